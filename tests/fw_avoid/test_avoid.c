/* The avoidance state machine, branch by branch. Expected commands and numbers are worked by
 * hand from the listing (appendix 3) and the Pascal model (appendix 6). */
#include "avoid_fixture.h"
#include "oa/err.h"
#include "oa/nav.h"

static const struct oa_avoid_scan CENTRE_LISTING = {true, true, true, false, 100, 150};
static const struct oa_avoid_scan BOTH = {true, true, false, true, 20, 230};

/* The thesis' machine: every test below that does not name a policy tests THESIS. */
static void setup(void)
{
	setup_mode(OA_AVOID_MODE_THESIS);
}

static void avoid_defaults_are_the_listing_constants(void)
{
	setup();
	OA_CHECK_EQ(cfg.enough_advances, 0x24);
	OA_CHECK_EQ(cfg.allowable_u, 0x50);
	OA_CHECK_EQ(cfg.aisle_limit_u, 0x0FFF);
	OA_CHECK_EQ(cfg.max_turn_steps, 18);
	OA_CHECK_EQ(cfg.margin_turns, 2);
	OA_CHECK_EQ(cfg.pass_check_advances, 4);
	OA_CHECK_EQ(cfg.apriori_side, OA_SIDE_RIGHT);
	OA_CHECK_EQ(cfg.policy, OA_AVOID_POLICY_THESIS);
	OA_CHECK_EQ(cfg.table, OA_AVOID_TABLE_THESIS);
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), 0);
	oa_avoid_cfg_default(&cfg);
	OA_CHECK_EQ(cfg.mode, OA_AVOID_MODE_SAFE);
	OA_CHECK_EQ(cfg.aisle_left_u, 0);
	OA_CHECK_EQ(cfg.aisle_right_u, 0);
	OA_CHECK_EQ(cfg.side_room_margin_u, 256);
	OA_CHECK_EQ(cfg.side_extent_margin_col, 16);
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), 0);
}

static void avoid_cfg_check_rejects_each_out_of_range_field(void)
{
	struct oa_avoid_cfg c;

	setup();
	OA_CHECK_EQ(oa_avoid_cfg_check(NULL), -OA_EINVAL);
	c = cfg;
	c.enough_advances = 0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.enough_advances = 1001;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.aisle_limit_u = 0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.aisle_limit_u = 32001;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.allowable_u = 0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.max_turn_steps = 0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.max_turn_steps = 19;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.margin_turns = 19;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.apriori_side = (enum oa_side)0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.policy = (enum oa_avoid_policy)2;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.table = (enum oa_avoid_table)2;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), -OA_EINVAL);
	c = cfg;
	c.margin_turns = 0;
	c.pass_check_advances = 0;
	OA_CHECK_EQ(oa_avoid_cfg_check(&c), 0);
	OA_CHECK_EQ(oa_avoid_init(&sm, &c), 0);
	c.max_turn_steps = 0;
	OA_CHECK_EQ(oa_avoid_init(&sm, &c), -OA_EINVAL);
}

static void avoid_left_or_right_passes_on_the_side_away_from_the_obstacle(void)
{
	setup();
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &LEFT), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &RIGHT), OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &CENTRE), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &CENTRE_LISTING), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &BOTH), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &CLEAR), OA_SIDE_RIGHT);
}

static void avoid_left_or_right_uses_apriori_side_for_centre_and_full_view(void)
{
	setup();
	cfg.apriori_side = OA_SIDE_LEFT;
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &CENTRE), OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &CENTRE_LISTING), OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &BOTH), OA_SIDE_LEFT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &LEFT), OA_SIDE_RIGHT);
	OA_CHECK_EQ(oa_avoid_left_or_right(&cfg, &RIGHT), OA_SIDE_LEFT);
}

