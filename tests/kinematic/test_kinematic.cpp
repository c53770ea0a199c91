// Figure 8.3.2 of the thesis and the failure cases of chapter 8, in the kinematic world,
// with the firmware's avoidance machine deciding every move.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "world.hpp"

using namespace oa::kinematic;

namespace
{

constexpr double U_M = 0.05 / 256.0; // 1 u in metres

struct avoid_cfg : oa_avoid_cfg {
	avoid_cfg()
	{
		oa_avoid_cfg_default(this);
		mode = OA_AVOID_MODE_THESIS; // the thesis' machine; SAFE has its own tests
	}
};

std::string trail_path(const std::string &name)
{
	return std::string(OA_KINEMATIC_OUT_DIR) + "/" + name + ".svg";
}

const char *policy_name(enum oa_avoid_policy p)
{
	return p == OA_AVOID_POLICY_HOLD ? "hold" : "thesis";
}

void report(const std::string &name, const world &w, const outcome &r)
{
	std::printf("%-28s avoidances %d turns %d advances %d end %s fail %s  pose x %.3f y %.4f "
		    "heading %.1f deg  fw dev %d u heading %d\n",
		    name.c_str(), r.avoidances, r.turns, r.advances,
		    r.end == OA_AVOID_CMD_DONE	   ? "DONE"
		    : r.end == OA_AVOID_CMD_FAILED ? "FAILED"
						   : "-",
		    oa_avoid_fail_name(r.fail), w.vehicle.x, w.vehicle.y,
		    w.vehicle.heading * 180.0 / M_PI, r.final_nav.deviation_u,
		    r.final_nav.heading_steps);
}

// The run's trail as NAME.svg in the trails folder (titled TITLE, or NAME) and its summary line.
void record(const world &w, const outcome &r, const std::string &name,
	    const std::string &title = std::string())
{
	w.write_svg(trail_path(name), title.empty() ? name : title);
	report(name, w, r);
}

// Back on the path: firmware says |deviation| < allowable and heading 0, and after each
// avoidance the true pose agrees within the dead-reckoning error (sine table rounding, < 0.5 u
// per advance). Each avoidance starts a new zero vector, so offsets of successive ones add.
void expect_rejoined(const world &w, const outcome &r, const oa_avoid_cfg &cfg)
{
	EXPECT_FALSE(r.timed_out);
	EXPECT_FALSE(r.collided);
	EXPECT_EQ(r.end, OA_AVOID_CMD_DONE);
	EXPECT_LT(std::abs(r.final_nav.deviation_u), cfg.allowable_u);
	EXPECT_EQ(r.final_nav.heading_steps, 0);
	EXPECT_NEAR(w.vehicle.heading, 0.0, 1e-9);
	ASSERT_EQ(r.displacement_m.size(), static_cast<size_t>(r.avoidances));
	for (size_t i = 0; i < r.displacement_m.size(); i++) {
		EXPECT_LT(std::abs(r.displacement_m[i]),
			  (cfg.allowable_u + 0.5 * r.advances_each[i]) * U_M)
		    << "avoidance " << i;
	}
}

// The figure's runs: listing defaults but for `enough`, 20 advances = 1 m, one body length,
// so that the centre of turning passes the obstacle (figure 8.2.3.1) as the model's 15
// advances of 1/12 body length each roughly do. With the listing's 36 advances (1.8 m) the
// vehicle leaves more than 0.8 m from the path and a second obstacle ends at the aisle limit.
struct figure_cfg : avoid_cfg {
	explicit figure_cfg(enum oa_avoid_policy p)
	{
		enough_advances = 20;
		policy = p;
	}
};

class fig_8_3_2 : public ::testing::TestWithParam<enum oa_avoid_policy>
{
};

} // namespace

TEST_P(fig_8_3_2, one_obstacle_is_avoided_and_path_rejoined)
{
	figure_cfg cfg(GetParam());
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4)});
	w.verbose = getenv("OA_VERBOSE") != nullptr;
	outcome r = w.run(cfg, 12.0);
	std::string name = std::string("fig_8_3_2a_one_obstacle_") + policy_name(GetParam());
	record(w, r, name);
	EXPECT_EQ(r.avoidances, 1);
	expect_rejoined(w, r, cfg);
}

