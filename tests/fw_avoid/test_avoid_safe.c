/* The SAFE policy of the avoidance machine (issue 13): per-side aisle limits, the first side by
 * free space, and the other side when the first fails before any advance. Expected command
 * sequences are worked by hand from the rules in oa/avoid.h; each test also runs THESIS where
 * the two must differ, so a SAFE rule that does nothing fails here. */
#include "avoid_fixture.h"
#include "oa/err.h"

/* mid view, reaching 43 left and 12 right: further left */
static const struct oa_avoid_scan CENTRE_WIDE_LEFT = {true, false, true, false, 85, 139};
/* mid view, reaching 8 left and 42 right: further right */
static const struct oa_avoid_scan CENTRE_WIDE_RIGHT = {true, false, true, false, 120, 169};

static enum oa_avoid_cmd cmd(struct oa_avoid_scan scan)
{
	return step(scan, true).cmd;
}

static void safe_is_the_default_and_its_fields_are_checked(void)
{
	struct oa_avoid_cfg c;

	oa_avoid_cfg_default(&c);
	OA_CHECK_EQ(c.mode, OA_AVOID_MODE_SAFE);
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), 0);
	c.mode = (enum oa_avoid_mode)2;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	oa_avoid_cfg_default(&c);
	c.aisle_left_u = 32001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	oa_avoid_cfg_default(&c);
	c.aisle_right_u = 32001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	oa_avoid_cfg_default(&c);
	c.side_room_margin_u = 32001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	oa_avoid_cfg_default(&c);
	c.aisle_left_u = 32000u;
	c.aisle_right_u = 32000u;
	c.side_room_margin_u = 32000u;
	c.side_extent_margin_col = 255u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), 0);
}

static void side_limit_is_per_side_in_safe_and_common_in_thesis(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_limit_u = 1000u;
	cfg.aisle_left_u = 3000u;
	cfg.aisle_right_u = 0u;
	OA_CHECK_EQ(oa_avoid_side_limit_u(&cfg, OA_SIDE_LEFT), 3000);
	OA_CHECK_EQ(oa_avoid_side_limit_u(&cfg, OA_SIDE_RIGHT), 1000); /* 0 = the common one */
	cfg.mode = OA_AVOID_MODE_THESIS;
	OA_CHECK_EQ(oa_avoid_side_limit_u(&cfg, OA_SIDE_LEFT), 1000);
	OA_CHECK_EQ(oa_avoid_side_limit_u(&cfg, OA_SIDE_RIGHT), 1000);
}

static void choose_side_by_aisle_then_extent_then_apriori(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	/* a side flag alone decides, whatever the aisle */
	cfg.aisle_left_u = 5000u;
	cfg.aisle_right_u = 100u;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &LEFT), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &RIGHT), OA_SIDE_LEFT);
	/* (1) the aisle: 4900 u more room on the left; also against the extent */
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE), OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE_WIDE_LEFT), OA_SIDE_LEFT);
	cfg.aisle_left_u = 100u;
	cfg.aisle_right_u = 5000u;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE), OA_SIDE_RIGHT);
	/* within the margin (256 u) the aisle does not decide */
	cfg.aisle_left_u = 2000u;
	cfg.aisle_right_u = 2256u;
	/* (2) the extent: 43 left vs 12 right columns -> pass right; 8 vs 42 -> pass left */
	cfg.apriori_side = OA_SIDE_LEFT;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE_WIDE_LEFT), OA_SIDE_RIGHT);
	cfg.apriori_side = OA_SIDE_RIGHT;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE_WIDE_RIGHT), OA_SIDE_LEFT);
	/* (3) balanced (28 vs 23 within 16): the a-priori side */
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE), OA_SIDE_RIGHT);
	cfg.apriori_side = OA_SIDE_LEFT;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE), OA_SIDE_LEFT);
	/* THESIS: always the a-priori side for a centre obstacle */
	cfg.mode = OA_AVOID_MODE_THESIS;
	cfg.apriori_side = OA_SIDE_RIGHT;
	cfg.aisle_left_u = 5000u;
	cfg.aisle_right_u = 100u;
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_choose_side(&cfg, &CENTRE_WIDE_RIGHT), OA_SIDE_RIGHT);
}

static void safe_first_turn_goes_to_the_roomier_side(void)
{
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_left_u = 9216u;  /* 1.8 m */
	cfg.aisle_right_u = 1024u; /* 0.2 m */
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.side, OA_SIDE_LEFT);
	setup_mode(OA_AVOID_MODE_THESIS);
	cfg.aisle_left_u = 9216u;
	cfg.aisle_right_u = 1024u;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
}

