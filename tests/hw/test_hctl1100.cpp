// HCTL-1100 emulator, register rule by register rule, against the shared reference
// (hctl1100-8255.md section 1). Expected values are worked out by hand or by the double-precision
// difference equation written out here, not taken from the emulator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "hw/hctl1100.hpp"

using oa::sil::hw::hctl1100;
using oa::sil::hw::hctl1100_params;

namespace
{

void write24(hctl1100 &c, std::uint8_t r_hi, std::uint8_t r_mid, std::uint8_t r_lo, std::int32_t v)
{
	const auto u = static_cast<std::uint32_t>(v);
	c.bus_write(r_hi, static_cast<std::uint8_t>(u >> 16));
	c.bus_write(r_mid, static_cast<std::uint8_t>(u >> 8));
	c.bus_write(r_lo, static_cast<std::uint8_t>(u));
}

void set_filter(hctl1100 &c, std::uint8_t k, std::uint8_t a, std::uint8_t b)
{
	c.bus_write(0x22, k);
	c.bus_write(0x20, a);
	c.bus_write(0x21, b);
}

} // namespace

TEST(Hctl1100, ResetValuesAreTheParametersAndTheChipIdles)
{
	hctl1100 c;
	EXPECT_EQ(c.current_state(), hctl1100::state::init_idle);
	EXPECT_EQ(c.bus_read(0x0F), 0x40);
	EXPECT_EQ(c.bus_read(0x20), 0xE5);
	EXPECT_EQ(c.bus_read(0x21), 0x00);
	EXPECT_EQ(c.bus_read(0x22), 0x40);
	EXPECT_EQ(c.bus_read(0x08), 0x80);
	EXPECT_EQ(c.sample_period_clocks(), 16u * 0x41u);
	hctl1100_params p;
	p.reset_sample_timer = 0x07;
	hctl1100 d(p);
	EXPECT_EQ(d.bus_read(0x0F), 0x07);
}

TEST(Hctl1100, SoftResetReloadsTheResetValues)
{
	hctl1100 c;
	c.bus_write(0x0F, 0x20);
	c.bus_write(0x05, 0x00);
	EXPECT_EQ(c.bus_read(0x0F), 0x40);
	EXPECT_EQ(c.current_state(), hctl1100::state::init_idle);
}

TEST(Hctl1100, SamplePeriodIs16TimesTPlus1Clocks)
{
	hctl1100 c;
	c.bus_write(0x0F, 0x20);
	c.advance_clock(16 * 33 * 10 - 1);
	EXPECT_EQ(c.samples(), 9u);
	c.advance_clock(1);
	EXPECT_EQ(c.samples(), 10u);
}

TEST(Hctl1100, CommandPositionChangesOnlyWhenR0EHIsWritten)
{
	hctl1100 c;
	c.bus_write(0x0C, 0x01);
	c.bus_write(0x0D, 0x02);
	EXPECT_EQ(c.command_position(), 0);
	c.bus_write(0x0E, 0x03);
	EXPECT_EQ(c.command_position(), 0x010203);
	EXPECT_EQ(c.bus_read(0x0C), 0x01);
	EXPECT_EQ(c.bus_read(0x0D), 0x02);
	EXPECT_EQ(c.bus_read(0x0E), 0x03);
	write24(c, 0x0C, 0x0D, 0x0E, -0x290);
	EXPECT_EQ(c.command_position(), -0x290);
}

TEST(Hctl1100, ReadingR14HLatchesTheThreeActualPositionBytes)
{
	hctl1100 c;
	c.inject_counts(0x123456);
	EXPECT_EQ(c.bus_read(0x14), 0x56);
	c.inject_counts(0x010101); // moves on after the latch
	EXPECT_EQ(c.bus_read(0x13), 0x34);
	EXPECT_EQ(c.bus_read(0x12), 0x12);
	EXPECT_EQ(c.bus_read(0x14), 0x57);
	EXPECT_EQ(c.bus_read(0x13), 0x35);
	EXPECT_EQ(c.bus_read(0x12), 0x13);
}