static void avoid_testturn_fails_only_for_the_side_turned_to_alone(void)
{
	/* turning left: an obstacle from the left alone fails, anything else passes */
	OA_CHECK(!oa_avoid_test_turn(&LEFT, OA_SIDE_LEFT));
	OA_CHECK(oa_avoid_test_turn(&RIGHT, OA_SIDE_LEFT));
	OA_CHECK(oa_avoid_test_turn(&BOTH, OA_SIDE_LEFT));
	OA_CHECK(oa_avoid_test_turn(&CENTRE_LISTING, OA_SIDE_LEFT));
	OA_CHECK(oa_avoid_test_turn(&CLEAR, OA_SIDE_LEFT));
	/* turning right: mirror image */
	OA_CHECK(!oa_avoid_test_turn(&RIGHT, OA_SIDE_RIGHT));
	OA_CHECK(oa_avoid_test_turn(&LEFT, OA_SIDE_RIGHT));
	OA_CHECK(oa_avoid_test_turn(&BOTH, OA_SIDE_RIGHT));
	OA_CHECK(oa_avoid_test_turn(&CENTRE, OA_SIDE_RIGHT));
	OA_CHECK(oa_avoid_test_turn(&CLEAR, OA_SIDE_RIGHT));
}

static void avoid_idle_machine_commands_stop(void)
{
	struct oa_avoid_out out;

	setup();
	OA_CHECK_EQ(oa_avoid_init(&sm, &cfg), 0);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_IDLE);
	out = step(LEFT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_STOP);
}

static void avoid_step_rejects_null_arguments(void)
{
	struct oa_avoid_in in = {{false, false, false, false, 255, 0}, false};
	struct oa_avoid_out out;

	setup();
	begin();
	OA_CHECK_EQ(oa_avoid_step(NULL, &in, &out), -OA_EINVAL);
	OA_CHECK_EQ(oa_avoid_step(&sm, NULL, &out), -OA_EINVAL);
	OA_CHECK_EQ(oa_avoid_step(&sm, &in, NULL), -OA_EINVAL);
}

static void avoid_turns_away_while_obstacle_is_seen(void)
{
	setup();
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.side, OA_SIDE_RIGHT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	/* the turn has not finished: wait, heading unchanged */
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_WAIT);
	OA_CHECK_EQ(sm.nav.heading_steps, 0);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.nav.heading_steps, -1);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.nav.heading_steps, -2);
	OA_CHECK_EQ(sm.turns, 3);
}

static void avoid_obstacle_from_right_turns_left(void)
{
	setup();
	begin();
	OA_CHECK_EQ(step(RIGHT, false).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(step(RIGHT, true).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.nav.heading_steps, 1);
}

static void avoid_makes_two_margin_turns_after_view_clears(void)
{
	setup();
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_MARGIN);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_ADVANCE);
	OA_CHECK_EQ(sm.nav.heading_steps, -3);
}

static void avoid_testturn_failure_is_failed_during_turn(void)
{
	struct oa_avoid_out out;

	setup();
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	out = step(RIGHT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_BLOCKED);
	OA_CHECK(oa_avoid_fail_is_turn(out.fail));
	OA_CHECK(!sm.canpass);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_FAILED);
	/* it stays failed */
	out = step(CLEAR, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_BLOCKED);
}

static void avoid_turn_limit_fails_when_still_blocked(void)
{
	struct oa_avoid_out out;
	int i;

	setup();
	cfg.max_turn_steps = 3;
	begin();
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	for (i = 0; i < 2; i++) {
		OA_CHECK_EQ(step(CENTRE, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	}
	out = step(CENTRE, true);
	OA_CHECK_EQ(sm.nav.heading_steps, -3);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_LIMIT);
	OA_CHECK(oa_avoid_fail_is_turn(out.fail));
}

static void avoid_default_turn_limit_is_90_degrees(void)
{
	struct oa_avoid_out out;
	int i;

	setup();
	begin();
	out = step(LEFT, false);
	for (i = 0; i < 18 && out.cmd == OA_AVOID_CMD_TURN_RIGHT; i++) {
		out = step(LEFT, true);
	}
	OA_CHECK_EQ(i, 18);
	OA_CHECK_EQ(sm.nav.heading_steps, -18);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_TURN_LIMIT);
}

static void avoid_margin_turns_stop_at_the_turn_limit(void)
{
	setup();
	cfg.max_turn_steps = 3;
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(sm.nav.heading_steps, -3);
}

