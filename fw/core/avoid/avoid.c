/*
 * The avoidance manoeuvre as one state machine. Structure of the listing's `obstav`
 * (appendix 3), with the scans of the Pascal model (appendix 6):
 *
 *   REPEAT
 *     lor := LeftOrRight
 *     TURNAGV:    WHILE detected AND canpass DO turn(lor); canpass := TESTTURN
 *                 IF canpass THEN two margin turns
 *     ADVANCEAGV: WHILE NOT detected AND NOT passedyet AND canpass DO
 *                   advance; passedyet := advances >= enough; canpass := |dev| <= aisle
 *                 IF detected AND NOT passedyet AND advances >= 4 AND from the side
 *                   opposite the first THEN canpass := false
 *     IF NOT detected AND passedyet THEN RECOVER (abandoned on a new obstacle)
 *   UNTIL (NOT detected AND passedyet) OR NOT canpass
 *
 * One state variable, sm->entry (enum entry below), says where the next decision resumes; go()
 * is the one place it changes and publishes sm->phase = phase_of(sm->entry). decide()
 * dispatches on it to one helper per thesis routine (figure 8.2.2.1 and its neighbours):
 * left_or_right() (the REPEAT's LeftOrRight and TURNAGV's first turn), turnagv() (TESTTURN,
 * the further turns and the margin turns), advanceagv() and recover(). Each helper either
 * decides (commands a move, finishes or fails: it returns true) or moves the state on and
 * returns false, and decide() runs the next helper; every path either commands a move,
 * finishes, or goes back to the REPEAT with an obstacle in view (which commands a turn), so
 * it ends within a few iterations.
 */
#include "oa/avoid.h"

#include <stddef.h>

#include "oa/err.h"
#include "oa/lut.h"

#define TURN_STEP_DEG 5

/* The machine's one state variable (struct oa_avoid::entry): where the next decision
 * resumes. */
enum entry {
	ENTRY_REPEAT,	    /* top of the REPEAT: LeftOrRight then TURNAGV */
	ENTRY_TURN_DONE,    /* a TURNAGV turn has finished: TESTTURN */
	ENTRY_MARGIN,	    /* margin turns */
	ENTRY_ADVANCE_INIT, /* ADVANCEAGV begins */
	ENTRY_ADVANCE_DONE, /* an ADVANCEAGV advance has finished */
	ENTRY_ADVANCE_LOOP, /* ADVANCEAGV's WHILE test */
	ENTRY_RECOVER,	    /* RECOVER's WHILE test */
	ENTRY_IDLE,	    /* initialised, not started */
	ENTRY_DONE,	    /* back on the path */
	ENTRY_FAILED,	    /* cannot pass; sm->fail says why */
};

/* What phase_of() returns for a corrupt state: no phase. */
#define PHASE_INVALID ((enum oa_avoid_phase)0xFF)

static enum oa_avoid_phase phase_of(uint8_t entry)
{
	switch ((enum entry)entry) {
	case ENTRY_REPEAT:
	case ENTRY_TURN_DONE:
		return OA_AVOID_PHASE_TURN;
	case ENTRY_MARGIN:
		return OA_AVOID_PHASE_MARGIN;
	case ENTRY_ADVANCE_INIT:
	case ENTRY_ADVANCE_DONE:
	case ENTRY_ADVANCE_LOOP:
		return OA_AVOID_PHASE_ADVANCE;
	case ENTRY_RECOVER:
		return OA_AVOID_PHASE_RECOVER;
	case ENTRY_IDLE:
		return OA_AVOID_PHASE_IDLE;
	case ENTRY_DONE:
		return OA_AVOID_PHASE_DONE;
	case ENTRY_FAILED:
		return OA_AVOID_PHASE_FAILED;
	default:
		return PHASE_INVALID;
	}
}

static void go(struct oa_avoid *sm, enum entry next)
{
	sm->entry = (uint8_t)next;
	sm->phase = phase_of(sm->entry);
}

static bool from_left(const struct oa_avoid_scan *s)
{
	return s->detected && s->left && !s->centre && !s->right;
}

static bool from_right(const struct oa_avoid_scan *s)
{
	return s->detected && s->right && !s->centre && !s->left;
}

static int16_t abs16(int16_t v)
{
	/* deviation saturates at INT16_MIN; its magnitude is taken as INT16_MAX */
	if (v == INT16_MIN) {
		return INT16_MAX;
	}
	return (int16_t)(v < 0 ? -v : v);
}