TEST(Hctl1100, ActualPositionWrapsAt24Bits)
{
	hctl1100 c;
	write24(c, 0x15, 0x16, 0x17, 0x7FFFFF);
	c.inject_counts(1);
	EXPECT_EQ(c.actual_position(), -0x800000);
}

TEST(Hctl1100, WritingR13HClearsTheActualPositionInAnyMode)
{
	hctl1100 c;
	c.bus_write(0x05, 0x03);
	c.inject_counts(500);
	c.bus_write(0x13, 0x5A);
	EXPECT_EQ(c.actual_position(), 0);
	EXPECT_EQ(c.illegal_accesses(), 0u);
}

TEST(Hctl1100, PresetLoadsOnR17HInInitIdleOnly)
{
	hctl1100 c;
	write24(c, 0x15, 0x16, 0x17, 0x001020);
	EXPECT_EQ(c.actual_position(), 0x1020);
	c.bus_write(0x05, 0x03);
	write24(c, 0x15, 0x16, 0x17, 0x000005);
	EXPECT_EQ(c.actual_position(), 0x1020);
	EXPECT_EQ(c.illegal_accesses(), 1u);
	ASSERT_FALSE(c.events().empty());
	EXPECT_NE(c.events().back().what.find("preset outside Init/Idle"), std::string::npos);
}

TEST(Hctl1100, WritesToReadOnlyRegistersAreIgnoredAndCounted)
{
	hctl1100 c;
	c.inject_counts(5);
	c.bus_write(0x12, 0xFF);
	c.bus_write(0x14, 0xFF);
	c.bus_write(0x34, 0xFF);
	c.bus_write(0x35, 0xFF);
	EXPECT_EQ(c.actual_position(), 5);
	EXPECT_EQ(c.illegal_accesses(), 4u);
}

TEST(Hctl1100, ReservedAndWriteOnlyRegistersReadTheUnreadableValue)
{
	hctl1100_params p;
	p.unreadable_value = 0xEE;
	hctl1100 c(p);
	c.bus_write(0x01, 0x12);
	EXPECT_EQ(c.bus_read(0x01), 0xEE);
	EXPECT_EQ(c.bus_read(0x15), 0xEE);
	EXPECT_EQ(c.bus_read(0xC0), 0xEE);
	EXPECT_EQ(c.illegal_accesses(), 4u);
}

TEST(Hctl1100, ProgramCounterAlignAndControlAreRefusedOutsideInitIdle)
{
	hctl1100 c;
	c.bus_write(0x05, 0x03);
	ASSERT_EQ(c.current_state(), hctl1100::state::control);
	c.bus_write(0x05, 0x02);
	EXPECT_EQ(c.current_state(), hctl1100::state::control);
	EXPECT_EQ(c.illegal_accesses(), 1u);
	c.bus_write(0x05, 0x07);
	EXPECT_EQ(c.illegal_accesses(), 2u);
	hctl1100_params p;
	p.pc_outside_idle_obeyed = true;
	hctl1100 d(p);
	d.bus_write(0x05, 0x03);
	d.bus_write(0x05, 0x02);
	EXPECT_EQ(d.current_state(), hctl1100::state::align);
}

TEST(Hctl1100, AlignEnergisesTwoPhasesFor2048SamplesEachThenHoldsPosition)
{
	hctl1100 c;
	c.bus_write(0x0F, 0x07);
	c.bus_write(0x05, 0x02);
	c.step_samples(4095);
	EXPECT_EQ(c.current_state(), hctl1100::state::align);
	c.step_samples(1);
	EXPECT_EQ(c.current_state(), hctl1100::state::control);
	EXPECT_EQ(c.current_mode(), hctl1100::mode::position);
}

TEST(Hctl1100, FlagWritesSetAndClearByBit3AndF1IsTheControllers)
{
	hctl1100 c;
	c.bus_write(0x00, 0x0B); // set F3
	EXPECT_EQ(c.flags(), 0x08);
	c.bus_write(0x00, 0xF3); // clear F3, bits 7-4 ignored
	EXPECT_EQ(c.flags(), 0x00);
	c.bus_write(0x00, 0x09); // F1: refused
	EXPECT_EQ(c.flags(), 0x00);
	c.bus_write(0x00, 0x0E); // no F6
	EXPECT_EQ(c.illegal_accesses(), 2u);
}