/* Turn right once, clear, no margin: advancing at -5 degrees (22 u per advance). */
static void reach_advance(void)
{
	cfg.margin_turns = 0;
	begin();
	OA_CHECK_EQ(step(LEFT, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
}

static void avoid_advances_enough_then_recovers(void)
{
	int i;

	setup();
	cfg.enough_advances = 5;
	reach_advance();
	for (i = 1; i < 5; i++) {
		OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
		OA_CHECK_EQ(sm.howmanysofar, i);
		OA_CHECK(!sm.passedyet);
	}
	/* the fifth advance passes: RECOVER's first turn, back to the left */
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK(sm.passedyet);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_RECOVER);
	OA_CHECK_EQ(sm.nav.deviation_u, -5 * 22);
	OA_CHECK_EQ(sm.advances, 5);
}

static void avoid_aisle_limit_fails_during_advance(void)
{
	struct oa_avoid_out out;

	setup();
	cfg.aisle_limit_u = 44;
	reach_advance();
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE); /* -22 */
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE); /* -44: at the limit */
	out = step(CLEAR, true);				  /* -66 > 44 */
	OA_CHECK_EQ(sm.nav.deviation_u, -66);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_AISLE_LIMIT);
	OA_CHECK(!oa_avoid_fail_is_turn(out.fail));
}

static void advance_times(int n)
{
	int i;

	for (i = 0; i < n; i++) {
		OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	}
}

static void avoid_opposite_side_after_four_advances_cannot_pass(void)
{
	struct oa_avoid_out out;

	setup();
	reach_advance();
	advance_times(3); /* four advances commanded, three done */
	out = step(RIGHT, true);
	OA_CHECK_EQ(sm.howmanysofar, 4);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_ADVANCE_BLOCKED);
	OA_CHECK(!oa_avoid_fail_is_turn(out.fail));
}

static void avoid_opposite_side_passing_on_left_cannot_pass(void)
{
	struct oa_avoid_out out;

	setup();
	cfg.margin_turns = 0;
	begin();
	OA_CHECK_EQ(step(RIGHT, false).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	advance_times(3);
	out = step(LEFT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_ADVANCE_BLOCKED);
}

static void avoid_opposite_side_before_four_advances_starts_again(void)
{
	setup();
	reach_advance();
	advance_times(2);
	/* three advances: the gap check does not apply; LeftOrRight now says pass on the left */
	OA_CHECK_EQ(step(RIGHT, true).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.side, OA_SIDE_LEFT);
	OA_CHECK_EQ(sm.restarts, 1);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
}

static void avoid_same_side_obstacle_starts_again_at_turnagv(void)
{
	setup();
	reach_advance();
	advance_times(5);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.restarts, 1);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	/* dead reckoning carries on from where it was */
	OA_CHECK_EQ(sm.nav.heading_steps, -1);
	OA_CHECK_EQ(sm.nav.deviation_u, -6 * 22);
}

static void avoid_centre_obstacle_during_advance_starts_again(void)
{
	setup();
	reach_advance();
	advance_times(5);
	OA_CHECK_EQ(step(CENTRE_LISTING, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.restarts, 1);
}

/* Bring the machine to a RECOVER decision with the given side, deviation and heading. */
static struct oa_avoid_out recover_case(enum oa_side side, int16_t dev_u, int16_t heading_steps)
{
	cfg.margin_turns = 0;
	cfg.enough_advances = 1;
	begin();
	OA_CHECK_EQ(step(side == OA_SIDE_RIGHT ? LEFT : RIGHT, false).cmd,
		    side == OA_SIDE_RIGHT ? OA_AVOID_CMD_TURN_RIGHT : OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	/* the advance finishing adds the gain of the heading set here */
	sm.nav.heading_steps = heading_steps;
	sm.nav.deviation_u = (int16_t)(dev_u - oa_nav_advance_gain_u(heading_steps));
	return step(CLEAR, true);
}

static void avoid_recover_right_side_negative_deviation_turns_back_left(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_RIGHT, -100, 0);
	OA_CHECK_EQ(sm.destheta_deg, 5);
	OA_CHECK_EQ(sm.errtheta_deg, 5);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
	/* then the advance */
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
}

static void avoid_recover_right_side_positive_deviation_turns_right(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_RIGHT, 100, 0);
	OA_CHECK_EQ(sm.destheta_deg, -5);
	OA_CHECK_EQ(sm.errtheta_deg, -5);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_RIGHT);
}

