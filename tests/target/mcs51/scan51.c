/*
 * One scan on the 8031, under uCsim s51: the firmware's oa_framestore_scan() of the benchmark
 * frame, built by SDCC 4.2 for the MCS-51. The frame's eight lines sit in code memory (the
 * EPROM), every variable in external RAM (--model-large); the 8031's 128 bytes of internal
 * RAM hold registers and the stack.
 *
 * Protocol with run_s51.cmake: a write to SFR 0xA9 marks the start (1) and the end (2) of the
 * scan, where the simulator stops and reports its cycle count; the result goes out through
 * uCsim's simulator interface at xram 0xFFFF ('p' + byte prints, 's' stops).
 */
#include <stdint.h>

#include "scan_run.h"

__sfr __at(0xA9) SCAN_MARK;

#define SIMIF (*(volatile __xdata uint8_t *)0xFFFF)

static void put_c(char c)
{
	SIMIF = 'p';
	SIMIF = (uint8_t)c;
}

static void put_s(const char *s)
{
	while (*s != '\0') {
		put_c(*s++);
	}
}

static void put_hex16(uint16_t v)
{
	static const char hex[] = "0123456789ABCDEF";
	uint8_t i;

	for (i = 0u; i < 4u; i++) {
		put_c(hex[(v >> 12) & 0xfu]);
		v = (uint16_t)(v << 4);
	}
}

static void put_u8(uint8_t v)
{
	put_c((char)('0' + v / 100u));
	put_c((char)('0' + (v / 10u) % 10u));
	put_c((char)('0' + v % 10u));
}

static struct scan_run s;

void main(void)
{
	int err = scan_run_init(&s);
	int bad;

	SCAN_MARK = 1u;
	if (err == 0) {
		err = scan_run_once(&s);
	}
	SCAN_MARK = 2u;
	bad = err == 0 ? scan_run_check(&s) : 100;
	put_s("codes ");
	put_u8(s.result.code_count);
	put_s(" leftmost ");
	put_u8(s.result.leftmost_col);
	put_s(" rightmost ");
	put_u8(s.result.rightmost_col);
	put_s(s.result.left ? " left 1" : " left 0");
	put_s(s.result.centre ? " centre 1" : " centre 0");
	put_s(s.result.right ? " right 1" : " right 0");
	put_s(" digest 0x");
	put_hex16(scan_run_digest(&s.result));
	put_s(bad == 0 ? " matches the reference\n" : " MISMATCH\n");
	SIMIF = 's';
	for (;;) {
	}
}