void oa_avoid_cfg_default(struct oa_avoid_cfg *cfg)
{
	cfg->enough_advances = 0x24u;
	cfg->aisle_limit_u = 0x0FFFu;
	cfg->allowable_u = 0x50u;
	cfg->max_turn_steps = OA_NAV_MAX_HEADING_STEPS;
	cfg->margin_turns = 2u;
	cfg->pass_check_advances = 4u;
	cfg->apriori_side = OA_SIDE_RIGHT;
	cfg->policy = OA_AVOID_POLICY_THESIS;
	cfg->table = OA_AVOID_TABLE_THESIS;
	cfg->mode = OA_AVOID_MODE_SAFE;
	cfg->aisle_left_u = 0u;
	cfg->aisle_right_u = 0u;
	cfg->side_room_margin_u = 256u;
	cfg->side_extent_margin_col = 16u;
	cfg->listing_order = false;
	cfg->recover_keep_side_u = OA_AVOID_KEEP_SIDE_U_DEFAULT;
	cfg->recover_keep_back_u = OA_AVOID_KEEP_BACK_U_DEFAULT;
}

int oa_avoid_cfg_check(const struct oa_avoid_cfg *cfg)
{
	if (cfg == NULL) {
		return -OA_EINVAL;
	}
	if (cfg->enough_advances < 1u || cfg->enough_advances > OA_AVOID_ENOUGH_ADVANCES_MAX) {
		return -OA_EINVAL;
	}
	if (cfg->aisle_limit_u < 1u || cfg->aisle_limit_u > OA_AVOID_LIMIT_U_MAX) {
		return -OA_EINVAL;
	}
	if (cfg->allowable_u < 1u || cfg->allowable_u > OA_AVOID_LIMIT_U_MAX) {
		return -OA_EINVAL;
	}
	if (cfg->max_turn_steps < 1u || cfg->max_turn_steps > OA_NAV_MAX_HEADING_STEPS) {
		return -OA_EINVAL;
	}
	if (cfg->margin_turns > OA_NAV_MAX_HEADING_STEPS) {
		return -OA_EINVAL;
	}
	if (cfg->apriori_side != OA_SIDE_LEFT && cfg->apriori_side != OA_SIDE_RIGHT) {
		return -OA_EINVAL;
	}
	if (cfg->policy != OA_AVOID_POLICY_THESIS && cfg->policy != OA_AVOID_POLICY_HOLD) {
		return -OA_EINVAL;
	}
	if (cfg->table != OA_AVOID_TABLE_THESIS && cfg->table != OA_AVOID_TABLE_HYPERBOLA) {
		return -OA_EINVAL;
	}
	if (cfg->mode != OA_AVOID_MODE_THESIS && cfg->mode != OA_AVOID_MODE_SAFE) {
		return -OA_EINVAL;
	}
	if (cfg->aisle_left_u > OA_AVOID_LIMIT_U_MAX || cfg->aisle_right_u > OA_AVOID_LIMIT_U_MAX ||
	    cfg->side_room_margin_u > OA_AVOID_SIDE_MARGIN_U_MAX ||
	    cfg->recover_keep_side_u > OA_AVOID_LIMIT_U_MAX ||
	    cfg->recover_keep_back_u > OA_AVOID_LIMIT_U_MAX) {
		return -OA_EINVAL;
	}
	return 0;
}

enum oa_side oa_avoid_left_or_right(const struct oa_avoid_cfg *cfg,
				    const struct oa_avoid_scan *scan)
{
	if (from_left(scan)) {
		return OA_SIDE_RIGHT;
	}
	if (from_right(scan)) {
		return OA_SIDE_LEFT;
	}
	return cfg->apriori_side;
}

uint16_t oa_avoid_side_limit_u(const struct oa_avoid_cfg *cfg, enum oa_side side)
{
	uint16_t lim = side == OA_SIDE_LEFT ? cfg->aisle_left_u : cfg->aisle_right_u;

	if (cfg->mode != OA_AVOID_MODE_SAFE || lim == 0u) {
		return cfg->aisle_limit_u;
	}
	return lim;
}

enum oa_side oa_avoid_choose_side(const struct oa_avoid_cfg *cfg, const struct oa_avoid_scan *scan)
{
	int32_t room_l;
	int32_t room_r;
	int32_t reach_l;
	int32_t reach_r;