static void avoid_recover_left_side_positive_deviation_turns_back_right(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_LEFT, 200, 0);
	OA_CHECK_EQ(sm.destheta_deg, -15);
	OA_CHECK_EQ(sm.errtheta_deg, 15);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_RIGHT);
}

static void avoid_recover_left_side_negative_deviation_turns_left(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_LEFT, -160, 0);
	OA_CHECK_EQ(sm.destheta_deg, 10);
	OA_CHECK_EQ(sm.errtheta_deg, -10);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
}

static void avoid_recover_large_deviation_uses_20_and_40_degrees(void)
{
	setup();
	/* heading -8 (40 deg right): 256 sin 40 = 165 gained on the way */
	(void)recover_case(OA_SIDE_RIGHT, -3071, -8);
	OA_CHECK_EQ(sm.destheta_deg, 20);
	OA_CHECK_EQ(sm.errtheta_deg, 60);
	setup();
	(void)recover_case(OA_SIDE_RIGHT, -3072, -8);
	OA_CHECK_EQ(sm.destheta_deg, 40);
	OA_CHECK_EQ(sm.errtheta_deg, 80);
}

static void avoid_recover_thesis_policy_turns_when_error_is_zero(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_RIGHT, -100, 1);
	OA_CHECK_EQ(sm.destheta_deg, 5);
	OA_CHECK_EQ(sm.errtheta_deg, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_RIGHT);
}

static void avoid_recover_hold_policy_advances_when_error_is_zero(void)
{
	struct oa_avoid_out out;

	setup();
	cfg.policy = OA_AVOID_POLICY_HOLD;
	out = recover_case(OA_SIDE_RIGHT, -100, 1);
	OA_CHECK_EQ(sm.errtheta_deg, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_ADVANCE);
	/* and with a non-zero error it still turns */
	setup();
	cfg.policy = OA_AVOID_POLICY_HOLD;
	out = recover_case(OA_SIDE_RIGHT, -100, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
	setup();
	cfg.policy = OA_AVOID_POLICY_HOLD;
	out = recover_case(OA_SIDE_RIGHT, 100, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_RIGHT);
}

static void avoid_recover_on_path_but_turned_turns_straight(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_RIGHT, 0, -1);
	OA_CHECK_EQ(sm.destheta_deg, 0);
	OA_CHECK_EQ(sm.errtheta_deg, 5);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
}

static void avoid_recover_ends_on_path_with_zero_heading(void)
{
	struct oa_avoid_out out;

	setup();
	out = recover_case(OA_SIDE_RIGHT, -79, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_DONE);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_DONE);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_DONE);
	setup();
	out = recover_case(OA_SIDE_RIGHT, 79, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_DONE);
	/* |deviation| equal to allowable is not yet on the path */
	setup();
	out = recover_case(OA_SIDE_RIGHT, -80, 0);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_TURN_LEFT);
}

static void avoid_recover_uses_hyperbola_table_when_selected(void)
{
	setup();
	cfg.table = OA_AVOID_TABLE_HYPERBOLA;
	(void)recover_case(OA_SIDE_RIGHT, -1000, -8);
	/* atan(y^2 / 0.05), y = 1000 u = 0.195 m: 37.3 deg -> 35 */
	OA_CHECK_EQ(sm.destheta_deg, 35);
	setup();
	(void)recover_case(OA_SIDE_RIGHT, -1000, -8);
	OA_CHECK_EQ(sm.destheta_deg, 20);
}

