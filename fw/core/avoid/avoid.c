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
 * decide() runs from one state to the next until it has a move to command; every path in it
 * either commands a move, finishes, or goes back to the REPEAT with an obstacle in view (which
 * commands a turn), so it ends within a few iterations.
 */
#include "oa/avoid.h"

#include <stddef.h>

#include "oa/err.h"
#include "oa/lut.h"

#define TURN_STEP_DEG 5

/* Internal position inside a phase: where the next decision resumes. */
enum entry {
	ENTRY_REPEAT,	    /* top of the REPEAT: LeftOrRight then TURNAGV */
	ENTRY_TURN_DONE,    /* a TURNAGV turn has finished: TESTTURN */
	ENTRY_MARGIN,	    /* margin turns */
	ENTRY_ADVANCE_INIT, /* ADVANCEAGV begins */
	ENTRY_ADVANCE_DONE, /* an ADVANCEAGV advance has finished */
	ENTRY_ADVANCE_LOOP, /* ADVANCEAGV's WHILE test */
	ENTRY_RECOVER,	    /* RECOVER's WHILE test */
};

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
	sm->phase = OA_AVOID_PHASE_IDLE;
	return 0;
}

void oa_avoid_start(struct oa_avoid *sm)
{
	oa_nav_reset(&sm->nav);
	sm->phase = OA_AVOID_PHASE_TURN;
	sm->entry = (uint8_t)ENTRY_REPEAT;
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
	sm->phase = OA_AVOID_PHASE_FAILED;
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

static int decide(struct oa_avoid *sm, struct oa_avoid_out *out)
{
	const struct oa_avoid_cfg *cfg = sm->cfg;
	const struct oa_avoid_scan *scan = &sm->scan;
	int guard;

	for (guard = 0; guard < 16; guard++) {
		switch ((enum entry)sm->entry) {
		case ENTRY_REPEAT:
			sm->side = oa_avoid_left_or_right(cfg, scan);
			sm->phase = OA_AVOID_PHASE_TURN;
			if (!scan->detected) {
				/* only reached at the very start with a clear view: TURNAGV
				 * makes its margin turns and ADVANCEAGV goes on from there */
				sm->margin_left = cfg->margin_turns;
				sm->entry = (uint8_t)ENTRY_MARGIN;
				break;
			}
			if (abs16(sm->nav.heading_steps) >= (int16_t)cfg->max_turn_steps) {
				fail(sm, out, OA_AVOID_FAIL_TURN_LIMIT);
				return 0;
			}
			sm->entry = (uint8_t)ENTRY_TURN_DONE;
			turn(sm, out, true);
			return 0;
		case ENTRY_TURN_DONE:
			if (!oa_avoid_test_turn(scan, sm->side)) {
				fail(sm, out, OA_AVOID_FAIL_TURN_BLOCKED);
				return 0;
			}
			if (scan->detected) {
				if (abs16(sm->nav.heading_steps) >= (int16_t)cfg->max_turn_steps) {
					fail(sm, out, OA_AVOID_FAIL_TURN_LIMIT);
					return 0;
				}
				turn(sm, out, true);
				return 0;
			}
			sm->margin_left = cfg->margin_turns;
			sm->entry = (uint8_t)ENTRY_MARGIN;
			break;
		case ENTRY_MARGIN:
			sm->phase = OA_AVOID_PHASE_MARGIN;
			/* margin turns stop at the turn limit rather than fail: the view is clear
			 */
			if (sm->margin_left > 0u &&
			    abs16(sm->nav.heading_steps) < (int16_t)cfg->max_turn_steps) {
				sm->margin_left--;
				turn(sm, out, true);
				return 0;
			}
			sm->passedyet = false;
			sm->entry = (uint8_t)ENTRY_ADVANCE_INIT;
			break;
		case ENTRY_ADVANCE_INIT:
			sm->phase = OA_AVOID_PHASE_ADVANCE;
			sm->canpass = true;
			sm->howmanysofar = 0;
			sm->passedyet = false;
			sm->entry = (uint8_t)ENTRY_ADVANCE_LOOP;
			break;
		case ENTRY_ADVANCE_DONE:
			sm->passedyet = sm->howmanysofar >= cfg->enough_advances;
			if (abs16(sm->nav.deviation_u) > (int16_t)cfg->aisle_limit_u) {
				fail(sm, out, OA_AVOID_FAIL_AISLE_LIMIT);
				return 0;
			}
			sm->entry = (uint8_t)ENTRY_ADVANCE_LOOP;
			break;
		case ENTRY_ADVANCE_LOOP:
			if (!scan->detected && !sm->passedyet) {
				sm->entry = (uint8_t)ENTRY_ADVANCE_DONE;
				set_cmd(sm, out, OA_AVOID_CMD_ADVANCE);
				return 0;
			}
			if (scan->detected && !sm->passedyet &&
			    sm->howmanysofar >= cfg->pass_check_advances &&
			    ((sm->side == OA_SIDE_LEFT && from_left(scan)) ||
			     (sm->side == OA_SIDE_RIGHT && from_right(scan)))) {
				fail(sm, out, OA_AVOID_FAIL_ADVANCE_BLOCKED);
				return 0;
			}
			if (!scan->detected) {
				/* passed: RECOVER */
				sm->phase = OA_AVOID_PHASE_RECOVER;
				sm->recover_turned = false;
				sm->entry = (uint8_t)ENTRY_RECOVER;
				break;
			}
			/* an obstacle from the same side or the centre: start again */
			sm->restarts++;
			sm->entry = (uint8_t)ENTRY_REPEAT;
			break;
		case ENTRY_RECOVER:
			sm->phase = OA_AVOID_PHASE_RECOVER;
			if (scan->detected) {
				/* a new obstacle abandons RECOVER (also right after its turn,
				 * before advancing into what the turn revealed) */
				sm->restarts++;
				sm->entry = (uint8_t)ENTRY_REPEAT;
				break;
			}
			if (sm->recover_turned) {
				sm->recover_turned = false;
				set_cmd(sm, out, OA_AVOID_CMD_ADVANCE);
				return 0;
			}
			if (abs16(sm->nav.deviation_u) < (int16_t)cfg->allowable_u &&
			    sm->nav.heading_steps == 0) {
				sm->phase = OA_AVOID_PHASE_DONE;
				out->cmd = OA_AVOID_CMD_DONE;
				out->fail = OA_AVOID_FAIL_NONE;
				return 0;
			}
			recover_step(sm, out);
			return 0;
		default:
			fail(sm, out, OA_AVOID_FAIL_INTERNAL);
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
	switch (sm->phase) {
	case OA_AVOID_PHASE_IDLE:
		out->cmd = OA_AVOID_CMD_STOP;
		return 0;
	case OA_AVOID_PHASE_DONE:
		out->cmd = OA_AVOID_CMD_DONE;
		return 0;
	case OA_AVOID_PHASE_FAILED:
		out->cmd = OA_AVOID_CMD_FAILED;
		out->fail = sm->fail;
		return 0;
	case OA_AVOID_PHASE_TURN:
	case OA_AVOID_PHASE_MARGIN:
	case OA_AVOID_PHASE_ADVANCE:
	case OA_AVOID_PHASE_RECOVER:
		break;
	default:
		fail(sm, out, OA_AVOID_FAIL_INTERNAL);
		return 0;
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
	}
	sm->scan = in->scan;
	return decide(sm, out);
}
