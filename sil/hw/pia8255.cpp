#include "hw/pia8255.hpp"

namespace oa::sil::hw
{

pia8255::pia8255(const pia8255_params &p) : params_(p)
{
	reset();
}

void pia8255::reset()
{
	mode_ = 0x9B;
	latch_[0] = latch_[1] = latch_[2] = 0;
	in_pins_[0] = in_pins_[1] = in_pins_[2] = params_.undriven_level;
	++generation_;
}

void pia8255::set_input_pins(unsigned p, std::uint8_t value)
{
	if (p <= port_c) {
		in_pins_[p] = value;
	}
}

void pia8255::release_input_pins(unsigned p)
{
	if (p <= port_c) {
		in_pins_[p] = params_.undriven_level;
	}
}

void pia8255::cpu_write(unsigned addr, std::uint8_t value)
{
	addr &= 3u;
	if (addr == control) {
		if (value & 0x80u) {
			// Mode definition: every output latch is reset, whatever the mode.
			if (value & 0x64u) { // group A mode 1/2 (D6-D5) or group B mode 1 (D2)
				++unsupported_modes_;
			}
			mode_ = value;
			latch_[0] = latch_[1] = latch_[2] = 0;
		} else {
			// Bit set/reset: D3-D1 bit number, D0 value; D6-D4 don't care.
			const unsigned bit = (value >> 1) & 7u;
			if (value & 1u) {
				latch_[2] = static_cast<std::uint8_t>(latch_[2] | (1u << bit));
			} else {
				latch_[2] = static_cast<std::uint8_t>(latch_[2] & ~(1u << bit));
			}
		}
	} else {
		// A write always lands in the latch; only output bits reach the pins.
		latch_[addr] = value;
	}
	++generation_;
}

std::uint8_t pia8255::cpu_read(unsigned addr)
{
	addr &= 3u;
	if (addr == control) {
		if (params_.control_readback) {
			return static_cast<std::uint8_t>(mode_ | 0x80u);
		}
		++illegal_reads_;
		return params_.undriven_level;
	}
	const unsigned out = output_mask(addr);
	return static_cast<std::uint8_t>((latch_[addr] & out) | (in_pins_[addr] & ~out));
}

} // namespace oa::sil::hw
