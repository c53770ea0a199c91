// The harness's firmware configuration for a scenario (firmware_overrides()): the thesis' one
// aisle limit from the nearer edge, per-side limits for an asymmetric aisle, the policy from
// overrides.fw. Expected limits are worked by hand: (edge - 0.25 m) / (0.05 m / 256).
#include "sim/firmware.hpp"

#include <gtest/gtest.h>

extern "C" {
#include "oa/app.h"
}

#include <map>
#include <string>

using namespace oa::sil;

namespace
{

std::map<std::string, double> overrides_of(const std::string &json)
{
	const auto sc = parse_scenario_text(json, "test");
	std::map<std::string, double> m;
	for (const auto &[name, value] : firmware_overrides(sc)) {
		m[name] = value; // later entries win, as oa_app_cfg_set() applied in order
	}
	return m;
}

oa_app_cfg applied(const std::string &json)
{
	oa_app_cfg cfg{};
	oa_app_cfg_default(&cfg);
	for (const auto &[name, value] : firmware_overrides(parse_scenario_text(json, "test"))) {
		EXPECT_EQ(oa_app_cfg_set(&cfg, name.c_str(), static_cast<int32_t>(value)), 0)
		    << name;
	}
	return cfg;
}

} // namespace

TEST(FirmwareOverrides, SymmetricAisleIsTheOneLimitOnly)
{
	const auto m = overrides_of(R"({"name": "s", "duration_s": 1})"); // aisle +/- 1.5 m
	EXPECT_EQ(m.at("aisle_limit_u"), 6400.0);			  // 1.25 m
	EXPECT_EQ(m.count("aisle_limit_left_u"), 0u);
	EXPECT_EQ(m.count("aisle_limit_right_u"), 0u);
	EXPECT_EQ(m.count("policy"), 0u);
}

TEST(FirmwareOverrides, AsymmetricAisleGivesEachSideItsLimit)
{
	const auto cfg = applied(R"({"name": "s", "duration_s": 1,
				     "aisle": {"left_m": 1.8, "right_m": -0.5}})");
	EXPECT_EQ(cfg.avoid.aisle_limit_u, 1280);      // the nearer edge, 0.25 m
	EXPECT_EQ(cfg.avoid.aisle_left_u, 7936);       // 1.55 m
	EXPECT_EQ(cfg.avoid.aisle_right_u, 1280);      // 0.25 m
	EXPECT_EQ(cfg.avoid.mode, OA_AVOID_MODE_SAFE); // the harness' default policy
	EXPECT_EQ(oa_avoid_side_limit_u(&cfg.avoid, OA_SIDE_LEFT), 7936);
}

TEST(FirmwareOverrides, ScenarioSelectsTheThesisPolicy)
{
	const auto cfg = applied(R"({"name": "s", "duration_s": 1,
				     "aisle": {"left_m": 1.8, "right_m": -0.5},
				     "overrides": {"fw": {"policy": 0}}})");
	EXPECT_EQ(cfg.avoid.mode, OA_AVOID_MODE_THESIS);
	// THESIS: left == right == the one limit, whatever the per-side settings
	EXPECT_EQ(oa_avoid_side_limit_u(&cfg.avoid, OA_SIDE_LEFT), 1280);
	EXPECT_EQ(oa_avoid_side_limit_u(&cfg.avoid, OA_SIDE_RIGHT), 1280);
}
