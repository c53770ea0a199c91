/*
 * The supervisor against fakes: the boot dialogue byte for byte, the hand-over sequence as
 * seen on the PIA (HOST/8031 line and the HCTL-1100 register transactions the fake decodes
 * on its own), the poll in the scan loop, TURN and ADVANCE as appendix 3 writes them, DONE,
 * FAILED, the timeouts (with a clock that wraps), garbage on the line, and the table of
 * settable configuration fields.
 */
#include "fake_board.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa_test.h"

/* HCTL-1100 registers (data sheet addresses), typed here from appendix 4/5 */
#define R_PC	    0x05
#define R_ACT_MID   0x13
#define R_VEL_LSB   0x23
#define R_VEL_MSB   0x24
#define R_FINAL_LSB 0x29
#define R_FINAL_MID 0x2A
#define R_FINAL_MSB 0x2B

static struct oa_app_cfg cfg;
static struct oa_app app;
static struct fake_pia pia;
static struct fake_serial ser;
static struct fake_fs fs;
static uint32_t now;

#define EXPECT_TX(lit) fake_serial_expect(&ser, lit, sizeof(lit) - 1u, __func__)

static void setup(void)
{
	oa_app_cfg_default(&cfg);
	/* the fake chips stand still during a move and jump to its end: no encoder checks
	 * (tests/fw_app/test_detect.c tests them) */
	cfg.detect.stall_us = 0u;
	cfg.detect.jump_counts_per_ms = 0u;
	cfg.detect.frozen_moves = 0u;	       /* the fake camera's picture ignores the moves */
	cfg.avoid.mode = OA_AVOID_MODE_THESIS; /* the listing's supervisor, as recorded */
	now = 1000;
}

static void boot(void)
{
	struct oa_app_board b = fake_board_reset(&pia, &ser, &fs);

	OA_CHECK_EQ(oa_app_init(&app, &cfg, &b), 0);
}

static void step(void)
{
	now += 1000;
	OA_CHECK_EQ(oa_app_step(&app, now), 0);
}

static void key(char c)
{
	fake_serial_feed(&ser, &c, 1);
	step();
}

static void frame(enum fake_view v)
{
	fs.view = v;
	fs.ready = true;
	now += 24000;
	step();
	OA_CHECK(!fs.ready); /* it was taken */
}

static bool host_has_drives(void)
{
	return (pia.pc & FK_HOST) != 0u;
}

/* Boot without the dialogue's keys: 'Q' then 'C'. */
static void boot_running(void)
{
	boot();
	key('Q');
	key('C');
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	fake_serial_clear_tx(&ser);
	pia.n_tx = 0;
}

static int32_t final_pos(int chip)
{
	uint32_t raw = (uint32_t)pia.regs[chip][R_FINAL_LSB] |
		       ((uint32_t)pia.regs[chip][R_FINAL_MID] << 8) |
		       ((uint32_t)pia.regs[chip][R_FINAL_MSB] << 16);
	return (raw & 0x800000u) != 0u ? (int32_t)raw - 0x1000000 : (int32_t)raw;
}

/* The fake chips reach the final position (actual := final, profile flag clear), then a step. */
static void finish_move(void)
{
	fake_board_finish_move(&pia);
	step();
}

/* A transaction "chip wrote reg = value" since pia.n_tx was last zeroed. */
static bool wrote(int chip, uint8_t reg, uint8_t value)
{
	int i;

	for (i = 0; i < pia.n_tx; i++) {
		if (!pia.tx[i].is_read && pia.tx[i].chip == chip && pia.tx[i].reg == reg &&
		    pia.tx[i].value == value) {
			return true;
		}
	}
	return false;
}

/* Both motors commanded to zero velocity (R23H/R24H = 0) since n_tx was zeroed. */
static bool stopped_both(void)
{
	return wrote(0, R_VEL_LSB, 0) && wrote(0, R_VEL_MSB, 0) && wrote(1, R_VEL_LSB, 0) &&
	       wrote(1, R_VEL_MSB, 0);
}

/* --- the boot dialogue ------------------------------------------------------------------ */

static void app_reset_offers_the_learning_sequence(void)
{
	setup();
	boot();
	step();
	EXPECT_TX("\r\n\r\nOBSTACLE AVOIDANCE LEARNING SEQUENCE\r\n\r\nIf Not Required Press 'Q' "
		  "Now, Any Other Key Will Continue The Sequence\r\n\0\0");
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_OFFER);
	OA_CHECK(host_has_drives());
}

