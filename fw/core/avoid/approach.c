/*
 * SAFE's final approach and bounded wire search, run by the supervisor after the avoidance
 * machine's DONE. See oa/approach.h for the sequence.
 */
#include "oa/approach.h"

#include <stddef.h>

#include "oa/err.h"

enum state {
	ST_SETTLE = 0, /* waiting settle_us after the last move */
	ST_SAMPLE,     /* taking the round's samples */
	ST_MOVING,     /* a move of the plan is running */
	ST_DONE,       /* the wire is detected and nulled */
	ST_FAILED,     /* the search ended without the wire */
};

/* 65536 / (2 pi) * 1000: binary-angle units per radian, times 1000, rounded. */
#define BAM_X1000_PER_RAD 10430378LL

static int32_t abs32(int32_t v)
{
	return v < 0 ? -v : v;
}

static int32_t deg_to_bam(uint32_t deg)
{
	return (int32_t)((deg * 65536u + 180u) / 360u);
}

void oa_approach_cfg_default(struct oa_approach_cfg *cfg)
{
	cfg->pickup_ahead_mm = 300u;
	cfg->samples = 16u;
	cfg->tolerance_mm = 2u;
	cfg->angle_deg = 15u;
	cfg->max_moves = 6u;
	cfg->search_step_mm = 150u;
	cfg->search_legs = 6u;
	cfg->search_angle_deg = 45u;
	cfg->search_clearance_mm = 100u;
	cfg->body_pivot_end_mm = 500u;
	cfg->body_width_mm = 500u;
	cfg->heading_tol_bam = 18u;
	cfg->settle_us = 100000u;
	cfg->sample_us = 20000u;
	cfg->calib_mm = 300u;
}

int oa_approach_cfg_check(const struct oa_approach_cfg *cfg)
{
	if (cfg == NULL || cfg->pickup_ahead_mm > OA_APPROACH_PICKUP_MM_MAX || cfg->samples < 1u ||
	    cfg->samples > OA_APPROACH_SAMPLES_MAX || cfg->tolerance_mm < 1u ||
	    cfg->tolerance_mm > OA_APPROACH_TOLERANCE_MM_MAX || cfg->angle_deg < 1u ||
	    cfg->angle_deg > OA_APPROACH_ANGLE_DEG_MAX || cfg->max_moves < 1u ||
	    cfg->max_moves > OA_APPROACH_MOVES_MAX || cfg->search_step_mm < 10u ||
	    cfg->search_step_mm > OA_APPROACH_SEARCH_STEP_MM_MAX ||
	    cfg->search_legs > OA_APPROACH_SEARCH_LEGS_MAX || cfg->search_angle_deg < 1u ||
	    cfg->search_angle_deg > OA_APPROACH_ANGLE_DEG_MAX ||
	    cfg->search_clearance_mm > OA_APPROACH_BODY_MM_MAX ||
	    cfg->body_pivot_end_mm > OA_APPROACH_BODY_MM_MAX ||
	    cfg->body_width_mm > OA_APPROACH_BODY_MM_MAX ||
	    cfg->heading_tol_bam > OA_APPROACH_HEADING_TOL_MAX ||
	    cfg->settle_us > OA_APPROACH_SETTLE_US_MAX ||
	    cfg->sample_us > OA_APPROACH_SAMPLE_US_MAX ||
	    cfg->calib_mm > OA_APPROACH_CALIB_MM_MAX) {
		return -OA_EINVAL;
	}
	return 0;
}

int32_t oa_approach_axle_offset_um(const struct oa_approach_cfg *cfg, int32_t pickup_um,
				   int32_t heading_bam)
{
	return pickup_um - (int32_t)oa_odom_div_round((int64_t)cfg->pickup_ahead_mm * 1000 *
							  oa_odom_sin_q15(heading_bam),
						      (uint32_t)OA_ODOM_Q15_ONE);
}

