// Scenario input that used to crash or stall the tools: a number too large for a double, a
// file of unbounded size, parsing quadratic in the number of obstacles, deep nesting, a vehicle
// that starts inside an obstacle, a wall or outside the aisle. Each is an error naming the JSON
// path (oa-sil exits 2 with it), found in time linear in the input.
#include "error_of.hpp"
#include "scenario/scenario.hpp"
#include "world/vehicle.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

using oa::sil::parse_scenario_text;
using oa::sil::scenario_error;

namespace
{

std::string with_obstacle(const std::string &obstacle, const std::string &more = "")
{
	return R"({"name": "a", "obstacles": [)" + obstacle + "]" + more + "}";
}

// A scenario text with n obstacles (more than the schema allows, and incomplete: the parse is
// timed, the validation then rejects the array at once).
std::string many_obstacles(std::size_t n)
{
	std::string s = R"({"name": "many", "obstacles": [)";
	for (std::size_t i = 0; i < n; ++i) {
		s += std::string(i ? "," : "") + R"({"shape": "box"})";
	}
	return s + "]}";
}

double seconds_to_parse(const std::string &text)
{
	const auto t0 = std::chrono::steady_clock::now();
	const std::string e = error_of(text);
	const double s =
	    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
	EXPECT_NE(e.find("obstacles: must have at most 64 items"), std::string::npos) << e;
	return s;
}

} // namespace

TEST(ScenarioLimits, ANumberTooLargeForADoubleNamesItsPath)
{
	EXPECT_EQ(error_of(R"({"name": "a", "duration_s": 1e999})"),
		  "t.json: duration_s: number too large for a double, got '1e999'");
	EXPECT_EQ(error_of(with_obstacle(R"({"shape": "box", "x_m": 3, "y_m": -1e400,
		"length_m": 0.2, "width_m": 0.2, "height_m": 0.3})")),
		  "t.json: obstacles[0].y_m: number too large for a double, got '-1e400'");
	EXPECT_EQ(error_of(R"({"name": "a", "walls": [{"from_m": [0, 1], "to_m": [1, 1e999]}]})"),
		  "t.json: walls[0].to_m[1]: number too large for a double, got '1e999'");
	EXPECT_EQ(error_of("1e999"),
		  "t.json: top level: number too large for a double, got '1e999'");
	// an integer too long for 64 bits is a double (then out of the schema's range)
	EXPECT_EQ(error_of(R"({"name": "a", "seed": 123456789012345678901234567890})"),
		  "t.json: seed: must be <= 4294967295, got 1.2345678901234568e+29");
}

TEST(ScenarioLimits, MalformedJsonAndDuplicateKeysStillNameWhere)
{
	EXPECT_EQ(error_of("{\"name\": \"a\",\n \"seed\" 1}"),
		  "t.json: malformed JSON: parse error at line 2, column 9: syntax error while "
		  "parsing object separator - unexpected number literal; expected ':'");
	EXPECT_EQ(
	    error_of(
		R"({"name": "a", "obstacles": [{"shape": "box"}, {"shape": "box", "x_m": 1, "x_m": 2}]})"),
	    "t.json: duplicate key 'x_m' at obstacles[1]");
	EXPECT_EQ(error_of(R"({"name": "a", "name": "b"})"),
		  "t.json: duplicate key 'name' at top level");
}

TEST(ScenarioLimits, DeepNestingIsRejectedWithItsPath)
{
	const std::string deep = R"({"name": "a", "description": )" + std::string(100000, '[') +
				 std::string(100000, ']') + "}";
	const std::string e = error_of(deep);
	EXPECT_EQ(e.rfind("t.json: description", 0), 0u) << e;
	EXPECT_NE(e.find("nested deeper than 64 levels"), std::string::npos) << e;
}

