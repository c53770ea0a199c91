/* SAFE's obstacle memory and swept-path clearance (oa/footprint.h, oa/avoid.h) and the wire
 * search's clearance (oa/approach.h). Expected boxes are worked by hand from the optics of
 * oa/footprint.h (a code in column c at forward distance d from the camera lies
 * d * (255 - 2c) / 618 mm to the left); the gate's cases place a one-millimetre box at a point
 * worked out by hand in the vehicle's frame (corners of the 1.0 x 0.5 m body after a 5 degree
 * turn and a 50 mm advance). */
#include "avoid_fixture.h"
#include "oa/approach.h"
#include "oa/err.h"
#include "oa/footprint.h"

static struct oa_fp_body body(uint16_t clearance_mm)
{
	struct oa_fp_body b = {500u, 500u, 500u, clearance_mm, 300u};

	return b;
}

static struct oa_pose pose_mm(int32_t x_mm, int32_t y_mm, int32_t heading_bam)
{
	struct oa_pose p = {x_mm * 1000, y_mm * 1000, heading_bam};

	return p;
}

static void observe_bounds_the_outer_columns_over_the_band(void)
{
	struct oa_fp fp;
	struct oa_fp_body b = body(100u);
	struct oa_pose p = pose_mm(0, 0, 0);

	oa_fp_reset(&fp);
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	OA_CHECK_EQ(fp.count, 1);
	/* x: camera 500 + 1280 .. 500 + 1430 + depth 300; y: 1730 * 55 / 618 = 153 left,
	 * -1730 * 45 / 618 = -125 right */
	OA_CHECK_EQ(fp.box[0].x0_mm, 1780);
	OA_CHECK_EQ(fp.box[0].x1_mm, 2230);
	OA_CHECK_EQ(fp.box[0].y0_mm, -125);
	OA_CHECK_EQ(fp.box[0].y1_mm, 153);
	/* facing left (90 degrees) from (1000, -500): world x = 1000 - py, y = -500 + px */
	oa_fp_reset(&fp);
	p = pose_mm(1000, -500, 16384);
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	OA_CHECK_EQ(fp.box[0].x0_mm, 847);
	OA_CHECK_EQ(fp.box[0].x1_mm, 1125);
	OA_CHECK_EQ(fp.box[0].y0_mm, 1280);
	OA_CHECK_EQ(fp.box[0].y1_mm, 1730);
}

static void observe_merges_near_boxes_and_never_forgets(void)
{
	struct oa_fp fp;
	struct oa_fp_body b = body(100u);
	struct oa_pose p = pose_mm(0, 0, 0);

	oa_fp_reset(&fp);
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	p = pose_mm(100, 0, 0); /* the same obstacle 100 mm later: grows the box */
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	OA_CHECK_EQ(fp.count, 1);
	OA_CHECK_EQ(fp.box[0].x0_mm, 1780);
	OA_CHECK_EQ(fp.box[0].x1_mm, 2330);
	p = pose_mm(5000, 0, 0); /* far from it: a second box */
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	OA_CHECK_EQ(fp.count, 2);
	OA_CHECK_EQ(fp.box[1].x0_mm, 6780);
	p = pose_mm(10000, 0, 0); /* no slot left: joins the last, the first is kept */
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430);
	OA_CHECK_EQ(fp.count, 2);
	OA_CHECK_EQ(fp.box[0].x1_mm, 2330);
	OA_CHECK_EQ(fp.box[1].x0_mm, 6780);
	OA_CHECK_EQ(fp.box[1].x1_mm, 12230);
}

