#include "oa/nav.h"

#include "oa/err.h"
#include "oa/lut.h"

void oa_nav_reset(struct oa_nav *nav)
{
	nav->heading_steps = 0;
	nav->deviation_u = 0;
}

int oa_nav_turn(struct oa_nav *nav, bool anticlockwise)
{
	int32_t next = (int32_t)nav->heading_steps + (anticlockwise ? 1 : -1);

	if (next > OA_NAV_MAX_HEADING_STEPS || next < -OA_NAV_MAX_HEADING_STEPS) {
		return -OA_ERANGE;
	}
	nav->heading_steps = (int16_t)next;
	return 0;
}

int16_t oa_nav_advance_gain_u(int16_t heading_steps)
{
	if (heading_steps > OA_NAV_MAX_HEADING_STEPS || heading_steps < -OA_NAV_MAX_HEADING_STEPS) {
		return 0;
	}
	if (heading_steps < 0) {
		return (int16_t) - (int16_t)oa_lut_sin_x256[-heading_steps];
	}
	return (int16_t)oa_lut_sin_x256[heading_steps];
}

int oa_nav_advance(struct oa_nav *nav)
{
	int32_t sum;

	if (nav->heading_steps > OA_NAV_MAX_HEADING_STEPS ||
	    nav->heading_steps < -OA_NAV_MAX_HEADING_STEPS) {
		return -OA_EINVAL;
	}
	sum = (int32_t)nav->deviation_u + (int32_t)oa_nav_advance_gain_u(nav->heading_steps);
	if (sum > INT16_MAX) {
		nav->deviation_u = INT16_MAX;
		return -OA_ERANGE;
	}
	if (sum < INT16_MIN) {
		nav->deviation_u = INT16_MIN;
		return -OA_ERANGE;
	}
	nav->deviation_u = (int16_t)sum;
	return 0;
}