TEST(ScenarioLimits, TextLargerThanTheBoundIsRejectedBeforeParsing)
{
	const std::string big(oa::sil::max_scenario_bytes + 1, ' ');
	EXPECT_EQ(error_of(big), "t.json: larger than 4194304 bytes, the limit of a scenario");
	const std::string path = ::testing::TempDir() + "oa_scenario_big.json";
	{
		std::ofstream f(path, std::ios::binary);
		f << R"({"name": "a", "description": ")"
		  << std::string(oa::sil::max_scenario_bytes, 'x') << "\"}";
	}
	try {
		oa::sil::load_scenario(path);
		FAIL() << "a file above the bound loaded";
	} catch (const scenario_error &e) {
		EXPECT_EQ(std::string(e.what()),
			  path + ": larger than 4194304 bytes, the limit of a scenario file");
	}
	std::remove(path.c_str());
}

TEST(ScenarioLimits, AnEndlessFileIsRejectedPromptly)
{
	const auto t0 = std::chrono::steady_clock::now();
	try {
		oa::sil::load_scenario("/dev/zero");
		FAIL() << "/dev/zero loaded";
	} catch (const scenario_error &e) {
		EXPECT_NE(std::string(e.what()).find("larger than 4194304 bytes"),
			  std::string::npos)
		    << e.what();
	}
	EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
		  5.0);
}

// Parsing is linear in the number of obstacles. nlohmann json's callback parser, used before,
// rescanned the obstacles array at the end of every obstacle: quadratic (2.4 s for 64 000
// obstacles and 45 s for 256 000 in oa-sil run). The reference is nlohmann's plain DOM parse
// of the same text, linear and with the same memory traffic (so that cache effects, which make
// 4x the obstacles take 8-14x as long on a loaded machine, cancel out): the scenario parser,
// duplicate-key and path tracking included, must stay within a small factor of it at 20 000
// and at 80 000 obstacles (the callback parser was 50x slower at 80 000).
TEST(ScenarioLimits, ParsingTimeIsLinearInTheNumberOfObstacles)
{
	for (std::size_t n : {20000u, 80000u}) {
		const std::string text = many_obstacles(n);
		ASSERT_LT(text.size(), oa::sil::max_scenario_bytes);
		// the fastest of 5 alternating runs each: other load on the machine only adds time
		double ours = 1e9, plain = 1e9;
		for (int k = 0; k < 5; ++k) {
			ours = std::min(ours, seconds_to_parse(text));
			const auto t0 = std::chrono::steady_clock::now();
			std::size_t parsed = 0;
			{
				const auto doc = nlohmann::ordered_json::parse(text);
				parsed = doc["obstacles"].size();
			} /* destroyed inside the timing, as the scenario parser's document is */
			plain = std::min(plain, std::chrono::duration<double>(
						    std::chrono::steady_clock::now() - t0)
						    .count());
			ASSERT_EQ(parsed, n);
		}
		std::printf("%zu obstacles: %.4f s, nlohmann's DOM parse %.4f s, ratio %.1f\n", n,
			    ours, plain, ours / plain);
		EXPECT_LT(ours, 5.0 * plain) << n << " obstacles: not linear";
	}
}