/* Turn right once, clear, no margin: advancing at -5 degrees (-22 u per advance), or, from an
 * obstacle from the right, at +5 degrees (+22 u). */
static void reach_advance(const struct oa_avoid_scan *first)
{
	cfg.margin_turns = 0;
	begin();
	(void)step(*first, false);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
}

static void safe_aisle_limit_is_per_side(void)
{
	struct oa_avoid_out out;

	/* passing right against a right limit of 44 u: fails at -66 u (allowable 10 u, so the
	 * side has room to be entered at all) */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.allowable_u = 10u;
	cfg.aisle_right_u = 44u;
	reach_advance(&LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE); /* -22 */
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE); /* -44 */
	out = step(CLEAR, true);		       /* -66 */
	OA_CHECK_EQ(sm.nav.deviation_u, -66);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_AISLE_LIMIT);
	/* passing left with the same right limit: +66 u is inside the left one (4095) */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_right_u = 44u;
	reach_advance(&RIGHT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.nav.deviation_u, 66);
	/* THESIS ignores the per-side limits */
	setup_mode(OA_AVOID_MODE_THESIS);
	cfg.aisle_right_u = 44u;
	reach_advance(&LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.nav.deviation_u, -66);
}

static void safe_turn_blocked_tries_the_other_side(void)
{
	struct oa_avoid_out out;

	setup_mode(OA_AVOID_MODE_SAFE);
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT); /* a-priori right */
	/* heading -1: a new obstacle from the right: blocked; turn back left */
	OA_CHECK_EQ(cmd(RIGHT), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK(sm.other_side);
	OA_CHECK_EQ(sm.side, OA_SIDE_LEFT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	/* heading 0: still crossing; a view from the left alone (the first obstacle, seen from
	 * the first side's heading) would fail TESTTURN on the left, but is not tested yet */
	OA_CHECK_EQ(cmd(LEFT), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.nav.heading_steps, 0);
	/* heading +1: on the left now; TESTTURN again, obstacle still in view: turn on */
	OA_CHECK_EQ(cmd(CENTRE), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.nav.heading_steps, 1);
	OA_CHECK(!sm.crossing);
	/* heading +2: clear: two margin turns, then the advance at +4 */
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.nav.heading_steps, 4);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_ADVANCE);
	/* THESIS: the same scans halt at the first block */
	setup_mode(OA_AVOID_MODE_THESIS);
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	out = step(RIGHT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_BLOCKED);
}

static void safe_other_side_is_tried_once(void)
{
	struct oa_avoid_out out;

	setup_mode(OA_AVOID_MODE_SAFE);
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(RIGHT), OA_AVOID_CMD_TURN_LEFT);  /* -1 -> 0 */
	OA_CHECK_EQ(cmd(CENTRE), OA_AVOID_CMD_TURN_LEFT); /* 0 -> +1 */
	/* +1, on the left: a new obstacle from the left: both sides blocked, halt */
	out = step(LEFT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_BLOCKED);
	OA_CHECK(sm.other_side);
	OA_CHECK_EQ(sm.advances, 0);
}

static void safe_no_other_side_after_an_advance(void)
{
	struct oa_avoid_out out;

	setup_mode(OA_AVOID_MODE_SAFE);
	reach_advance(&LEFT);
	/* advanced once; an obstacle from the left again restarts TURNAGV to the right */
	OA_CHECK_EQ(cmd(LEFT), OA_AVOID_CMD_TURN_RIGHT);
	out = step(RIGHT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_BLOCKED);
	OA_CHECK(!sm.other_side);
}

static void safe_turn_limit_tries_the_other_side(void)
{
	int i;

	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.max_turn_steps = 3;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(CENTRE), OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(CENTRE), OA_AVOID_CMD_TURN_RIGHT);
	/* -3, still blocked: the limit; back through the path: -3 -> ... -> +1 is 4 turns */
	for (i = 0; i < 4; i++) {
		OA_CHECK_EQ(cmd(CENTRE), OA_AVOID_CMD_TURN_LEFT);
	}
	OA_CHECK_EQ(sm.nav.heading_steps, 0);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT); /* +1: clear: two margin turns */
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.nav.heading_steps, 3);
}

