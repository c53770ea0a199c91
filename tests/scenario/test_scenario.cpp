// Scenario files: every kind of error names the key's JSON path; valid files load with the
// documented defaults; the geometry helpers give the footprints the world and camera use.
#include "error_of.hpp"
#include "scenario/scenario.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

using oa::sil::parse_scenario_text;
using oa::sil::scenario;
using oa::sil::scenario_error;

namespace
{

const char *minimal = R"({"name": "m"})";

const char *full = R"({
  "name": "single_box_centre",
  "description": "the DESIGN.md example",
  "seed": 7,
  "duration_s": 300,
  "vehicle": {"x_m": 0.5, "y_m": 0.01, "heading_deg": 2.0},
  "host": {"speed_m_s": 0.2},
  "camera": "geometric",
  "aisle": {"left_m": 1.2, "right_m": -1.4},
  "obstacles": [
    {"shape": "box", "x_m": 3.0, "y_m": 0.05, "length_m": 0.3, "width_m": 0.4,
     "height_m": 0.5, "yaw_deg": 30, "material": "matt_black"},
    {"shape": "cylinder", "x_m": 5.0, "y_m": -0.2, "radius_m": 0.15, "height_m": 0.9,
     "material": "steel"},
    {"shape": "polygon", "points_m": [[7.0, 0.1], [7.3, 0.2], [7.2, -0.2]], "height_m": 0.3,
     "material": "cardboard", "motion": [{"t_s": 20, "x_m": 7.0, "y_m": 0.5}]}
  ],
  "walls": [{"from_m": [0, 1.5], "to_m": [20, 1.5], "height_m": 2.0, "texture": "uniform_bars"}],
  "floor_markings": [{"shape": "box", "x_m": 2.0, "y_m": 0.0, "length_m": 0.3, "width_m": 0.6,
                      "albedo": 0.95}],
  "overrides": {"fw": {"enough_advances": 15, "a_priori_side": -1},
                "vehicle": {"wheel_diameter_ratio": 1.002}},
  "expect": {"outcome": "rejoined", "max_final_deviation_m": 0.02, "collision": false,
             "avoid_side": "right", "host_reacquired": true}
})";

} // namespace

TEST(Scenario, FullExampleLoadsEveryField)
{
	const scenario sc = parse_scenario_text(full, "full.json");
	EXPECT_EQ(sc.name, "single_box_centre");
	EXPECT_EQ(sc.source, "full.json");
	EXPECT_EQ(sc.seed, 7u);
	EXPECT_DOUBLE_EQ(sc.duration_s, 300.0);
	EXPECT_DOUBLE_EQ(sc.vehicle_x_m, 0.5);
	EXPECT_DOUBLE_EQ(sc.vehicle_y_m, 0.01);
	EXPECT_DOUBLE_EQ(sc.vehicle_heading_deg, 2.0);
	EXPECT_DOUBLE_EQ(sc.host_speed_m_s, 0.2);
	EXPECT_EQ(sc.camera, "geometric");
	EXPECT_DOUBLE_EQ(sc.aisle_left_m, 1.2);
	EXPECT_DOUBLE_EQ(sc.aisle_right_m, -1.4);
	ASSERT_EQ(sc.obstacles.size(), 3u);
	EXPECT_EQ(sc.obstacles[0].shape, oa::sil::shape_kind::box);
	EXPECT_DOUBLE_EQ(sc.obstacles[0].yaw_deg, 30.0);
	EXPECT_EQ(sc.obstacles[0].material, "matt_black");
	EXPECT_EQ(sc.obstacles[1].shape, oa::sil::shape_kind::cylinder);
	EXPECT_DOUBLE_EQ(sc.obstacles[1].radius_m, 0.15);
	EXPECT_EQ(sc.obstacles[2].shape, oa::sil::shape_kind::polygon);
	ASSERT_EQ(sc.obstacles[2].points_m.size(), 3u);
	ASSERT_EQ(sc.obstacles[2].motion.size(), 1u);
	EXPECT_DOUBLE_EQ(sc.obstacles[2].motion[0].y_m, 0.5);
	ASSERT_EQ(sc.walls.size(), 1u);
	EXPECT_EQ(sc.walls[0].texture, "uniform_bars");
	EXPECT_DOUBLE_EQ(sc.walls[0].thickness_m, 0.1);
	ASSERT_EQ(sc.floor_markings.size(), 1u);
	EXPECT_DOUBLE_EQ(sc.floor_markings[0].albedo, 0.95);
	// overrides keep the file's order, not alphabetical
	ASSERT_EQ(sc.overrides_fw.size(), 2u);
	EXPECT_EQ(sc.overrides_fw[0].first, "enough_advances");
	EXPECT_EQ(sc.overrides_fw[1].first, "a_priori_side");
	EXPECT_DOUBLE_EQ(sc.overrides_fw[1].second, -1.0);
	ASSERT_EQ(sc.overrides_vehicle.size(), 1u);
	EXPECT_DOUBLE_EQ(sc.overrides_vehicle[0].second, 1.002);
	EXPECT_EQ(*sc.expect.outcome, "rejoined");
	EXPECT_DOUBLE_EQ(*sc.expect.max_final_deviation_m, 0.02);
	EXPECT_FALSE(*sc.expect.collision);
	EXPECT_EQ(*sc.expect.avoid_side, "right");
	EXPECT_FALSE(sc.expect.detected.has_value());
}

