// The motor board of appendix A4.1 and the 8031 side of it: an 8255 PIA (mode 0), the
// HOST/8031 buffers, two HCTL-1100s (IC5 = chip A, IC6 = chip B) and, optionally, their two
// drives (H-bridge + DC motor + gearbox + encoder, see motor.hpp).
//
// Wiring (port C bits decoded from the 1992 listing's #define block, board_wiring below):
//   port B  -> AD0-7 of both chips through a buffer, enabled while HOST/8031 is low and
//              DDRWR is high (8031 writing);
//   AD0-7   -> port A through a buffer, enabled while HOST/8031 is low and DDRWR is low;
//   port C  -> ALE, R/W (both chips), CS A, OE A (chip A), CS B, OE B (chip B) while HOST/8031
//              is low; HOST/8031 itself selects the buffers. An undriven port C pin (8255 after
//              reset, all inputs) floats high, so at power-up the host owns the board.
// While HOST/8031 is high the chips' bus belongs to the host navigation computer, which the
// harness drives with host_write()/host_read(); the 8031 side then reads port A undriven.
//
// Time: advance_clock(n) runs both chips n clocks and, with simulate_motors, steps both
// drives in chunks of chunk_clocks, turning each motor's encoder position into CHA/CHB edges
// (each held for the chip's filter time) and each chip's PULSE/SIGN into the H-bridge duty.
// Nothing else advances time; the board is deterministic.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "hw/hctl1100.hpp"
#include "hw/motor.hpp"
#include "hw/pia8255.hpp"

namespace oa::sil::hw
{

// Port C bit of each motor-board line (0..7). Defaults: the listing's contword bits.
struct board_wiring {
	unsigned oe_b = 0;
	unsigned host8031 = 1;
	unsigned ddrwr = 2;
	unsigned rw = 3;
	unsigned ale = 4;
	unsigned cs_b = 5;
	unsigned cs_a = 6;
	unsigned oe_a = 7;
};

struct motor_board_params {
	pia8255_params pia;
	hctl1100_params chip;
	dc_motor_params motor;
	board_wiring wiring;
	// true: the board steps its own motor models and feeds the encoders; false: the harness
	// feeds chip(i).set_encoder()/inject_counts() and reads chip(i) PULSE/SIGN itself.
	bool simulate_motors = true;
	// Clocks per motor step (32 clocks = 16 us at 2 MHz).
	std::uint32_t chunk_clocks = 32;
	// true: positive motor rotation counts down (encoder wired the other way round: the loop
	// then runs away, as on a miswired vehicle).
	bool invert_encoder = false;
	// true: a PIA access that leaves a chip's ALE, CS, OE and R/W as they were skips that
	// chip's pin update (the chip acts only on edges of these, so the result is the same; the
	// differential test tests/hw/test_bus_fast_path.cpp runs random bus sequences with it on
	// and off); and a PIA access that leaves port C's pins as they were (a data byte on port
	// B, a read) re-uses the last evaluation of the bus, which is then the same (the chips see
	// no edge: their pins, AD0-7 driven and the contention are as they were; anything else
	// that can change a chip or the PIA, a clock advance, a host access, a fault, the
	// non-const chip() and pia(), makes the next access evaluate it again). false: every
	// access goes to both chips' pins.
	bool bus_fast_path = true;
};

class motor_board
{
      public:
	static constexpr unsigned chip_a = 0;
	static constexpr unsigned chip_b = 1;

	explicit motor_board(const motor_board_params &p = {});

	// 8031 side: the PIA bus cycles (addr = A1:A0). These are what a board's oa_pia_ops call.
	void cpu_write(unsigned addr, std::uint8_t value);
	std::uint8_t cpu_read(unsigned addr);

	// Host side: register-level access for the host navigation computer. Refused (false /
	// nullopt) while the 8031 owns the board (HOST/8031 low).
	bool host_owns_bus() const;
	bool host_write(unsigned chip, std::uint8_t reg, std::uint8_t value);
	std::optional<std::uint8_t> host_read(unsigned chip, std::uint8_t reg);

	void advance_clock(std::uint64_t clocks);
	std::uint64_t clock() const
	{
		return chips_[0].clock();
	}

