// The firmware's HCTL-1100 driver (fw/drivers) closed through the emulated motor board: PIA,
// buffers, both chips and both drives. Pass criteria are the listing's (|error| < 40h, F0 clear)
// and the (proportional velocity within 1 count per sample).
#include <gtest/gtest.h>

#include <cstdlib>

#include "hw/motor_board.hpp"
#include "hw/pia_adapter.hpp"

extern "C" {
#include "oa/err.h"
#include "oa/hctl1100.h"
}

namespace hw = oa::sil::hw;

namespace
{

constexpr std::uint64_t clocks_per_ms = 2000;

struct rig {
	const oa_hctl_cfg cfg;
	hw::motor_board board;
	oa_hctl drv{};
	unsigned illegal_after_init[2] = {0, 0};
	unsigned contentions_after_init = 0;

	explicit rig(const oa_hctl_cfg &c = OA_HCTL_CFG_LISTING,
		     const hw::motor_board_params &p = hw::motor_board_params{})
	    : cfg(c), board(p)
	{
		const oa_pia pia = hw::make_pia(board);
		EXPECT_EQ(oa_hctl_init(&drv, &pia, &cfg), 0);
		// The PIA mode word clears port C, so for one write every strobe is active: the
		// chips see one stray cycle (a read of R0FFh) and both drive the bus. Count from
		// here.
		illegal_after_init[0] = board.chip(0).illegal_accesses();
		illegal_after_init[1] = board.chip(1).illegal_accesses();
		contentions_after_init = board.bus_contentions();
		EXPECT_EQ(oa_hctl_take_drives(&drv), 0);
		EXPECT_EQ(oa_hctl_configure_both(&drv), 0);
	}

	// Polls the driver every millisecond; returns the time the move finished, or -1.
	int run_move(std::int32_t right, std::int32_t left, int limit_ms)
	{
		EXPECT_EQ(oa_hctl_move_trapezoid(&drv, right, left), 0);
		for (int t = 1; t <= limit_ms; ++t) {
			board.advance_clock(clocks_per_ms);
			bool done = false;
			EXPECT_EQ(oa_hctl_move_finished(&drv, &done), 0);
			if (done) {
				return t;
			}
		}
		return -1;
	}
};

} // namespace

TEST(ClosedLoop, ConfigureLoadsTheListingsTuningIntoBothChips)
{
	rig r;
	for (unsigned i = 0; i < 2; ++i) {
		EXPECT_EQ(r.board.chip(i).bus_read(0x22), 0x05);
		EXPECT_EQ(r.board.chip(i).bus_read(0x20), 0xE5);
		EXPECT_EQ(r.board.chip(i).bus_read(0x21), 0x40);
		EXPECT_EQ(r.board.chip(i).bus_read(0x0F), 0x20);
		EXPECT_EQ(r.board.chip(i).bus_read(0x07) & 0x0F, 0x01);
		EXPECT_EQ(r.board.chip(i).current_state(), hw::hctl1100::state::init_idle);
		EXPECT_EQ(r.board.chip(i).illegal_accesses(), r.illegal_after_init[i]);
		EXPECT_LE(r.illegal_after_init[i], 1u);
	}
	EXPECT_EQ(r.board.bus_contentions(), r.contentions_after_init);
}

TEST(ClosedLoop, AdvanceOf800hEndsWithinTolerance)
{
	rig r;
	const int t = r.run_move(0x800, 0x800, 5000);
	ASSERT_GT(t, 0) << "ADVANCE did not finish in 5 s";
	for (unsigned i = 0; i < 2; ++i) {
		EXPECT_LT(std::abs(r.board.chip(i).actual_position() - 0x800), 0x40);
		EXPECT_EQ(r.board.chip(i).flags() & 0x01, 0);
		EXPECT_EQ(r.board.chip(i).command_position(), 0x800);
	}
	// and it stays there
	r.board.advance_clock(1000 * clocks_per_ms);
	for (unsigned i = 0; i < 2; ++i) {
		EXPECT_LT(std::abs(r.board.chip(i).actual_position() - 0x800), 0x40);
	}
	EXPECT_EQ(r.board.chip(0).illegal_accesses(), r.illegal_after_init[0]);
}

TEST(ClosedLoop, TurnOfPlusMinus290hEndsWithinTolerance)
{
	rig r;
	const int t = r.run_move(0x290, -0x290, 5000);
	ASSERT_GT(t, 0) << "TURN did not finish in 5 s";
	EXPECT_LT(std::abs(r.board.chip(0).actual_position() - 0x290), 0x40);
	EXPECT_LT(std::abs(r.board.chip(1).actual_position() + 0x290), 0x40);
	EXPECT_GT(r.board.motor(0).shaft_angle_rad(), 0.0);
	EXPECT_LT(r.board.motor(1).shaft_angle_rad(), 0.0);
	bool done = false;
	EXPECT_EQ(oa_hctl_move_finished(&r.drv, &done), 0);
	EXPECT_TRUE(done);
}

