/*
 * The supervisor's SAFE hand-back (oa/approach.h run after the avoidance's DONE) against the
 * fakes: with the wire detected it nulls the heading the listing's right-turn correction left
 * and hands back; with the wire never detected it searches and halts, drives kept; without a
 * sensor, and with THESIS, it hands back at DONE as before.
 */
#include <string.h>

#include "fake_board.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa_test.h"

#define R_FINAL_LSB 0x29
#define R_FINAL_MID 0x2A
#define R_FINAL_MSB 0x2B

static struct oa_app_cfg cfg;
static struct oa_app app;
static struct fake_pia pia;
static struct fake_serial ser;
static struct fake_fs fs;
static uint32_t now;

/* The fake guidance sensor. */
struct fake_guidance {
	bool detected;
	int16_t offset_mm;
	int reads;
};
static struct fake_guidance wire;

static int fake_guidance_read(void *ctx, bool *detected, int16_t *offset_mm)
{
	struct fake_guidance *g = ctx;

	g->reads++;
	*detected = g->detected;
	*offset_mm = g->offset_mm;
	return 0;
}

static const struct oa_guidance_ops fake_guidance_ops = {fake_guidance_read};

static void setup(enum oa_avoid_mode mode)
{
	oa_app_cfg_default(&cfg);
	/* the fake chips stand still during a move and jump to its end: no encoder checks
	 * (tests/fw_app/test_detect.c tests them) */
	cfg.detect.stall_us = 0u;
	cfg.detect.jump_counts_per_ms = 0u;
	cfg.detect.frozen_moves = 0u; /* the fake camera's picture ignores the moves */
	cfg.avoid.mode = mode;
	cfg.avoid.enough_advances = 1;
	cfg.avoid.margin_turns = 0;
	memset(&wire, 0, sizeof(wire));
	now = 1000;
}

static void step(void)
{
	now += 1000;
	OA_CHECK_EQ(oa_app_step(&app, now), 0);
}

static void frame(enum fake_view v)
{
	fs.view = v;
	fs.ready = true;
	now += 24000;
	step();
}

static bool host_has_drives(void)
{
	return (pia.pc & FK_HOST) != 0u;
}

static int32_t final_pos(int chip)
{
	uint32_t raw = (uint32_t)pia.regs[chip][R_FINAL_LSB] |
		       ((uint32_t)pia.regs[chip][R_FINAL_MID] << 8) |
		       ((uint32_t)pia.regs[chip][R_FINAL_MSB] << 16);
	return (raw & 0x800000u) != 0u ? (int32_t)raw - 0x1000000 : (int32_t)raw;
}

static void after_move(enum fake_view v)
{
	fake_board_finish_move(&pia);
	step();
	frame(v);
	frame(v);
	frame(v);
	frame(v);
}

/* Boot ('Q', 'C'), an obstacle from the left, TURN right, ADVANCE, RECOVER's TURN left and
 * ADVANCE: the avoidance machine's DONE (as app_avoidance_done_stops_and_gives_drives_back). */