TEST(Hctl1100, ControlFlagsSelectTheMode)
{
	hctl1100 c;
	c.bus_write(0x05, 0x03);
	EXPECT_EQ(c.current_mode(), hctl1100::mode::position);
	c.bus_write(0x00, 0x0B);
	EXPECT_EQ(c.current_mode(), hctl1100::mode::prop_velocity);
	c.bus_write(0x00, 0x03);
	c.bus_write(0x00, 0x0D);
	EXPECT_EQ(c.current_mode(), hctl1100::mode::integral_velocity);
	c.bus_write(0x00, 0x05);
	c.bus_write(0x00, 0x08);
	EXPECT_EQ(c.current_mode(), hctl1100::mode::trapezoid);
	EXPECT_EQ(c.illegal_accesses(), 0u);
	c.bus_write(0x00, 0x0B); // a second control flag
	EXPECT_EQ(c.illegal_accesses(), 1u);
}

TEST(Hctl1100, StatusRegisterHasWritableLowBitsAndActiveLowStopAndLimit)
{
	hctl1100 c;
	c.bus_write(0x07, 0xFD); // bits 7-4 ignored, bit 3 must be 0
	EXPECT_EQ(c.illegal_accesses(), 1u);
	EXPECT_EQ(c.bus_read(0x07), 0xE5); // 101b | F1 (idle) | STOP and LIMIT not triggered
	c.set_limit_pin(false);
	EXPECT_EQ(c.bus_read(0x07), 0x65);
	c.set_stop_pin(false);
	EXPECT_EQ(c.bus_read(0x07), 0x25);
	c.bus_write(0x05, 0x03);
	c.bus_write(0x00, 0x08);
	EXPECT_EQ(c.bus_read(0x07), 0x15); // F0 set, F1 clear
}

TEST(Hctl1100, QuadratureCountsUpWhenChannelBLeadsA)
{
	hctl1100 c;
	const bool up[4][2] = {{false, true}, {true, true}, {true, false}, {false, false}};
	for (auto &s : up) {
		c.set_encoder(s[0], s[1]);
		c.advance_clock(3);
	}
	EXPECT_EQ(c.actual_position(), 4);
	for (int i = 2; i >= -1; --i) {
		const auto &s = up[(i + 4) % 4];
		c.set_encoder(s[0], s[1]);
		c.advance_clock(3);
	}
	EXPECT_EQ(c.actual_position(), 0);
}

TEST(Hctl1100, EncoderStatesShorterThanThreeClocksAreFilteredOut)
{
	hctl1100 c;
	c.set_encoder(false, true);
	c.advance_clock(2);
	c.set_encoder(false, false);
	c.advance_clock(10);
	EXPECT_EQ(c.actual_position(), 0);
	c.set_encoder(true, true); // both channels at once: no count, an error
	c.advance_clock(3);
	EXPECT_EQ(c.actual_position(), 0);
	EXPECT_EQ(c.encoder_errors(), 1u);
}

TEST(Hctl1100, MotorCommandPortIsTwosComplementPlus80h)
{
	hctl1100 c;
	c.bus_write(0x08, 0x7D);
	EXPECT_EQ(c.motor_command(), -3);
	EXPECT_EQ(c.motor_command_port(), 0x7D);
	EXPECT_EQ(c.bus_read(0x08), 0x7D);
	EXPECT_EQ(c.illegal_accesses(), 0u);
	set_filter(c, 0x04, 0x00, 0x00); // D(z) = 1: MC = X
	write24(c, 0x0C, 0x0D, 0x0E, -20);
	c.bus_write(0x05, 0x03);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), -20);
	EXPECT_EQ(c.motor_command_port(), 0x80 - 20);
	c.bus_write(0x00, 0x0A); // F2: unipolar
	EXPECT_EQ(c.motor_command_port(), 0x80 + 20);
	c.bus_write(0x08, 0x00); // the chip owns R08H in a control mode
	EXPECT_EQ(c.illegal_accesses(), 1u);
}

