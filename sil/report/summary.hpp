// summary.json (DESIGN.md section 5) and the check of a scenario's `expect` block.
#pragma once

#include "scenario/scenario.hpp"
#include "sim/run_result.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace oa::sil
{

// The summary as JSON, keys in the order DESIGN.md lists them, except that the two fields that
// depend on the wall clock (wall_time_s, realtime_factor) come last, after events, so that the
// deterministic part is a prefix. Nullable fields are null when not applicable. Times are
// rounded to 1 us and lengths to 1 um (deterministically), so the file reads well.
nlohmann::ordered_json summary_json(const run_result &r);

// The keys that depend on the wall clock and are left out when runs are compared.
const std::vector<std::string> &summary_wall_keys();

// Writes summary_json(r) to `path` (2-space indent, trailing newline). Throws usage_error when
// the file cannot be written.
void write_summary(const run_result &r, const std::string &path);

// One line for people: "default: rejoined, final deviation 4.2 mm, 14 turns, 31 advances,
// sim 95.3 s, 412x real time".
std::string summary_line(const run_result &r);

// The expectations of `e` that `r` does not meet, one message each ("outcome: expected
// rejoined, got collision"); empty when all hold (or none is set).
std::vector<std::string> check_expect(const expectation &e, const run_result &r);

} // namespace oa::sil
