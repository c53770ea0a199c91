// Every override group goes through the one field-table mechanism (sil/common/fields.hpp,
// sil/sim/overrides.hpp): the same error wording for an unknown name, a value out of range and
// a fraction in a whole-number field, for every group and on the geometric camera too (which
// uses neither overrides.render nor the renderer's fields). The expected texts are written out
// by hand from the ranges in the tables' sources.
#include "sim/overrides.hpp"
#include "world/noise.hpp"

#include <gtest/gtest.h>

#include <string>

using namespace oa::sil;

namespace
{

// The error check_overrides() gives for `json`'s overrides, or "" when it accepts them.
std::string error_of(const std::string &group_json)
{
	const std::string json =
	    R"({"name": "t", "camera": "geometric", "duration_s": 1, )" + group_json + "}";
	try {
		check_overrides(parse_scenario_text(json, "t.json"));
	} catch (const scenario_error &e) {
		return e.what();
	}
	return "";
}

// The error of world.noise_overrides `ov` on the "none" preset, or "".
std::string noise_error_of(const override_map &ov)
{
	try {
		(void)make_noise_params("none", ov, "t.json");
	} catch (const scenario_error &e) {
		return e.what();
	}
	return "";
}

} // namespace

TEST(Overrides, UnknownNameSameWordingInEveryGroup)
{
	EXPECT_EQ(
	    error_of(R"("overrides": {"fw": {"nosuch": 1}})")
		.rfind("t.json: overrides.fw.nosuch: unknown field (one of enough_advances ", 0),
	    0u);
	EXPECT_EQ(error_of(R"("overrides": {"vehicle": {"nosuch": 1}})")
		      .rfind("t.json: overrides.vehicle.nosuch: unknown field (one of mass_kg ", 0),
		  0u);
	EXPECT_EQ(
	    error_of(R"("overrides": {"optics": {"nosuch": 1}})")
		.rfind("t.json: overrides.optics.nosuch: unknown field (one of mount_x_m ", 0),
	    0u);
	EXPECT_EQ(error_of(R"("overrides": {"render": {"nosuch": 1}})")
		      .rfind("t.json: overrides.render.nosuch: unknown field (one of ambient ", 0),
		  0u);
	// (a scenario file's world.noise_overrides meets the schema's names and ranges first)
	EXPECT_EQ(noise_error_of({{"nosuch", 1.0}})
		      .rfind("t.json: world.noise_overrides.nosuch: unknown field (one of "
			     "wheel_diameter_ratio_sigma ",
			     0),
		  0u);
}

TEST(Overrides, RangeAndIntegerSameWordingInEveryGroup)
{
	EXPECT_EQ(
	    error_of(R"("overrides": {"fw": {"hctl_pwm_init": 256}})"),
	    "t.json: overrides.fw.hctl_pwm_init: must be in [0, 255] (PWM after reset (100)), "
	    "got 256");
	EXPECT_EQ(error_of(R"("overrides": {"fw": {"hctl_pwm_init": 2.5}})"),
		  "t.json: overrides.fw.hctl_pwm_init: must be an integer, got 2.5");
	EXPECT_EQ(error_of(R"("overrides": {"vehicle": {"mass_kg": 1}})"),
		  "t.json: overrides.vehicle.mass_kg: must be in [5, 2000] (mass of the vehicle, "
		  "kg), got 1");
	EXPECT_EQ(error_of(R"("overrides": {"optics": {"camera_z_m": 0}})"),
		  "t.json: overrides.optics.camera_z_m: must be in (0, 2] (camera height above the "
		  "floor, m), got 0");
	EXPECT_EQ(error_of(R"("overrides": {"optics": {"letterbox_rows": 7.5}})"),
		  "t.json: overrides.optics.letterbox_rows: must be an integer, got 7.5");
	EXPECT_EQ(error_of(R"("overrides": {"render": {"supersample": 2.5}})"),
		  "t.json: overrides.render.supersample: must be an integer, got 2.5");
	EXPECT_EQ(noise_error_of({{"slip_sigma", 0.5}}),
		  "t.json: world.noise_overrides.slip_sigma: must be in [0, 0.2] (per-wheel slip "
		  "fraction std dev (Gauss-Markov process), fraction), got 0.5");
	// the cross-field checks of the groups run too
	EXPECT_EQ(error_of(R"("overrides": {"vehicle": {"width_m": 0.3}})"),
		  "t.json: overrides.vehicle.width_m: must exceed track_m");
	EXPECT_EQ(error_of(R"("overrides": {"render": {"iris_gain_min": 10, "iris_gain_max": 1}})"),
		  "t.json: overrides.render.iris_gain_max: must be >= iris_gain_min");
}

TEST(Overrides, GoodValuesAreAcceptedAndListedWithTheirDefaults)
{
	EXPECT_EQ(error_of(R"("overrides": {"fw": {"policy": 0}, "vehicle": {"mass_kg": 100},
			"optics": {"camera_pitch_deg": 10}, "render": {"supersample": 2}},
			"world": {"noise": "realistic", "noise_overrides": {"slip_sigma": 0.01}})"),
		  "");
	const auto groups = override_groups();
	ASSERT_EQ(groups.size(), 5u);
	EXPECT_EQ(groups[0].key, "overrides.fw");
	EXPECT_EQ(groups[4].key, "world.noise_overrides");
	// defaults as the structs' initialisers and oa_app_cfg_default() give them
	for (const auto &f : groups[1].fields) {
		if (f.name == "mass_kg") {
			EXPECT_EQ(f.default_value, 80.0);
		}
	}
	for (const auto &f : groups[0].fields) {
		if (f.name == "enough_advances") {
			EXPECT_EQ(f.default_value, 36.0); // the listing's 36
		}
	}
}