TEST(ClosedLoop, AMiswiredEncoderRunsAwayInsteadOfFinishing)
{
	// The same move with the encoder counting the other way: positive feedback. Shows that the
	// passing tests above close the loop through the encoder and the motor model.
	hw::motor_board_params p;
	p.invert_encoder = true;
	rig r(OA_HCTL_CFG_LISTING, p);
	EXPECT_EQ(r.run_move(0x290, -0x290, 2000), -1);
	EXPECT_GT(std::abs(r.board.chip(0).actual_position()), 0x400);
}

TEST(ClosedLoop, MoveIsNotFinishedWhileTheProfileRuns)
{
	rig r;
	ASSERT_EQ(oa_hctl_move_trapezoid(&r.drv, 0x800, 0x800), 0);
	r.board.advance_clock(100 * clocks_per_ms);
	bool done = true;
	EXPECT_EQ(oa_hctl_move_finished(&r.drv, &done), 0);
	EXPECT_FALSE(done);
	std::uint8_t status = 0;
	EXPECT_EQ(oa_hctl_read_status(&r.drv, OA_HCTL_MOTOR_A, &status), 0);
	EXPECT_NE(status & OA_HCTL_STATUS_F0, 0);
}

TEST(ClosedLoop, ConsecutiveMovesStartFromZeroEachTime)
{
	rig r;
	ASSERT_GT(r.run_move(0x800, 0x800, 5000), 0);
	ASSERT_GT(r.run_move(0x290, -0x290, 5000), 0);
	EXPECT_LT(std::abs(r.board.chip(0).actual_position() - 0x290), 0x40);
	EXPECT_LT(std::abs(r.board.chip(1).actual_position() + 0x290), 0x40);
}

TEST(ClosedLoop, ProportionalVelocityTracksWithinOneCountPerSample)
{
	// The listing's K = 05h leaves a large proportional droop (MC = K/4 * error); a velocity
	// loop worth the name needs a larger gain: K = C0h.
	oa_hctl_cfg cfg = OA_HCTL_CFG_LISTING;
	cfg.gain_k = 0xC0;
	rig r(cfg);
	const std::int16_t cmd_q12_4 = 4 * 16; // 4 counts per sample
	ASSERT_EQ(oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_A, cmd_q12_4), 0);
	ASSERT_EQ(r.board.chip(0).current_mode(), hw::hctl1100::mode::prop_velocity);
	const std::uint32_t sample = r.board.chip(0).sample_period_clocks();
	r.board.advance_clock(2000ull * sample); // settle (0.5 s)
	const std::int32_t p0 = r.board.chip(0).actual_position();
	const int n = 1000;
	int worst = 0;
	std::int32_t prev = p0;
	for (int i = 0; i < n; ++i) {
		r.board.advance_clock(sample);
		const std::int32_t p = r.board.chip(0).actual_position();
		worst = std::max(worst, std::abs((p - prev) - 4));
		prev = p;
	}
	const double mean = double(prev - p0) / n;
	EXPECT_NEAR(mean, 4.0, 1.0);
	EXPECT_LE(worst, 1) << "per-sample velocity left 4 +/- 1";
	std::int16_t vel = 0;
	ASSERT_EQ(oa_hctl_read_actual_velocity(&r.drv, OA_HCTL_MOTOR_A, &vel), 0);
	EXPECT_NEAR(vel, 4, 1);
}

TEST(ClosedLoop, StopBringsBothMotorsToRest)
{
	rig r;
	ASSERT_EQ(oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_A, 3 * 16), 0);
	ASSERT_EQ(oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_B, -3 * 16), 0);
	r.board.advance_clock(500 * clocks_per_ms);
	ASSERT_GT(std::abs(r.board.motor(0).shaft_speed_rad_s()), 1.0);
	ASSERT_EQ(oa_hctl_stop(&r.drv), 0);
	r.board.advance_clock(1000 * clocks_per_ms);
	EXPECT_LT(std::abs(r.board.motor(0).shaft_speed_rad_s()), 0.5);
	EXPECT_LT(std::abs(r.board.motor(1).shaft_speed_rad_s()), 0.5);
	EXPECT_EQ(r.board.chip(0).current_mode(), hw::hctl1100::mode::prop_velocity);
}

