/*
 * The latched safe stop (issue 14): FAULT and HALTED keep the vehicle stopped and the drives
 * away from the host until the operator's clear sequence ('R', a quiet line, the prompt,
 * 'Y', a quiet line); no single byte and no line noise leaves them. The safe stop is read
 * back (actual velocity of both drives) as a state, and a stop that does not read back is a
 * recorded fault of its own.
 */
#include <string.h>

#include "fake_unit.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa_test.h"

/* HCTL-1100 registers (data sheet addresses), typed here from appendix 4/5 */
#define R_VEL_LSB     0x23
#define R_VEL_MSB     0x24
#define R_FINAL_LSB   0x29
#define R_ACT_VEL_LSB 0x34
#define R_ACT_VEL_MSB 0x35

static struct fake_unit u;

/* The drive-power relay (oa_app_use_drive_relay()), attached at boot when use_relay. */
static bool use_relay;
static bool relay_on;
static int relay_writes;

static int relay_write(void *ctx, bool active)
{
	(void)ctx;
	relay_on = active;
	relay_writes++;
	return 0;
}

static const struct oa_output_ops relay_ops = {relay_write};

static bool latched(void)
{
	enum oa_app_state st = oa_app_get_state(&u.app);

	return st == OA_APP_STATE_FAULT || st == OA_APP_STATE_HALTED;
}

/* Boot, 'Q', 'C': the host drives. */
static void boot_running(void)
{
	struct oa_app_board b;

	oa_app_cfg_default(&u.cfg);
	/* the fake chips stand still during a move and jump to its end: no encoder checks
	 * (tests/fw_app/test_detect.c tests them) */
	u.cfg.detect.stall_us = 0u;
	u.cfg.detect.jump_counts_per_ms = 0u;
	u.cfg.move_timeout_us = 50000u;
	/* the thesis' rules: a blocked turn halts (SAFE would try the other side first) */
	u.cfg.avoid.mode = OA_AVOID_MODE_THESIS;
	b = fake_board_reset(&u.pia, &u.ser, &u.fs);
	u.now = 1000u;
	OA_CHECK_EQ(oa_app_init(&u.app, &u.cfg, &b), 0);
	relay_on = false; /* a fail-safe relay at reset: open */
	relay_writes = 0;
	if (use_relay) {
		struct oa_output out = {&relay_ops, NULL};

		OA_CHECK_EQ(oa_app_use_drive_relay(&u.app, &out), 0);
	}
	fake_unit_key_after(&u, 'Q', 1000u);
	OA_CHECK(!relay_on); /* not before the unit runs */
	fake_unit_key_after(&u, 'C', 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
}

/* Running, a code from the left takes the drives and the first move never ends: FAULT by the
 * move timeout, the stop written. */
static void running_into_move_timeout(void)
{
	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_step_us(&u, 60000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
}

/* Into FAULT by a move that never finishes (the fake chips never reach the final position). */
static void fault_by_move_timeout(void)
{
	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_MOVING);
	fake_unit_step_us(&u, 60000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	OA_CHECK(!fake_unit_host_has_drives(&u));
	fake_unit_step_us(&u, 1000u);
}

/* Into HALTED by FAILED DURING TURN: a new obstacle on the side the unit turns to. */
static void halt_by_failed_turn(void)
{
	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_board_finish_move(&u.pia);
	fake_unit_step_us(&u, 1000u);
	fake_unit_frame(&u, VIEW_CLEAR); /* settle */
	fake_unit_frame(&u, VIEW_RIGHT);
	fake_unit_frame(&u, VIEW_RIGHT);
	fake_unit_frame(&u, VIEW_RIGHT);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_HALTED);
	OA_CHECK(!fake_unit_host_has_drives(&u));
	fake_unit_step_us(&u, 1000u);
}

/* The bytes of the issue: FF re-initialised, 00 and 13 went through the dialogue, 'C' took
 * the drives and handed them to the host. */
static void four_bytes(void)
{
	static const char bytes[] = {'\xFF', '\x00', '\x13', '\x43'};
	int i;

	u.pia.n_tx = 0;
	for (i = 0; i < 4; i++) {
		fake_unit_key_after(&u, bytes[i], 1000u);
	}
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(latched());
	OA_CHECK(!fake_unit_host_has_drives(&u));
	OA_CHECK(!fake_board_wrote_any(&u.pia, R_FINAL_LSB)); /* no new move commanded */
}

static void latch_ff_00_13_43_does_not_restart_a_faulted_unit(void)
{
	fault_by_move_timeout();
	four_bytes();
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
}

static void latch_ff_00_13_43_does_not_restart_a_halted_unit(void)
{
	halt_by_failed_turn();
	four_bytes();
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_HALTED);
}