	// (A chip or the PIA handed out for change: the next access re-evaluates the bus.)
	hctl1100 &chip(unsigned i)
	{
		bus_valid_ = false;
		return chips_[i & 1u];
	}
	const hctl1100 &chip(unsigned i) const
	{
		return chips_[i & 1u];
	}
	dc_motor &motor(unsigned i)
	{
		return motors_[i & 1u];
	}
	const dc_motor &motor(unsigned i) const
	{
		return motors_[i & 1u];
	}
	pia8255 &pia()
	{
		bus_valid_ = false;
		return pia_;
	}
	// --- injected faults (sil/sim/faults.hpp; none by default) ---------------------------
	// The 8255's RESET pin (the unit's own reset): every port an input, so port C floats
	// high and the host owns the board until the 8031 writes a mode word again.
	void reset_pia()
	{
		pia_.reset();
		bus_valid_ = false;
		update_bus();
	}
	// Chip i's bus interface: no_ack: it sees none of the 8031's cycles (writes lost, reads
	// float to FFh); read_xor: bits flipped in every byte the 8031 reads from it.
	void set_chip_bus_fault(unsigned i, bool no_ack, std::uint8_t read_xor)
	{
		no_ack_[i & 1u] = no_ack;
		read_xor_[i & 1u] = read_xor;
		bus_valid_ = false;
		update_bus();
	}
	// Chip i's encoder: frozen: the chip sees no edges (the counts it missed stay missed when
	// the freeze ends); offset: counts added to what the motor's encoder gives (a jump, noise).
	void set_encoder_frozen(unsigned i, bool frozen);
	void set_encoder_offset(unsigned i, std::int64_t offset_counts)
	{
		enc_offset_[i & 1u] = offset_counts;
	}
	std::int64_t encoder_offset(unsigned i) const
	{
		return enc_offset_[i & 1u];
	}
	// The drives' supply through the unit's drive-power relay (fw oa_app_use_drive_relay()):
	// off, neither H-bridge passes current whatever PULSE says (as with PULSE low: no
	// current, the motors coast against their friction). On by default.
	void set_drive_power(bool on)
	{
		drive_power_ = on;
	}
	bool drive_power() const
	{
		return drive_power_;
	}
	// Load torque the world applies at wheel i (N m, opposing positive rotation).
	void set_wheel_load_torque(unsigned i, double nm)
	{
		load_nm_[i & 1u] = nm;
	}
	// Times both a chip and the port B buffer (or both chips) drove AD0-7 at once.
	unsigned bus_contentions() const
	{
		return contentions_;
	}
	// Encoder edges the chip's filter could not have seen (too fast for chunk_clocks) and that
	// were therefore injected as counts.
	std::uint64_t encoder_overruns() const
	{
		return overruns_;
	}

      private:
	bool pc_bit(std::uint8_t pc, unsigned bit) const
	{
		return ((pc >> (bit & 7u)) & 1u) != 0;
	}
	// Port C decoded through the wiring, one table entry per port C level (bits below).
	enum : std::uint8_t {
		pc_host = 1u << 0,
		pc_writing = 1u << 1,
		pc_ale = 1u << 2,
		pc_rw = 1u << 3,
		pc_cs_a = 1u << 4,
		pc_oe_a = 1u << 5,
		pc_cs_b = 1u << 6,
		pc_oe_b = 1u << 7,
	};
	void update_bus();
	void drive_chip(unsigned i, const hctl1100::bus_pins &pins);
	void feed_and_advance(unsigned i, std::uint32_t clocks);

	motor_board_params params_;
	std::array<std::uint8_t, 256> pc_decode_{};
	pia8255 pia_;
	std::array<hctl1100, 2> chips_;
	std::array<dc_motor, 2> motors_;
	std::array<double, 2> load_nm_{0.0, 0.0};
	std::array<std::int64_t, 2> fed_counts_{0, 0};
	std::array<bool, 2> no_ack_{false, false};
	std::array<std::uint8_t, 2> read_xor_{0, 0};
	std::array<bool, 2> enc_frozen_{false, false};
	std::array<std::int64_t, 2> enc_offset_{0, 0};
	std::array<std::int64_t, 2> enc_frozen_at_{0, 0}; // motor counts when frozen
	bool drive_power_ = true;
	// the last evaluation of the bus (bus_fast_path): valid, for port C's pins bus_pc_, and
	// whether it found a contention (counted again at each access it stands for)
	bool bus_valid_ = false;
	std::uint8_t bus_pc_ = 0;
	bool bus_contended_ = false;
	unsigned contentions_ = 0;
	std::uint64_t overruns_ = 0;
};

} // namespace oa::sil::hw