	if (cfg->mode != OA_AVOID_MODE_SAFE || from_left(scan) || from_right(scan)) {
		return oa_avoid_left_or_right(cfg, scan);
	}
	/* (1) the aisle: more room on one side by more than the margin */
	room_l = (int32_t)oa_avoid_side_limit_u(cfg, OA_SIDE_LEFT);
	room_r = (int32_t)oa_avoid_side_limit_u(cfg, OA_SIDE_RIGHT);
	if (room_l - room_r > (int32_t)cfg->side_room_margin_u) {
		return OA_SIDE_LEFT;
	}
	if (room_r - room_l > (int32_t)cfg->side_room_margin_u) {
		return OA_SIDE_RIGHT;
	}
	/* (2) the obstacle's seen extent: how far its codes reach past the view centre (columns
	 * 0..255, centre between 127 and 128) on each side; pass where it reaches less */
	if (scan->detected && scan->leftmost_col <= scan->rightmost_col) {
		reach_l = 128 - (int32_t)scan->leftmost_col;
		reach_r = (int32_t)scan->rightmost_col - 127;
		if (reach_l - reach_r > (int32_t)cfg->side_extent_margin_col) {
			return OA_SIDE_RIGHT;
		}
		if (reach_r - reach_l > (int32_t)cfg->side_extent_margin_col) {
			return OA_SIDE_LEFT;
		}
	}
	/* (3) the thesis' a-priori side */
	return cfg->apriori_side;
}

bool oa_avoid_test_turn(const struct oa_avoid_scan *scan, enum oa_side side)
{
	if (side == OA_SIDE_LEFT && from_left(scan)) {
		return false;
	}
	if (side == OA_SIDE_RIGHT && from_right(scan)) {
		return false;
	}
	return true;
}

bool oa_avoid_fail_is_turn(enum oa_avoid_fail fail)
{
	return fail == OA_AVOID_FAIL_TURN_BLOCKED || fail == OA_AVOID_FAIL_TURN_LIMIT;
}

const char *oa_avoid_fail_name(enum oa_avoid_fail fail)
{
	switch (fail) {
	case OA_AVOID_FAIL_NONE:
		return "none";
	case OA_AVOID_FAIL_TURN_BLOCKED:
		return "turn_blocked";
	case OA_AVOID_FAIL_TURN_LIMIT:
		return "turn_limit";
	case OA_AVOID_FAIL_ADVANCE_BLOCKED:
		return "advance_blocked";
	case OA_AVOID_FAIL_AISLE_LIMIT:
		return "aisle_limit";
	case OA_AVOID_FAIL_RANGE:
		return "range";
	case OA_AVOID_FAIL_INTERNAL:
		return "internal";
	default:
		return "unknown";
	}
}

const char *oa_avoid_phase_name(enum oa_avoid_phase phase)
{
	switch (phase) {
	case OA_AVOID_PHASE_IDLE:
		return "idle";
	case OA_AVOID_PHASE_TURN:
		return "turn";
	case OA_AVOID_PHASE_MARGIN:
		return "margin";
	case OA_AVOID_PHASE_ADVANCE:
		return "advance";
	case OA_AVOID_PHASE_RECOVER:
		return "recover";
	case OA_AVOID_PHASE_DONE:
		return "done";
	case OA_AVOID_PHASE_FAILED:
		return "failed";
	default:
		return "unknown";
	}
}

int oa_avoid_init(struct oa_avoid *sm, const struct oa_avoid_cfg *cfg)
{
	if (sm == NULL || oa_avoid_cfg_check(cfg) != 0) {
		return -OA_EINVAL;
	}
	sm->cfg = cfg;
	oa_avoid_start(sm);
	go(sm, ENTRY_IDLE);
	return 0;
}

void oa_avoid_start(struct oa_avoid *sm)
{
	oa_nav_reset(&sm->nav);
	go(sm, ENTRY_REPEAT);
	sm->side = sm->cfg->apriori_side;
	sm->pending = OA_AVOID_CMD_STOP;
	sm->fail = OA_AVOID_FAIL_NONE;
	sm->scan.detected = false;
	sm->scan.left = false;
	sm->scan.centre = false;
	sm->scan.right = false;
	sm->canpass = true;
	sm->passedyet = false;
	sm->recover_turned = false;
	sm->margin_left = 0;
	sm->howmanysofar = 0;
	sm->destheta_deg = 0;
	sm->errtheta_deg = 0;
	sm->turns = 0;
	sm->advances = 0;
	sm->restarts = 0;
	sm->other_side = false;
	sm->crossing = false;
	oa_odom_reset(&sm->pose);
	sm->pose_valid = false;
	sm->recover_dev_u = 0;
}