static void latch_single_bytes_never_clear(void)
{
	int c;

	fault_by_move_timeout();
	for (c = 0; c < 256; c++) {
		fake_unit_key_after(&u, (char)c, OA_APP_CLEAR_QUIET_US + 1000u);
		fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
		OA_CHECK(latched());
		OA_CHECK(!fake_unit_host_has_drives(&u));
	}
}

/* A key typed by an operator: quiet line before, the key, quiet line after. */
static void lone_key(char c)
{
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	fake_unit_key_after(&u, c, 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
}

/* The documented sequence: 'R', the prompt with the cause, 'Y', a quiet line: cleared. */
static void latch_operator_sequence_clears_and_names_the_cause(void)
{
	fault_by_move_timeout();
	fake_serial_clear_tx(&u.ser);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	fake_unit_key_after(&u, 'R', 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US - 1000u);
	OA_CHECK(!fake_unit_tx_contains(&u, "Clear")); /* the prompt waits for the quiet line */
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(fake_unit_tx_contains(&u, "\r\nClear fault: move timeout? Y/N\r\n"));
	OA_CHECK(latched());
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US);
	fake_unit_key_after(&u, 'Y', 1000u);
	OA_CHECK(latched()); /* not yet: the line must stay quiet after the 'Y' */
	OA_CHECK(!fake_unit_host_has_drives(&u));
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
	OA_CHECK(fake_unit_host_has_drives(&u));
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_RESUMED);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_NONE);
}

static void latch_halt_is_cleared_by_the_same_sequence(void)
{
	halt_by_failed_turn();
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAILED_TURN);
	fake_serial_clear_tx(&u.ser);
	lone_key('R');
	OA_CHECK(fake_unit_tx_contains(&u, "\r\nClear FAILED DURING TURN? Y/N\r\n"));
	lone_key('Y');
	OA_CHECK(fake_unit_host_has_drives(&u));
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
}