TEST(ScenarioLimits, AVehicleStartingInsideAnObstacleIsRejected)
{
	const std::string box = R"({"shape": "box", "x_m": 0.3, "y_m": 0.1, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5})";
	const std::string e = error_of(with_obstacle(box));
	EXPECT_EQ(e.rfind("t.json: obstacles[0]: the vehicle's start (1 x 0.5 m at x 0, y 0, "
			  "heading 0 deg) overlaps this obstacle",
			  0),
		  0u)
	    << e;
	// the second obstacle is the one named
	const std::string clear = R"({"shape": "box", "x_m": 3, "y_m": 0, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5})";
	EXPECT_NE(error_of(with_obstacle(clear + "," + R"({"shape": "cylinder", "x_m": -0.6,
		"y_m": 0.2, "radius_m": 0.15, "height_m": 0.5})"))
		      .find("obstacles[1]: the vehicle's start"),
		  std::string::npos);
	EXPECT_NE(error_of(with_obstacle(R"({"shape": "polygon", "points_m": [[0.4, 0.2],
		[0.7, 0.2], [0.6, 0.5]], "height_m": 0.5})"))
		      .find("obstacles[0]: the vehicle's start"),
		  std::string::npos);
	// a wall across the vehicle
	EXPECT_NE(error_of(R"({"name": "a", "walls": [{"from_m": [0.2, -1], "to_m": [0.2, 1]}]})")
		      .find("walls[0]: the vehicle's start"),
		  std::string::npos);
	// clear: just ahead of the front (x 0.5), beside the side (y 0.25), a cylinder off the
	// corner (its bounding square would touch the body, the circle does not)
	EXPECT_EQ(error_of(with_obstacle(R"({"shape": "box", "x_m": 0.66, "y_m": 0, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5})")),
		  "");
	EXPECT_EQ(
	    error_of(with_obstacle(R"({"shape": "box", "x_m": 0, "y_m": -0.41, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5})")),
	    "");
	EXPECT_EQ(error_of(with_obstacle(R"({"shape": "cylinder", "x_m": 0.6, "y_m": 0.35,
		"radius_m": 0.13, "height_m": 0.5})")),
		  "");
	// an obstacle that moves in later is not in the way at the start
	EXPECT_EQ(error_of(with_obstacle(R"({"shape": "box", "x_m": 3, "y_m": 0, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5, "motion": [{"t_s": 10, "x_m": 0, "y_m": 0}]})")),
		  "");
	// a smaller vehicle (overrides.vehicle) clears what the default one hits
	const std::string near = R"({"shape": "box", "x_m": 0.55, "y_m": 0, "length_m": 0.3,
		"width_m": 0.3, "height_m": 0.5})";
	EXPECT_NE(error_of(with_obstacle(near)), "");
	EXPECT_EQ(error_of(with_obstacle(near, R"(, "overrides": {"vehicle": {"length_m": 0.6}})")),
		  "");
}

TEST(ScenarioLimits, AVehicleWhoseBodyLeavesTheAisleIsRejected)
{
	EXPECT_EQ(error_of(R"({"name": "a", "vehicle": {"y_m": 1.4}})"),
		  "t.json: vehicle: the vehicle's start (1 x 0.5 m at x 0, y 1.4, heading 0 deg) "
		  "reaches y 1.65 m, outside the aisle [-1.5, 1.5]");
	EXPECT_NE(error_of(R"({"name": "a", "vehicle": {"y_m": -1.1, "heading_deg": 90}})")
		      .find("outside the aisle"),
		  std::string::npos);
	EXPECT_EQ(error_of(R"({"name": "a", "vehicle": {"y_m": 1.25}})"), "");
	EXPECT_EQ(error_of(R"({"name": "a", "vehicle": {"y_m": 0.5, "heading_deg": 90}})"), "");
}

TEST(ScenarioLimits, TheParsersVehicleIsTheSimulatedOne)
{
	const oa::sil::vehicle_params vp{};
	EXPECT_DOUBLE_EQ(oa::sil::default_vehicle_length_m, vp.length_m);
	EXPECT_DOUBLE_EQ(oa::sil::default_vehicle_width_m, vp.width_m);
}

// Found by fuzz_scenario: a string with a newline in it (a value, a key) made the error two
// lines. Control characters are escaped in every message.
TEST(ScenarioLimits, StringsInMessagesStayOnOneLine)
{
	EXPECT_EQ(error_of("\"A{ax\\n1\\n11\\\"fw\""),
		  "t.json: must be an object, got a string 'A{ax\\n1\\n11\"fw'");
	EXPECT_EQ(error_of("{\"name\": \"a\", \"co\\nlour\\u0001\": 1}")
		      .rfind("t.json: unknown key 'co\\nlour\\u0001' at top level", 0),
		  0u);
	EXPECT_EQ(error_of("{\"name\": \"a\", \"host\": {\"x\\ty\": 1, \"x\\ty\": 2}}"),
		  "t.json: duplicate key 'x\\ty' at host");
	EXPECT_EQ(error_of("{\"name\": \"a\", \"overrides\": {\"fw\": {\"a\\nb\": \"1\"}}}"),
		  "t.json: overrides.fw.a\\nb: must be a number, got a string '1'");
}