// The drive-power relay open (motor_board::set_drive_power(false)): a chip still commanding
// its motor (as one that no longer takes the stop) drives nothing; the wheel comes to rest on
// its friction alone and stays there; closed again, the chip drives it once more.
TEST(ClosedLoop, DrivePowerOffLeavesAChipsCommandWithoutEffect)
{
	rig r;
	ASSERT_TRUE(r.board.drive_power()); // on by default: every other test is unchanged
	ASSERT_EQ(oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_A, 3 * 16), 0);
	r.board.advance_clock(500 * clocks_per_ms);
	ASSERT_GT(std::abs(r.board.motor(0).shaft_speed_rad_s()), 1.0);
	r.board.set_drive_power(false);
	r.board.advance_clock(1000 * clocks_per_ms);
	EXPECT_EQ(r.board.motor(0).shaft_speed_rad_s(), 0.0);
	EXPECT_EQ(r.board.motor(0).duty(), 0.0);
	const std::int32_t p = r.board.chip(0).actual_position();
	r.board.advance_clock(1000 * clocks_per_ms);
	EXPECT_EQ(r.board.chip(0).actual_position(), p); // still, whatever the chip commands
	EXPECT_EQ(r.board.chip(0).current_mode(), hw::hctl1100::mode::prop_velocity);
	r.board.set_drive_power(true);
	r.board.advance_clock(500 * clocks_per_ms);
	EXPECT_GT(std::abs(r.board.motor(0).shaft_speed_rad_s()), 1.0);
}

TEST(ClosedLoop, EnteringInitIdleThroughTheDriverClearsTheFilterHistory)
{
	rig r;
	ASSERT_EQ(oa_hctl_start_position_control(&r.drv, OA_HCTL_MOTOR_A), 0);
	ASSERT_EQ(oa_hctl_write_command_position(&r.drv, OA_HCTL_MOTOR_A, 0x100), 0);
	r.board.advance_clock(5 * r.board.chip(0).sample_period_clocks());
	ASSERT_NE(r.board.chip(0).filter_x_prev(), 0);
	ASSERT_NE(r.board.chip(0).filter_mc_prev(), 0);
	ASSERT_EQ(oa_hctl_init_idle(&r.drv, OA_HCTL_MOTOR_A), 0);
	EXPECT_EQ(r.board.chip(0).filter_x_prev(), 0);
	EXPECT_EQ(r.board.chip(0).filter_mc_prev(), 0);
	EXPECT_EQ(r.board.chip(0).current_state(), hw::hctl1100::state::init_idle);
}

TEST(ClosedLoop, DriverReadsWhatTheChipsHold)
{
	rig r;
	r.board.chip(1).inject_counts(-12345);
	std::int32_t pos = 0;
	ASSERT_EQ(oa_hctl_read_actual_position(&r.drv, OA_HCTL_MOTOR_B, &pos), 0);
	EXPECT_EQ(pos, -12345);
	ASSERT_EQ(oa_hctl_preset_actual_position(&r.drv, OA_HCTL_MOTOR_A, 0x123456), 0);
	EXPECT_EQ(r.board.chip(0).actual_position(), 0x123456);
	ASSERT_EQ(oa_hctl_clear_actual_position(&r.drv, OA_HCTL_MOTOR_A), 0);
	EXPECT_EQ(r.board.chip(0).actual_position(), 0);
	std::uint8_t status = 0;
	ASSERT_EQ(oa_hctl_read_status(&r.drv, OA_HCTL_MOTOR_A, &status), 0);
	EXPECT_EQ(status, 0xE1); // LIMIT, STOP not triggered, F1 (idle), sign-reversal inhibit
	std::uint8_t flags = 0xFF;
	ASSERT_EQ(oa_hctl_read_flags(&r.drv, OA_HCTL_MOTOR_A, &flags), 0);
	EXPECT_EQ(flags, 0x00);
	EXPECT_EQ(r.board.chip(0).illegal_accesses(), r.illegal_after_init[0]);
	EXPECT_EQ(r.board.chip(1).illegal_accesses(), r.illegal_after_init[1]);
}

TEST(ClosedLoop, GivingTheDrivesBackHandsTheChipsToTheHost)
{
	rig r;
	EXPECT_FALSE(r.board.host_owns_bus());
	EXPECT_FALSE(r.board.host_write(0, 0x0F, 0x10));
	ASSERT_EQ(oa_hctl_give_back_drives(&r.drv), 0);
	EXPECT_TRUE(r.board.host_owns_bus());
	EXPECT_TRUE(r.board.host_write(0, 0x0F, 0x10));
	EXPECT_EQ(r.board.chip(0).bus_read(0x0F), 0x10);
	EXPECT_EQ(oa_hctl_write_reg(&r.drv, OA_HCTL_MOTOR_A, 0x0F, 0x20), -OA_EBUSY);
	EXPECT_EQ(r.board.chip(0).bus_read(0x0F), 0x10);
	ASSERT_EQ(oa_hctl_take_drives(&r.drv), 0);
	EXPECT_FALSE(r.board.host_owns_bus());
}