TEST(Scenario, OmittedKeysTakeTheSchemaDefaults)
{
	const scenario sc = parse_scenario_text(minimal, "m.json");
	const auto &d = oa::sil::scenario_schema()["properties"];
	EXPECT_EQ(sc.seed, d["seed"]["default"].get<std::uint64_t>());
	EXPECT_DOUBLE_EQ(sc.duration_s, d["duration_s"]["default"].get<double>());
	EXPECT_DOUBLE_EQ(sc.host_speed_m_s,
			 d["host"]["properties"]["speed_m_s"]["default"].get<double>());
	EXPECT_EQ(sc.camera, d["camera"]["default"].get<std::string>());
	EXPECT_DOUBLE_EQ(sc.aisle_left_m,
			 d["aisle"]["properties"]["left_m"]["default"].get<double>());
	EXPECT_DOUBLE_EQ(sc.aisle_right_m,
			 d["aisle"]["properties"]["right_m"]["default"].get<double>());
	const auto &w = d["walls"]["items"]["properties"];
	EXPECT_DOUBLE_EQ(oa::sil::wall{}.height_m, w["height_m"]["default"].get<double>());
	EXPECT_DOUBLE_EQ(oa::sil::wall{}.thickness_m, w["thickness_m"]["default"].get<double>());
	const auto &defs = oa::sil::scenario_schema()["$defs"];
	EXPECT_EQ(oa::sil::obstacle{}.material, defs["material"]["default"].get<std::string>());
	EXPECT_EQ(oa::sil::obstacle{}.texture, defs["texture"]["default"].get<std::string>());
	EXPECT_DOUBLE_EQ(oa::sil::marking{}.albedo,
			 defs["box_marking"]["properties"]["albedo"]["default"].get<double>());
	EXPECT_TRUE(sc.obstacles.empty());
	EXPECT_TRUE(sc.expect.empty());
}