static void app_q_keeps_defaults_and_asks_for_c(void)
{
	setup();
	boot();
	step();
	fake_serial_clear_tx(&ser);
	key('Q');
	EXPECT_TX("Q\r\n\r\nLearning Sequence Aborted, System Now Using Defaults\r\n\0"
		  "\r\n\r\n Press 'C' to continue, any other key will re-initialise the "
		  "system\r\n\r\n\0");
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_PRESS_C);
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 24);
}

static void app_c_resets_controllers_and_hands_drives_to_host(void)
{
	setup();
	boot();
	key('Q');
	fake_serial_clear_tx(&ser);
	pia.n_tx = 0;
	key('C');
	OA_CHECK_EQ(ser.tx_len, 0);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK(host_has_drives());
	OA_CHECK(stopped_both());
	OA_CHECK(wrote(0, R_PC, 0x01) || wrote(0, R_PC, 0x00)); /* controllers reset */
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_RUNNING);
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_other_key_than_c_reinitialises(void)
{
	setup();
	boot();
	key('Q');
	fake_serial_clear_tx(&ser);
	key('x');
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_OFFER);
	OA_CHECK(ser.tx_len > 40u);
}

static void app_learning_sequence_learns_and_reports_the_template(void)
{
	int i;

	setup();
	boot();
	step();
	fake_serial_clear_tx(&ser);
	key('L');
	EXPECT_TX("L\r\n\r\n Position Calibration Object and Press 'C' To Continue\r\n\0");
	fake_serial_clear_tx(&ser);
	key('C');
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_LEARN);
	for (i = 0; i < 8; i++) {
		frame(VIEW_BOARD);
	}
	/* The board (period 16: bar 3, gap 3, bar 3, gap 7) learns T1 1..3, T2 3..3, T3 7..7 px:
	 * the independent Python reference's learn() (tests/ref/vision_ref.py) on the same 8
	 * frames with the default settings gives (1, 3, 3, 3, 7, 7). The app must install it and
	 * report it in the listing's format. */
	EXPECT_TX("C\r\n\r\n Learned Feature Parameters Are:\r\n\r\n\0"
		  "\r\n T1min = \0$01 \r\n T1max = \0$03 "
		  "\r\n\r\n T2min = \0$03 \r\n T2max = \0$03 "
		  "\r\n\r\n T3min = \0$07 \r\n T3max = \0$07 "
		  "\r\n\r\n\r\n System is Now Running\r\n\0"
		  "\r\n\r\n Press 'C' to continue, any other key will re-initialise the "
		  "system\r\n\r\n\0");
	OA_CHECK_EQ(oa_app_template(&app)->t1_min_px, 1);
	OA_CHECK_EQ(oa_app_template(&app)->t1_max_px, 3);
	OA_CHECK_EQ(oa_app_template(&app)->t2_min_px, 3);
	OA_CHECK_EQ(oa_app_template(&app)->t2_max_px, 3);
	OA_CHECK_EQ(oa_app_template(&app)->t3_min_px, 7);
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 7);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_LEARNED);
}

static void app_learning_on_a_blank_view_keeps_defaults(void)
{
	int i;

	setup();
	boot();
	key('L');
	key('C');
	fake_serial_clear_tx(&ser);
	for (i = 0; i < 8; i++) {
		frame(VIEW_CLEAR);
	}
	EXPECT_TX("\r\n\r\nLearning Failed, System Now Using Defaults\r\n\0"
		  "\r\n\r\n Press 'C' to continue, any other key will re-initialise the "
		  "system\r\n\r\n\0");
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 24);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_LEARN_FAILED);
}

static void app_no_c_at_position_prompt_aborts_learning(void)
{
	setup();
	boot();
	key('L');
	fake_serial_clear_tx(&ser);
	key('n');
	EXPECT_TX("n\r\n\r\nLearning Sequence Aborted, System Now Using Defaults\r\n\0"
		  "\r\n\r\n Press 'C' to continue, any other key will re-initialise the "
		  "system\r\n\r\n\0");
}

