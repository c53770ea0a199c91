/*
 * Odometry from the wheels' actual counts. See oa/odom.h for the frame, units and scales.
 */
#include "oa/odom.h"

#include <stddef.h>

#include "oa/err.h"

/* 65536 * 1e6 / (2 pi): binary-angle units per radian, times 1e6 (um per m), rounded. */
#define BAM_X1E6_PER_RAD 10430378350LL

/* Micrometres per u, times 256: 1 u = 50 mm / 256, so 256 u = 50000 um. */
#define UM_PER_256U 50000LL

/* round(32768 sin(k * 90 / 64 degrees)), k = 0..64: one quarter turn in 64 intervals of 256
 * binary-angle units (generated in double precision; tests/fw_nav checks every entry). */
/* clang-format off */
static const uint16_t sin_q15[65] = {
	0, 804, 1608, 2411, 3212, 4011, 4808, 5602,
	6393, 7180, 7962, 8740, 9512, 10279, 11039, 11793,
	12540, 13279, 14010, 14733, 15447, 16151, 16846, 17531,
	18205, 18868, 19520, 20160, 20788, 21403, 22006, 22595,
	23170, 23732, 24279, 24812, 25330, 25833, 26320, 26791,
	27246, 27684, 28106, 28511, 28899, 29269, 29622, 29957,
	30274, 30572, 30853, 31114, 31357, 31581, 31786, 31972,
	32138, 32286, 32413, 32522, 32610, 32679, 32729, 32758,
	32768,
};
/* clang-format on */

/* n / d, restoring division one bit at a time: no 64-bit divide from the compiler's
 * library (its __aeabi_ldivmod costs 860 bytes of flash on the Cortex-M4). d > 0. */
static uint64_t udiv64(uint64_t n, uint32_t d)
{
	uint64_t q = 0u;
	uint64_t r = 0u;
	int i;

	for (i = 0; i < 64; i++) {
		r = (r << 1) | (n >> 63);
		n <<= 1;
		q <<= 1;
		if (r >= d) {
			r -= d;
			q |= 1u;
		}
	}
	return q;
}

int64_t oa_odom_div_round(int64_t n, uint32_t d)
{
	uint64_t m = n >= 0 ? (uint64_t)n : (uint64_t)0u - (uint64_t)n;
	uint64_t q = udiv64(m + d / 2u, d);

	return n >= 0 ? (int64_t)q : -(int64_t)q;
}

static int64_t div_round(int64_t n, uint32_t d)
{
	return oa_odom_div_round(n, d);
}

static int32_t sat32(int64_t v, int *rc)
{
	if (v > INT32_MAX) {
		*rc = -OA_ERANGE;
		return INT32_MAX;
	}
	if (v < INT32_MIN) {
		*rc = -OA_ERANGE;
		return INT32_MIN;
	}
	return (int32_t)v;
}

void oa_odom_cfg_default(struct oa_odom_cfg *cfg)
{
	cfg->counts_per_m = 40960;
	cfg->track_um = 367000;
}

int oa_odom_cfg_check(const struct oa_odom_cfg *cfg)
{
	if (cfg == NULL || cfg->counts_per_m < OA_ODOM_COUNTS_PER_M_MIN ||
	    cfg->counts_per_m > OA_ODOM_COUNTS_PER_M_MAX || cfg->track_um < OA_ODOM_TRACK_UM_MIN ||
	    cfg->track_um > OA_ODOM_TRACK_UM_MAX) {
		return -OA_EINVAL;
	}
	return 0;
}

void oa_odom_reset(struct oa_pose *pose)
{
	pose->x_um = 0;
	pose->y_um = 0;
	pose->heading_bam = 0;
}

int32_t oa_odom_sin_q15(int32_t bam)
{
	uint32_t a = (uint32_t)bam & 0xFFFFu; /* modulo one turn */
	uint32_t quadrant = a >> 14;
	uint32_t r = a & 0x3FFFu;
	uint32_t idx;
	uint32_t frac;
	int32_t v;

	if (quadrant == 1u || quadrant == 3u) {
		r = 16384u - r; /* 1..16384: the mirror of the first quadrant */
	}
	idx = r >> 8;
	frac = r & 0xFFu;
	v = (int32_t)sin_q15[idx];
	if (idx < 64u) {
		v += (((int32_t)sin_q15[idx + 1u] - v) * (int32_t)frac + 128) >> 8;
	}
	return quadrant >= 2u ? -v : v;
}

int32_t oa_odom_cos_q15(int32_t bam)
{
	return oa_odom_sin_q15((int32_t)((uint32_t)bam + 16384u));
}

int oa_odom_update(struct oa_pose *pose, const struct oa_odom_cfg *cfg, int32_t right_counts,
		   int32_t left_counts)
{
	int64_t sum = (int64_t)right_counts + (int64_t)left_counts;
	int64_t diff = (int64_t)right_counts - (int64_t)left_counts;
	int64_t dist_um;
	int64_t dheading;
	int32_t mid;
	int rc = 0;

	if (right_counts > OA_ODOM_COUNTS_MAX || right_counts < -OA_ODOM_COUNTS_MAX ||
	    left_counts > OA_ODOM_COUNTS_MAX || left_counts < -OA_ODOM_COUNTS_MAX) {
		return -OA_EINVAL;
	}
	dist_um = div_round(sum * 500000LL, (uint32_t)cfg->counts_per_m);
	/* / (counts_per_m * track_um) in two steps: within one unit of the rounded quotient */
	dheading = div_round(div_round(diff * BAM_X1E6_PER_RAD, (uint32_t)cfg->counts_per_m),
			     (uint32_t)cfg->track_um);
	mid = (int32_t)((int64_t)pose->heading_bam + div_round(dheading, 2));
	pose->x_um = sat32((int64_t)pose->x_um +
			       div_round(dist_um * (int64_t)oa_odom_cos_q15(mid), OA_ODOM_Q15_ONE),
			   &rc);
	pose->y_um = sat32((int64_t)pose->y_um +
			       div_round(dist_um * (int64_t)oa_odom_sin_q15(mid), OA_ODOM_Q15_ONE),
			   &rc);
	pose->heading_bam = (int32_t)((int64_t)pose->heading_bam + dheading);
	return rc;
}

int16_t oa_odom_y_u(const struct oa_pose *pose)
{
	int64_t u = div_round((int64_t)pose->y_um * 256LL, (uint32_t)UM_PER_256U);

	if (u > INT16_MAX) {
		return INT16_MAX;
	}
	if (u < INT16_MIN) {
		return INT16_MIN;
	}
	return (int16_t)u;
}

int32_t oa_odom_turn_counts(const struct oa_odom_cfg *cfg, int32_t dheading_bam)
{
	/* dheading * 2 pi / 65536 * track / 2 * counts_per_m / 1e6
	 * = dheading * track * pi * counts_per_m / (1e6 * 65536), pi as 355 / 113 (8.5e-8) */
	int64_t t = div_round((int64_t)dheading_bam * (int64_t)cfg->track_um * 355, 113u);

	return (int32_t)div_round(div_round(t * (int64_t)cfg->counts_per_m, 1000000u), 65536u);
}

int32_t oa_odom_advance_counts(const struct oa_odom_cfg *cfg, int32_t dist_um)
{
	return (int32_t)div_round((int64_t)dist_um * (int64_t)cfg->counts_per_m, 1000000u);
}
