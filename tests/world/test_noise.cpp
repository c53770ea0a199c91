// The world's noise model (sil/world/noise.hpp): the stream hash against published reference
// values, independence of the streams, off means identity, ranges checked by name.
#include "world/noise.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace oa::sil;

namespace
{

scenario with_noise(const std::string &preset, override_map ov = {})
{
	scenario sc;
	sc.source = "test.json";
	sc.name = "t";
	sc.world_noise = preset;
	sc.world_noise_overrides = std::move(ov);
	obstacle o;
	o.x_m = 2.0;
	o.y_m = 0.1;
	o.length_m = 0.3;
	o.width_m = 0.4;
	o.height_m = 0.5;
	sc.obstacles.push_back(o);
	return sc;
}

} // namespace

TEST(Noise, HashesMatchTheirReferences)
{
	// splitmix64 seeded with 0: first output 0xE220A8397B1DCDAF (Vigna's reference code);
	// FNV-1a 64 of "" and "a" (the FNV specification's test vectors).
	EXPECT_EQ(splitmix64(0), 0xE220A8397B1DCDAFULL);
	EXPECT_EQ(fnv1a64(""), 0xCBF29CE484222325ULL);
	EXPECT_EQ(fnv1a64("a"), 0xAF63DC4C8601EC8CULL);
	EXPECT_EQ(noise_stream_seed(5, "slip"), splitmix64(5ULL ^ fnv1a64("slip")));
	noise_rng r(0);
	EXPECT_EQ(r.next(), 0xE220A8397B1DCDAFULL);
	EXPECT_EQ(r.next(), 0x6E789E6AA1B965F4ULL); // the reference sequence's second output
}

TEST(Noise, OffIsTheIdentity)
{
	const scenario sc = with_noise("none");
	noise_model nz(sc, 42);
	EXPECT_FALSE(nz.active());
	vehicle_params vp, ref;
	nz.perturb(vp);
	EXPECT_EQ(vp.wheel_diameter_ratio, ref.wheel_diameter_ratio);
	EXPECT_EQ(vp.slip_sigma, ref.slip_sigma);
	EXPECT_EQ(vp.caster_drag_n_s_m, ref.caster_drag_n_s_m);
	EXPECT_EQ(nz.world_seed(42), 42U);
	EXPECT_EQ(nz.host_speed_m_s(0.1), 0.1);
	EXPECT_EQ(nz.pickup_y_m(0.0123), 0.0123);
	const scenario p = nz.perturb(sc);
	EXPECT_EQ(p.obstacles[0].x_m, 2.0);
	EXPECT_EQ(p.obstacles[0].y_m, 0.1);
	frame f;
	for (size_t i = 0; i < f.px.size(); ++i) {
		f.px[i] = static_cast<std::uint8_t>(i * 7);
	}
	const frame g = f;
	nz.apply_camera(f, 0, frame_height_px - 1);
	EXPECT_EQ(f.px, g.px);
}

TEST(Noise, SeedsDifferAndRepeat)
{
	const scenario sc = with_noise("realistic");
	vehicle_params a, b, c;
	noise_model(sc, 1).perturb(a);
	noise_model(sc, 1).perturb(b);
	noise_model(sc, 2).perturb(c);
	EXPECT_EQ(a.wheel_diameter_ratio, b.wheel_diameter_ratio);
	EXPECT_NE(a.wheel_diameter_ratio, c.wheel_diameter_ratio);
	EXPECT_NEAR(a.wheel_diameter_ratio, 1.0, 0.01); // sigma 0.1 %: 10 sigma
	EXPECT_EQ(a.slip_sigma, 0.003);
	EXPECT_NE(noise_model(sc, 1).perturb(sc).obstacles[0].y_m,
		  noise_model(sc, 2).perturb(sc).obstacles[0].y_m);
}

TEST(Noise, AnotherParameterDoesNotReshuffleTheOthers)
{
	// turning the camera noise off, or the obstacle jitter up, leaves every other draw as it
	// was
	const scenario base = with_noise("realistic");
	const scenario other =
	    with_noise("realistic", {{"camera_noise_grey", 0.0}, {"obstacle_xy_sigma_m", 0.05}});
	vehicle_params a, b;
	noise_model na(base, 9), nb(other, 9);
	na.perturb(a);
	nb.perturb(b);
	EXPECT_EQ(a.wheel_diameter_ratio, b.wheel_diameter_ratio);
	EXPECT_EQ(a.lateral_mu, b.lateral_mu);
	EXPECT_EQ(a.caster_drag_n_s_m, b.caster_drag_n_s_m);
	EXPECT_EQ(na.host_speed_m_s(0.1), nb.host_speed_m_s(0.1));
	for (int k = 0; k < 5; ++k) {
		EXPECT_EQ(na.pickup_y_m(0.0), nb.pickup_y_m(0.0));
	}
	// the jitter scales with sigma on the same draw: 5 times the realistic 1 cm
	const double da = na.perturb(base).obstacles[0].x_m - 2.0;
	const double db = nb.perturb(other).obstacles[0].x_m - 2.0;
	EXPECT_NEAR(db, 5.0 * da, 1e-12);
}

TEST(Noise, BadNamesAndRangesNameTheKey)
{
	try {
		noise_model(with_noise("realistic", {{"warp", 1.0}}), 1);
		FAIL() << "no exception";
	} catch (const scenario_error &e) {
		EXPECT_NE(std::string(e.what()).find("world.noise_overrides.warp"),
			  std::string::npos);
	}
	try {
		noise_model(with_noise("none", {{"slip_sigma", 0.5}}), 1);
		FAIL() << "no exception";
	} catch (const scenario_error &e) {
		EXPECT_NE(
		    std::string(e.what()).find("world.noise_overrides.slip_sigma: must be in"),
		    std::string::npos);
	}
}

TEST(Noise, TableAgreesWithTheSchema)
{
	// schema.json is the single source of truth for names and ranges: the code's table must
	// hold the same names with the same bounds, and nothing else
	const auto &props =
	    scenario_schema()["properties"]["world"]["properties"]["noise_overrides"]["properties"];
	ASSERT_EQ(props.size(), noise_param_fields().fields.size());
	for (const auto &f : noise_param_fields().fields) {
		ASSERT_TRUE(props.contains(f.name)) << f.name;
		EXPECT_EQ(props[f.name]["minimum"].get<double>(), f.min) << f.name;
		EXPECT_EQ(props[f.name]["maximum"].get<double>(), f.max) << f.name;
		EXPECT_GE(f.get(realistic_noise_params()), f.min);
		EXPECT_LE(f.get(realistic_noise_params()), f.max);
	}
}