TEST_P(fig_8_3_2, obstacle_from_right_is_passed_on_the_left)
{
	figure_cfg cfg(GetParam());
	world w(geometry{}, {box(4.0, -0.2, 0.4, 0.4)});
	outcome r = w.run(cfg, 12.0);
	std::string name = std::string("fig_8_3_2a_from_right_") + policy_name(GetParam());
	record(w, r, name);
	EXPECT_EQ(r.avoidances, 1);
	expect_rejoined(w, r, cfg);
	ASSERT_FALSE(w.trail.empty());
	double ymax = 0;
	for (const auto &p : w.trail) {
		ymax = std::max(ymax, p.y);
	}
	EXPECT_GT(ymax, 0.3); // passed on the left
}

TEST_P(fig_8_3_2, two_obstacles_are_avoided_and_path_rejoined)
{
	figure_cfg cfg(GetParam());
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4), box(11.0, 0.2, 0.4, 0.4)});
	outcome r = w.run(cfg, 18.0);
	std::string name = std::string("fig_8_3_2b_two_obstacles_") + policy_name(GetParam());
	record(w, r, name);
	EXPECT_EQ(r.avoidances, 2);
	expect_rejoined(w, r, cfg);
}

TEST_P(fig_8_3_2, three_obstacles_are_avoided_and_path_rejoined)
{
	figure_cfg cfg(GetParam());
	world w(geometry{},
		{box(4.0, 0.15, 0.4, 0.4), box(11.0, 0.2, 0.4, 0.4), box(18.0, -0.15, 0.4, 0.4)});
	outcome r = w.run(cfg, 26.0);
	std::string name = std::string("fig_8_3_2c_three_obstacles_") + policy_name(GetParam());
	record(w, r, name);
	EXPECT_EQ(r.avoidances, 3);
	expect_rejoined(w, r, cfg);
}

INSTANTIATE_TEST_SUITE_P(policies, fig_8_3_2,
			 ::testing::Values(OA_AVOID_POLICY_THESIS, OA_AVOID_POLICY_HOLD),
			 [](const auto &p) { return std::string(policy_name(p.param)); });

TEST(kinematic, one_obstacle_with_the_listing_defaults_rejoins_the_path)
{
	avoid_cfg cfg;
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4)});
	outcome r = w.run(cfg, 14.0);
	record(w, r, "one_obstacle_listing_defaults", "listing defaults (enough 36)");
	EXPECT_EQ(r.avoidances, 1);
	expect_rejoined(w, r, cfg);
}

TEST(kinematic, gap_too_narrow_fails_during_advance)
{
	avoid_cfg cfg;
	// two obstacles side by side, 0.6 m apart (the body is 0.5 m wide): passing the first on
	// the right, the second emerges from the right after 4 advances (figure 8.2.3.3)
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4), box(4.0, -0.9, 0.4, 0.5)});
	outcome r = w.run(cfg, 12.0);
	EXPECT_EQ(r.advances, 4);
	record(w, r, "gap_too_narrow", "gap too narrow: FAILED DURING ADVANCE");
	EXPECT_EQ(r.end, OA_AVOID_CMD_FAILED);
	EXPECT_EQ(r.fail, OA_AVOID_FAIL_ADVANCE_BLOCKED);
	EXPECT_FALSE(oa_avoid_fail_is_turn(r.fail));
	EXPECT_FALSE(r.collided);
}

