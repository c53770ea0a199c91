// Differential test of the motor board's bus fast path (motor_board_params::bus_fast_path:
// chips whose control pins do not change are not driven, and an access that leaves port C as
// it was re-uses the last evaluation of the bus): random 8031 bus sequences, with the faults'
// hooks now and then, go through a board with the fast path and through one without it,
// and everything the firmware or the harness can observe must agree after every step: each
// PIA read, each chip's registers as the inspection accessors show them, its outputs, its
// event log and counters, the board's contention count and the motors.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>

#include "hw/motor_board.hpp"

using oa::sil::hw::hctl1100;
using oa::sil::hw::motor_board;
using oa::sil::hw::motor_board_params;

namespace
{

void expect_same_chip(const hctl1100 &a, const hctl1100 &b, int step)
{
	SCOPED_TRACE(step);
	EXPECT_EQ(a.clock(), b.clock());
	EXPECT_EQ(a.current_state(), b.current_state());
	EXPECT_EQ(a.current_mode(), b.current_mode());
	EXPECT_EQ(a.flags(), b.flags());
	EXPECT_EQ(a.actual_position(), b.actual_position());
	EXPECT_EQ(a.command_position(), b.command_position());
	EXPECT_EQ(a.motor_command(), b.motor_command());
	EXPECT_EQ(a.motor_command_port(), b.motor_command_port());
	EXPECT_EQ(a.pulse_pin(), b.pulse_pin());
	EXPECT_EQ(a.sign_pin(), b.sign_pin());
	EXPECT_EQ(a.filter_x_prev(), b.filter_x_prev());
	EXPECT_EQ(a.filter_mc_prev(), b.filter_mc_prev());
	EXPECT_EQ(a.ad_out(), b.ad_out());
	EXPECT_EQ(a.illegal_accesses(), b.illegal_accesses());
	ASSERT_EQ(a.events().size(), b.events().size());
	for (size_t i = 0; i < a.events().size(); ++i) {
		EXPECT_EQ(a.events()[i].clock, b.events()[i].clock);
		EXPECT_EQ(a.events()[i].what, b.events()[i].what);
	}
}

// Port C values the listing's cycles use (OEB 0, HOST 1, DDRWR 2, RW 3, ALE 4, CSB 5, CSA 6,
// OEA 7), so that most random steps are real register cycles rather than noise.
constexpr std::uint8_t listing_pc[] = {0xFD, 0xED, 0xBD, 0xDD, 0xB5, 0xD5, 0xF5, 0xF9,
				       0xB9, 0xD9, 0xB1, 0xD1, 0x31, 0x50, 0xF1, 0xFF};

// A register the firmware drives, or any address now and then.
std::uint8_t random_reg(std::mt19937 &g)
{
	constexpr std::uint8_t regs[] = {0x00, 0x05, 0x07, 0x08, 0x09, 0x0C, 0x0D, 0x0E, 0x0F,
					 0x12, 0x13, 0x14, 0x17, 0x20, 0x21, 0x22, 0x23, 0x24,
					 0x26, 0x27, 0x28, 0x29, 0x2A, 0x2B, 0x3C};
	if (g() % 8 == 0) {
		return static_cast<std::uint8_t>(g());
	}
	return regs[g() % (sizeof regs)];
}

void run_sequence(std::uint32_t seed, int steps, bool motors)
{
	motor_board_params fast;
	fast.simulate_motors = motors;
	fast.bus_fast_path = true;
	motor_board_params plain = fast;
	plain.bus_fast_path = false;
	motor_board f(fast);
	motor_board p(plain);
	std::mt19937 g(seed);
	// the mode word the firmware writes: ports A input, B and C output
	f.cpu_write(3, 0x90);
	p.cpu_write(3, 0x90);
	for (int s = 0; s < steps; ++s) {
		const unsigned what = g() % 100;
		if (what < 45) {
			const std::uint8_t pc = g() % 4 == 0
						    ? static_cast<std::uint8_t>(g())
						    : listing_pc[g() % (sizeof listing_pc)];
			f.cpu_write(2, pc);
			p.cpu_write(2, pc);
		} else if (what < 70) {
			const std::uint8_t v =
			    g() % 2 ? random_reg(g) : static_cast<std::uint8_t>(g());
			f.cpu_write(1, v);
			p.cpu_write(1, v);
		} else if (what < 85) {
			const unsigned port = g() % 3;
			ASSERT_EQ(f.cpu_read(port), p.cpu_read(port)) << "step " << s;
		} else if (what < 88) {
			// a bit set/reset or, rarely, a new mode word
			const std::uint8_t c = g() % 16 == 0
						   ? static_cast<std::uint8_t>(0x80 | (g() & 0x1B))
						   : static_cast<std::uint8_t>(g() & 0x0F);
			f.cpu_write(3, c);
			p.cpu_write(3, c);
		} else if (what < 95) {
			const std::uint64_t n = g() % 700;
			f.advance_clock(n);
			p.advance_clock(n);
		} else {
			const unsigned chip = g() % 2;
			const std::uint8_t reg = random_reg(g);
			if (g() % 2) {
				const std::uint8_t v = static_cast<std::uint8_t>(g());
				ASSERT_EQ(f.host_write(chip, reg, v), p.host_write(chip, reg, v));
			} else {
				ASSERT_EQ(f.host_read(chip, reg), p.host_read(chip, reg));
			}
		}
		if (g() % 64 == 0) {
			// the faults' hooks: a chip's bus fault, the PIA's RESET, a chip resetting
			// itself (through the non-const accessor)
			const unsigned chip = g() % 2;
			const unsigned kind = g() % 3;
			if (kind == 0) {
				const bool no_ack = g() % 2 == 0;
				const std::uint8_t x = g() % 2 ? static_cast<std::uint8_t>(g()) : 0;
				f.set_chip_bus_fault(chip, no_ack, x);
				p.set_chip_bus_fault(chip, no_ack, x);
			} else if (kind == 1) {
				f.reset_pia();
				p.reset_pia();
				f.cpu_write(3, 0x90);
				p.cpu_write(3, 0x90);
			} else {
				f.chip(chip).hard_reset();
				p.chip(chip).hard_reset();
			}
		}
		const motor_board &fc = f;
		const motor_board &pc = p;
		expect_same_chip(fc.chip(0), pc.chip(0), s);
		expect_same_chip(fc.chip(1), pc.chip(1), s);
		ASSERT_EQ(f.bus_contentions(), p.bus_contentions()) << "step " << s;
		ASSERT_EQ(f.host_owns_bus(), p.host_owns_bus()) << "step " << s;
		if (motors) {
			ASSERT_EQ(f.motor(0).shaft_angle_rad(), p.motor(0).shaft_angle_rad());
			ASSERT_EQ(f.motor(1).shaft_angle_rad(), p.motor(1).shaft_angle_rad());
		}
		if (::testing::Test::HasFailure()) {
			return;
		}
	}
}

TEST(BusFastPath, RandomBusSequencesGiveTheSameChipsAsThePinLevelPath)
{
	for (std::uint32_t seed = 1; seed <= 20; ++seed) {
		SCOPED_TRACE(seed);
		run_sequence(seed, 2000, seed % 4 == 0);
	}
}

TEST(BusFastPath, TheSequencesReachTheRegisters)
{
	// The comparison above means something only if the random cycles really write and read
	// registers: the fast board's chip must change what it shows (command position, flags,
	// state, motor command, the byte it drives) often, and log illegal accesses.
	motor_board_params fast;
	fast.simulate_motors = false;
	motor_board f(fast);
	std::mt19937 g(7);
	f.cpu_write(3, 0x90);
	unsigned changes = 0;
	auto signature = [&f]() {
		const hctl1100 &c = f.chip(0);
		return std::int64_t{c.command_position()} * 131 + c.flags() * 7 +
		       static_cast<int>(c.current_state()) + c.motor_command() * 1031 +
		       c.ad_out().value_or(0) * 65537;
	};
	std::int64_t last = signature();
	for (int s = 0; s < 20000; ++s) {
		if (g() % 2) {
			f.cpu_write(2, listing_pc[g() % (sizeof listing_pc)]);
		} else {
			f.cpu_write(1, g() % 2 ? random_reg(g) : static_cast<std::uint8_t>(g()));
		}
		if (signature() != last) {
			++changes;
			last = signature();
		}
	}
	EXPECT_GT(changes, 100u);
	EXPECT_GT(f.chip(0).illegal_accesses() + f.chip(1).illegal_accesses(), 10u);
}

} // namespace
