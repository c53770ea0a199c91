// The scenario file of DESIGN.md section 5, as the harness holds it after loading.
//
// A scenario file is JSON checked against sil/scenario/schema.json, the single source of truth
// for key names, types and ranges: unknown keys, wrong types, out-of-range values and missing
// required keys are errors naming the key's JSON path ("obstacles[1].height_m: must be > 0, got
// -0.2"). Keys the file omits take the defaults written here (and in schema.json's "default");
// nothing the file sets is ever replaced by a default.
//
// Coordinates: world x along the guide path, y to the left, metres; angles in degrees in the
// file and here (the simulation converts); heading anticlockwise positive.
#pragma once

#include "common/error.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace oa::sil
{

// Bad scenario input throws scenario_error (common/error.hpp), naming the file and JSON path.

using point2 = std::array<double, 2>; // {x_m, y_m}

enum class shape_kind { box, cylinder, polygon };

// A motion waypoint: the obstacle's reference point (box/cylinder centre, or the polygon's
// first point) is at (x_m, y_m) at t_s; between waypoints it moves linearly in time; before
// the first waypoint it stands where declared; after the last it stays there.
struct waypoint {
	double t_s = 0.0;
	double x_m = 0.0;
	double y_m = 0.0;
};

struct obstacle {
	shape_kind shape = shape_kind::box;
	// box and cylinder: centre; polygon: unused (points_m are absolute at t = 0).
	double x_m = 0.0;
	double y_m = 0.0;
	double length_m = 0.0;	      // box: along its yaw
	double width_m = 0.0;	      // box: across its yaw
	double radius_m = 0.0;	      // cylinder
	std::vector<point2> points_m; // polygon: 3..64 vertices, any winding, simple
	double height_m = 0.0;	      // > 0, for the camera
	double yaw_deg = 0.0;	      // box only: anticlockwise rotation of its length from world x
	std::string material =
	    "painted"; // matt_black cardboard wood steel copper plastic painted gloss_white
	std::string texture = "none"; // none uniform_bars text
	std::vector<waypoint> motion; // empty: static; otherwise a kinematic body, t_s increasing
};

struct wall {
	point2 from_m{};
	point2 to_m{};
	double height_m = 2.0;
	double thickness_m = 0.1; // centred on the from-to line
	std::string material = "painted";
	std::string texture = "none";
};

// A flat patch on the floor, never an obstacle: a box (centre, length along yaw, width across)
// or a polygon.
struct marking {
	shape_kind shape = shape_kind::box; // box or polygon
	double x_m = 0.0;
	double y_m = 0.0;
	double length_m = 0.0;
	double width_m = 0.0;
	double yaw_deg = 0.0;
	std::vector<point2> points_m;
	double albedo = 0.9;   // 0..1
	bool specular = false; // spilt liquid
};

// A fault injected at t_s for duration_s (sil/README.md, Fault injection, lists the kinds, what
// each models and the firmware's detection bound; sil/sim/faults.hpp injects them). Only the
// fields of its kind are read; the others keep these defaults (schema.json's).
struct fault {
	std::string kind; // camera_off, camera_stuck, ..., brown_out (schema.json $defs fault_*)
	double t_s = 0.0; // from the start of the run, or from the first entry into after_phase
	double duration_s = 0.0;
	// after_phase: empty, t_s from the start; else "turn", "margin", "advance" or "recover"
	// (the firmware's avoidance phase names)
	std::string after_phase;
	std::string wheel = "left";  // encoder_*, hctl_*, wheel_blocked: "left" or "right"
	int factor = 4;		     // camera_slow: frame period x factor
	double gain = 0.0;	     // camera_dark: every pixel x gain (default 0.02)
	int level = 252;	     // camera_saturated: every pixel at least this
	std::int32_t counts = 4096;  // encoder_jump: the step, counts
	int amplitude_counts = 50;   // encoder_noisy: +/- offset, counts
	int xor_mask = 0x10;	     // hctl_readback: bits flipped in each byte read
	double rate_bytes_s = 100.0; // serial_garbage: mean bytes per second
	int bytes = 64;		     // serial_burst: bytes
	bool corrupt_nv = false;     // brown_out: the flash page is corrupted too
};

// The kinds a scenario may name, in schema order.
const std::vector<std::string> &fault_kinds();

// What a run is expected to give; each item unset is not checked. Checked by check_expect()
// (sil/report/expect.hpp) against the run's summary.
struct expectation {
	std::optional<std::string> outcome; // one of the summary outcomes
	std::optional<bool> collision;
	std::optional<bool> host_reacquired;
	std::optional<bool> detected;		     // first_detection_s is (not) null
	std::optional<double> max_final_deviation_m; // |final_deviation_m| <= this
	std::optional<double> max_abs_deviation_m;   // |max_deviation_m| <= this
	std::optional<std::string> avoid_side;	 // "left" (max_deviation_m > 0) or "right" (< 0)
	std::optional<int> max_false_detections; // false_detections <= this
	std::optional<double> max_rejoin_time_s; // rejoin_time_s not null and <= this
	// A recorded expected failure and its reason ("thesis 9.2: ..."): the expectations are
	// still checked and reported, but a failure does not fail run or sweep (counted apart).
	std::optional<std::string> known_failure;
	bool empty() const
	{
		return !outcome && !collision && !host_reacquired && !detected &&
		       !max_final_deviation_m && !max_abs_deviation_m && !avoid_side &&
		       !max_false_detections && !max_rejoin_time_s;
	}
};

// An ordered name -> number map, in file order (overrides.fw, overrides.vehicle). The
// simulation validates the names when it sets up and throws scenario_error naming
// "overrides.fw.<name>" / "overrides.vehicle.<name>" for one it does not know.
using override_map = std::vector<std::pair<std::string, double>>;

// The simulated vehicle's body when overrides.vehicle does not set length_m / width_m (the
// defaults of vehicle_params in sil/world/vehicle.hpp; a test keeps them equal): the parser
// checks that the body starts inside the aisle and clear of every obstacle and wall.
inline constexpr double default_vehicle_length_m = 1.0;
inline constexpr double default_vehicle_width_m = 0.5;

struct scenario {
	std::string source;	   // the file it came from (or the name given to parse_scenario)
	std::string name;	   // required; [A-Za-z0-9_.-]+, used as the default output folder
	std::uint64_t seed = 1;	   // every random source of the run derives from it
	double duration_s = 120.0; // simulated time limit: (0, 3600]
	double vehicle_x_m = 0.0;
	double vehicle_y_m = 0.0;
	double vehicle_heading_deg = 0.0;
	double host_speed_m_s = 0.1;	 // [0, 2]
	std::string camera = "rendered"; // "rendered" or "geometric"
	// The named optics set overrides.optics starts from (sil/render/scenario_scene.hpp
	// optics_profile): "harness" (struct optics' defaults) or "thesis" (thesis 5.1-5.2).
	std::string optics = "harness";
	// The processor-time model (sil/sim/timing.hpp): "modern" (none) or "8031".
	std::string timing = "modern";
	bool timing_explicit = false; // the file names "timing" (summary.json then has "timing")
	std::int64_t timing_scan_cycles = 194096; // uCsim, ctest mcs51_scan_cycles
	std::int64_t timing_clock_hz = 12000000;
	std::int64_t timing_baud = 4800;
	std::int64_t timing_report_bytes = 254; // the listing's AGV STATUS REPORT
	// 1: a poll's scans after the first clear one cost no processor time (the listing's
	// triplescan stops there); 0: every scan costs timing_scan_cycles.
	std::int64_t timing_triplescan = 0;
	double aisle_left_m = 1.5; // > aisle_right_m
	double aisle_right_m = -1.5;
	std::vector<obstacle> obstacles;
	std::vector<wall> walls;
	std::vector<marking> floor_markings;
	std::vector<fault> faults; // in file order
	override_map overrides_fw;
	override_map overrides_vehicle;
	override_map overrides_optics; // overrides.optics: struct optics fields (sil/render checks)
	override_map overrides_render; // overrides.render: struct render_params fields
	std::string world_noise = "none";   // world.noise: preset of sil/world/noise.hpp
	override_map world_noise_overrides; // world.noise_overrides, in file order
	expectation expect;
};

// Parses and validates one scenario document. `source_name` prefixes every error message
// ("<source_name>: obstacles[1].height_m: must be > 0, got -0.2"). Throws scenario_error.
// The ordered_json form keeps the file's key order (overrides are applied in that order and
// errors name the first offending key in the file); the json form sorts keys.
scenario parse_scenario(const nlohmann::ordered_json &doc, const std::string &source_name);
scenario parse_scenario(const nlohmann::json &doc, const std::string &source_name);

// Bounds of a scenario's text: its size in bytes (a file or a logged scenario; a larger one,
// or /dev/zero, is rejected before it is parsed) and the nesting depth of its JSON.
inline constexpr std::size_t max_scenario_bytes = 4u << 20; // 4 MiB
inline constexpr std::size_t max_scenario_depth = 64;

// Parses JSON text (line and column in the error for malformed JSON; duplicate keys, numbers
// too large for a double and nesting deeper than max_scenario_depth rejected with their path)
// in time linear in its size, and validates it. Throws scenario_error.
scenario parse_scenario_text(const std::string &text, const std::string &source_name);

// Reads the file (at most max_scenario_bytes; errors for an unreadable or larger file, and
// for malformed JSON with line and column) and parses it. Throws scenario_error.
scenario load_scenario(const std::string &path);

// The JSON schema the files are checked against (sil/scenario/schema.json, compiled in).
const nlohmann::ordered_json &scenario_schema();

// Geometry helpers shared by the world, the camera and the report.
// Footprint (counter-clockwise polygon, world metres) of the obstacle at time t_s, following
// its motion; a cylinder is approximated by `cylinder_sides` sides (its vertices on the circle).
std::vector<point2> obstacle_footprint(const obstacle &o, double t_s, int cylinder_sides = 32);
// Offset of the obstacle's reference point at t_s from where it is declared (motion).
point2 obstacle_offset_at(const obstacle &o, double t_s);
// The obstacle's reference point (box or cylinder centre, the polygon's first point) at t_s:
// where it is declared plus obstacle_offset_at().
point2 obstacle_position_at(const obstacle &o, double t_s);
// Footprint of a wall: the rectangle of its thickness around from-to, counter-clockwise.
std::vector<point2> wall_footprint(const wall &w);
// Footprint of a floor marking, counter-clockwise.
std::vector<point2> marking_footprint(const marking &m);

const char *to_string(shape_kind s);

} // namespace oa::sil
