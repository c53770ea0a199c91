/*
 * A soak of the supervisor: 60 000 steps of pseudo-random keys (mostly garbage, some 'Q', 'C',
 * 'R'), frames (clear, left, centre, right, board), move completions and clock jumps, from a
 * fixed seed. It checks the safety rules after every step rather than outcomes:
 * - the 8255 bus rules hold (the fake decodes them independently of the driver);
 * - the host has the drives only in states where the unit is not manoeuvring or halted;
 * - after FAILED or a fault the host never gets the drives back without the clear
 *   sequence's 'Y' having been typed while latched (a 'C' or any other single byte does not);
 * - every step returns 0, and (under the sanitizers on the host) nothing overflows.
 */
#include "fake_board.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa_test.h"

#define STEPS 60000

static struct oa_app_cfg cfg;
static struct oa_app app;
static struct fake_pia pia;
static struct fake_serial ser;
static struct fake_fs fs;
static uint32_t rng = 12345u;

static uint32_t rnd(uint32_t n)
{
	rng = rng * 1664525u + 1013904223u;
	return (rng >> 8) % n;
}

static bool host_has_drives(void)
{
	return (pia.pc & FK_HOST) != 0u;
}

static void app_soak_keeps_the_safety_rules(void)
{
	static const char keys[] = "QCRYRYRYxQCRYC\r\n\x00\xff";
	struct oa_app_board b;
	uint32_t now = 0xFFF00000u; /* wraps early in the run */
	int i, bad_host = 0, bad_halt = 0, bad_rc = 0;
	uint32_t events = 0, last_seq = 0;
	bool halted_prev = false, y_in_latch = false;

	oa_app_cfg_default(&cfg);
	/* the fake chips stand still during a move and jump to its end: no encoder checks
	 * (tests/fw_app/test_detect.c tests them) */
	cfg.detect.stall_us = 0u;
	cfg.detect.jump_counts_per_ms = 0u;
	cfg.detect.frozen_moves = 0u; /* the fake camera's picture ignores the moves */
	cfg.move_timeout_us = 3000000u;
	cfg.frame_timeout_us = 1000000u; /* frames come at random, not every 25 ms */
	cfg.detect.slow_frame_us = 0u;	 /* and so their rate is no fault */
	cfg.avoid.enough_advances = 6;
	b = fake_board_reset(&pia, &ser, &fs);
	OA_CHECK_EQ(oa_app_init(&app, &cfg, &b), 0);
	for (i = 0; i < STEPS; i++) {
		enum oa_app_state st;
		uint32_t seq;
		char k;

		if (rnd(40) == 0) {
			k = keys[rnd(sizeof(keys) - 1u)];
			fake_serial_feed(&ser, &k, 1);
			y_in_latch = y_in_latch || (halted_prev && k == 'Y');
		}
		if (rnd(3) == 0) {
			fs.ready = true;
			fs.view = rnd(2) == 0 ? VIEW_CLEAR : (enum fake_view)rnd(5);
		}
		if (rnd(6) == 0) {
			fake_board_finish_move(&pia);
		}
		now += rnd(30000);
		if (rnd(5000) == 0) {
			now += 4000000u; /* a long stall: move or frame timeout */
		}
		if (ser.tx_len > FAKE_TX_MAX - 512) {
			ser.tx_len = 0;
		}
		pia.n_ops = 0;
		pia.n_tx = 0;
		if (oa_app_step(&app, now) != 0) {
			bad_rc++;
		}
		st = oa_app_get_state(&app);
		if (host_has_drives() &&
		    (st == OA_APP_STATE_POLL || st == OA_APP_STATE_MOVING ||
		     st == OA_APP_STATE_SETTLE || st == OA_APP_STATE_MOVE_POLL ||
		     st == OA_APP_STATE_HALTED || st == OA_APP_STATE_FAULT)) {
			bad_host++;
		}
		if (halted_prev && host_has_drives() && !y_in_latch) {
			bad_halt++;
		}
		halted_prev = st == OA_APP_STATE_HALTED || st == OA_APP_STATE_FAULT;
		if (!halted_prev) {
			y_in_latch = false;
		}
		(void)oa_app_last_event(&app, &seq);
		if (seq != last_seq) {
			events++;
			last_seq = seq;
		}
	}
	OA_CHECK_EQ(bad_rc, 0);
	OA_CHECK_EQ(bad_host, 0);
	OA_CHECK_EQ(bad_halt, 0);
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
	/* the run did exercise the machine */
	OA_CHECK(oa_app_get_counts(&app)->avoidances > 10u);
	OA_CHECK(oa_app_get_counts(&app)->turns > 10u);
	OA_CHECK(oa_app_get_counts(&app)->advances > 10u);
	OA_CHECK(events > 50u);
	printf(
	    "soak: %u scans, %u avoidances, %u turns, %u advances, %u rejected polls, "
	    "%u faults, %u events\n",
	    (unsigned)oa_app_get_counts(&app)->scans, (unsigned)oa_app_get_counts(&app)->avoidances,
	    (unsigned)oa_app_get_counts(&app)->turns, (unsigned)oa_app_get_counts(&app)->advances,
	    (unsigned)oa_app_get_counts(&app)->polls_rejected,
	    (unsigned)oa_app_get_counts(&app)->faults, (unsigned)events);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"app_soak_keeps_the_safety_rules", app_soak_keeps_the_safety_rules},
	};
	return oa_test_run("app_soak", cases, OA_TEST_COUNT(cases));
}