TEST(Scenario, UnknownKeyIsNamedWithItsPath)
{
	EXPECT_EQ(
	    error_of(R"({"name": "a", "obstacles": [{"shape": "box", "x_m": 1, "y_m": 0,
		"length_m": 0.2, "width_m": 0.2, "height_m": 0.3, "colour": "red"}]})"),
	    "t.json: unknown key 'colour' at obstacles[0] (allowed: shape, x_m, y_m, length_m, "
	    "width_m, height_m, yaw_deg, material, texture, motion)");
	EXPECT_NE(error_of(R"({"name": "a", "speed": 1})").find("unknown key 'speed' at top level"),
		  std::string::npos);
	EXPECT_NE(
	    error_of(R"({"name": "a", "host": {"speed": 1}})").find("unknown key 'speed' at host"),
	    std::string::npos);
	// a key of another shape is unknown for this shape
	EXPECT_NE(error_of(R"({"name": "a", "obstacles": [{"shape": "cylinder", "x_m": 1, "y_m": 0,
		"radius_m": 0.2, "height_m": 0.3, "yaw_deg": 10}]})")
		      .find("unknown key 'yaw_deg' at obstacles[0]"),
		  std::string::npos);
}

TEST(Scenario, WrongTypeIsNamedWithItsPath)
{
	EXPECT_EQ(error_of(R"({"name": "a", "duration_s": "long"})"),
		  "t.json: duration_s: must be a number, got a string 'long'");
	EXPECT_EQ(error_of(R"({"name": "a", "seed": 1.5})"),
		  "t.json: seed: must be an integer, got a number 1.5");
	EXPECT_EQ(error_of(R"({"name": "a", "walls": [{"from_m": [0, 1], "to_m": [1, "x"]}]})"),
		  "t.json: walls[0].to_m[1]: must be a number, got a string 'x'");
	EXPECT_EQ(error_of(R"({"name": "a", "expect": {"collision": 0}})"),
		  "t.json: expect.collision: must be a boolean, got an integer 0");
	EXPECT_EQ(error_of(R"({"name": "a", "overrides": {"fw": {"enough_advances": "15"}}})"),
		  "t.json: overrides.fw.enough_advances: must be a number, got a string '15'");
	EXPECT_EQ(error_of(R"([1, 2])"), "t.json: must be an object, got an array");
}

TEST(Scenario, OutOfRangeIsNamedWithItsPathAndLimit)
{
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"shape": "box", "x_m": 1, "y_m": 0,
		"length_m": 0.2, "width_m": 0.2, "height_m": 0.3},
		{"shape": "cylinder", "x_m": 1, "y_m": 0, "radius_m": 0.1, "height_m": -0.2}]})"),
		  "t.json: obstacles[1].height_m: must be > 0, got -0.2");
	EXPECT_EQ(error_of(R"({"name": "a", "host": {"speed_m_s": 2.5}})"),
		  "t.json: host.speed_m_s: must be <= 2, got 2.5");
	EXPECT_EQ(error_of(R"({"name": "a", "duration_s": 0})"),
		  "t.json: duration_s: must be > 0, got 0");
	EXPECT_EQ(error_of(R"({"name": "a", "floor_markings": [{"shape": "box", "x_m": 1, "y_m": 0,
		"length_m": 0.2, "width_m": 0.2, "albedo": 1.5}]})"),
		  "t.json: floor_markings[0].albedo: must be <= 1, got 1.5");
	EXPECT_EQ(error_of(R"({"name": "a", "aisle": {"right_m": 0.2}})"),
		  "t.json: aisle.right_m: must be < 0, got 0.2");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"shape": "polygon",
		"points_m": [[0, 0], [1, 0]], "height_m": 1}]})"),
		  "t.json: obstacles[0].points_m: must have at least 3 items, got 2");
}