static void latch_any_other_byte_cancels_the_prompt(void)
{
	fault_by_move_timeout();
	lone_key('R');
	fake_serial_clear_tx(&u.ser);
	lone_key('N');
	OA_CHECK(fake_unit_tx_contains(&u, "Not cleared, still latched"));
	lone_key('Y'); /* a 'Y' without a prompt */
	OA_CHECK(latched());
	/* a byte right after the 'Y' cancels */
	lone_key('R');
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	fake_unit_key_after(&u, 'Y', 1000u);
	fake_unit_key_after(&u, 'x', 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	OA_CHECK(latched());
	/* a byte right after the 'R' (not a lone key): no prompt */
	fake_serial_clear_tx(&u.ser);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	fake_unit_key_after(&u, 'R', 1000u);
	fake_unit_key_after(&u, 'R', 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	OA_CHECK(!fake_unit_tx_contains(&u, "Clear"));
	/* a 'Y' with no quiet line before it */
	lone_key('R');
	fake_unit_key_after(&u, 'Y', 1000u);
	fake_unit_key_after(&u, 'Y', 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	OA_CHECK(latched());
	/* the prompt times out */
	lone_key('R');
	fake_unit_step_us(&u, OA_APP_CLEAR_PROMPT_US);
	lone_key('Y');
	OA_CHECK(latched());
	OA_CHECK(!fake_unit_host_has_drives(&u));
	/* and the sequence still works afterwards */
	lone_key('R');
	lone_key('Y');
	OA_CHECK(!latched());
	OA_CHECK(fake_unit_host_has_drives(&u));
}

static uint32_t rng;

static uint32_t rnd(uint32_t n)
{
	rng = rng * 1664525u + 1013904223u;
	return (rng >> 8) % n;
}

/* Line noise: seeded random streams of up to 512 bytes at line rate (0..3 ms apart, several
 * bytes in one step), half of the bytes from the sequence's own keys, fed to a latched unit in
 * both latched states; none may leave the latch. */
static void latch_random_byte_streams_never_leave(void)
{
	static const char keys[] = "RYRYRYNrCy\r\n";
	int stream, halted;
	uint32_t ry_pairs = 0;

	rng = 14u;
	for (halted = 0; halted < 2; halted++) {
		if (halted) {
			halt_by_failed_turn();
		} else {
			fault_by_move_timeout();
		}
		for (stream = 0; stream < 200; stream++) {
			uint32_t len = 1u + rnd(512u), i;
			int prev = -1;

			for (i = 0; i < len; i++) {
				char c =
				    rnd(2u) == 0u ? keys[rnd(sizeof(keys) - 1u)] : (char)rnd(256u);

				ry_pairs += (prev == 'R' && c == 'Y') ? 1u : 0u;
				prev = (unsigned char)c;
				fake_serial_feed(&u.ser, &c, 1);
				if (rnd(3u) != 0u) {
					fake_unit_step_us(&u, rnd(3001u));
				}
				if (!latched() || fake_unit_host_has_drives(&u)) {
					printf("  stream %d byte %u left the latch\n", stream,
					       (unsigned)i);
					oa_test_failures++;
					return;
				}
			}
			fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u); /* the burst ends */
			fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
			OA_CHECK(latched());
			OA_CHECK(!fake_unit_host_has_drives(&u));
			if (u.ser.tx_len > FAKE_TX_MAX - 1024) {
				u.ser.tx_len = 0;
			}
		}
	}
	OA_CHECK(ry_pairs > 1000u); /* the streams did contain the sequence's keys in order */
	printf("  %u 'R','Y' pairs in the streams\n", (unsigned)ry_pairs);
}

/* The safe stop is read back: both actual velocities 0 within OA_APP_STOP_VERIFY_US. */
static void latch_stop_is_read_back_as_a_state(void)
{
	fault_by_move_timeout();
	OA_CHECK(oa_app_stop_verified(&u.app));
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_MOVE);
}

static void latch_a_drive_still_moving_is_a_stop_fault(void)
{
	uint32_t t0;

	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_MOVING);
	u.pia.regs[1][R_ACT_VEL_LSB] = 0xFBu; /* drive B still turning at -5 counts per sample */
	u.pia.regs[1][R_ACT_VEL_MSB] = 0xFFu;
	fake_unit_step_us(&u, 60000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	t0 = u.now;
	u.pia.n_tx = 0;
	while ((uint32_t)(u.now - t0) < OA_APP_STOP_VERIFY_US - 1000u) {
		fake_unit_step_us(&u, 1000u);
	}
	OA_CHECK(!oa_app_stop_verified(&u.app));
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_MOVE);
	/* the stop is commanded again while it does not read back */
	OA_CHECK(fake_board_wrote_any(&u.pia, R_VEL_LSB) &&
		 fake_board_wrote_any(&u.pia, R_VEL_MSB));
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_STOP);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_STOP);
	OA_CHECK_EQ(oa_app_get_counts(&u.app)->faults, 2);
	OA_CHECK(fake_unit_tx_contains(&u, "FAULT: DRIVES NOT VERIFIED STOPPED"));
	/* the clear sequence is refused while the stop does not read back */
	lone_key('R');
	OA_CHECK(fake_unit_tx_contains(&u, "\r\nClear fault: stop not verified? Y/N\r\n"));
	lone_key('Y');
	OA_CHECK(latched());
	OA_CHECK(!fake_unit_host_has_drives(&u));
	/* the drive comes to rest: read back, and the sequence clears */
	u.pia.regs[1][R_ACT_VEL_LSB] = 0u;
	u.pia.regs[1][R_ACT_VEL_MSB] = 0u;
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(oa_app_stop_verified(&u.app));
	lone_key('R');
	lone_key('Y');
	OA_CHECK(fake_unit_host_has_drives(&u));
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
}