static void app_without_boot_dialogue_runs_at_once(void)
{
	setup();
	cfg.boot_dialogue = false;
	boot();
	step();
	EXPECT_TX("\r\n\r\n\r\n System is Now Running\r\n\0");
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK(host_has_drives());
}

static void app_serial_output_never_blocks(void)
{
	int i;

	setup();
	boot();
	ser.tx_room = 0;
	for (i = 0; i < 50; i++) {
		step();
		ser.tx_room = 4; /* a slow line: 4 bytes per step */
	}
	ser.tx_room = -1;
	step();
	EXPECT_TX("\r\n\r\nOBSTACLE AVOIDANCE LEARNING SEQUENCE\r\n\r\nIf Not Required Press 'Q' "
		  "Now, Any Other Key Will Continue The Sequence\r\n\0\0");
}

static void app_garbage_on_the_line_is_ignored(void)
{
	static const char junk[] = "\x00\xff\x1b[2J zq\r\n\x7f";
	int i;

	setup();
	boot_running();
	for (i = 0; i < 20; i++) {
		fake_serial_feed(&ser, junk, sizeof(junk) - 1u);
		step();
	}
	frame(VIEW_CLEAR);
	OA_CHECK_EQ(ser.tx_len, 0);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK(host_has_drives());
}

static void app_r_prints_the_status_report(void)
{
	setup();
	boot_running();
	key('R');
	OA_CHECK(ser.tx_len > 100u);
	OA_CHECK(memcmp(ser.tx, "\f\r\nAGV STATUS REPORT", 20) == 0);
}

/* --- the scan loop and the hand-over ---------------------------------------------------- */

static void app_clear_scans_leave_the_host_driving(void)
{
	int i;

	setup();
	boot_running();
	for (i = 0; i < 5; i++) {
		frame(VIEW_CLEAR);
	}
	OA_CHECK(host_has_drives());
	OA_CHECK_EQ(pia.n_tx, 0); /* not one motor-controller access */
	OA_CHECK_EQ(oa_app_get_counts(&app)->scans, 5);
	OA_CHECK_EQ(fs.freezes, 5);
	OA_CHECK_EQ(fs.releases, 5);
}

static void app_first_positive_scan_takes_drives_and_stops(void)
{
	setup();
	boot_running();
	frame(VIEW_LEFT);
	OA_CHECK(!host_has_drives());
	OA_CHECK(oa_app_has_drives(&app));
	OA_CHECK(stopped_both());
	OA_CHECK(!fake_board_wrote_any(&pia, R_FINAL_LSB)); /* no move yet */
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_POLL);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_OBSTACLE);
	EXPECT_TX("\r\nObstacle Detected Code : \0$01 ");
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

/* First scan positive, then s1 and s2: start avoiding only for 2 of 3. */
static void poll_case(bool s1, bool s2)
{
	setup();
	boot_running();
	frame(VIEW_LEFT);
	frame(s1 ? VIEW_LEFT : VIEW_CLEAR);
	frame(s2 ? VIEW_LEFT : VIEW_CLEAR);
	if (s1 || s2) {
		OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_AVOIDING);
		OA_CHECK(!host_has_drives());
		OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
		OA_CHECK_EQ(oa_app_get_counts(&app)->avoidances, 1);
	} else {
		OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_POLL_REJECTED);
		OA_CHECK(host_has_drives());
		OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
		OA_CHECK_EQ(oa_app_get_counts(&app)->polls_rejected, 1);
		OA_CHECK(!fake_board_wrote_any(&pia, R_FINAL_LSB));
	}
}

static void app_poll_positive_then_two_negatives_gives_drives_back(void)
{
	poll_case(false, false);
}

static void app_poll_positive_negative_positive_avoids(void)
{
	poll_case(false, true);
}

static void app_poll_positive_positive_negative_avoids(void)
{
	poll_case(true, false);
}

static void app_poll_three_positives_avoids(void)
{
	poll_case(true, true);
}

static void app_poll_early_exit_needs_two_frames(void)
{
	setup();
	cfg.poll.early_exit = true;
	boot_running();
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
}

