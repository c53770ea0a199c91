// Cycle-free emulator of an Intel 8255 / 82C55A PIA in mode 0 (shared reference
// hctl1100-8255.md, section 2). Written from the data-sheet facts there, not from the firmware.
//
// CPU side: cpu_write(addr, v) / cpu_read(addr) with addr = A1:A0 (0 = A, 1 = B, 2 = C,
// 3 = control), exactly as the 8031 sees the chip. Board side: output_pins(port) are the levels
// the chip drives (input bits read as the pull-up level), set_input_pins(port, v) are the levels
// the board drives into input bits.
//
// Behaviour:
//   - reset(): every port an input, output latches 00h (the NMOS 8255A's state equals control
//     word 9Bh [INF]).
//   - a mode word (D7 = 1) sets the four directions and clears every output latch to 00h,
//     whatever the mode; modes 1 and 2 are not emulated: the word is taken as its mode-0
//     directions and counted in unsupported_mode_words().
//   - a bit set/reset word (D7 = 0) changes one port C latch bit; D6-D4 are ignored, as the chip
//     ignores them.
//   - reading an output port returns its latch; an input port returns its pins; port C mixes the
//     two per nibble.
//   - reading the control register: the 82C55A returns the mode word (D7 always 1); the NMOS
//     8255A calls it illegal. pia8255_params::control_readback picks one.
#pragma once

#include <cstdint>

namespace oa::sil::hw
{

struct pia8255_params {
	// [INF] 82C55A (true): a control-register read returns the last mode word with D7 = 1.
	// NMOS 8255A (false): the read is illegal; it returns undriven_level and is counted.
	bool control_readback = true;
	// [DS 82C55A] bus-hold devices pull undriven lines to 1; an input bit nobody drives and a
	// read of a floating bus return this level.
	std::uint8_t undriven_level = 0xFF;
};

class pia8255
{
      public:
	enum port : unsigned { port_a = 0, port_b = 1, port_c = 2, control = 3 };

	explicit pia8255(const pia8255_params &p = {});

	// The RESET pin: all ports input, latches cleared.
	void reset();

	// CPU bus cycles. Only A1:A0 of @p addr count (addr & 3), as on the chip.
	void cpu_write(unsigned addr, std::uint8_t value);
	std::uint8_t cpu_read(unsigned addr);

	// Board side. Bits of the port configured as outputs carry the latch, the others the
	// undriven (pull-up) level: what a buffer on the board sees.
	// (Inline: the motor board asks for them at every bus access.)
	std::uint8_t output_pins(unsigned p) const
	{
		if (p > port_c) {
			return params_.undriven_level;
		}
		const unsigned out = output_mask(p);
		return static_cast<std::uint8_t>((latch_[p] & out) |
						 (params_.undriven_level & ~out));
	}
	// Mask of the bits of port @p p that are outputs (1 = output).
	std::uint8_t output_mask(unsigned p) const
	{
		switch (p) {
		case port_a:
			return (mode_ & 0x10u) ? 0x00 : 0xFF;
		case port_b:
			return (mode_ & 0x02u) ? 0x00 : 0xFF;
		case port_c:
			return static_cast<std::uint8_t>(((mode_ & 0x08u) ? 0x00u : 0xF0u) |
							 ((mode_ & 0x01u) ? 0x00u : 0x0Fu));
		default:
			return 0;
		}
	}
	// Levels the board drives into port @p p (only input bits are read from them).
	void set_input_pins(unsigned p, std::uint8_t value);
	// Stops the board driving port @p p: its input bits float to the undriven level.
	void release_input_pins(unsigned p);

	std::uint8_t latch(unsigned p) const
	{
		return latch_[p & 3u];
	}
	std::uint8_t mode_word() const
	{
		return mode_;
	}
	unsigned unsupported_mode_words() const
	{
		return unsupported_modes_;
	}
	unsigned illegal_reads() const
	{
		return illegal_reads_;
	}
	// Incremented by every change of a latch or mode: lets a board tell when to re-evaluate.
	std::uint64_t generation() const
	{
		return generation_;
	}

      private:
	pia8255_params params_;
	std::uint8_t mode_ = 0x9B;
	std::uint8_t latch_[3] = {0, 0, 0};
	std::uint8_t in_pins_[3] = {0xFF, 0xFF, 0xFF};
	unsigned unsupported_modes_ = 0;
	unsigned illegal_reads_ = 0;
	std::uint64_t generation_ = 0;
};

} // namespace oa::sil::hw