TEST(Scenario, ChecksBeyondTheSchemaNameTheirPath)
{
	EXPECT_EQ(error_of(R"({"name": "a", "vehicle": {"y_m": 2}})"),
		  "t.json: vehicle.y_m: must lie inside the aisle [-1.5, 1.5], got 2");
	EXPECT_EQ(
	    error_of(R"({"name": "a", "obstacles": [{"shape": "box", "x_m": 1, "y_m": 0,
		"length_m": 0.2, "width_m": 0.2, "height_m": 0.3,
		"motion": [{"t_s": 20, "x_m": 1, "y_m": 1}, {"t_s": 10, "x_m": 1, "y_m": 0}]}]})"),
	    "t.json: obstacles[0].motion[1].t_s: must be greater than the previous waypoint's "
	    "20, got 10");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"shape": "polygon",
		"points_m": [[0, 0], [1, 0], [0, 1], [1, 1]], "height_m": 1}]})"),
		  "t.json: obstacles[0].points_m: must be a convex polygon without repeated or "
		  "collinear vertices");
	EXPECT_EQ(error_of(R"({"name": "a", "walls": [{"from_m": [1, 1], "to_m": [1, 1]}]})"),
		  "t.json: walls[0]: from_m and to_m must be at least 1 mm apart");
}

TEST(Scenario, MissingRequiredKeyIsNamed)
{
	EXPECT_EQ(error_of(R"({"seed": 1})"), "t.json: top level: missing required key 'name'");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"shape": "box", "x_m": 1, "y_m": 0,
		"length_m": 0.2, "width_m": 0.2}]})"),
		  "t.json: obstacles[0]: missing required key 'height_m'");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"x_m": 1}]})"),
		  "t.json: obstacles[0]: missing required key 'shape'");
	EXPECT_EQ(error_of(R"({"name": "a", "walls": [{"from_m": [0, 1]}]})"),
		  "t.json: walls[0]: missing required key 'to_m'");
}

TEST(Scenario, BadEnumListsTheAllowedValues)
{
	EXPECT_EQ(error_of(R"({"name": "a", "camera": "fisheye"})"),
		  "t.json: camera: must be one of rendered, geometric, got 'fisheye'");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{"shape": "cone"}]})"),
		  "t.json: obstacles[0].shape: must be one of box, cylinder, polygon, got 'cone'");
	EXPECT_EQ(
	    error_of(R"({"name": "a", "obstacles": [{"shape": "cylinder", "x_m": 1, "y_m": 0,
		"radius_m": 0.2, "height_m": 0.3, "material": "velvet"}]})"),
	    "t.json: obstacles[0].material: must be one of matt_black, cardboard, wood, steel, "
	    "copper, plastic, painted, gloss_white, got 'velvet'");
	EXPECT_EQ(
	    error_of(R"({"name": "a", "expect": {"outcome": "won"}})"),
	    "t.json: expect.outcome: must be one of no_obstacle, rejoined, halted_cannot_pass, "
	    "halted_fault, collision, timeout, got 'won'");
	EXPECT_EQ(error_of(R"({"name": "has space"})"),
		  "t.json: name: must match ^[A-Za-z0-9_.-]{1,64}$, got 'has space'");
}

TEST(Scenario, MalformedJsonGivesLineAndColumn)
{
	const auto e = error_of("{\n  \"name\": \"a\",\n  \"seed\": ,\n}");
	EXPECT_TRUE(
	    std::regex_search(e, std::regex("^t\\.json: malformed JSON: .*line 3, column 11")))
	    << e;
	EXPECT_NE(error_of("").find("malformed JSON"), std::string::npos);
	EXPECT_NE(error_of("{\"name\": \"a\"} trailing").find("malformed JSON"), std::string::npos);
}

TEST(Scenario, DuplicateKeyIsAnErrorNamingItsPath)
{
	EXPECT_EQ(error_of(R"({"name": "a", "host": {"speed_m_s": 0.1, "speed_m_s": 0.3}})"),
		  "t.json: duplicate key 'speed_m_s' at host");
	EXPECT_EQ(error_of(R"({"name": "a", "obstacles": [{}, {"x_m": 1, "x_m": 2}]})"),
		  "t.json: duplicate key 'x_m' at obstacles[1]");
	EXPECT_EQ(error_of(R"({"name": "a", "name": "b"})"),
		  "t.json: duplicate key 'name' at top level");
}