static void app_turn_right_is_the_listings_corrected_move(void)
{
	setup();
	boot_running();
	frame(VIEW_LEFT);
	fake_serial_clear_tx(&ser);
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	/* right wheel (A) back 290h + 28h, left wheel (B) forward as much */
	OA_CHECK_EQ(final_pos(0), -(0x290 + 0x28));
	OA_CHECK_EQ(final_pos(1), 0x290 + 0x28);
	OA_CHECK(wrote(0, R_ACT_MID, 0)); /* positions reset before the move */
	OA_CHECK(wrote(1, R_ACT_MID, 0));
	EXPECT_TX("\r\nNow Doing Obstacle Avoidance\r\n\0\r\nAGV is now turning to avoid "
		  "obstacle\0");
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_turn_left_has_no_correction(void)
{
	setup();
	boot_running();
	frame(VIEW_RIGHT);
	frame(VIEW_RIGHT);
	frame(VIEW_RIGHT);
	OA_CHECK_EQ(final_pos(0), 0x290);
	OA_CHECK_EQ(final_pos(1), -0x290);
}

/* Obstacle from the left confirmed: the first TURN right is running. */
static void start_avoiding(void)
{
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
}

/* After a move: one settling frame, then the poll's three frames of view v. */
static void after_move(enum fake_view v)
{
	finish_move();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SETTLE);
	frame(v);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVE_POLL);
	frame(v);
	frame(v);
	frame(v);
}

static void app_move_waits_for_the_driver_to_report_finished(void)
{
	int i;

	setup();
	boot_running();
	start_avoiding();
	for (i = 0; i < 20; i++) {
		step();
		fs.ready = true; /* frames keep coming; a moving unit does not scan */
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	OA_CHECK_EQ(oa_app_get_counts(&app)->scans, 3);
	fs.ready = false;
	finish_move();
	OA_CHECK_EQ(oa_app_get_counts(&app)->turns, 1);
}

static void app_avoidance_done_stops_and_gives_drives_back(void)
{
	setup();
	cfg.avoid.enough_advances = 1;
	cfg.avoid.margin_turns = 0;
	boot_running();
	start_avoiding();	/* TURN right */
	after_move(VIEW_CLEAR); /* -> ADVANCE */
	OA_CHECK_EQ(final_pos(0), 0x800);
	OA_CHECK_EQ(final_pos(1), 0x800);
	after_move(VIEW_CLEAR); /* passed: RECOVER turns left (err 10 deg) */
	OA_CHECK_EQ(final_pos(0), 0x290);
	OA_CHECK_EQ(final_pos(1), -0x290);
	after_move(VIEW_CLEAR); /* -> ADVANCE */
	OA_CHECK_EQ(final_pos(0), 0x800);
	fake_serial_clear_tx(&ser);
	pia.n_tx = 0;
	after_move(VIEW_CLEAR); /* heading 0, |deviation| 22 u < 80: DONE */
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_DONE);
	OA_CHECK(host_has_drives());
	OA_CHECK(stopped_both());
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_get_counts(&app)->turns, 2);
	OA_CHECK_EQ(oa_app_get_counts(&app)->advances, 2);
	/* the report: heading 0, 2 advances, deviation -22 = FFEAh, desired 5, error 10 */
	EXPECT_TX("\f\r\nAGV STATUS REPORT\r\n\r\nTurns made so far: \0$00 "
		  "\r\nAdvances made so far: \0$02 "
		  "\r\nDeviation from path: \0$FF $EA "
		  "\r\nDesired Theta: \0$05 "
		  "\r\nError Angle: \0$0A "
		  "\r\n\r\nCANPASS: \0TRUE\0"
		  "\r\nPASSEDYET: \0TRUE\0"
		  "\r\nLOR: \0TRUE\0"
		  "\r\nOBSTFROMLEFT: \0FALSE\0"
		  "\r\nOBSTFROMCENTRE: \0FALSE\0"
		  "\r\nOBSTFROMRIGHT: \0FALSE\0"
		  "\r\nDrives Given Back To Host\r\n\0");
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_failed_during_turn_stops_and_keeps_drives(void)
{
	setup();
	boot_running();
	start_avoiding();
	fake_serial_clear_tx(&ser);
	pia.n_tx = 0;
	after_move(VIEW_RIGHT); /* turning right, a new obstacle from the right */
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAILED_TURN);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_HALTED);
	OA_CHECK(!host_has_drives());
	OA_CHECK(stopped_both());
	OA_CHECK(ser.tx_len > 22u);
	OA_CHECK(memcmp(ser.tx, "\r\nFAILED DURING TURN\0\f\r\nAGV STATUS REPORT", 41) == 0);
	/* the drives stay kept, and nothing is scanned, until the operator answers */
	fs.ready = true;
	step();
	step();
	OA_CHECK(fs.ready);
	OA_CHECK(!host_has_drives());
	/* a 'C' no longer gives them back (latched); the clear sequence does */
	fs.ready = false;
	key('C');
	OA_CHECK(!host_has_drives());
	now += OA_APP_CLEAR_QUIET_US;
	key('R');
	now += OA_APP_CLEAR_QUIET_US;
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_HALTED);
	key('Y');
	now += OA_APP_CLEAR_QUIET_US;
	step();
	OA_CHECK(host_has_drives());
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_RESUMED);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
}

