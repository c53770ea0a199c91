/*
 * SAFE's obstacle memory: boxes bounding what the scans saw, and the body against them. See
 * oa/footprint.h.
 */
#include "oa/footprint.h"

#include <stddef.h>

static int16_t clamp_mm(int32_t v)
{
	if (v > OA_FP_COORD_MM_MAX) {
		v = OA_FP_COORD_MM_MAX;
	} else if (v < -OA_FP_COORD_MM_MAX) {
		v = -OA_FP_COORD_MM_MAX;
	}
	return (int16_t)v;
}

void oa_fp_reset(struct oa_fp *fp)
{
	fp->count = 0u;
}

/* Whether a and b come within d of each other. */
static bool near_box(const struct oa_fp_box *a, const struct oa_fp_box *b, int32_t d)
{
	return a->x0_mm - d <= b->x1_mm && b->x0_mm - d <= a->x1_mm && a->y0_mm - d <= b->y1_mm &&
	       b->y0_mm - d <= a->y1_mm;
}

static void grow(struct oa_fp_box *b, int32_t x, int32_t y)
{
	int16_t xs = clamp_mm(x);
	int16_t ys = clamp_mm(y);

	b->x0_mm = xs < b->x0_mm ? xs : b->x0_mm;
	b->x1_mm = xs > b->x1_mm ? xs : b->x1_mm;
	b->y0_mm = ys < b->y0_mm ? ys : b->y0_mm;
	b->y1_mm = ys > b->y1_mm ? ys : b->y1_mm;
}

void oa_fp_observe(struct oa_fp *fp, const struct oa_fp_body *body, const struct oa_pose *pose,
		   uint8_t lcol, uint8_t rcol, int32_t near_mm, int32_t far_mm)
{
	int32_t c = oa_odom_cos_q15(pose->heading_bam);
	int32_t s = oa_odom_sin_q15(pose->heading_bam);
	struct oa_fp_box nb;
	struct oa_fp_box *into;
	uint8_t k;

	into = &nb;
	for (k = 0u; k < 4u; k++) {
		/* the two outer columns at the band's near end and at its far end + depth */
		int32_t d = (k & 2u) ? far_mm + (int32_t)body->depth_mm : near_mm;
		int32_t col = (k & 1u) ? rcol : lcol;
		int32_t px = (int32_t)body->front_mm + d;
		int32_t py = d * (255 - 2 * col) / (2 * OA_FP_FOCAL_PX);
		int32_t x = pose->x_um / 1000 + (px * c - py * s) / OA_ODOM_Q15_ONE;
		int32_t y = pose->y_um / 1000 + (px * s + py * c) / OA_ODOM_Q15_ONE;

		if (k == 0u) {
			nb.x0_mm = nb.x1_mm = clamp_mm(x);
			nb.y0_mm = nb.y1_mm = clamp_mm(y);
		}
		grow(&nb, x, y);
	}
	for (k = 0u; k < fp->count; k++) {
		if (near_box(&fp->box[k], &nb, OA_FP_JOIN_MM)) {
			into = &fp->box[k];
			break;
		}
	}
	if (into == &nb) {
		if (fp->count < OA_FP_MAX) {
			fp->box[fp->count++] = nb;
			return;
		}
		into = &fp->box[OA_FP_MAX - 1u];
	}
	grow(into, nb.x0_mm, nb.y0_mm);
	grow(into, nb.x1_mm, nb.y1_mm);
}

bool oa_fp_clear(const struct oa_fp *fp, const struct oa_fp_body *body, const struct oa_pose *pose)
{
	int32_t c = oa_odom_cos_q15(pose->heading_bam);
	int32_t s = oa_odom_sin_q15(pose->heading_bam);
	int32_t m = (int32_t)body->clearance_mm;
	int32_t hw = (int32_t)body->width_mm / 2;
	int32_t px;
	int32_t py;

	if (m == 0) {
		return true;
	}
	for (px = -(int32_t)body->rear_mm; px <= (int32_t)body->front_mm; px += OA_FP_STEP_MM) {
		for (py = -hw; py <= hw; py += OA_FP_STEP_MM) {
			int32_t x = pose->x_um / 1000 + (px * c - py * s) / OA_ODOM_Q15_ONE;
			int32_t y = pose->y_um / 1000 + (px * s + py * c) / OA_ODOM_Q15_ONE;
			uint8_t k;

			for (k = 0u; k < fp->count; k++) {
				const struct oa_fp_box *b = &fp->box[k];

				if (x >= b->x0_mm - m && x <= b->x1_mm + m && y >= b->y0_mm - m &&
				    y <= b->y1_mm + m) {
					return false;
				}
			}
		}
	}
	return true;
}