static void avoid_to_done(bool with_sensor)
{
	struct oa_app_board b = fake_board_reset(&pia, &ser, &fs);
	struct oa_guidance g = {&fake_guidance_ops, &wire};

	OA_CHECK_EQ(oa_app_init(&app, &cfg, &b), 0);
	if (with_sensor) {
		OA_CHECK_EQ(oa_app_use_guidance(&app, &g), 0);
	}
	fake_serial_feed(&ser, "Q", 1);
	step();
	fake_serial_feed(&ser, "C", 1);
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	frame(VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	after_move(VIEW_CLEAR);
	after_move(VIEW_CLEAR);
	after_move(VIEW_CLEAR);
	after_move(VIEW_CLEAR);
}

/* Steps of 1 ms in APPROACH, finishing every move at once, until the state changes. */
static int run_approach(int max_steps)
{
	int moves = 0;
	bool was_moving = false;
	int i;

	for (i = 0; i < max_steps && oa_app_get_state(&app) == OA_APP_STATE_APPROACH; i++) {
		if (app.approach_moving) {
			fake_board_finish_move(&pia);
			if (!was_moving) {
				moves++;
			}
		}
		was_moving = app.approach_moving;
		step();
	}
	return moves;
}

/* Steps until the approach commands a move (or 1000 steps). */
static void until_move(void)
{
	int i;

	for (i = 0; i < 1000 && !app.approach_moving; i++) {
		step();
	}
	OA_CHECK(app.approach_moving);
}

static void app_safe_nulls_the_heading_then_hands_back(void)
{
	setup(OA_AVOID_MODE_SAFE);
	cfg.approach.calib_mm = 0; /* trust the odometry's heading */
	wire.detected = true;
	wire.offset_mm = 0;
	avoid_to_done(true);
	/* DONE of the avoidance: not yet given back, the approach samples the sensor */
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_APPROACH);
	OA_CHECK(!host_has_drives());
	/* the right turn was 290h + 28h counts, the left 290h: the wheels say the heading is
	 * 2 * 28h counts clockwise of the path; after the 100 ms settle and 16 samples the
	 * approach turns back by 28h = 40 counts each wheel (right forward) */
	until_move();
	OA_CHECK_EQ(final_pos(0), 40);
	OA_CHECK_EQ(final_pos(1), -40);
	OA_CHECK(wire.reads >= 16);
	OA_CHECK_EQ(run_approach(2000), 1);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_DONE);
	OA_CHECK(host_has_drives());
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_safe_calibrates_the_heading_on_the_wire(void)
{
	setup(OA_AVOID_MODE_SAFE);
	wire.detected = true;
	wire.offset_mm = 0;
	avoid_to_done(true);
	/* first the heading calibration: 300 mm straight = 12288 counts each wheel; the
	 * offset stays 0 over it, so the true heading is 0 (the odometry's -56 bam is the
	 * wheels' belief) and no turn follows: handed back after that one move */
	until_move();
	OA_CHECK_EQ(final_pos(0), 12288);
	OA_CHECK_EQ(final_pos(1), 12288);
	OA_CHECK_EQ(run_approach(5000), 1);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_DONE);
	OA_CHECK(host_has_drives());
	OA_CHECK_EQ(oa_app_approach(&app)->heading_bias_bam, 56);
}

static void app_safe_without_the_wire_searches_and_halts_with_the_drives(void)
{
	int moves;

	setup(OA_AVOID_MODE_SAFE);
	wire.detected = false;
	avoid_to_done(true);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_APPROACH);
	moves = run_approach(60000);
	/* six legs of at most three moves each, then the halt */
	OA_CHECK(moves >= 6);
	OA_CHECK(moves <= 18);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_HALTED);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_FAILED_WIRE);
	OA_CHECK_EQ(oa_app_latch_cause(&app), OA_APP_EVENT_FAILED_WIRE);
	OA_CHECK_EQ(oa_app_approach(&app)->fail, OA_APPROACH_FAIL_WIRE_NOT_FOUND);
	OA_CHECK(!host_has_drives());
	/* it stays halted, drives kept */
	run_approach(100);
	step();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_HALTED);
	OA_CHECK(!host_has_drives());
	OA_CHECK_EQ(fake_pia_violations(&pia), 0);
}

static void app_safe_without_a_sensor_hands_back_at_done(void)
{
	setup(OA_AVOID_MODE_SAFE);
	avoid_to_done(false);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_DONE);
	OA_CHECK(host_has_drives());
}

static void app_thesis_hands_back_at_done_and_never_reads_the_sensor(void)
{
	setup(OA_AVOID_MODE_THESIS);
	wire.detected = false;
	avoid_to_done(true);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), OA_APP_EVENT_DONE);
	OA_CHECK(host_has_drives());
	OA_CHECK_EQ(wire.reads, 0);
}