static void avoid_obstacle_during_recover_abandons_it(void)
{
	setup();
	(void)recover_case(OA_SIDE_RIGHT, -100, 0); /* TURN_LEFT commanded */
	OA_CHECK_EQ(step(CLEAR, true).cmd, OA_AVOID_CMD_ADVANCE);
	OA_CHECK_EQ(step(LEFT, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	OA_CHECK_EQ(sm.restarts, 1);
}

static void avoid_obstacle_after_recover_turn_abandons_before_advancing(void)
{
	setup();
	(void)recover_case(OA_SIDE_RIGHT, -100, 0); /* TURN_LEFT commanded */
	OA_CHECK_EQ(step(RIGHT, true).cmd, OA_AVOID_CMD_TURN_LEFT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	OA_CHECK_EQ(sm.side, OA_SIDE_LEFT);
}

static void avoid_start_resets_a_finished_machine(void)
{
	setup();
	(void)recover_case(OA_SIDE_RIGHT, -10, 0);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_DONE);
	oa_avoid_start(&sm);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
	OA_CHECK_EQ(sm.nav.deviation_u, 0);
	OA_CHECK_EQ(sm.nav.heading_steps, 0);
	OA_CHECK_EQ(sm.turns, 0);
	OA_CHECK_EQ(sm.advances, 0);
	OA_CHECK(sm.canpass);
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_TURN_RIGHT);
}

static void avoid_corrupt_phase_fails_loudly(void)
{
	struct oa_avoid_out out;

	setup();
	begin();
	sm.phase = (enum oa_avoid_phase)42;
	out = step(LEFT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_INTERNAL);
	begin();
	sm.entry = 200;
	out = step(LEFT, true);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_INTERNAL);
	/* a pending move that is no move: nothing to account for, so it cannot be finished */
	begin();
	sm.pending = (enum oa_avoid_cmd)99;
	out = step(LEFT, true);
	OA_CHECK_EQ(out.cmd, OA_AVOID_CMD_FAILED);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_INTERNAL);
	begin();
	sm.pending = OA_AVOID_CMD_WAIT;
	out = step(LEFT, true);
	OA_CHECK_EQ(out.fail, OA_AVOID_FAIL_INTERNAL);
}

/* The listing's order (appendix 3): `turnright` runs `triplescan` before it writes the turn and
 * `straightmove` scans while the ADVANCE runs, so each decision after a move sees the view from
 * before that move. Worked by hand from TURNAGV / ADVANCEAGV: the view clears after the first
 * turn; the Pascal order then makes its two margin turns (3 turns, then ADVANCE), the listing
 * still sees the obstacle and turns once more in TURNAGV before them (4 turns). During
 * ADVANCEAGV an obstacle that appears after an advance is acted on one advance later. */
static void avoid_listing_order_decides_on_the_scan_before_each_move(void)
{
	static const enum oa_avoid_cmd pascal[] = {OA_AVOID_CMD_TURN_RIGHT, OA_AVOID_CMD_TURN_RIGHT,
						   OA_AVOID_CMD_TURN_RIGHT, OA_AVOID_CMD_ADVANCE,
						   OA_AVOID_CMD_TURN_RIGHT};
	static const enum oa_avoid_cmd listing[] = {
	    OA_AVOID_CMD_TURN_RIGHT, OA_AVOID_CMD_TURN_RIGHT, OA_AVOID_CMD_TURN_RIGHT,
	    OA_AVOID_CMD_TURN_RIGHT, OA_AVOID_CMD_ADVANCE,    OA_AVOID_CMD_ADVANCE,
	    OA_AVOID_CMD_TURN_RIGHT};
	/* the scans after each move: the centre obstacle, clear from the first turn on, and a
	 * centre obstacle again after the first advance */
	const struct oa_avoid_scan seen_p[] = {CENTRE, CLEAR, CLEAR, CLEAR, CENTRE};
	const struct oa_avoid_scan seen_l[] = {CENTRE, CLEAR, CLEAR, CLEAR, CLEAR, CENTRE, CLEAR};
	size_t i;

	setup();
	OA_CHECK(!cfg.listing_order);
	begin();
	for (i = 0; i < sizeof pascal / sizeof pascal[0]; i++) {
		OA_CHECK_EQ(step(seen_p[i], i > 0).cmd, pascal[i]);
	}
	OA_CHECK_EQ(sm.turns, 4);
	setup();
	cfg.listing_order = true;
	OA_CHECK_EQ(oa_avoid_cfg_check(&cfg), 0);
	begin();
	for (i = 0; i < sizeof listing / sizeof listing[0]; i++) {
		OA_CHECK_EQ(step(seen_l[i], i > 0).cmd, listing[i]);
		if (i == 1) {
			/* still in TURNAGV on the view before the first turn, not in its margin */
			OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_TURN);
		}
	}
	OA_CHECK_EQ(sm.turns, 5);
	OA_CHECK_EQ(sm.advances, 2);
	OA_CHECK_EQ(sm.restarts, 1);
	/* the last view before this turn was clear: the turn after it is a margin turn, whatever
	 * is seen after it (and a step while the move runs keeps nothing) */
	OA_CHECK_EQ(step(CENTRE, false).cmd, OA_AVOID_CMD_WAIT);
	OA_CHECK_EQ(step(CENTRE, true).cmd, OA_AVOID_CMD_TURN_RIGHT);
	OA_CHECK_EQ(sm.phase, OA_AVOID_PHASE_MARGIN);
}

