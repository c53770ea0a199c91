// The lock-step loop with the host line follower: following the wire, losing it, and
// determinism of the whole run.
#include "sim/sim.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace oa::sil;

namespace {

scenario plain(double y0, double duration_s)
{
	scenario sc;
	sc.name = "plain";
	sc.source = "test";
	sc.camera = "geometric";
	sc.duration_s = duration_s;
	sc.vehicle_y_m = y0;
	sc.host_speed_m_s = 0.1;
	return sc;
}

} // namespace

TEST(Host, FollowsTheWireFromFiveCentimetresOff)
{
	const run_result r = run_scenario(plain(0.05, 60.0), run_options{});
	EXPECT_EQ(r.outcome, run_outcome::no_obstacle);
	EXPECT_FALSE(r.first_detection_s.has_value());
	ASSERT_FALSE(r.trail.empty());
	const trail_sample &last = r.trail.back();
	// 0.1 m/s for 60 s, minus the start
	EXPECT_NEAR(last.x_m, 6.0, 0.6);
	EXPECT_LT(std::fabs(last.y_m), 0.01);
	// it converged without overshooting past the wire by more than a centimetre or two
	double min_y = 1.0;
	for (const auto &s : r.trail) {
		min_y = std::min(min_y, s.y_m);
	}
	EXPECT_GT(min_y, -0.02);
}

TEST(Host, StaysStoppedWhenTheWireIsOutOfRange)
{
	const run_result r = run_scenario(plain(0.12, 20.0), run_options{});
	EXPECT_FALSE(r.host_reacquired);
	ASSERT_FALSE(r.trail.empty());
	EXPECT_NEAR(r.trail.back().x_m, 0.0, 0.005);
	bool stranded = false;
	for (const auto &e : r.events) {
		stranded |= e.kind == "host_stranded";
	}
	EXPECT_TRUE(stranded);
}

TEST(Sim, SameScenarioAndSeedGiveTheSameRunFlatOutAndPaced)
{
	scenario sc = plain(0.03, 3.0);
	const run_result a = run_scenario(sc, run_options{});
	const run_result b = run_scenario(sc, run_options{});
	run_options paced;
	paced.realtime = 20.0;
	const run_result c = run_scenario(sc, paced);
	ASSERT_EQ(a.trail.size(), b.trail.size());
	ASSERT_EQ(a.trail.size(), c.trail.size());
	for (size_t i = 0; i < a.trail.size(); ++i) {
		EXPECT_EQ(a.trail[i].x_m, b.trail[i].x_m);
		EXPECT_EQ(a.trail[i].y_m, b.trail[i].y_m);
		EXPECT_EQ(a.trail[i].x_m, c.trail[i].x_m);
		EXPECT_EQ(a.trail[i].y_m, c.trail[i].y_m);
	}
	EXPECT_EQ(a.max_deviation_m, c.max_deviation_m);
	EXPECT_GE(c.wall_time_s, 3.0 / 20.0 * 0.9);
}
