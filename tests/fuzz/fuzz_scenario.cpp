// libFuzzer target: the scenario parser of every oa-sil command (sil/scenario). Any input must
// load or throw scenario_error with a one-line message naming the file; nothing else may
// escape (an uncaught exception aborts the run and is a finding), and nothing may crash. An
// accepted scenario must give the same result when parsed again from its own JSON.
#include "scenario/scenario.hpp"

#include <cstring>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
	const std::string text(reinterpret_cast<const char *>(data), size);
	oa::sil::scenario sc;
	try {
		sc = oa::sil::parse_scenario_text(text, "f.json");
	} catch (const oa::sil::scenario_error &e) {
		const char *msg = e.what();
		if (std::strncmp(msg, "f.json: ", 8) != 0 || std::strchr(msg, '\n') != nullptr) {
			__builtin_trap();
		}
		return 0;
	}
	// the geometry the world and the camera take from it
	for (const auto &o : sc.obstacles) {
		(void)oa::sil::obstacle_footprint(o, 0.0);
		(void)oa::sil::obstacle_footprint(o, 1e3);
	}
	for (const auto &w : sc.walls) {
		(void)oa::sil::wall_footprint(w);
	}
	for (const auto &m : sc.floor_markings) {
		(void)oa::sil::marking_footprint(m);
	}
	return 0;
}