static void clear_keeps_the_clearance_ahead_beside_and_in_a_turn(void)
{
	struct oa_fp fp;
	struct oa_fp_body b = body(100u);
	struct oa_pose p = pose_mm(0, 0, 0);

	oa_fp_reset(&fp);
	OA_CHECK(oa_fp_clear(&fp, &b, &p));		    /* nothing remembered */
	oa_fp_observe(&fp, &b, &p, 100u, 150u, 1280, 1430); /* box 1780..2230 x -125..153 */
	p = pose_mm(1150, 0, 0); /* front 1650: 130 mm short of the box */
	OA_CHECK(oa_fp_clear(&fp, &b, &p));
	p = pose_mm(1200, 0, 0); /* front 1700: 80 mm */
	OA_CHECK(!oa_fp_clear(&fp, &b, &p));
	p = pose_mm(2000, 510, 0); /* right side 260: 107 mm beside the box's 153 */
	OA_CHECK(oa_fp_clear(&fp, &b, &p));
	p = pose_mm(2000, 500, 0); /* 97 mm */
	OA_CHECK(!oa_fp_clear(&fp, &b, &p));
	/* beside the box's near end, clear; turned 30 degrees towards it, the front right corner
	 * is at (1800 + 433 - 125, 520 - 250 - 217) = (2108, 53), inside the box */
	p = pose_mm(1800, 520, 0);
	OA_CHECK(oa_fp_clear(&fp, &b, &p));
	p = pose_mm(1800, 520, -5461);
	OA_CHECK(!oa_fp_clear(&fp, &b, &p));
	/* clearance 0: the gate is off */
	b.clearance_mm = 0u;
	p = pose_mm(2000, 0, 0);
	OA_CHECK(oa_fp_clear(&fp, &b, &p));
}

/* The machine with the pose moved nominally after every move, as the supervisor's odometry
 * would: 5 degrees per turn, 50 mm per advance. */
static struct oa_avoid_out drive(struct oa_avoid_scan scan)
{
	struct oa_avoid_out out = step(scan, true);

	if (out.cmd == OA_AVOID_CMD_TURN_LEFT) {
		sm.pose.heading_bam += 910;
	} else if (out.cmd == OA_AVOID_CMD_TURN_RIGHT) {
		sm.pose.heading_bam -= 910;
	} else if (out.cmd == OA_AVOID_CMD_ADVANCE) {
		sm.pose.x_um += 50000 * oa_odom_cos_q15(sm.pose.heading_bam) / OA_ODOM_Q15_ONE;
		sm.pose.y_um += 50000 * oa_odom_sin_q15(sm.pose.heading_bam) / OA_ODOM_Q15_ONE;
	}
	return out;
}

/* A one-millimetre footprint at (fwd, left) mm in the frame of the vehicle at -10 degrees. */
static void footprint_at(int32_t fwd_mm, int32_t left_mm)
{
	/* cos 10 = 0.9848, sin 10 = 0.1736 */
	int32_t x = sm.pose.x_um / 1000 + (fwd_mm * 9848 + left_mm * 1736) / 10000;
	int32_t y = sm.pose.y_um / 1000 + (-fwd_mm * 1736 + left_mm * 9848) / 10000;

	sm.fp.box[0].x0_mm = (int16_t)x;
	sm.fp.box[0].x1_mm = (int16_t)(x + 1);
	sm.fp.box[0].y0_mm = (int16_t)y;
	sm.fp.box[0].y1_mm = (int16_t)(y + 1);
	sm.fp.count = 1u;
}

/* Rebuild the state of RECOVER's first decision with a footprint at (fwd, left), then step. */
static struct oa_avoid_out recover_with_footprint(int32_t fwd_mm, int32_t left_mm)
{
	int i;

	begin();
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	for (i = 0; i < 36; i++) {
		OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_ADVANCE);
	}
	footprint_at(fwd_mm, left_mm);
	return step(CLEAR, true);
}