TEST(kinematic, obstacle_reappearing_on_the_turn_side_fails_during_turn)
{
	avoid_cfg cfg;
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4)});
	// after the first turn, an obstacle is put in the right third of the light pattern, as
	// the thesis' experiment of section 9.3 kept moving it into the vehicle's way
	int turns = 0;
	w.after_move = [&turns](world &wd, bool turned) {
		if (!turned || ++turns != 1) {
			return;
		}
		const pose &v = wd.vehicle;
		double fx = (wd.geo.pattern_near_m + wd.geo.pattern_far_m) / 2, fy = -0.25;
		double cx = v.x + fx * std::cos(v.heading) - fy * std::sin(v.heading);
		double cy = v.y + fx * std::sin(v.heading) + fy * std::cos(v.heading);
		wd.obstacles[0] = box(cx, cy, 0.15, 0.1); // across the pattern's right edge
	};
	outcome r = w.run(cfg, 12.0);
	record(w, r, "reappearing_obstacle", "reappearing obstacle: FAILED DURING TURN");
	EXPECT_EQ(r.end, OA_AVOID_CMD_FAILED);
	EXPECT_EQ(r.fail, OA_AVOID_FAIL_TURN_BLOCKED);
	EXPECT_TRUE(oa_avoid_fail_is_turn(r.fail));
	EXPECT_EQ(r.turns, 1);
}

TEST(kinematic, enveloping_obstacle_stops_at_the_90_degree_limit)
{
	avoid_cfg cfg;
	// a ring sector round the vehicle's stopping point, open behind it: every heading the
	// vehicle turns to keeps the light pattern on it
	world w(geometry{}, {});
	polygon ring;
	const double cx = 3.0, r_in = 0.95, r_out = 1.05;
	for (int a = -150; a <= 150; a += 5) {
		ring.push_back(
		    {cx + r_out * std::cos(a * M_PI / 180), r_out * std::sin(a * M_PI / 180)});
	}
	for (int a = 150; a >= -150; a -= 5) {
		ring.push_back(
		    {cx + r_in * std::cos(a * M_PI / 180), r_in * std::sin(a * M_PI / 180)});
	}
	// shift the ring so that the vehicle meets it at x = cx - 0.0 with its pattern
	w.obstacles.push_back(ring);
	w.vehicle.x = cx - 0.2;
	w.trail.assign(1, w.vehicle);
	outcome r = w.run(cfg, 12.0);
	record(w, r, "enveloping_90_degree_limit", "90 degree limit: FAILED DURING TURN");
	EXPECT_EQ(r.end, OA_AVOID_CMD_FAILED);
	EXPECT_EQ(r.fail, OA_AVOID_FAIL_TURN_LIMIT);
	EXPECT_EQ(std::abs(r.final_nav.heading_steps), 18);
	EXPECT_NEAR(std::abs(w.vehicle.heading), M_PI / 2, 1e-9);
}

TEST(kinematic, aisle_limit_fails_during_advance)
{
	avoid_cfg cfg;
	cfg.aisle_limit_u = 1024; // 0.2 m
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4)});
	outcome r = w.run(cfg, 12.0);
	record(w, r, "aisle_limit", "aisle limit 0.2 m: FAILED DURING ADVANCE");
	EXPECT_EQ(r.end, OA_AVOID_CMD_FAILED);
	EXPECT_EQ(r.fail, OA_AVOID_FAIL_AISLE_LIMIT);
	EXPECT_GT(std::abs(r.final_nav.deviation_u), 1024);
	EXPECT_LT(std::abs(r.final_nav.deviation_u), 1024 + 256);
}

TEST(kinematic, clear_road_never_starts_an_avoidance)
{
	avoid_cfg cfg;
	world w(geometry{}, {});
	outcome r = w.run(cfg, 10.0);
	EXPECT_EQ(r.avoidances, 0);
	EXPECT_NEAR(w.vehicle.y, 0.0, 1e-12);
	EXPECT_GE(w.vehicle.x, 10.0);
}

TEST(kinematic, hyperbola_table_also_rejoins_the_path)
{
	avoid_cfg cfg;
	cfg.table = OA_AVOID_TABLE_HYPERBOLA;
	world w(geometry{}, {box(4.0, 0.15, 0.4, 0.4)});
	outcome r = w.run(cfg, 12.0);
	record(w, r, "one_obstacle_hyperbola_table", "hyperbola table");
	expect_rejoined(w, r, cfg);
}