static void safe_side_without_room_is_not_entered(void)
{
	struct oa_avoid_out out;
	int i;

	/* right limit 1 u (< allowable 80 u), left ample; the aisle does not choose (margin
	 * 32000), so the a-priori right is tried, found without room before advancing, and
	 * the left taken */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_right_u = 1u;
	cfg.side_room_margin_u = 32000u;
	cfg.margin_turns = 0;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT); /* -1: no room on the right */
	OA_CHECK(sm.other_side);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT); /* 0 -> +1 */
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);	 /* +1 on the left, clear */
	OA_CHECK_EQ(sm.nav.heading_steps, 1);
	/* no room on either side: halts before any advance */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_right_u = 1u;
	cfg.aisle_left_u = 1u;
	cfg.margin_turns = 0;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	out = step(CLEAR, true);
	for (i = 0; i < 3 && out.cmd != OA_AVOID_CMD_FAILED; i++) {
		out = step(CLEAR, true);
	}
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_AISLE_LIMIT);
	OA_CHECK_EQ(sm.advances, 0);
	/* THESIS advances regardless (its limit is the common one) */
	setup_mode(OA_AVOID_MODE_THESIS);
	cfg.aisle_right_u = 1u;
	cfg.margin_turns = 0;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
}

/* The start of recover_meets_an_obstacle_from_the_right_after() below: pass right to RECOVER's
 * first turn (-660 u, -15 -> -10); with `fix_in_advance`, oa_avoid_fix_deviation() is called after
 * every advance (no effect). */
static void pass_right_to_recover(bool fix_in_advance)
{
	int i;

	cfg.margin_turns = 0;
	cfg.enough_advances = 10u;
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(LEFT), OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(cmd(LEFT), OA_AVOID_CMD_TURN_RIGHT);
	for (i = 0; i < 10; i++) {
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
		if (fix_in_advance) {
			oa_avoid_fix_deviation(&sm, 10);
		}
	}
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.nav.deviation_u, -660);
}

/* Pass right (three turns to -15 degrees, 10 advances: -660 u), then RECOVER's turns and
 * advances by hand from the listing's table (20 degrees beyond 255 u): turn to -10, advance
 * (-44: -704), turn to -5, advance (-22: -726), turn to 0, advance, turn to +5: the heading
 * points back across the path with the vehicle 726 u right of it. The scan after that turn
 * shows an obstacle from the right; the command that answers it is returned. */
static enum oa_avoid_cmd recover_meets_an_obstacle_from_the_right_after(struct oa_avoid_scan last)
{
	int i;

	pass_right_to_recover(false);
	for (i = 0; i < 3; i++) {
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	}
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_RECOVER);
	OA_CHECK_EQ(sm.nav.deviation_u, -726);
	return cmd(last); /* heading +5 */
}

static enum oa_avoid_cmd recover_meets_an_obstacle_from_the_right(void)
{
	return recover_meets_an_obstacle_from_the_right_after(RIGHT);
}

/* As above, but RECOVER goes on with a clear view: advance at +5 (+22: -704), turn to +10,
 * advance (+44: -660), turn to +15, advance (+66: -594), turn to +20: the vehicle has come
 * back 660 - 594 = 66 u since RECOVER began when the obstacle from the right appears. */
static enum oa_avoid_cmd recover_comes_back_66_u_and_meets_an_obstacle(void)
{
	int i;

	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right_after(CLEAR), OA_AVOID_CMD_ADVANCE);
	for (i = 0; i < 2; i++) {
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
	}
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.nav.deviation_u, -594);
	OA_CHECK_EQ(sm.nav.heading_steps, 3);
	return cmd(RIGHT); /* heading +20 */
}