static void app_failed_during_advance_reports_it(void)
{
	setup();
	cfg.avoid.margin_turns = 0;
	cfg.avoid.pass_check_advances = 1;
	boot_running();
	start_avoiding();
	after_move(VIEW_CLEAR); /* -> ADVANCE */
	fake_serial_clear_tx(&ser);
	after_move(VIEW_RIGHT); /* passing on the right, an obstacle from the right */
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAILED_ADVANCE);
	OA_CHECK(!host_has_drives());
	OA_CHECK(memcmp(ser.tx, "\r\nFAILED DURING ADVANCE\0", 24) == 0);
}

static void app_move_timeout_is_a_fault_that_keeps_drives(void)
{
	setup();
	cfg.move_timeout_us = 50000;
	boot_running();
	start_avoiding();
	pia.n_tx = 0;
	now += 48000;
	step(); /* 49 ms */
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	step(); /* 50 ms */
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAULT_MOVE);
	OA_CHECK_EQ(oa_app_last_fault(&app), -OA_ETIMEDOUT);
	OA_CHECK(!host_has_drives());
	OA_CHECK(stopped_both());
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 1);
}

static void app_timeouts_survive_the_clock_wrap(void)
{
	setup();
	cfg.move_timeout_us = 50000;
	/* the 32-bit microsecond clock wraps during the move (set before the boot: a jump of the
	 * clock while running is a stalled loop to the step watchdog) */
	now = 0xFFFFFFFFu - 30000u - 80000u;
	boot_running();
	start_avoiding();
	now += 48000;
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
}

static void app_frame_store_silence_is_a_fault(void)
{
	setup();
	cfg.frame_timeout_us = 100000;
	boot_running();
	frame(VIEW_CLEAR);
	now += 98000;
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	now += 2000;
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAULT_FRAME);
	OA_CHECK(!host_has_drives()); /* a safe stop takes the drives */
	OA_CHECK(memcmp(ser.tx, "\r\nFAULT: AGV STOPPED, DRIVES KEPT\r\n\0", 36) == 0);
}

static void app_frame_store_error_is_a_fault(void)
{
	setup();
	boot_running();
	fs.freeze_err = -OA_EIO;
	fs.ready = true;
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAULT_IO);
	OA_CHECK_EQ(oa_app_last_fault(&app), -OA_EIO);
}

static void app_corrupt_state_is_a_recorded_fault(void)
{
	/* with a key waiting (the key switch) and without one (the step switch) */
	int with_key;

	for (with_key = 0; with_key < 2; with_key++) {
		setup();
		boot_running();
		app.state = (enum oa_app_state)77;
		if (with_key) {
			key('x');
		} else {
			step();
		}
		OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
		OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAULT_IO);
		OA_CHECK_EQ(oa_app_last_fault(&app), -OA_EINVAL);
		OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 1);
		OA_CHECK(!host_has_drives());
		OA_CHECK(stopped_both());
	}
}

static void app_telemetry_accessors_follow_the_avoidance(void)
{
	uint32_t seq0, seq1;

	setup();
	boot_running();
	(void)oa_app_last_event(&app, &seq0);
	start_avoiding();
	(void)oa_app_last_event(&app, &seq1);
	OA_CHECK(seq1 > seq0);
	OA_CHECK(oa_app_last_scan(&app)->left);
	OA_CHECK_EQ(oa_app_avoid(&app)->phase, OA_AVOID_PHASE_TURN);
	OA_CHECK_EQ(oa_app_avoid(&app)->side, OA_SIDE_RIGHT);
	finish_move();
	OA_CHECK_EQ(oa_app_avoid(&app)->turns, 1);
	OA_CHECK(strcmp(oa_app_state_name(oa_app_get_state(&app)), "settle") == 0);
	OA_CHECK(strcmp(oa_app_event_text(OA_APP_EVENT_DONE),
			"back on the path, drives given back") == 0);
}

