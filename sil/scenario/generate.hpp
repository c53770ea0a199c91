// Generated scenario families (oa-sil generate, sil/README.md "Generated scenario families"):
// N scenario files of one family, sizes, positions, materials, host speed drawn from the
// documented ranges with the splitmix64 streams of sil/world/noise.hpp, each with an `expect`
// block computed from the geometry (judge_geometry), never from running the firmware.
#pragma once

#include "scenario/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace oa::sil
{

// The families, in the order oa-sil generate lists them.
const std::vector<std::string> &generator_families();

// What the geometry says about a scenario. The solids (obstacles at their place after their
// motion, walls) that lie ahead of the vehicle inside the aisle are grouped into clusters
// (solids less than one vehicle length apart along x); in each cluster the widest free lateral
// interval inside the aisle (aisle.right_m .. aisle.left_m) is measured.
//   pass:      every cluster leaves at least vehicle width + 2 * margin -> rejoined, no collision
//   blocked:   some cluster leaves less than the vehicle width -> halted_cannot_pass, no collision
//   ambiguous: in between (the generator draws again)
//   clear:     nothing ahead in the aisle
struct geometry_verdict {
	enum class kind { clear, pass, blocked, ambiguous } verdict = kind::clear;
	double narrowest_widest_gap_m = 0.0; // the smallest over clusters of the widest free gap
	int clusters = 0;
};
geometry_verdict judge_geometry(const scenario &sc, double vehicle_width_m, double margin_m);

// Side margin the generator's expectation rule asks for on each side of the vehicle.
constexpr double generator_margin_m = 0.05;

struct generate_options {
	std::string family;
	int n = 1;
	std::uint64_t seed = 1;
	std::string camera = "geometric"; // or "rendered"
	std::string noise = "realistic";  // world.noise of every file
};

// The files of a family: (file name without ".json", document), deterministic in the options.
// Throws usage_error for an unknown family (naming FAMILY), n out of 1..100000 ("--n"), an
// unknown camera ("--camera") or noise preset ("--noise").
std::vector<std::pair<std::string, nlohmann::ordered_json>>
generate_family(const generate_options &opt);

} // namespace oa::sil
