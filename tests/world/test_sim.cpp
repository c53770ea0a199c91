// The lock-step loop with the host line follower: following the wire, losing it, and
// determinism of the whole run.
#include "sim/sim.hpp"

#include <gtest/gtest.h>

#include "host/host.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>
#include <vector>

using namespace oa::sil;

namespace
{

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

namespace
{

// Records the host's register writes per chip and answers reads with a position.
struct fake_bus : hctl_bus {
	std::vector<std::tuple<int, int, int>> writes;
	std::int32_t pos[2] = {0, 0};
	void write(int chip, std::uint8_t addr, std::uint8_t value) override
	{
		writes.emplace_back(chip, addr, value);
	}
	std::uint8_t read(int chip, std::uint8_t addr) override
	{
		const auto p = static_cast<std::uint32_t>(pos[chip]);
		switch (addr) {
		case 0x14:
			return static_cast<std::uint8_t>(p);
		case 0x13:
			return static_cast<std::uint8_t>(p >> 8);
		case 0x12:
			return static_cast<std::uint8_t>(p >> 16);
		default:
			return 0;
		}
	}
};

} // namespace

TEST(Host, PickupSeesTheWireWithinTenCentimetresOnly)
{
	const host_follower h(host_params{});
	EXPECT_TRUE(h.measure(0.0999).has_value());
	EXPECT_TRUE(h.measure(-0.0999).has_value());
	EXPECT_FALSE(h.measure(0.1001).has_value());
	EXPECT_FALSE(h.measure(-0.1001).has_value());
}

TEST(Host, StartsBothChipsInProportionalVelocityWithTheThesisFilter)
{
	fake_bus bus;
	host_follower h(host_params{});
	EXPECT_EQ(h.step(0, true, 0.0, bus), host_event::started);
	// per chip: PC=01 (Init/Idle), T=20h, A=E5h, B=40h, K=05h, clear F0 F2 F3 F4 F5,
	// set F3, velocity 0 (R23H, R24H), PC=03 (Control)
	const std::vector<std::pair<int, int>> expect = {
	    {0x05, 0x01}, {0x0F, 0x20}, {0x20, 0xE5}, {0x21, 0x40}, {0x22, 0x05},
	    {0x00, 0x00}, {0x00, 0x02}, {0x00, 0x03}, {0x00, 0x04}, {0x00, 0x05},
	    {0x00, 0x0B}, {0x23, 0x00}, {0x24, 0x00}, {0x05, 0x03}};
	ASSERT_EQ(bus.writes.size(), 2 * expect.size());
	for (size_t i = 0; i < expect.size(); ++i) {
		EXPECT_EQ(std::get<0>(bus.writes[i]), 0);
		EXPECT_EQ(std::get<1>(bus.writes[i]), expect[i].first) << i;
		EXPECT_EQ(std::get<2>(bus.writes[i]), expect[i].second) << i;
		EXPECT_EQ(std::get<0>(bus.writes[expect.size() + i]), 1);
	}
	// a cycle later, on the wire: both wheels commanded forward at 0.1 m/s = 1.08
	// counts/sample = 17.3 in 12.4 (plus the outer loop's first correction)
	bus.writes.clear();
	EXPECT_EQ(h.step(20000, true, 0.0, bus), host_event::none);
	EXPECT_GT(h.command_q4()[0], 17);
	EXPECT_EQ(h.command_q4()[0], h.command_q4()[1]);
	// left of the wire: the right wheel (chip 0) slower than the left (chip 1)
	bus.pos[0] = bus.pos[1] = 82;
	h.step(40000, true, 0.05, bus);
	EXPECT_LT(h.command_q4()[0], h.command_q4()[1]);
}

TEST(Host, StopsWhenGivenTheDrivesBackOffTheWire)
{
	fake_bus bus;
	host_follower h(host_params{});
	h.step(0, true, 0.0, bus);
	EXPECT_EQ(h.step(20000, false, 0.0, bus), host_event::handed_over);
	bus.writes.clear();
	EXPECT_EQ(h.step(40000, false, 0.3, bus), host_event::none); // waits while the unit drives
	EXPECT_TRUE(bus.writes.empty());
	EXPECT_EQ(h.step(60000, true, 0.15, bus), host_event::stranded);
	EXPECT_EQ(h.current_state(), host_follower::state::stranded);
	// both chips: velocity 0 and Init/Idle
	ASSERT_FALSE(bus.writes.empty());
	EXPECT_EQ(std::get<1>(bus.writes.back()), 0x05);
	EXPECT_EQ(std::get<2>(bus.writes.back()), 0x01);
	EXPECT_EQ(h.step(80000, true, 0.0, bus), host_event::none); // stays stopped
	EXPECT_EQ(h.current_state(), host_follower::state::stranded);
}

TEST(Host, ReacquiresWhenGivenTheDrivesBackNearTheWire)
{
	fake_bus bus;
	host_follower h(host_params{});
	h.step(0, true, 0.0, bus);
	h.step(20000, false, 0.0, bus);
	EXPECT_EQ(h.step(40000, true, 0.08, bus), host_event::reacquired);
	EXPECT_EQ(h.reacquired_us(), 40000);
	EXPECT_EQ(h.current_state(), host_follower::state::following);
}