/* --- configuration by name -------------------------------------------------------------- */

static void app_cfg_fields_set_and_get_by_name(void)
{
	int32_t v = 0;

	setup();
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "enough_advances", 15), 0);
	OA_CHECK_EQ(cfg.avoid.enough_advances, 15);
	OA_CHECK_EQ(oa_app_cfg_get(&cfg, "enough_advances", &v), 0);
	OA_CHECK_EQ(v, 15);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "apriori_side", -1), 0);
	OA_CHECK_EQ(cfg.avoid.apriori_side, OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_app_cfg_get(&cfg, "apriori_side", &v), 0);
	OA_CHECK_EQ(v, -1);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "turn_right_extra_counts", -3), 0);
	OA_CHECK_EQ(cfg.motion.turn_right_extra_counts, -3);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "poll_early_exit", 1), 0);
	OA_CHECK(cfg.poll.early_exit);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "hctl_accel_q8_8", 0x0100), 0);
	OA_CHECK_EQ(cfg.hctl.accel_q8_8, 0x0100);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "recovery_policy", 1), 0);
	OA_CHECK_EQ(cfg.avoid.policy, OA_AVOID_POLICY_HOLD);
}

static void app_cfg_rejects_unknown_names_and_bad_values(void)
{
	setup();
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "enough", 15), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "enough_advances_", 15), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "enough_advances", 0), -OA_ERANGE);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "enough_advances", 1001), -OA_ERANGE);
	OA_CHECK_EQ(cfg.avoid.enough_advances, 36);
	/* in the field's range but invalid with the rest: refused, nothing changed */
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "apriori_side", 0), -OA_ERANGE);
	OA_CHECK_EQ(cfg.avoid.apriori_side, OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, "t1_min_px", 7), -OA_ERANGE);
	OA_CHECK_EQ(cfg.vision.tmpl.t1_min_px, 2);
	OA_CHECK_EQ(oa_app_cfg_set(NULL, "enough_advances", 15), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_cfg_set(&cfg, NULL, 15), -OA_EINVAL);
}

static void app_cfg_table_names_are_unique_and_defaults_in_range(void)
{
	size_t n, i, j;
	const struct oa_app_cfg_field *f = oa_app_cfg_fields(&n);

	setup();
	OA_CHECK(n >= 30u);
	for (i = 0; i < n; i++) {
		int32_t v = 0;

		OA_CHECK_EQ(oa_app_cfg_get(&cfg, f[i].name, &v), 0);
		if (v < f[i].min || v > f[i].max) {
			printf("  %s default %ld outside %ld..%ld\n", f[i].name, (long)v,
			       (long)f[i].min, (long)f[i].max);
			oa_test_failures++;
		}
		/* writing the default back is accepted and changes nothing */
		OA_CHECK_EQ(oa_app_cfg_set(&cfg, f[i].name, v), 0);
		OA_CHECK(f[i].size == 1u || f[i].size == 2u || f[i].size == 4u);
		OA_CHECK(f[i].doc != NULL && f[i].doc[0] != '\0');
		for (j = i + 1; j < n; j++) {
			OA_CHECK(strcmp(f[i].name, f[j].name) != 0);
		}
	}
	OA_CHECK_EQ(oa_app_cfg_check(&cfg), 0);
}

static void app_learned_template_survives_a_power_cycle(void)
{
	uint8_t rec[OA_SETTINGS_SIZE];
	int i;

	setup();
	boot();
	key('L');
	key('C');
	for (i = 0; i < 8; i++) {
		frame(VIEW_BOARD);
	}
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_LEARNED);
	OA_CHECK_EQ(oa_app_save_settings(&app, rec), 0);
	boot(); /* power cycle: defaults again */
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 24);
	OA_CHECK_EQ(oa_app_load_settings(&app, rec, sizeof(rec)), 0);
	OA_CHECK(oa_app_template(&app)->t3_max_px != 24);
	/* the boot dialogue's 'Q' means "System Now Using Defaults": the stored one goes */
	key('Q');
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 24);
	rec[5] ^= 0x01u; /* corrupted storage: defaults stay */
	boot();
	OA_CHECK_EQ(oa_app_load_settings(&app, rec, sizeof(rec)), -OA_EBADMSG);
	OA_CHECK_EQ(oa_app_template(&app)->t3_max_px, 24);
}

