/*
 * TURN and ADVANCE as appendix 3: positions reset, relative trapezoidal moves. See
 * oa/motion.h.
 */
#include "oa/motion.h"

#include <stdbool.h>

#include "oa/err.h"

static bool in_range(int32_t v, int32_t lo, int32_t hi)
{
	return v >= lo && v <= hi;
}

void oa_motion_cfg_default(struct oa_motion_cfg *m)
{
	m->turn_counts = 0x290;
	m->turn_right_extra_counts = 0x28;
	m->turn_left_extra_counts = 0;
	m->advance_counts = 0x800;
}

int oa_motion_cfg_check(const struct oa_motion_cfg *m)
{
	if (!in_range(m->turn_counts, 1, OA_MOTION_TURN_COUNTS_MAX) ||
	    !in_range(m->advance_counts, 1, OA_MOTION_ADVANCE_COUNTS_MAX) ||
	    !in_range(m->turn_right_extra_counts, -OA_MOTION_EXTRA_COUNTS_MAX,
		      OA_MOTION_EXTRA_COUNTS_MAX) ||
	    !in_range(m->turn_left_extra_counts, -OA_MOTION_EXTRA_COUNTS_MAX,
		      OA_MOTION_EXTRA_COUNTS_MAX) ||
	    m->turn_counts + m->turn_right_extra_counts < 1 ||
	    m->turn_counts + m->turn_left_extra_counts < 1) {
		return -OA_EINVAL;
	}
	return 0;
}

/* Motor A is the right wheel, B the left; a right turn drives the right wheel back and the
 * left forward. */
int oa_motion_start(struct oa_hctl *hctl, const struct oa_motion_cfg *m, enum oa_avoid_cmd cmd)
{
	int32_t c;

	switch (cmd) {
	case OA_AVOID_CMD_TURN_RIGHT:
		c = m->turn_counts + m->turn_right_extra_counts;
		return oa_hctl_move_trapezoid(hctl, -c, c);
	case OA_AVOID_CMD_TURN_LEFT:
		c = m->turn_counts + m->turn_left_extra_counts;
		return oa_hctl_move_trapezoid(hctl, c, -c);
	case OA_AVOID_CMD_ADVANCE:
		return oa_hctl_move_trapezoid(hctl, m->advance_counts, m->advance_counts);
	default:
		return -OA_EINVAL;
	}
}