int32_t oa_approach_search_margin_um(const struct oa_approach_cfg *cfg, uint32_t angle_deg)
{
	int32_t a = deg_to_bam(angle_deg);
	int32_t hw = (int32_t)cfg->body_width_mm * 500;
	int32_t reach = (int32_t)(((int64_t)cfg->body_pivot_end_mm * 1000 * oa_odom_sin_q15(a) +
				   (int64_t)hw * oa_odom_cos_q15(a)) /
				  OA_ODOM_Q15_ONE);

	return (reach > hw ? reach - hw : 0) + (int32_t)cfg->search_clearance_mm * 1000;
}

void oa_approach_start(struct oa_approach *ap, const struct oa_approach_cfg *cfg,
		       const struct oa_odom_cfg *odom, int32_t left_limit_um,
		       int32_t right_limit_um, uint32_t now_us)
{
	ap->cfg = cfg;
	ap->odom = odom;
	ap->state = (uint8_t)ST_SETTLE;
	ap->plan_len = 0u;
	ap->plan_next = 0u;
	ap->nsamples = 0u;
	ap->all_detected = true;
	ap->sum_mm = 0;
	ap->moves = 0u;
	ap->legs = 0u;
	ap->since_us = now_us;
	ap->sample_at_us = now_us;
	ap->left_limit_um = left_limit_um < 0 ? 0 : left_limit_um;
	ap->right_limit_um = right_limit_um > 0 ? 0 : right_limit_um;
	ap->last_y_um = 0;
	ap->fail = OA_APPROACH_FAIL_NONE;
	ap->calibrating = false;
	ap->piece_left = false;
	ap->bias_valid = false;
	ap->heading_bias_bam = 0;
	ap->cal_mean_um = 0;
	ap->cal_heading_bam = 0;
}

/* Plan a lateral shift by dy_um: turn to (true) heading sign(dy) * angle, advance
 * |dy| / sin(angle), turn back to (true) heading 0 (+ heading is anticlockwise, towards + y).
 * Headings are planned in the odometry's terms: true heading - heading_bias_bam. */
static void plan_shift(struct oa_approach *ap, int32_t dy_um, uint32_t angle_deg)
{
	int32_t a = deg_to_bam(angle_deg);
	int64_t s = oa_odom_div_round((int64_t)abs32(dy_um) * OA_ODOM_Q15_ONE,
				      (uint32_t)oa_odom_sin_q15(a));

	ap->plan_heading_bam[0] = (dy_um >= 0 ? a : -a) - ap->heading_bias_bam;
	ap->plan_advance_um[0] = 0;
	ap->plan_heading_bam[1] = 0;
	ap->plan_advance_um[1] = (int32_t)s;
	ap->plan_heading_bam[2] = -ap->heading_bias_bam;
	ap->plan_advance_um[2] = 0;
	ap->plan_len = 3u;
	ap->plan_next = 0u;
}

static void plan_turn_to_zero(struct oa_approach *ap)
{
	ap->plan_heading_bam[0] = -ap->heading_bias_bam;
	ap->plan_advance_um[0] = 0;
	ap->plan_len = 1u;
	ap->plan_next = 0u;
}

/* The heading calibration: a straight advance between two rounds of samples. */
static void plan_calibration(struct oa_approach *ap, int32_t mean_um, int32_t heading_bam)
{
	ap->plan_heading_bam[0] = 0;
	ap->plan_advance_um[0] = (int32_t)ap->cfg->calib_mm * 1000;
	ap->plan_len = 1u;
	ap->plan_next = 0u;
	ap->calibrating = true;
	ap->cal_mean_um = mean_um;
	ap->cal_heading_bam = heading_bam;
}

static void settle(struct oa_approach *ap, uint32_t now_us)
{
	ap->state = (uint8_t)ST_SETTLE;
	ap->since_us = now_us;
}