TEST(Scenario, UnknownFaultKindIsRejectedNamingTheKinds)
{
	const auto e = error_of(R"({"name": "a", "faults": [{"t_s": 12, "kind": "camera_freeze",
		"duration_s": 2.0}]})");
	EXPECT_EQ(e.rfind("t.json: faults[0].kind: must be one of camera_off, camera_stuck,", 0),
		  0u)
	    << e;
	EXPECT_NE(e.find("got 'camera_freeze'"), std::string::npos) << e;
	EXPECT_EQ(error_of(R"({"name": "a", "faults": []})"), "");
}

TEST(Scenario, FaultEntriesTakeTheirKindsParametersAndDefaults)
{
	const scenario sc = parse_scenario_text(R"({"name": "a", "faults": [
		{"kind": "camera_slow", "t_s": 1, "duration_s": 2},
		{"kind": "camera_dark", "t_s": 1, "duration_s": 2, "gain": 0.25},
		{"kind": "camera_saturated", "t_s": 1, "duration_s": 2},
		{"kind": "encoder_jump", "t_s": 3.5, "wheel": "right", "counts": -100,
		 "after_phase": "recover"},
		{"kind": "brown_out", "t_s": 4, "duration_s": 0.1, "corrupt_nv": true}]})",
						"t.json");
	ASSERT_EQ(sc.faults.size(), 5u);
	const auto &defs = oa::sil::scenario_schema()["$defs"];
	EXPECT_EQ(sc.faults[0].kind, "camera_slow");
	EXPECT_EQ(sc.faults[0].factor,
		  defs["fault_camera_slow"]["properties"]["factor"]["default"].get<int>());
	EXPECT_DOUBLE_EQ(sc.faults[1].gain, 0.25);
	EXPECT_EQ(sc.faults[2].level,
		  defs["fault_camera_saturated"]["properties"]["level"]["default"].get<int>());
	EXPECT_EQ(sc.faults[3].wheel, "right");
	EXPECT_EQ(sc.faults[3].counts, -100);
	EXPECT_EQ(sc.faults[3].after_phase, "recover");
	EXPECT_DOUBLE_EQ(sc.faults[3].t_s, 3.5);
	EXPECT_DOUBLE_EQ(sc.faults[3].duration_s, 0.0);
	EXPECT_TRUE(sc.faults[4].corrupt_nv);
	EXPECT_EQ(oa::sil::fault_kinds().size(), 19u);
}

TEST(Scenario, BadFaultEntriesAreNamedWithTheirPath)
{
	EXPECT_EQ(error_of(R"({"name": "a", "faults": [{"kind": "bumper", "t_s": 1,
		"duration_s": 1}, {"kind": "wheel_blocked", "t_s": -1, "duration_s": 1}]})"),
		  "t.json: faults[1].t_s: must be >= 0, got -1");
	EXPECT_EQ(error_of(R"({"name": "a", "faults": [{"kind": "serial_garbage", "t_s": 1,
		"duration_s": 1, "rate_bytes_s": 0}]})"),
		  "t.json: faults[0].rate_bytes_s: must be > 0, got 0");
	EXPECT_EQ(error_of(R"({"name": "a", "faults": [{"kind": "bumper", "t_s": 1}]})"),
		  "t.json: faults[0].duration_s: must be > 0 for a bumper fault, got 0");
	EXPECT_EQ(error_of(R"({"name": "a", "faults": [{"kind": "encoder_noisy", "t_s": 1,
		"duration_s": 1, "amplitude_counts": 1.5}]})"),
		  "t.json: faults[0].amplitude_counts: must be an integer, got a number 1.5");
}

TEST(Scenario, UnreadableFileIsNamed)
{
	try {
		oa::sil::load_scenario("no/such/file.json");
		FAIL() << "no exception";
	} catch (const scenario_error &e) {
		EXPECT_STREQ(e.what(), "no/such/file.json: cannot open the scenario file");
	}
}