void oa_avoid_fix_deviation(struct oa_avoid *sm, int16_t deviation_u)
{
	if (sm->cfg->mode == OA_AVOID_MODE_SAFE && sm->phase == OA_AVOID_PHASE_RECOVER) {
		sm->nav.deviation_u = deviation_u;
	}
}

void oa_avoid_set_pose(struct oa_avoid *sm, const struct oa_pose *pose)
{
	sm->pose = *pose;
	sm->pose_valid = true;
}

static void set_cmd(struct oa_avoid *sm, struct oa_avoid_out *out, enum oa_avoid_cmd cmd)
{
	if (cmd == OA_AVOID_CMD_TURN_LEFT || cmd == OA_AVOID_CMD_TURN_RIGHT) {
		sm->turns++;
	} else if (cmd == OA_AVOID_CMD_ADVANCE) {
		sm->advances++;
	}
	sm->pending = cmd;
	out->cmd = cmd;
	out->fail = OA_AVOID_FAIL_NONE;
}

static void fail(struct oa_avoid *sm, struct oa_avoid_out *out, enum oa_avoid_fail why)
{
	sm->canpass = false;
	sm->fail = why;
	go(sm, ENTRY_FAILED);
	sm->pending = OA_AVOID_CMD_STOP;
	out->cmd = OA_AVOID_CMD_FAILED;
	out->fail = why;
}

/* Turn towards the side being passed on (toward == true) or back towards the path. */
static void turn(struct oa_avoid *sm, struct oa_avoid_out *out, bool toward)
{
	bool right = (sm->side == OA_SIDE_RIGHT) == toward;

	set_cmd(sm, out, right ? OA_AVOID_CMD_TURN_RIGHT : OA_AVOID_CMD_TURN_LEFT);
}

/* Account for the move that has just finished: OA_AVOID_FAIL_NONE, OA_AVOID_FAIL_RANGE when
 * dead reckoning failed, OA_AVOID_FAIL_INTERNAL when the pending command is no move. */
static enum oa_avoid_fail complete_move(struct oa_avoid *sm)
{
	int rc;

	switch (sm->pending) {
	case OA_AVOID_CMD_TURN_LEFT:
		rc = oa_nav_turn(&sm->nav, true);
		break;
	case OA_AVOID_CMD_TURN_RIGHT:
		rc = oa_nav_turn(&sm->nav, false);
		break;
	case OA_AVOID_CMD_ADVANCE:
		rc = oa_nav_advance(&sm->nav);
		sm->howmanysofar++;
		break;
	default:
		/* corrupt state: no move was commanded, so none can have finished */
		return OA_AVOID_FAIL_INTERNAL;
	}
	sm->pending = OA_AVOID_CMD_STOP;
	if (rc == 0 && sm->cfg->mode == OA_AVOID_MODE_SAFE && sm->pose_valid) {
		/* SAFE: the deviation the wheels actually made (oa_avoid_set_pose()) */
		sm->nav.deviation_u = oa_odom_y_u(&sm->pose);
	}
	return rc == 0 ? OA_AVOID_FAIL_NONE : OA_AVOID_FAIL_RANGE;
}

/* RECOVER, one pass of its WHILE loop: the desired heading and the turn (or, HOLD, none). */
static void recover_step(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	const struct oa_lut_recovery *table = sm->cfg->table == OA_AVOID_TABLE_HYPERBOLA
						  ? &oa_lut_recovery_hyperbola
						  : &oa_lut_recovery_thesis;
	int16_t dev = sm->nav.deviation_u;
	int16_t heading_deg = (int16_t)(sm->nav.heading_steps * TURN_STEP_DEG);
	int16_t des;

	des = (int16_t)(oa_lut_recovery_steps(table, (uint16_t)abs16(dev)) * TURN_STEP_DEG);
	if (dev >= 0) {
		des = (int16_t)-des;
	}
	sm->destheta_deg = des;
	sm->errtheta_deg = (int16_t)((int16_t)sm->side * (des - heading_deg));
	sm->recover_turned = true;
	if (sm->errtheta_deg >= TURN_STEP_DEG) {
		turn(sm, out, false);
	} else if (sm->errtheta_deg == 0 && sm->cfg->policy == OA_AVOID_POLICY_HOLD) {
		sm->recover_turned = false;
		set_cmd(sm, out, OA_AVOID_CMD_ADVANCE);
	} else {
		turn(sm, out, true);
	}
}