/* Command the plan's next move that moves a wheel at all; settle when none is left. */
static void issue_next(struct oa_approach *ap, const struct oa_approach_in *in,
		       struct oa_approach_out *out)
{
	while (ap->plan_next < ap->plan_len) {
		uint8_t i = ap->plan_next;
		int32_t c;

		if (ap->plan_advance_um[i] != 0) {
			/* long advances in pieces, each well within the move timeout */
			int32_t piece = ap->plan_advance_um[i];

			if (piece > OA_APPROACH_ADVANCE_PIECE_UM) {
				piece = OA_APPROACH_ADVANCE_PIECE_UM;
			} else if (piece < -OA_APPROACH_ADVANCE_PIECE_UM) {
				piece = -OA_APPROACH_ADVANCE_PIECE_UM;
			}
			ap->plan_advance_um[i] -= piece;
			ap->piece_left = ap->plan_advance_um[i] != 0;
			c = oa_odom_advance_counts(ap->odom, piece);
			out->right_counts = c;
			out->left_counts = c;
		} else {
			ap->piece_left = false;
			int32_t dh = ap->plan_heading_bam[i] - in->pose.heading_bam;

			if (dh > 32768) {
				dh = 32768;
			} else if (dh < -32768) {
				dh = -32768;
			}
			c = oa_odom_turn_counts(ap->odom, dh);
			out->right_counts = c;
			out->left_counts = -c;
		}
		if (c != 0) {
			ap->state = (uint8_t)ST_MOVING;
			out->cmd = OA_APPROACH_CMD_MOVE;
			return;
		}
		ap->plan_next++;
	}
	settle(ap, in->now_us);
}

/* Whether y keeps the margin m inside both limits. */
static bool inside(const struct oa_approach *ap, int32_t y_um, int32_t m_um)
{
	return y_um + m_um <= ap->left_limit_um && y_um - m_um >= ap->right_limit_um;
}

/* The round's samples are in: finish, correct, search or fail. */
static void decide(struct oa_approach *ap, const struct oa_approach_in *in,
		   struct oa_approach_out *out)
{
	const struct oa_approach_cfg *cfg = ap->cfg;

	if (ap->all_detected) {
		int32_t n = (int32_t)ap->nsamples;
		int32_t mean_um = (ap->sum_mm * 1000 + (ap->sum_mm >= 0 ? n / 2 : -n / 2)) / n;
		int32_t heading;
		int32_t y;
		bool lateral_ok;
		bool heading_ok;

		if (ap->calibrating) {
			/* the offset changed by calib * sin(true heading) over the straight
			 * advance: true heading (small angle) = change / calib radians */
			int64_t d = (int64_t)mean_um - (int64_t)ap->cal_mean_um;

			ap->calibrating = false;
			ap->heading_bias_bam =
			    (int32_t)oa_odom_div_round(d * BAM_X1000_PER_RAD,
						       (uint32_t)cfg->calib_mm * 1000000u) -
			    ap->cal_heading_bam;
			ap->bias_valid = true;
		}
		heading = in->pose.heading_bam + ap->heading_bias_bam;
		y = oa_approach_axle_offset_um(cfg, mean_um, heading);
		lateral_ok = abs32(y) <= (int32_t)cfg->tolerance_mm * 1000;
		heading_ok = abs32(heading) <= (int32_t)cfg->heading_tol_bam;
		ap->last_y_um = y;
		if ((lateral_ok && heading_ok && (ap->bias_valid || cfg->calib_mm == 0u)) ||
		    ap->moves >= cfg->max_moves) {
			ap->state = (uint8_t)ST_DONE;
			out->cmd = OA_APPROACH_CMD_DONE;
			return;
		}
		ap->moves++;
		if (!ap->bias_valid && cfg->calib_mm > 0u &&
		    abs32(mean_um) <= OA_APPROACH_CALIB_OFFSET_MM * 1000) {
			plan_calibration(ap, mean_um, in->pose.heading_bam);
		} else if (lateral_ok) {
			plan_turn_to_zero(ap);
		} else {
			plan_shift(ap, -y, cfg->angle_deg);
		}
	} else {
		/* the next of +s, -s, +2s, -2s, ... about where dead reckoning puts the wire */
		int32_t k = (int32_t)ap->legs + 1;
		int32_t target = ((k + 1) / 2) * (int32_t)cfg->search_step_mm * 1000;
		int32_t m;
		uint32_t angle = cfg->search_angle_deg;

		if ((k & 1) == 0) {
			target = -target;
		}
		/* the steepest leg (search_angle_deg, 5 degrees less each time) at which the body
		 * keeps the clearance inside both edges where it turns now and at the target;
		 * at the least angle the target is clipped to fit */
		for (;;) {
			m = oa_approach_search_margin_um(cfg, angle);
			if ((inside(ap, in->pose.y_um, m) && inside(ap, target, m)) ||
			    angle <= OA_APPROACH_SEARCH_MIN_DEG) {
				break;
			}
			angle -= 5u;
		}
		if (ap->legs >= cfg->search_legs || !inside(ap, in->pose.y_um, m)) {
			/* the legs are used up, or no leg fits where the vehicle is */
			ap->state = (uint8_t)ST_FAILED;
			ap->fail = OA_APPROACH_FAIL_WIRE_NOT_FOUND;
			out->cmd = OA_APPROACH_CMD_FAILED;
			out->fail = ap->fail;
			return;
		}
		ap->legs++;
		if (target > ap->left_limit_um - m) {
			target = ap->left_limit_um - m - OA_APPROACH_CLIP_SLACK_UM;
		}
		if (target < ap->right_limit_um + m) {
			target = ap->right_limit_um + m + OA_APPROACH_CLIP_SLACK_UM;
		}
		plan_shift(ap, target - in->pose.y_um, angle);
	}
	issue_next(ap, in, out);
}