TEST(Scenario, ScenarioErrorIsAUsageError)
{
	// oa-sil maps usage_error to exit code 2
	EXPECT_THROW(parse_scenario_text("{", "x"), oa::sil::usage_error);
}

TEST(ScenarioGeometry, BoxFootprintIsRotatedAboutItsCentreAnticlockwise)
{
	oa::sil::obstacle o;
	o.shape = oa::sil::shape_kind::box;
	o.x_m = 3.0;
	o.y_m = 1.0;
	o.length_m = 0.4;
	o.width_m = 0.2;
	o.yaw_deg = 90.0;
	const auto p = oa::sil::obstacle_footprint(o, 0.0);
	ASSERT_EQ(p.size(), 4u);
	// yaw 90: the length lies along y. Corner (-l/2, -w/2) -> (3 + 0.1, 1 - 0.2)
	EXPECT_NEAR(p[0][0], 3.1, 1e-12);
	EXPECT_NEAR(p[0][1], 0.8, 1e-12);
	EXPECT_NEAR(p[2][0], 2.9, 1e-12);
	EXPECT_NEAR(p[2][1], 1.2, 1e-12);
}

TEST(ScenarioGeometry, PolygonFootprintIsMadeAnticlockwise)
{
	oa::sil::obstacle o;
	o.shape = oa::sil::shape_kind::polygon;
	o.points_m = {{0, 0}, {0, 1}, {1, 0}}; // clockwise
	const auto p = oa::sil::obstacle_footprint(o, 0.0);
	double area2 = 0;
	for (std::size_t i = 0; i < p.size(); ++i) {
		area2 += p[i][0] * p[(i + 1) % 3][1] - p[(i + 1) % 3][0] * p[i][1];
	}
	EXPECT_NEAR(area2, 1.0, 1e-12);
}

TEST(ScenarioGeometry, MotionIsLinearFromTheDeclaredPoseThroughTheWaypoints)
{
	oa::sil::obstacle o;
	o.shape = oa::sil::shape_kind::cylinder;
	o.x_m = 2.0;
	o.y_m = 1.0;
	o.radius_m = 0.1;
	o.motion = {{10.0, 2.0, 1.0}, {20.0, 2.0, 0.0}, {30.0, 4.0, 0.0}};
	auto at = [&](double t) { return oa::sil::obstacle_offset_at(o, t); };
	EXPECT_DOUBLE_EQ(at(0.0)[1], 0.0);
	EXPECT_DOUBLE_EQ(at(5.0)[1], 0.0); // first waypoint where declared: stands still
	EXPECT_DOUBLE_EQ(at(15.0)[1], -0.5);
	EXPECT_DOUBLE_EQ(at(25.0)[0], 1.0);
	EXPECT_DOUBLE_EQ(at(25.0)[1], -1.0);
	EXPECT_DOUBLE_EQ(at(99.0)[0], 2.0); // stays at the last waypoint
	const auto f = oa::sil::obstacle_footprint(o, 15.0, 4);
	ASSERT_EQ(f.size(), 4u);
	EXPECT_NEAR(f[0][0], 2.1, 1e-12);
	EXPECT_NEAR(f[0][1], 0.5, 1e-12);
}

TEST(ScenarioGeometry, WallFootprintHasItsThicknessAroundTheLine)
{
	oa::sil::wall w;
	w.from_m = {0.0, 1.5};
	w.to_m = {10.0, 1.5};
	w.thickness_m = 0.2;
	const auto p = oa::sil::wall_footprint(w);
	ASSERT_EQ(p.size(), 4u);
	EXPECT_NEAR(p[0][0], 0.0, 1e-12);
	EXPECT_NEAR(p[0][1], 1.4, 1e-12);
	EXPECT_NEAR(p[2][0], 10.0, 1e-12);
	EXPECT_NEAR(p[2][1], 1.6, 1e-12);
}