static void safe_recover_keeps_its_side_for_a_new_obstacle(void)
{
	/* THESIS: from the right -> pass left, across the path in front of it */
	setup_mode(OA_AVOID_MODE_THESIS);
	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right(), OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.side, OA_SIDE_LEFT);
	/* SAFE: room 4095 - 726 = 3369 u >= 2560: keep passing right; turn right through the
	 * path without TESTTURN (the obstacle still from the right at heading 0), then on the
	 * side TESTTURN as usual: a clear view, no margin turns, ADVANCEAGV */
	setup_mode(OA_AVOID_MODE_SAFE);
	OA_CHECK_EQ(cfg.recover_keep_side_u, 2560);
	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right(), OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.side, OA_SIDE_RIGHT);
	OA_CHECK_EQ(cmd(RIGHT), OA_AVOID_CMD_TURN_RIGHT); /* heading 0: still crossing */
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);	  /* heading -5, on the side */
	OA_CHECK_EQ(sm.nav.heading_steps, -1);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_ADVANCE);
	/* on the side, an obstacle still from the right is TESTTURN's block (after advances:
	 * no other side) */
	setup_mode(OA_AVOID_MODE_SAFE);
	(void)recover_meets_an_obstacle_from_the_right();
	OA_CHECK_EQ(cmd(RIGHT), OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(RIGHT, true).fail, OA_AVOID_FAIL_TURN_BLOCKED);
	/* too little room left (right limit 3000: 2274 u < 2560), or the rule off: the thesis'
	 * side */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_right_u = 3000u;
	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right(), OA_AVOID_CMD_TURN_LEFT);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.aisle_right_u = 3286u; /* 3286 - 726 = 2560: just enough */
	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right(), OA_AVOID_CMD_TURN_RIGHT);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_side_u = 0u;
	OA_CHECK_EQ(recover_meets_an_obstacle_from_the_right(), OA_AVOID_CMD_TURN_LEFT);
	/* come back 66 u since RECOVER began: kept below a bound of 67, not at 66; 0 = none */
	setup_mode(OA_AVOID_MODE_SAFE);
	OA_CHECK_EQ(cfg.recover_keep_back_u, 1792);
	OA_CHECK_EQ(recover_comes_back_66_u_and_meets_an_obstacle(), OA_AVOID_CMD_TURN_RIGHT);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_back_u = 67u;
	OA_CHECK_EQ(recover_comes_back_66_u_and_meets_an_obstacle(), OA_AVOID_CMD_TURN_RIGHT);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_back_u = 66u;
	OA_CHECK_EQ(recover_comes_back_66_u_and_meets_an_obstacle(), OA_AVOID_CMD_TURN_LEFT);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_back_u = 0u;
	OA_CHECK_EQ(recover_comes_back_66_u_and_meets_an_obstacle(), OA_AVOID_CMD_TURN_RIGHT);
	/* its range */
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_back_u = 32001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), -OA_EINVAL);
	setup_mode(OA_AVOID_MODE_SAFE);
	cfg.recover_keep_side_u = 32001u;
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), -OA_EINVAL);
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

/* The wire fix (oa_avoid_fix_deviation()): pass right as in
 * recover_meets_an_obstacle_from_the_right_after() to RECOVER's advance at heading 0 (-726 u),
 * after which the thesis turns on to +5. A measured deviation of 10 u (within allowable, 80 u)
 * given before that advance is accounted ends RECOVER there; the same call in ADVANCE, or with
 * THESIS, changes nothing. */
static enum oa_avoid_cmd recover_at_heading_0_fixed_to(enum oa_avoid_mode mode, bool fix)
{
	int i;

	setup_mode(mode);
	pass_right_to_recover(true); /* the fix in ADVANCE: no effect */
	for (i = 0; i < 2; i++) {
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE);
		OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_TURN_LEFT);
	}
	OA_CHECK_EQ(cmd(CLEAR), OA_AVOID_CMD_ADVANCE); /* at heading 0 */
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_RECOVER);
	OA_CHECK_EQ(sm.nav.heading_steps, 0);
	OA_CHECK_EQ(sm.nav.deviation_u, -726);
	if (fix) {
		oa_avoid_fix_deviation(&sm, 10);
		OA_CHECK_EQ(sm.nav.deviation_u, mode == OA_AVOID_MODE_SAFE ? 10 : -726);
	}
	return cmd(CLEAR);
}

static void safe_recover_takes_the_wire_fix(void)
{
	OA_CHECK_EQ(recover_at_heading_0_fixed_to(OA_AVOID_MODE_SAFE, false),
		    OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(recover_at_heading_0_fixed_to(OA_AVOID_MODE_SAFE, true), OA_AVOID_CMD_DONE);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_DONE);
	OA_CHECK_EQ(recover_at_heading_0_fixed_to(OA_AVOID_MODE_THESIS, true),
		    OA_AVOID_CMD_TURN_LEFT);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(safe_is_the_default_and_its_fields_are_checked),
	    CASE(side_limit_is_per_side_in_safe_and_common_in_thesis),
	    CASE(choose_side_by_aisle_then_extent_then_apriori),
	    CASE(safe_first_turn_goes_to_the_roomier_side),
	    CASE(safe_aisle_limit_is_per_side),
	    CASE(safe_turn_blocked_tries_the_other_side),
	    CASE(safe_other_side_is_tried_once),
	    CASE(safe_no_other_side_after_an_advance),
	    CASE(safe_turn_limit_tries_the_other_side),
	    CASE(safe_side_without_room_is_not_entered),
	    CASE(safe_recover_keeps_its_side_for_a_new_obstacle),
	    CASE(safe_recover_takes_the_wire_fix),
	};
	return oa_test_run("avoid_safe", cases, OA_TEST_COUNT(cases));
}