TEST(Hctl1100, PositionFilterFollowsTheDifferenceEquationOfDz)
{
	hctl1100 c;
	const int k = 0x05, a = 0xE5, b = 0x40;
	set_filter(c, k, a, b);
	c.bus_write(0x0F, 0x20);
	write24(c, 0x0C, 0x0D, 0x0E, 100);
	c.bus_write(0x05, 0x03);
	double x_prev = 0.0, mc_prev = 0.0;
	for (int n = 0; n < 12; ++n) {
		const double x = 100.0 - c.actual_position();
		double mc =
		    (k / 4.0) * x - (a / 256.0) * (k / 4.0) * x_prev - (b / 256.0) * mc_prev;
		mc = std::trunc(mc);
		mc = std::fmin(127.0, std::fmax(-128.0, mc));
		c.step_samples(1);
		EXPECT_EQ(c.motor_command(), static_cast<int>(mc)) << "sample " << n;
		x_prev = x;
		mc_prev = mc;
		c.inject_counts(n); // the "motor" moves a little, differently each sample
	}
}

TEST(Hctl1100, FilterOutputSaturatesAt127)
{
	hctl1100 c;
	set_filter(c, 0x05, 0xE5, 0x40);
	write24(c, 0x0C, 0x0D, 0x0E, 1000);
	c.bus_write(0x05, 0x03);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), 127);
	write24(c, 0x0C, 0x0D, 0x0E, -1000);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), -128);
}

TEST(Hctl1100, EnteringInitIdleClearsTheFilterHistory)
{
	hctl1100 c;
	set_filter(c, 0x05, 0xE5, 0x40);
	write24(c, 0x0C, 0x0D, 0x0E, 100);
	c.bus_write(0x05, 0x03);
	c.step_samples(3);
	ASSERT_NE(c.filter_x_prev(), 0);
	ASSERT_NE(c.filter_mc_prev(), 0);
	c.bus_write(0x05, 0x01);
	EXPECT_EQ(c.filter_x_prev(), 0);
	EXPECT_EQ(c.filter_mc_prev(), 0);
	EXPECT_EQ(c.motor_command(), 0);
	c.bus_write(0x05, 0x03);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), 125); // (K/4) * 100 with no history
}

namespace
{

// Runs a trapezoid of @p dist counts from 0 and returns the command position of every sample
// until F0 clears (at most 10000 samples).
std::vector<std::int32_t> trapezoid(std::int32_t dist, std::uint16_t acc_q8, std::uint8_t vmax)
{
	hctl1100 c;
	set_filter(c, 0, 0, 0); // no drive: only the profile generator matters here
	c.bus_write(0x27, static_cast<std::uint8_t>(acc_q8 >> 8));
	c.bus_write(0x26, static_cast<std::uint8_t>(acc_q8));
	c.bus_write(0x28, vmax);
	write24(c, 0x2B, 0x2A, 0x29, dist);
	c.bus_write(0x05, 0x03);
	c.bus_write(0x00, 0x08);
	std::vector<std::int32_t> cmd;
	while (c.flags() & 0x01u) {
		c.step_samples(1);
		cmd.push_back(c.command_position());
		if (cmd.size() > 10000) {
			break;
		}
	}
	return cmd;
}

std::int32_t peak_step(const std::vector<std::int32_t> &cmd)
{
	std::int32_t prev = 0, peak = 0;
	for (std::int32_t v : cmd) {
		peak = std::max(peak, std::abs(v - prev));
		prev = v;
	}
	return peak;
}

} // namespace