/* --- predicates ------------------------------------------------------------------------- */

/* OBSTDETECTED: a code anywhere in the view. */
static bool obstacle_in_view(const struct oa_avoid *sm)
{
	return sm->scan.detected;
}

/* TESTTURN's 90 degree limit: |heading| has reached max_turn_steps. */
static bool at_turn_limit(const struct oa_avoid *sm)
{
	return abs16(sm->nav.heading_steps) >= (int16_t)sm->cfg->max_turn_steps;
}

/* ADVANCEAGV: enough advances to have passed the obstacle. */
static bool passed_enough(const struct oa_avoid *sm)
{
	return sm->howmanysofar >= sm->cfg->enough_advances;
}

/* ADVANCEAGV: the deviation has left the aisle. */
static bool outside_aisle(const struct oa_avoid *sm)
{
	int16_t dev = sm->nav.deviation_u;

	if (sm->cfg->mode != OA_AVOID_MODE_SAFE) {
		return abs16(dev) > (int16_t)sm->cfg->aisle_limit_u;
	}
	/* + deviation is left: each side against its own limit */
	if (dev >= 0) {
		return (int32_t)dev > (int32_t)oa_avoid_side_limit_u(sm->cfg, OA_SIDE_LEFT);
	}
	return -(int32_t)dev > (int32_t)oa_avoid_side_limit_u(sm->cfg, OA_SIDE_RIGHT);
}

/* SAFE, before the first advance on a side: its aisle limit is below allowable_u, so the
 * vehicle cannot leave the path on it at all. */
static bool no_room_on_side(const struct oa_avoid *sm)
{
	return sm->cfg->mode == OA_AVOID_MODE_SAFE && sm->advances == 0u &&
	       oa_avoid_side_limit_u(sm->cfg, sm->side) < sm->cfg->allowable_u;
}

/* SAFE: the heading has crossed back through the path onto the side being tried (heading +
 * is anticlockwise = towards the left). */
static bool heading_on_side(const struct oa_avoid *sm)
{
	return (sm->side == OA_SIDE_LEFT) ? sm->nav.heading_steps > 0 : sm->nav.heading_steps < 0;
}

/* SAFE, an obstacle seen in RECOVER: the heading points back towards the path (not on the
 * avoidance side) and the deviation is still on that side (+ deviation is left). */
static bool keep_side_on_repeat(const struct oa_avoid *sm)
{
	int32_t dev = sm->nav.deviation_u;
	int32_t start = sm->recover_dev_u;
	int32_t room;

	if (sm->side == OA_SIDE_RIGHT) {
		dev = -dev;
		start = -start;
	}
	room = (int32_t)oa_avoid_side_limit_u(sm->cfg, sm->side) - dev;
	return sm->cfg->mode == OA_AVOID_MODE_SAFE && sm->cfg->recover_keep_side_u != 0u &&
	       !heading_on_side(sm) && dev > 0 && room >= (int32_t)sm->cfg->recover_keep_side_u &&
	       (sm->cfg->recover_keep_back_u == 0u ||
		start - dev < (int32_t)sm->cfg->recover_keep_back_u);
}

/* SAFE, TURNAGV failed: whether the other side may still be tried (before any advance, once). */
static bool may_try_other_side(const struct oa_avoid *sm)
{
	return sm->cfg->mode == OA_AVOID_MODE_SAFE && !sm->other_side && sm->advances == 0u;
}

/* ADVANCEAGV: an obstacle on the side being passed on, after pass_check_advances advances:
 * cannot pass. */
static bool blocked_on_passing_side(const struct oa_avoid *sm)
{
	const struct oa_avoid_scan *scan = &sm->scan;

	return scan->detected && !sm->passedyet &&
	       sm->howmanysofar >= sm->cfg->pass_check_advances &&
	       ((sm->side == OA_SIDE_LEFT && from_left(scan)) ||
		(sm->side == OA_SIDE_RIGHT && from_right(scan)));
}

