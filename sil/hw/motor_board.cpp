#include "hw/motor_board.hpp"

#include <algorithm>
#include <cstdlib>

namespace oa::sil::hw
{

namespace
{

// CHA/CHB levels of quadrature position p (0..3) for an encoder whose channel B leads A when
// turning positively: 00, 01, 11, 10.
void levels_of(std::int64_t count, bool &a, bool &b)
{
	switch (((count % 4) + 4) % 4) {
	case 0:
		a = false;
		b = false;
		break;
	case 1:
		a = false;
		b = true;
		break;
	case 2:
		a = true;
		b = true;
		break;
	default:
		a = true;
		b = false;
		break;
	}
}

} // namespace

motor_board::motor_board(const motor_board_params &p)
    : params_(p),
      pia_(p.pia), chips_{hctl1100(p.chip), hctl1100(p.chip)}, motors_{dc_motor(p.motor),
								       dc_motor(p.motor)}
{
	if (params_.chunk_clocks == 0) {
		params_.chunk_clocks = 1;
	}
	const board_wiring &w = params_.wiring;
	for (unsigned pc = 0; pc < 256; ++pc) {
		const auto bit = [pc, this](unsigned b, std::uint8_t flag) {
			return pc_bit(static_cast<std::uint8_t>(pc), b) ? flag : std::uint8_t{0};
		};
		pc_decode_[pc] = static_cast<std::uint8_t>(
		    bit(w.host8031, pc_host) | bit(w.ddrwr, pc_writing) | bit(w.ale, pc_ale) |
		    bit(w.rw, pc_rw) | bit(w.cs_a, pc_cs_a) | bit(w.oe_a, pc_oe_a) |
		    bit(w.cs_b, pc_cs_b) | bit(w.oe_b, pc_oe_b));
	}
	update_bus();
}

bool motor_board::host_owns_bus() const
{
	return pc_bit(pia_.output_pins(pia8255::port_c), params_.wiring.host8031);
}

void motor_board::drive_chip(unsigned i, const hctl1100::bus_pins &pins)
{
	hctl1100 &c = chips_[i];
	if (params_.bus_fast_path) {
		const hctl1100::bus_pins &now = c.bus_pin_levels();
		// The chip acts only on an edge of ALE, CS or OE, and takes AD0-7 only at such an
		// edge: levels that change nothing else (a new byte on port B) are left for the
		// call that brings the edge.
		if (now.ale == pins.ale && now.cs_n == pins.cs_n && now.oe_n == pins.oe_n &&
		    now.rw == pins.rw) {
			return;
		}
	}
	c.set_bus_pins(pins);
}

void motor_board::update_bus()
{
	const std::uint8_t pc_pins = pia_.output_pins(pia8255::port_c);
	if (params_.bus_fast_path && bus_valid_ && pc_pins == bus_pc_) {
		if (bus_contended_) {
			++contentions_;
		}
		return;
	}
	bus_valid_ = true;
	bus_pc_ = pc_pins;
	bus_contended_ = false;
	const std::uint8_t pc = pc_decode_[pc_pins];
	if (pc & pc_host) {
		// The host owns the chips: the 8031's lines are cut off; its bus idles.
		hctl1100::bus_pins idle{};
		drive_chip(0, idle);
		drive_chip(1, idle);
		pia_.release_input_pins(pia8255::port_a);
		return;
	}
	const bool writing = (pc & pc_writing) != 0;
	hctl1100::bus_pins pins{};
	pins.ad = writing ? pia_.output_pins(pia8255::port_b) : 0xFF;
	pins.ale = (pc & pc_ale) != 0;
	pins.rw = (pc & pc_rw) != 0;
	pins.cs_n = (pc & pc_cs_a) != 0;
	pins.oe_n = (pc & pc_oe_a) != 0;
	const hctl1100::bus_pins idle{};
	drive_chip(0, no_ack_[0] ? idle : pins);
	pins.cs_n = (pc & pc_cs_b) != 0;
	pins.oe_n = (pc & pc_oe_b) != 0;
	drive_chip(1, no_ack_[1] ? idle : pins);

	auto a = chips_[0].ad_out();
	auto b = chips_[1].ad_out();
	if (a) {
		*a ^= read_xor_[0];
	}
	if (b) {
		*b ^= read_xor_[1];
	}
	if ((a && b) || (writing && (a || b))) {
		++contentions_;
		bus_contended_ = true;
	}
	if (!writing && (a || b)) {
		const std::uint8_t v = static_cast<std::uint8_t>((a ? *a : 0xFF) & (b ? *b : 0xFF));
		pia_.set_input_pins(pia8255::port_a, v);
	} else {
		pia_.release_input_pins(pia8255::port_a);
	}
}

void motor_board::cpu_write(unsigned addr, std::uint8_t value)
{
	pia_.cpu_write(addr, value);
	update_bus();
}

std::uint8_t motor_board::cpu_read(unsigned addr)
{
	update_bus();
	return pia_.cpu_read(addr);
}

bool motor_board::host_write(unsigned chip, std::uint8_t reg, std::uint8_t value)
{
	bus_valid_ = false;
	if (!host_owns_bus()) {
		return false;
	}
	if (!no_ack_[chip & 1u]) {
		chips_[chip & 1u].bus_write(reg, value);
	}
	return true;
}

std::optional<std::uint8_t> motor_board::host_read(unsigned chip, std::uint8_t reg)
{
	bus_valid_ = false;
	if (!host_owns_bus()) {
		return std::nullopt;
	}
	if (no_ack_[chip & 1u]) {
		return params_.pia.undriven_level;
	}
	return static_cast<std::uint8_t>(chips_[chip & 1u].bus_read(reg) ^ read_xor_[chip & 1u]);
}

void motor_board::set_encoder_frozen(unsigned i, bool frozen)
{
	i &= 1u;
	std::int64_t now = motors_[i].encoder_counts();
	if (params_.invert_encoder) {
		now = -now;
	}
	if (frozen && !enc_frozen_[i]) {
		enc_frozen_at_[i] = now;
	} else if (!frozen && enc_frozen_[i]) {
		// the counts the motor turned while frozen were never seen: they stay lost
		enc_offset_[i] += enc_frozen_at_[i] - now;
	}
	enc_frozen_[i] = frozen;
}

void motor_board::feed_and_advance(unsigned i, std::uint32_t clocks)
{
	hctl1100 &c = chips_[i];
	std::int64_t target = motors_[i].encoder_counts();
	if (params_.invert_encoder) {
		target = -target;
	}
	if (enc_frozen_[i]) {
		target = enc_frozen_at_[i];
	}
	target += enc_offset_[i];
	std::int64_t delta = target - fed_counts_[i];
	const std::uint32_t hold = std::max<std::uint32_t>(c.params().encoder_filter_clocks, 1);
	const std::int64_t fit = clocks / hold;
	const std::int64_t steps = std::min<std::int64_t>(std::llabs(delta), fit);
	if (std::llabs(delta) > steps) {
		// Faster than the filter can follow: hand over the excess as counts, and say so.
		const std::int64_t excess = delta > 0 ? delta - steps : delta + steps;
		overruns_ += static_cast<std::uint64_t>(std::llabs(excess));
		fed_counts_[i] += excess;
		c.inject_counts(static_cast<std::int32_t>(excess % (std::int64_t{1} << 24)));
		delta -= excess;
	}
	std::uint32_t left = clocks;
	const int dir = delta > 0 ? 1 : -1;
	for (std::int64_t s = 0; s < steps; ++s) {
		fed_counts_[i] += dir;
		bool a = false;
		bool b = false;
		levels_of(fed_counts_[i], a, b);
		c.set_encoder(a, b);
		const std::uint32_t slice = s + 1 == steps ? left : hold;
		c.advance_clock(slice);
		left -= slice;
	}
	if (left > 0) {
		c.advance_clock(left);
	}
}

void motor_board::advance_clock(std::uint64_t clocks)
{
	bus_valid_ = false;
	const double clk_hz = static_cast<double>(params_.chip.clock_hz);
	// The step's length and the divisor of its duty, computed once for every chunk of the
	// same length (the same operations as per chunk, so the same values). A duty over a
	// power-of-two chunk (the default 32) is a product with its exact reciprocal.
	std::uint32_t n_was = 0;
	double dt_s = 0.0;
	double inv_n = 0.0;
	bool pow2 = false;
	const std::array<double, 2> shaft_load_nm = {motors_[0].shaft_load_nm(load_nm_[0]),
						     motors_[1].shaft_load_nm(load_nm_[1])};
	while (clocks > 0) {
		const std::uint32_t n = static_cast<std::uint32_t>(
		    std::min<std::uint64_t>(clocks, params_.chunk_clocks));
		if (n != n_was) {
			n_was = n;
			dt_s = n / clk_hz;
			pow2 = (n & (n - 1u)) == 0u;
			inv_n = 1.0 / n;
		}
		for (unsigned i = 0; i < 2; ++i) {
			if (!params_.simulate_motors) {
				chips_[i].advance_clock(n);
				continue;
			}
			feed_and_advance(i, n);
			const double pulse =
			    static_cast<double>(chips_[i].take_signed_pulse_clocks());
			const double duty = pow2 ? pulse * inv_n : pulse / n;
			motors_[i].set_duty(drive_power_ ? duty : 0.0);
			motors_[i].step_with_shaft_load(dt_s, shaft_load_nm[i]);
		}
		clocks -= n;
	}
}

} // namespace oa::sil::hw