int oa_approach_step(struct oa_approach *ap, const struct oa_approach_in *in,
		     struct oa_approach_out *out)
{
	if (ap == NULL || in == NULL || out == NULL) {
		return -OA_EINVAL;
	}
	out->cmd = OA_APPROACH_CMD_WAIT;
	out->right_counts = 0;
	out->left_counts = 0;
	out->fail = OA_APPROACH_FAIL_NONE;
	switch ((enum state)ap->state) {
	case ST_MOVING:
		if (in->move_done) {
			if (!ap->piece_left) {
				ap->plan_next++;
			}
			issue_next(ap, in, out);
		}
		return 0;
	case ST_SETTLE:
		if ((uint32_t)(in->now_us - ap->since_us) >= ap->cfg->settle_us) {
			ap->state = (uint8_t)ST_SAMPLE;
			ap->nsamples = 0u;
			ap->sum_mm = 0;
			ap->all_detected = true;
		}
		return 0;
	case ST_SAMPLE:
		if (ap->nsamples > 0u &&
		    (uint32_t)(in->now_us - ap->sample_at_us) < ap->cfg->sample_us) {
			return 0;
		}
		ap->sample_at_us = in->now_us;
		if (!in->reading.detected || in->reading.offset_mm > OA_APPROACH_OFFSET_MM_MAX ||
		    in->reading.offset_mm < -OA_APPROACH_OFFSET_MM_MAX) {
			ap->all_detected = false;
		} else {
			ap->sum_mm += in->reading.offset_mm;
		}
		ap->nsamples++;
		if (ap->nsamples >= ap->cfg->samples) {
			decide(ap, in, out);
		}
		return 0;
	case ST_DONE:
		out->cmd = OA_APPROACH_CMD_DONE;
		return 0;
	case ST_FAILED:
		out->cmd = OA_APPROACH_CMD_FAILED;
		out->fail = ap->fail;
		return 0;
	default:
		ap->state = (uint8_t)ST_FAILED;
		ap->fail = OA_APPROACH_FAIL_INTERNAL;
		out->cmd = OA_APPROACH_CMD_FAILED;
		out->fail = ap->fail;
		return 0;
	}
}

const char *oa_approach_fail_name(enum oa_approach_fail fail)
{
	switch (fail) {
	case OA_APPROACH_FAIL_NONE:
		return "none";
	case OA_APPROACH_FAIL_WIRE_NOT_FOUND:
		return "wire_not_found";
	case OA_APPROACH_FAIL_INTERNAL:
		return "internal";
	default:
		return "unknown";
	}
}