static void app_odometry_follows_the_wheels(void)
{
	setup(OA_AVOID_MODE_SAFE);
	cfg.final_approach = false;
	avoid_to_done(false);
	/* TURN right 696 counts each wheel (-965.9 bam = -5.306 deg), ADVANCE 2048 (50 mm),
	 * TURN left 656 (heading -55.5 bam = -0.305 deg), ADVANCE 2048: y = 50 mm sin(-5.306)
	 * + 50 mm sin(-0.305) = -4889.5 um, x = 99785.1 um (hand computed in double) */
	OA_CHECK(app.pose.heading_bam >= -56 && app.pose.heading_bam <= -55);
	OA_CHECK(app.pose.y_um <= -4880 && app.pose.y_um >= -4900);
	OA_CHECK(app.pose.x_um >= 99775 && app.pose.x_um <= 99795);
}

/* The wire fix (oa_app_cfg::recover_wire_fix_mm, 40 mm): avoid_to_done() with the pick-up
 * reading the wire at `offset_mm` throughout; dead reckoning's deviation there is -4.9 mm
 * (within allowable, 80 u = 15.6 mm: DONE, then the approach). */
static void recover_with_the_wire_at(int16_t offset_mm, uint16_t fix_mm)
{
	setup(OA_AVOID_MODE_SAFE);
	cfg.recover_wire_fix_mm = fix_mm;
	wire.detected = true;
	wire.offset_mm = offset_mm;
	avoid_to_done(true);
}

static void app_safe_recover_takes_the_deviation_from_the_wire(void)
{
	/* 60 mm: the axle 60 mm - 300 mm sin(-0.3 deg) = 61.6 mm left, 66.5 mm from dead
	 * reckoning: RECOVER's decision after its turn takes it (315 u) and goes on */
	recover_with_the_wire_at(60, 40u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	OA_CHECK_EQ(app.avoid.phase, OA_AVOID_PHASE_RECOVER);
	OA_CHECK(app.pose.y_um >= 61000 && app.pose.y_um <= 63500);
	OA_CHECK(app.avoid.nav.deviation_u >= 312 && app.avoid.nav.deviation_u <= 326);
	OA_CHECK(!host_has_drives());
	/* 20 mm: 26.5 mm from dead reckoning, under the 40: left to the approach */
	recover_with_the_wire_at(20, 40u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_APPROACH);
	OA_CHECK(app.pose.y_um <= -4880 && app.pose.y_um >= -4900);
	/* the same 20 mm with a 25 mm threshold is taken */
	recover_with_the_wire_at(20, 25u);
	OA_CHECK_EQ(app.avoid.phase, OA_AVOID_PHASE_RECOVER);
	OA_CHECK(app.pose.y_um >= 21000 && app.pose.y_um <= 23000);
	/* 0 = off: 60 mm is not taken either */
	recover_with_the_wire_at(60, 0u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_APPROACH);
	OA_CHECK(app.pose.y_um <= -4880 && app.pose.y_um >= -4900);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"app_safe_nulls_the_heading_then_hands_back",
	     app_safe_nulls_the_heading_then_hands_back},
	    {"app_safe_calibrates_the_heading_on_the_wire",
	     app_safe_calibrates_the_heading_on_the_wire},
	    {"app_safe_without_the_wire_searches_and_halts_with_the_drives",
	     app_safe_without_the_wire_searches_and_halts_with_the_drives},
	    {"app_safe_without_a_sensor_hands_back_at_done",
	     app_safe_without_a_sensor_hands_back_at_done},
	    {"app_thesis_hands_back_at_done_and_never_reads_the_sensor",
	     app_thesis_hands_back_at_done_and_never_reads_the_sensor},
	    {"app_odometry_follows_the_wheels", app_odometry_follows_the_wheels},
	    {"app_safe_recover_takes_the_deviation_from_the_wire",
	     app_safe_recover_takes_the_deviation_from_the_wire},
	};
	return oa_test_run("approach_app", cases, OA_TEST_COUNT(cases));
}
