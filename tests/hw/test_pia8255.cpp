// 8255 emulator against the data-sheet facts of the shared reference (section 2).
#include <gtest/gtest.h>

#include "hw/pia8255.hpp"

using oa::sil::hw::pia8255;
using oa::sil::hw::pia8255_params;

TEST(Pia8255, ResetMakesEveryPortAnInputReadingItsPins)
{
	pia8255 p;
	p.cpu_write(3, 0x80); // all outputs
	p.cpu_write(0, 0x11);
	p.reset();
	EXPECT_EQ(p.output_mask(0), 0x00);
	EXPECT_EQ(p.output_mask(1), 0x00);
	EXPECT_EQ(p.output_mask(2), 0x00);
	EXPECT_EQ(p.output_pins(2), 0xFF); // undriven lines float high (82C55A bus hold)
	p.set_input_pins(0, 0x3C);
	EXPECT_EQ(p.cpu_read(0), 0x3C);
}

TEST(Pia8255, ModeWordClearsEveryOutputLatch)
{
	pia8255 p;
	p.cpu_write(3, 0x80);
	p.cpu_write(0, 0xAA);
	p.cpu_write(1, 0x55);
	p.cpu_write(2, 0xF0);
	p.cpu_write(3, 0x80);
	EXPECT_EQ(p.cpu_read(0), 0x00);
	EXPECT_EQ(p.cpu_read(1), 0x00);
	EXPECT_EQ(p.cpu_read(2), 0x00);
}

TEST(Pia8255, Mode90hMakesAInputAndBAndCOutputs)
{
	pia8255 p;
	p.cpu_write(3, 0x90);
	EXPECT_EQ(p.output_mask(0), 0x00);
	EXPECT_EQ(p.output_mask(1), 0xFF);
	EXPECT_EQ(p.output_mask(2), 0xFF);
	p.cpu_write(1, 0x22);
	EXPECT_EQ(p.output_pins(1), 0x22);
	EXPECT_EQ(p.cpu_read(1), 0x22); // an output port reads back its latch
	p.set_input_pins(0, 0xA7);
	EXPECT_EQ(p.cpu_read(0), 0xA7);
	p.cpu_write(0, 0x00); // latched, but A is an input: its pins do not change
	EXPECT_EQ(p.output_pins(0), 0xFF);
	EXPECT_EQ(p.cpu_read(0), 0xA7);
}

TEST(Pia8255, BitSetResetChangesOneBitAndIgnoresD6ToD4)
{
	pia8255 p;
	p.cpu_write(3, 0x80);
	p.cpu_write(2, 0x00);
	p.cpu_write(3, 0x0B); // set PC5
	EXPECT_EQ(p.cpu_read(2), 0x20);
	p.cpu_write(3, 0x71); // set PC0, D6-D4 = 111 (don't care)
	EXPECT_EQ(p.cpu_read(2), 0x21);
	p.cpu_write(3, 0x0A); // reset PC5
	EXPECT_EQ(p.cpu_read(2), 0x01);
	EXPECT_EQ(p.mode_word(), 0x80); // the mode is untouched
}

TEST(Pia8255, PortCMixesLatchAndPinsPerNibble)
{
	pia8255 p;
	p.cpu_write(3, 0x88); // C upper input, C lower output
	p.cpu_write(2, 0x5A);
	p.set_input_pins(2, 0xC3);
	EXPECT_EQ(p.cpu_read(2), 0xCA);
	EXPECT_EQ(p.output_pins(2), 0xFA);
}

TEST(Pia8255, ControlReadIsTheModeWordOnCmosAndIllegalOnNmos)
{
	pia8255 cmos;
	cmos.cpu_write(3, 0x90);
	EXPECT_EQ(cmos.cpu_read(3), 0x90);
	pia8255_params nmos_p;
	nmos_p.control_readback = false;
	pia8255 nmos(nmos_p);
	nmos.cpu_write(3, 0x90);
	EXPECT_EQ(nmos.cpu_read(3), 0xFF);
	EXPECT_EQ(nmos.illegal_reads(), 1u);
}

TEST(Pia8255, OnlyA1A0SelectThePortAndModes1And2AreCounted)
{
	pia8255 p;
	p.cpu_write(7, 0x80); // 7 & 3 = control
	p.cpu_write(5, 0x42); // port B
	EXPECT_EQ(p.cpu_read(1), 0x42);
	p.cpu_write(3, 0xA0); // group A mode 1
	EXPECT_EQ(p.unsupported_mode_words(), 1u);
}