TEST(Hctl1100, TrapezoidCruisesAtMaximumVelocityAndEndsOnTheFinalPosition)
{
	// a = 1 count/sample^2, vmax = 4, 100 counts: about 100/4 + 4/1 = 29 samples.
	const auto cmd = trapezoid(100, 0x0100, 4);
	ASSERT_FALSE(cmd.empty());
	EXPECT_EQ(cmd.back(), 100);
	EXPECT_EQ(peak_step(cmd), 4);
	EXPECT_GE(cmd.size(), 27u);
	EXPECT_LE(cmd.size(), 31u);
	for (std::size_t i = 0; i + 1 < cmd.size(); ++i) {
		EXPECT_LT(cmd[i], 100)
		    << "F0 must clear with the last command position, sample " << i;
	}
}

TEST(Hctl1100, TrapezoidIsTriangularWhenMaximumVelocityIsNotReached)
{
	// a = 1, 100 counts, vmax 7Fh: peak velocity sqrt(a d) = 10, duration 2 sqrt(d/a) = 20.
	const auto cmd = trapezoid(100, 0x0100, 0x7F);
	ASSERT_FALSE(cmd.empty());
	EXPECT_EQ(cmd.back(), 100);
	EXPECT_GE(peak_step(cmd), 9);
	EXPECT_LE(peak_step(cmd), 11);
	EXPECT_GE(cmd.size(), 18u);
	EXPECT_LE(cmd.size(), 23u);
}

TEST(Hctl1100, TrapezoidRunsBackwardsToANegativeFinalPosition)
{
	const auto cmd = trapezoid(-0x290, 0x0001, 1);
	ASSERT_FALSE(cmd.empty());
	EXPECT_EQ(cmd.back(), -0x290);
	// 656 counts at 1 count/sample plus 256 samples of ramp each way, give or take.
	EXPECT_GE(cmd.size(), 656u + 200u);
	EXPECT_LE(cmd.size(), 656u + 300u);
}

TEST(Hctl1100, IntegralVelocityRampsAtTheAccelerationToTheCommand)
{
	hctl1100 c;
	set_filter(c, 0, 0, 0);
	c.bus_write(0x27, 0x00);
	c.bus_write(0x26, 0x80); // 0.5 counts/sample^2
	c.bus_write(0x05, 0x03);
	c.bus_write(0x00, 0x0D);
	c.bus_write(0x3C, 10);
	c.step_samples(40); // 20 samples of ramp
	const std::int32_t p0 = c.command_position();
	c.step_samples(1);
	EXPECT_EQ(c.command_position() - p0, 10);
	c.bus_write(0x3C, 0x64); // +100
	c.bus_write(0x3C, 0x9C); // -100: a step of 200 > 127, refused
	EXPECT_EQ(c.bus_read(0x3C), 0x64);
	EXPECT_EQ(c.illegal_accesses(), 1u);
}

TEST(Hctl1100, ProportionalVelocityDrivesKTimesTheVelocityErrorOver4)
{
	hctl1100 c;
	set_filter(c, 0x40, 0x00, 0x00);
	c.bus_write(0x24, 0x00);
	c.bus_write(0x23, 0x50); // 5.0 counts/sample
	c.bus_write(0x00, 0x0B);
	c.bus_write(0x05, 0x03);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), 80); // (64/4) * 5
	c.inject_counts(3);
	c.step_samples(1);
	EXPECT_EQ(c.motor_command(), 32); // (64/4) * (5 - 3)
	EXPECT_EQ(c.bus_read(0x34), 3);
	EXPECT_EQ(c.bus_read(0x35), 0);
	EXPECT_EQ(c.sample_velocity(), 3);
	c.inject_counts(-7);
	c.step_samples(1);
	EXPECT_EQ(c.actual_velocity_register(), -7);
	EXPECT_EQ(c.bus_read(0x34), 0xF9);
	EXPECT_EQ(c.bus_read(0x35), 0xFF);
}

TEST(Hctl1100, PwmDutyIsTheCommandInHundredthsOfThePeriod)
{
	hctl1100 c;
	c.bus_write(0x09, 0x32); // +50
	c.advance_clock(100);	 // takes effect at the next PWM period
	c.take_signed_pulse_clocks();
	c.advance_clock(300);
	EXPECT_EQ(c.take_signed_pulse_clocks(), 150);
	EXPECT_FALSE(c.sign_pin());
	c.bus_write(0x09, 0x7F); // above 64h: 100 %
	c.advance_clock(100);
	c.take_signed_pulse_clocks();
	c.advance_clock(200);
	EXPECT_EQ(c.take_signed_pulse_clocks(), 200);
}