/* RECOVER's exit: within allowable of the path and heading along it. */
static bool back_on_path(const struct oa_avoid *sm)
{
	return abs16(sm->nav.deviation_u) < (int16_t)sm->cfg->allowable_u &&
	       sm->nav.heading_steps == 0;
}

/* --- one helper per thesis routine: true when it decided, false to go on ------------------- */

/* TURNAGV failed: THESIS halts; SAFE, before any advance, turns back through the path to try
 * the other side once (TESTTURN is not applied until the heading is on that side). */
static bool turnagv_failed(struct oa_avoid *sm, struct oa_avoid_out *out, enum oa_avoid_fail why)
{
	if (!may_try_other_side(sm)) {
		fail(sm, out, why);
		return true;
	}
	sm->other_side = true;
	sm->crossing = true;
	sm->side = (enum oa_side)(-(int)sm->side);
	go(sm, ENTRY_TURN_DONE);
	turn(sm, out, true);
	return true;
}

/* Top of the REPEAT: lor := LeftOrRight, then TURNAGV's first turn (or, with a clear view at
 * the very start, straight to its margin turns). */
static bool left_or_right(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	if (sm->turns == 0u && sm->advances == 0u) {
		/* the first decision of the manoeuvre (SAFE: by free space) */
		sm->side = oa_avoid_choose_side(sm->cfg, &sm->scan);
	} else {
		sm->side = oa_avoid_left_or_right(sm->cfg, &sm->scan);
	}
	if (!obstacle_in_view(sm)) {
		/* only reached at the very start with a clear view: TURNAGV makes its margin
		 * turns and ADVANCEAGV goes on from there */
		sm->margin_left = sm->cfg->margin_turns;
		go(sm, ENTRY_MARGIN);
		return false;
	}
	if (at_turn_limit(sm)) {
		return turnagv_failed(sm, out, OA_AVOID_FAIL_TURN_LIMIT);
	}
	go(sm, ENTRY_TURN_DONE);
	turn(sm, out, true);
	return true;
}

/* TURNAGV after a turn: canpass := TESTTURN; WHILE detected turn again; then the margin
 * turns, which stop at the turn limit rather than fail (the view is clear). */
static bool turnagv(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	if ((enum entry)sm->entry == ENTRY_TURN_DONE) {
		if (sm->crossing) {
			if (!heading_on_side(sm)) {
				/* still turning back through the path: the first side's view */
				turn(sm, out, true);
				return true;
			}
			sm->crossing = false;
		}
		if (!oa_avoid_test_turn(&sm->scan, sm->side)) {
			return turnagv_failed(sm, out, OA_AVOID_FAIL_TURN_BLOCKED);
		}
		if (obstacle_in_view(sm)) {
			if (at_turn_limit(sm)) {
				return turnagv_failed(sm, out, OA_AVOID_FAIL_TURN_LIMIT);
			}
			turn(sm, out, true);
			return true;
		}
		sm->margin_left = sm->cfg->margin_turns;
		go(sm, ENTRY_MARGIN);
	}
	if (sm->margin_left > 0u && !at_turn_limit(sm)) {
		sm->margin_left--;
		turn(sm, out, true);
		return true;
	}
	sm->passedyet = false;
	go(sm, ENTRY_ADVANCE_INIT);
	return false;
}

/* ADVANCEAGV: WHILE NOT detected AND NOT passedyet AND canpass DO advance; then the
 * opposite-side check; a clear view goes on to RECOVER, an obstacle back to the REPEAT. */
static bool advanceagv(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	switch ((enum entry)sm->entry) {
	case ENTRY_ADVANCE_INIT:
		if (no_room_on_side(sm)) {
			/* SAFE: this side's aisle limit leaves no room to leave the path */
			return turnagv_failed(sm, out, OA_AVOID_FAIL_AISLE_LIMIT);
		}
		sm->canpass = true;
		sm->howmanysofar = 0;
		sm->passedyet = false;
		break;
	case ENTRY_ADVANCE_DONE:
		sm->passedyet = passed_enough(sm);
		if (outside_aisle(sm)) {
			fail(sm, out, OA_AVOID_FAIL_AISLE_LIMIT);
			return true;
		}
		break;
	default:
		break;
	}
	go(sm, ENTRY_ADVANCE_LOOP);
	if (!obstacle_in_view(sm) && !sm->passedyet) {
		go(sm, ENTRY_ADVANCE_DONE);
		set_cmd(sm, out, OA_AVOID_CMD_ADVANCE);
		return true;
	}
	if (blocked_on_passing_side(sm)) {
		fail(sm, out, OA_AVOID_FAIL_ADVANCE_BLOCKED);
		return true;
	}
	if (!obstacle_in_view(sm)) {
		/* passed: RECOVER */
		sm->recover_turned = false;
		sm->recover_dev_u = sm->nav.deviation_u;
		go(sm, ENTRY_RECOVER);
		return false;
	}
	/* an obstacle from the same side or the centre: start again */
	sm->restarts++;
	go(sm, ENTRY_REPEAT);
	return false;
}