static void app_hand_over_order_on_the_pia(void)
{
	int i, last_c = -1;

	setup();
	boot_running();
	pia.n_ops = 0;
	frame(VIEW_LEFT);
	/* the very first access is the port C write that takes the drives */
	OA_CHECK(pia.n_ops > 0);
	OA_CHECK(!pia.ops[0].is_read && pia.ops[0].port == OA_PIA_PORT_C &&
		 (pia.ops[0].value & FK_HOST) == 0u);
	frame(VIEW_CLEAR);
	pia.n_ops = 0;
	pia.n_tx = 0;
	frame(VIEW_CLEAR); /* poll rejects: stop, then give back */
	for (i = 0; i < pia.n_ops; i++) {
		if (!pia.ops[i].is_read && pia.ops[i].port == OA_PIA_PORT_C) {
			last_c = i;
		}
	}
	OA_CHECK(last_c == pia.n_ops - 1); /* nothing after the hand-back */
	OA_CHECK(last_c >= 0 && (pia.ops[last_c].value & FK_HOST) != 0u);
	OA_CHECK(stopped_both());
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_init_rejects_bad_arguments(void)
{
	struct oa_app_board b;

	setup();
	b = fake_board_reset(&pia, &ser, &fs);
	OA_CHECK_EQ(oa_app_init(NULL, &cfg, &b), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_init(&app, NULL, &b), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_init(&app, &cfg, NULL), -OA_EINVAL);
	cfg.move_timeout_us = 0;
	OA_CHECK_EQ(oa_app_init(&app, &cfg, &b), -OA_EINVAL);
	OA_CHECK_EQ(oa_app_step(NULL, 0), -OA_EINVAL);
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(app_reset_offers_the_learning_sequence),
	    CASE(app_q_keeps_defaults_and_asks_for_c),
	    CASE(app_c_resets_controllers_and_hands_drives_to_host),
	    CASE(app_other_key_than_c_reinitialises),
	    CASE(app_learning_sequence_learns_and_reports_the_template),
	    CASE(app_learning_on_a_blank_view_keeps_defaults),
	    CASE(app_no_c_at_position_prompt_aborts_learning),
	    CASE(app_without_boot_dialogue_runs_at_once),
	    CASE(app_serial_output_never_blocks),
	    CASE(app_garbage_on_the_line_is_ignored),
	    CASE(app_r_prints_the_status_report),
	    CASE(app_clear_scans_leave_the_host_driving),
	    CASE(app_first_positive_scan_takes_drives_and_stops),
	    CASE(app_poll_positive_then_two_negatives_gives_drives_back),
	    CASE(app_poll_positive_negative_positive_avoids),
	    CASE(app_poll_positive_positive_negative_avoids),
	    CASE(app_poll_three_positives_avoids),
	    CASE(app_poll_early_exit_needs_two_frames),
	    CASE(app_turn_right_is_the_listings_corrected_move),
	    CASE(app_turn_left_has_no_correction),
	    CASE(app_move_waits_for_the_driver_to_report_finished),
	    CASE(app_avoidance_done_stops_and_gives_drives_back),
	    CASE(app_failed_during_turn_stops_and_keeps_drives),
	    CASE(app_failed_during_advance_reports_it),
	    CASE(app_move_timeout_is_a_fault_that_keeps_drives),
	    CASE(app_timeouts_survive_the_clock_wrap),
	    CASE(app_frame_store_silence_is_a_fault),
	    CASE(app_frame_store_error_is_a_fault),
	    CASE(app_corrupt_state_is_a_recorded_fault),
	    CASE(app_telemetry_accessors_follow_the_avoidance),
	    CASE(app_cfg_fields_set_and_get_by_name),
	    CASE(app_cfg_rejects_unknown_names_and_bad_values),
	    CASE(app_cfg_table_names_are_unique_and_defaults_in_range),
	    CASE(app_learned_template_survives_a_power_cycle),
	    CASE(app_hand_over_order_on_the_pia),
	    CASE(app_init_rejects_bad_arguments),
	};
	return oa_test_run("app", cases, OA_TEST_COUNT(cases));
}
