// The motor board of appendix A4.1: PIA, HOST/8031 buffers, two HCTL-1100s, two drives.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <utility>

#include "hw/motor_board.hpp"

using oa::sil::hw::motor_board;
using oa::sil::hw::motor_board_params;

namespace
{

// The listing's cycles, by hand, on port C bits OEB 0, HOST 1, DDRWR 2, RW 3, ALE 4, CSB 5,
// CSA 6, OEA 7.
void write_reg(motor_board &b, bool chip_b, std::uint8_t reg, std::uint8_t v)
{
	const std::uint8_t cs = chip_b ? 0x20 : 0x40;
	b.cpu_write(2, 0xFD);
	b.cpu_write(1, reg);
	b.cpu_write(2, 0xED);
	b.cpu_write(2, 0xFD);
	b.cpu_write(1, v);
	b.cpu_write(2, static_cast<std::uint8_t>(0xFD & ~cs));
	b.cpu_write(2, static_cast<std::uint8_t>(0xF5 & ~cs));
	b.cpu_write(2, 0xF5);
	b.cpu_write(2, 0xFD);
}

std::uint8_t read_reg(motor_board &b, bool chip_b, std::uint8_t reg)
{
	const std::uint8_t cs = chip_b ? 0x20 : 0x40;
	const std::uint8_t oe = chip_b ? 0x01 : 0x80;
	b.cpu_write(2, 0xFD);
	b.cpu_write(1, reg);
	b.cpu_write(2, 0xED);
	b.cpu_write(2, 0xFD);
	b.cpu_write(2, 0xF9);
	b.cpu_write(2, static_cast<std::uint8_t>(0xF9 & ~cs));
	b.cpu_write(2, 0xF9);
	b.cpu_write(2, 0xF1);
	b.cpu_write(2, static_cast<std::uint8_t>(0xF1 & ~oe));
	const std::uint8_t v = b.cpu_read(0);
	b.cpu_write(2, 0xF1);
	return v;
}

} // namespace

TEST(MotorBoard, TheHostOwnsTheChipsAtPowerUp)
{
	motor_board b;
	EXPECT_TRUE(b.host_owns_bus());
	EXPECT_TRUE(b.host_write(motor_board::chip_a, 0x0F, 0x20));
	EXPECT_EQ(b.host_read(motor_board::chip_a, 0x0F).value_or(0), 0x20);
}

TEST(MotorBoard, The8031ReachesEachChipThroughThePiaOnceHost8031IsLow)
{
	motor_board b;
	b.cpu_write(3, 0x90);
	// The mode word clears port C: for one write every strobe of both chips is active, and
	// both chips drive AD0-7 (the 8255's behaviour; the 1992 board had the same glitch).
	EXPECT_EQ(b.bus_contentions(), 1u);
	b.cpu_write(2, 0xFD);
	EXPECT_FALSE(b.host_owns_bus());
	EXPECT_FALSE(b.host_write(motor_board::chip_a, 0x0F, 0x11));
	EXPECT_FALSE(b.host_read(motor_board::chip_a, 0x0F).has_value());
	write_reg(b, false, 0x0F, 0x20);
	write_reg(b, true, 0x0F, 0x33);
	EXPECT_EQ(b.chip(0).bus_read(0x0F), 0x20);
	EXPECT_EQ(b.chip(1).bus_read(0x0F), 0x33);
	b.chip(1).inject_counts(0x0290);
	EXPECT_EQ(read_reg(b, true, 0x14), 0x90);
	EXPECT_EQ(read_reg(b, true, 0x13), 0x02);
	EXPECT_EQ(read_reg(b, false, 0x0F), 0x20);
	EXPECT_EQ(b.bus_contentions(), 1u); // no more than the mode word's glitch
}

TEST(MotorBoard, WhileTheHostOwnsTheBoardThe8031ReadsAFloatingBus)
{
	motor_board b;
	b.cpu_write(3, 0x90);
	b.cpu_write(2, 0xFF); // HOST/8031 high
	b.chip(0).bus_write(0x0F, 0x20);
	b.cpu_write(2, 0x7F); // HOST high with OE A low: the buffers are off
	EXPECT_EQ(b.cpu_read(0), 0xFF);
	EXPECT_TRUE(b.host_owns_bus());
}

TEST(MotorBoard, AModeWordDropsHost8031AndThePinsFollowTheLatch)
{
	motor_board b;
	b.cpu_write(3, 0x90); // latches cleared: port C = 00h, HOST/8031 low
	EXPECT_FALSE(b.host_owns_bus());
	b.cpu_write(3, 0x03); // bit set/reset: set PC1 = HOST/8031
	EXPECT_TRUE(b.host_owns_bus());
}

TEST(MotorBoard, PositionLoopClosesThroughTheMotorModel)
{
	motor_board b;
	b.chip(0).bus_write(0x22, 0x05);
	b.chip(0).bus_write(0x21, 0x40);
	b.chip(0).bus_write(0x20, 0xE5);
	b.chip(0).bus_write(0x0F, 0x20);
	b.chip(0).bus_write(0x0C, 0x00);
	b.chip(0).bus_write(0x0D, 0x00);
	b.chip(0).bus_write(0x0E, 0x40);
	b.chip(0).bus_write(0x05, 0x03);
	b.advance_clock(2'000'000); // 1 s
	EXPECT_LT(std::abs(b.chip(0).actual_position() - 0x40), 0x20);
	EXPECT_GT(b.motor(0).shaft_angle_rad(), 0.0);
	EXPECT_EQ(b.chip(0).encoder_errors(), 0u);
	EXPECT_EQ(b.encoder_overruns(), 0u);
	EXPECT_EQ(b.motor(0).encoder_counts(), b.chip(0).actual_position());
	EXPECT_EQ(b.chip(1).actual_position(), 0); // chip B untouched
}

TEST(MotorBoard, AbsurdWorldInputsNeitherCrashNorPoisonTheCounters)
{
	motor_board b;
	b.motor(0).set_shaft_angle(1e300);
	b.motor(1).impose_wheel_speed(std::nan(""));
	b.set_wheel_load_torque(0, std::numeric_limits<double>::infinity());
	b.advance_clock(10'000);
	b.motor(0).set_shaft_angle(-1e6); // a jump of millions of counts in one step
	b.advance_clock(1'000);
	EXPECT_GT(b.encoder_overruns(), 0u);
	EXPECT_TRUE(std::isfinite(b.motor(0).shaft_angle_rad()));
	EXPECT_TRUE(std::isfinite(b.motor(1).shaft_angle_rad()));
	EXPECT_GE(b.chip(0).actual_position(), -0x800000);
	EXPECT_LE(b.chip(0).actual_position(), 0x7FFFFF);
}

TEST(MotorBoard, SameInputsGiveTheSameRunBitForBit)
{
	auto run = [] {
		motor_board b;
		b.chip(0).bus_write(0x22, 0x05);
		b.chip(0).bus_write(0x0E, 0x90);
		b.chip(0).bus_write(0x05, 0x03);
		b.advance_clock(400'000);
		return std::make_pair(b.chip(0).actual_position(), b.motor(0).shaft_angle_rad());
	};
	const auto a = run();
	const auto c = run();
	EXPECT_EQ(a.first, c.first);
	EXPECT_EQ(a.second, c.second);
	EXPECT_NE(a.first, 0);
}