/* The stop's write is read back: a chip whose command velocity does not read 0 is not
 * stopped; the stop is written again; one that never reads back is FAULT_STOP. */
static void latch_stop_write_is_read_back(void)
{
	uint32_t t0;

	running_into_move_timeout();
	u.pia.regs[0][R_VEL_MSB] = 0x10u; /* chip A's command velocity read back wrong */
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(!oa_app_stop_verified(&u.app));
	fake_unit_step_us(&u, 1000u); /* written again (the fake keeps the write): read back */
	OA_CHECK(oa_app_stop_verified(&u.app));
	/* a chip that never takes the write */
	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_step_us(&u, 60000u);
	t0 = u.now;
	while ((uint32_t)(u.now - t0) <= OA_APP_STOP_VERIFY_US) {
		u.pia.regs[1][R_VEL_LSB] = 0x22u;
		fake_unit_step_us(&u, 1000u);
	}
	OA_CHECK(!oa_app_stop_verified(&u.app));
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_STOP);
}

/* --- the bumper and the step watchdog ---------------------------------------------------- */

static bool bumper_contact;
static int bumper_err;

static int bumper_read(void *ctx, bool *active)
{
	(void)ctx;
	*active = bumper_contact;
	return bumper_err;
}

static const struct oa_input_ops bumper_ops = {bumper_read};

static void with_bumper(void)
{
	struct oa_input in = {&bumper_ops, NULL};

	bumper_contact = false;
	bumper_err = 0;
	OA_CHECK_EQ(oa_app_use_bumper(&u.app, &in), 0);
}

/* Contact in every state the unit can be in with the vehicle moving: the same step stops
 * both drives, takes them from the host and latches. */
static void latch_bumper_stops_within_one_step(void)
{
	int phase;

	for (phase = 0; phase < 3; phase++) {
		boot_running();
		with_bumper();
		if (phase >= 1) {
			fake_unit_frame(&u, VIEW_LEFT); /* POLL */
		}
		if (phase >= 2) {
			fake_unit_frame(&u, VIEW_LEFT);
			fake_unit_frame(&u, VIEW_LEFT); /* MOVING */
			OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_MOVING);
		}
		u.pia.n_tx = 0;
		bumper_contact = true;
		fake_unit_step_us(&u, 1000u);
		OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
		OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_BUMPER);
		OA_CHECK(!fake_unit_host_has_drives(&u));
		OA_CHECK(fake_board_wrote_any(&u.pia, R_VEL_LSB) &&
			 fake_board_wrote_any(&u.pia, R_VEL_MSB));
		OA_CHECK(fake_unit_tx_contains(&u, "BUMPER CONTACT"));
		/* no clearing while the contact lasts */
		lone_key('R');
		OA_CHECK(fake_unit_tx_contains(&u, "Clear fault: bumper? Y/N"));
		lone_key('Y');
		OA_CHECK(latched());
		bumper_contact = false;
		lone_key('R');
		lone_key('Y');
		OA_CHECK(fake_unit_host_has_drives(&u));
	}
	/* an unreadable bumper is contact (fail safe) */
	boot_running();
	with_bumper();
	bumper_err = -OA_EIO;
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_BUMPER);
	OA_CHECK_EQ(oa_app_last_fault(&u.app), -OA_EIO);
}