static void avoid_names_phases_and_reasons(void)
{
	OA_CHECK(strcmp(oa_avoid_phase_name(OA_AVOID_PHASE_RECOVER), "recover") == 0);
	OA_CHECK(strcmp(oa_avoid_phase_name((enum oa_avoid_phase)99), "unknown") == 0);
	OA_CHECK(strcmp(oa_avoid_fail_name(OA_AVOID_FAIL_AISLE_LIMIT), "aisle_limit") == 0);
	OA_CHECK(strcmp(oa_avoid_fail_name((enum oa_avoid_fail)99), "unknown") == 0);
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(avoid_defaults_are_the_listing_constants),
	    CASE(avoid_cfg_check_rejects_each_out_of_range_field),
	    CASE(avoid_left_or_right_passes_on_the_side_away_from_the_obstacle),
	    CASE(avoid_left_or_right_uses_apriori_side_for_centre_and_full_view),
	    CASE(avoid_testturn_fails_only_for_the_side_turned_to_alone),
	    CASE(avoid_idle_machine_commands_stop),
	    CASE(avoid_step_rejects_null_arguments),
	    CASE(avoid_turns_away_while_obstacle_is_seen),
	    CASE(avoid_obstacle_from_right_turns_left),
	    CASE(avoid_makes_two_margin_turns_after_view_clears),
	    CASE(avoid_testturn_failure_is_failed_during_turn),
	    CASE(avoid_turn_limit_fails_when_still_blocked),
	    CASE(avoid_default_turn_limit_is_90_degrees),
	    CASE(avoid_margin_turns_stop_at_the_turn_limit),
	    CASE(avoid_advances_enough_then_recovers),
	    CASE(avoid_aisle_limit_fails_during_advance),
	    CASE(avoid_opposite_side_after_four_advances_cannot_pass),
	    CASE(avoid_opposite_side_passing_on_left_cannot_pass),
	    CASE(avoid_opposite_side_before_four_advances_starts_again),
	    CASE(avoid_same_side_obstacle_starts_again_at_turnagv),
	    CASE(avoid_centre_obstacle_during_advance_starts_again),
	    CASE(avoid_recover_right_side_negative_deviation_turns_back_left),
	    CASE(avoid_recover_right_side_positive_deviation_turns_right),
	    CASE(avoid_recover_left_side_positive_deviation_turns_back_right),
	    CASE(avoid_recover_left_side_negative_deviation_turns_left),
	    CASE(avoid_recover_large_deviation_uses_20_and_40_degrees),
	    CASE(avoid_recover_thesis_policy_turns_when_error_is_zero),
	    CASE(avoid_recover_hold_policy_advances_when_error_is_zero),
	    CASE(avoid_recover_on_path_but_turned_turns_straight),
	    CASE(avoid_recover_ends_on_path_with_zero_heading),
	    CASE(avoid_recover_uses_hyperbola_table_when_selected),
	    CASE(avoid_obstacle_during_recover_abandons_it),
	    CASE(avoid_obstacle_after_recover_turn_abandons_before_advancing),
	    CASE(avoid_start_resets_a_finished_machine),
	    CASE(avoid_corrupt_phase_fails_loudly),
	    CASE(avoid_listing_order_decides_on_the_scan_before_each_move),
	    CASE(avoid_names_phases_and_reasons),
	};
	return oa_test_run("avoid", cases, OA_TEST_COUNT(cases));
}