TEST(Hctl1100, SignReversalInhibitSkipsOnePulseAfterASignChange)
{
	for (bool inhibit : {false, true}) {
		hctl1100 c;
		c.bus_write(0x07, inhibit ? 0x01 : 0x00);
		c.bus_write(0x09, 0x32);
		c.advance_clock(200);
		c.bus_write(0x09, 0xCE); // -50
		c.take_signed_pulse_clocks();
		c.advance_clock(
		    100); // finishes the present +50 period... and the next starts with -50
		c.take_signed_pulse_clocks();
		c.advance_clock(100);
		const std::int64_t first = c.take_signed_pulse_clocks();
		c.advance_clock(100);
		const std::int64_t second = c.take_signed_pulse_clocks();
		EXPECT_TRUE(c.sign_pin());
		EXPECT_EQ(second, -50);
		EXPECT_EQ(first, inhibit ? 0 : -50) << "inhibit " << inhibit;
	}
}

TEST(Hctl1100, PinLevelBusCyclesOfTheListingReachTheRegisters)
{
	hctl1100 c;
	hctl1100::bus_pins p;
	auto set = [&](auto f) {
		f(p);
		c.set_bus_pins(p);
	};
	// write 20h to R0FH: address, ALE low/high, data, CS low, R/W low, CS high, R/W high
	set([](auto &q) { q.ad = 0x0F; });
	set([](auto &q) { q.ale = false; });
	set([](auto &q) { q.ale = true; });
	set([](auto &q) { q.ad = 0x20; });
	set([](auto &q) { q.cs_n = false; });
	set([](auto &q) { q.rw = false; });
	set([](auto &q) { q.cs_n = true; });
	set([](auto &q) { q.rw = true; });
	EXPECT_EQ(c.bus_read(0x0F), 0x20);
	// read it back: address, CS pulse with R/W high, OE low
	set([](auto &q) { q.ad = 0x0F; });
	set([](auto &q) { q.ale = false; });
	set([](auto &q) { q.ale = true; });
	set([](auto &q) { q.cs_n = false; });
	set([](auto &q) { q.cs_n = true; });
	EXPECT_FALSE(c.ad_out().has_value());
	set([](auto &q) { q.rw = false; });
	set([](auto &q) { q.oe_n = false; });
	ASSERT_TRUE(c.ad_out().has_value());
	EXPECT_EQ(*c.ad_out(), 0x20);
	set([](auto &q) { q.oe_n = true; });
	EXPECT_FALSE(c.ad_out().has_value());
}

TEST(Hctl1100, RandomBusTrafficNeverCrashesAndIsDeterministic)
{
	hctl1100 a, b;
	std::mt19937 rng(1234);
	for (int i = 0; i < 20000; ++i) {
		const auto addr = static_cast<std::uint8_t>(rng() & 0x7F);
		const auto val = static_cast<std::uint8_t>(rng());
		const unsigned op = rng() % 4;
		if (op == 0) {
			a.bus_write(addr, val);
			b.bus_write(addr, val);
		} else if (op == 1) {
			EXPECT_EQ(a.bus_read(addr), b.bus_read(addr));
		} else if (op == 2) {
			const bool ea = rng() & 1, eb = rng() & 1;
			a.set_encoder(ea, eb);
			b.set_encoder(ea, eb);
		} else {
			const unsigned n = rng() % 700;
			a.advance_clock(n);
			b.advance_clock(n);
		}
	}
	EXPECT_EQ(a.actual_position(), b.actual_position());
	EXPECT_EQ(a.command_position(), b.command_position());
	EXPECT_EQ(a.motor_command(), b.motor_command());
	EXPECT_EQ(a.events().size(), b.events().size());
	EXPECT_GT(a.illegal_accesses(), 0u);
}