static void latch_step_watchdog_trips_on_a_stalled_loop(void)
{
	boot_running();
	u.cfg.frame_timeout_us = 1000000u; /* longer than the gaps: the watchdog is tested alone */
	fake_unit_step_us(&u, OA_APP_STEP_WATCHDOG_US - 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_MOVING);
	fake_unit_step_us(&u, OA_APP_STEP_WATCHDOG_US);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_WATCHDOG);
	OA_CHECK(!fake_unit_host_has_drives(&u));
	/* latched, long gaps are not faults (the operator's pauses) */
	fake_unit_step_us(&u, OA_APP_STEP_WATCHDOG_US * 10u);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_WATCHDOG);
	OA_CHECK_EQ(oa_app_get_counts(&u.app)->faults, 1);
}

/* --- the drive-power relay ------------------------------------------------------------- */

/* Closed when the unit starts running; opened once a latched stop reads back (FAULT and
 * HALTED); no byte, no time, only the operator's clear sequence closes it again. */
static void latch_relay_opens_when_stopped_and_only_the_clear_closes_it(void)
{
	use_relay = true;
	boot_running();
	OA_CHECK(relay_on);
	fault_by_move_timeout(); /* stopped and read back */
	OA_CHECK(oa_app_stop_verified(&u.app));
	OA_CHECK(!relay_on);
	four_bytes();
	fake_unit_step_us(&u, 2000000u);
	OA_CHECK(!relay_on);
	lone_key('R');
	OA_CHECK(!relay_on);
	lone_key('Y');
	OA_CHECK(fake_unit_host_has_drives(&u));
	OA_CHECK(relay_on);
	halt_by_failed_turn();
	OA_CHECK(!relay_on);
	lone_key('R');
	lone_key('Y');
	OA_CHECK(relay_on);
	use_relay = false;
}

/* A chip that does not take the stop (its command velocity reads back otherwise, as from a
 * chip that no longer acknowledges): the relay opens in the first latched step, not after
 * the stop's verification time. A wheel still slowing down (commands read 0) keeps the power
 * until its stop is verified or FAULT_STOP. */
static void latch_relay_opens_at_once_on_a_chip_that_ignores_the_stop(void)
{
	uint32_t t0;

	use_relay = true;
	running_into_move_timeout();
	OA_CHECK(relay_on);
	u.pia.regs[1][R_VEL_LSB] = 0xFFu; /* chip B reads FFh: the stop did not reach it */
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(!oa_app_stop_verified(&u.app));
	OA_CHECK(!relay_on);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_MOVE);

	boot_running();
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	u.pia.regs[1][R_ACT_VEL_LSB] = 0xFBu; /* drive B still turning at -5 counts per sample */
	u.pia.regs[1][R_ACT_VEL_MSB] = 0xFFu;
	fake_unit_step_us(&u, 60000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	t0 = u.now;
	while ((uint32_t)(u.now - t0) < OA_APP_STOP_VERIFY_US - 1000u) {
		fake_unit_step_us(&u, 1000u);
	}
	OA_CHECK(relay_on); /* slowing down under control */
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_STOP);
	OA_CHECK(!relay_on);
	use_relay = false;
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(latch_ff_00_13_43_does_not_restart_a_faulted_unit),
	    CASE(latch_ff_00_13_43_does_not_restart_a_halted_unit),
	    CASE(latch_single_bytes_never_clear),
	    CASE(latch_operator_sequence_clears_and_names_the_cause),
	    CASE(latch_halt_is_cleared_by_the_same_sequence),
	    CASE(latch_any_other_byte_cancels_the_prompt),
	    CASE(latch_random_byte_streams_never_leave),
	    CASE(latch_stop_is_read_back_as_a_state),
	    CASE(latch_a_drive_still_moving_is_a_stop_fault),
	    CASE(latch_stop_write_is_read_back),
	    CASE(latch_bumper_stops_within_one_step),
	    CASE(latch_step_watchdog_trips_on_a_stalled_loop),
	    CASE(latch_relay_opens_when_stopped_and_only_the_clear_closes_it),
	    CASE(latch_relay_opens_at_once_on_a_chip_that_ignores_the_stop),
	};
	return oa_test_run("latch", cases, OA_TEST_COUNT(cases));
}