static void recover_gate_advances_or_halts(void)
{
	struct oa_avoid_out out;

	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.body.clearance_mm = 100u;
	out = recover_with_footprint(520, 380);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.clearance_holds, 1);
	/* far out of the way: the turn */
	out = recover_with_footprint(520, 800);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
	/* at (560, 300) both the turn and the straight advance come within 100 mm: halt */
	out = recover_with_footprint(560, 300);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_CLEARANCE);
	/* the straight advance would leave the aisle (deviation -1584 u nominal, -1600 u by the
	 * pose, 44 u more after the advance; limit 1610): halt at the aisle limit */
	cfg.aisle_right_u = 1610u;
	out = recover_with_footprint(520, 380);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_AISLE_LIMIT);
	/* THESIS never holds */
	setup_mode(OA_AVOID_MODE_THESIS);
	cfg.body.clearance_mm = 100u;
	out = recover_with_footprint(520, 380);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
}

static void advance_not_clear_turns_further_away(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.body.clearance_mm = 100u;
	begin();
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	footprint_at(600, 0); /* 50 mm ahead of the front: within the clearance */
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_ADVANCE);
	cfg.body.clearance_mm = 0u;
	begin();
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	footprint_at(600, 0);
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_ADVANCE);
}

static void machine_remembers_with_the_band_of_the_last_move(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	/* the poll's scan: the face entered the band's far edge (x0 = 500 + 1430 - 150) */
	begin();
	(void)drive(CENTRE);
	OA_CHECK_EQ(sm.fp.count, 1);
	OA_CHECK_EQ(sm.fp.box[0].x0_mm, 1780);
	/* a face first seen after a turn: anywhere in the band (x0 about 500 + 650) */
	begin();
	OA_CHECK_EQ(drive(CLEAR).cmd, OA_AVOID_CMD_TURN_RIGHT);
	(void)drive(CENTRE);
	OA_CHECK_EQ(sm.fp.count, 1);
	OA_CHECK(sm.fp.box[0].x0_mm >= 1130 && sm.fp.box[0].x0_mm <= 1155);
	/* THESIS remembers nothing */
	setup_mode(OA_AVOID_MODE_THESIS);
	begin();
	(void)drive(CENTRE);
	OA_CHECK_EQ(sm.fp.count, 0);
}

static void search_margin_is_the_body_reach_plus_clearance(void)
{
	struct oa_approach_cfg c;
	int32_t m;

	oa_approach_cfg_default(&c);
	OA_CHECK_EQ(c.search_clearance_mm, 50);
	/* 500 sin 45 + 250 cos 45 - 250 + 50 = 330.3 mm */
	m = oa_approach_search_margin_um(&c, 500u, 500u);
	OA_CHECK(m >= 330230 && m <= 330430);
	/* at 60 degrees: 433.0 + 125.0 - 250 + 50 = 358.0 mm */
	c.search_angle_deg = 60u;
	m = oa_approach_search_margin_um(&c, 500u, 500u);
	OA_CHECK(m >= 357900 && m <= 358100);
	/* a point body: the clearance alone */
	m = oa_approach_search_margin_um(&c, 0u, 0u);
	OA_CHECK_EQ(m, 50000);
	c.search_clearance_mm = 2001u;
	OA_CHECK_EQ(oa_approach_cfg_check(&c), -OA_EINVAL);
}

static void body_settings_are_checked(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), 0);
	OA_CHECK_EQ(cfg.body.clearance_mm, 0); /* the gate is off by default */
	cfg.body.width_mm = 4001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), -OA_EINVAL);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.body.clearance_mm = 4000u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), 0);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(observe_bounds_the_outer_columns_over_the_band),
	    CASE(observe_merges_near_boxes_and_never_forgets),
	    CASE(clear_keeps_the_clearance_ahead_beside_and_in_a_turn),
	    CASE(recover_gate_advances_or_halts),
	    CASE(advance_not_clear_turns_further_away),
	    CASE(machine_remembers_with_the_band_of_the_last_move),
	    CASE(search_margin_is_the_body_reach_plus_clearance),
	    CASE(body_settings_are_checked),
	};
	return oa_test_run("footprint", cases, OA_TEST_COUNT(cases));
}