/* RECOVER: WHILE not back on the path DO turn towards the desired heading, advance;
 * abandoned for the REPEAT on a new obstacle. */
static bool recover(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	if (obstacle_in_view(sm)) {
		/* a new obstacle abandons RECOVER (also right after its turn, before advancing
		 * into what the turn revealed) */
		sm->restarts++;
		if (keep_side_on_repeat(sm)) {
			/* SAFE: pass it on the side the vehicle is on; turn away from the path
			 * without TESTTURN until the heading is on that side */
			sm->crossing = true;
			go(sm, ENTRY_TURN_DONE);
			turn(sm, out, true);
			return true;
		}
		go(sm, ENTRY_REPEAT);
		return false;
	}
	if (sm->recover_turned) {
		sm->recover_turned = false;
		set_cmd(sm, out, OA_AVOID_CMD_ADVANCE);
		return true;
	}
	if (back_on_path(sm)) {
		go(sm, ENTRY_DONE);
		out->cmd = OA_AVOID_CMD_DONE;
		out->fail = OA_AVOID_FAIL_NONE;
		return true;
	}
	recover_step(sm, out);
	return true;
}

static int decide(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	int guard;

	for (guard = 0; guard < 16; guard++) {
		bool decided;

		switch ((enum entry)sm->entry) {
		case ENTRY_REPEAT:
			decided = left_or_right(sm, out);
			break;
		case ENTRY_TURN_DONE:
		case ENTRY_MARGIN:
			decided = turnagv(sm, out);
			break;
		case ENTRY_ADVANCE_INIT:
		case ENTRY_ADVANCE_DONE:
		case ENTRY_ADVANCE_LOOP:
			decided = advanceagv(sm, out);
			break;
		case ENTRY_RECOVER:
			decided = recover(sm, out);
			break;
		default:
			fail(sm, out, OA_AVOID_FAIL_INTERNAL);
			return 0;
		}
		if (decided) {
			return 0;
		}
	}
	fail(sm, out, OA_AVOID_FAIL_INTERNAL);
	return 0;
}

int oa_avoid_step(struct oa_avoid *sm, const struct oa_avoid_in *in, struct oa_avoid_out *out)
{
	if (sm == NULL || in == NULL || out == NULL) {
		return -OA_EINVAL;
	}
	out->fail = OA_AVOID_FAIL_NONE;
	if (sm->phase != phase_of(sm->entry)) {
		/* a corrupt state, or a published phase overwritten */
		fail(sm, out, OA_AVOID_FAIL_INTERNAL);
		return 0;
	}
	switch ((enum entry)sm->entry) {
	case ENTRY_IDLE:
		out->cmd = OA_AVOID_CMD_STOP;
		return 0;
	case ENTRY_DONE:
		out->cmd = OA_AVOID_CMD_DONE;
		return 0;
	case ENTRY_FAILED:
		out->cmd = OA_AVOID_CMD_FAILED;
		out->fail = sm->fail;
		return 0;
	default:
		break;
	}
	if (sm->pending != OA_AVOID_CMD_STOP) {
		enum oa_avoid_fail why;

		if (!in->move_done) {
			out->cmd = OA_AVOID_CMD_WAIT;
			return 0;
		}
		why = complete_move(sm);
		if (why != OA_AVOID_FAIL_NONE) {
			fail(sm, out, why);
			return 0;
		}
		if (sm->cfg->listing_order) {
			/* the listing: decide on the view before the move that has finished */
			sm->scan = sm->before;
			sm->before = in->scan;
			return decide(sm, out);
		}
	}
	sm->scan = in->scan;
	sm->before = in->scan;
	return decide(sm, out);
}
