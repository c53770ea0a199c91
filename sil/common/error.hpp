// The harness's error types, shared by every sil/ library and the oa-sil commands. The lowest
// layer of the harness: it depends on nothing but the standard library.
#pragma once

#include <stdexcept>

namespace oa::sil
{

// Thrown for bad input (a file that cannot be read, a value out of range): oa-sil prints
// "oa-sil: <message>" and exits 2.
struct usage_error : std::runtime_error {
	using std::runtime_error::runtime_error;
};

// Bad scenario input: a file that cannot be read, malformed JSON, a schema violation, a fault
// kind not supported yet, or an override name the simulation does not know. The message names
// the file and the JSON path; oa-sil maps it to exit code 2.
struct scenario_error : usage_error {
	using usage_error::usage_error;
};

} // namespace oa::sil
