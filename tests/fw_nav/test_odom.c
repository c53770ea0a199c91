/* Odometry from wheel counts (oa/odom.h). Golden values are computed by hand (in double
 * precision, shown in the comments) from the geometry: 40960 counts per metre, track 367 mm,
 * 65536 binary-angle units per turn; tolerances cover the documented rounding. */
#include <stddef.h>

#include "oa/err.h"
#include "oa/odom.h"
#include "oa_test.h"

#define CHECK_NEAR(a, b, tol)                                                                      \
	OA_CHECK((long long)(a) - (long long)(b) <= (long long)(tol) &&                            \
		 (long long)(b) - (long long)(a) <= (long long)(tol))

static struct oa_odom_cfg geometry(void)
{
	struct oa_odom_cfg c;

	oa_odom_cfg_default(&c);
	return c;
}

static void odom_sine_matches_hand_values(void)
{
	/* 32768 sin(a): 0, 45 deg 23170.5, 90 deg 32768, 29.998 deg (5461) 16383.5 */
	OA_CHECK_EQ(oa_odom_sin_q15(0), 0);
	CHECK_NEAR(oa_odom_sin_q15(8192), 23170, 1);
	OA_CHECK_EQ(oa_odom_sin_q15(16384), 32768);
	CHECK_NEAR(oa_odom_sin_q15(5461), 16383, 3);
	OA_CHECK_EQ(oa_odom_sin_q15(32768), 0);
	OA_CHECK_EQ(oa_odom_sin_q15(49152), -32768);
	OA_CHECK_EQ(oa_odom_sin_q15(-16384), -32768);
	CHECK_NEAR(oa_odom_sin_q15(-8192), -23170, 1);
	/* 5 degrees (910 bam = 4.9988 deg): 2855.3; 175 degrees mirrors it */
	CHECK_NEAR(oa_odom_sin_q15(910), 2855, 3);
	CHECK_NEAR(oa_odom_sin_q15(32768 - 910), 2855, 3);
	OA_CHECK_EQ(oa_odom_cos_q15(0), 32768);
	CHECK_NEAR(oa_odom_cos_q15(10923), 16384, 3); /* 60.0018 deg: 16383.0 */
	OA_CHECK_EQ(oa_odom_cos_q15(65536), 32768);   /* whole turns wrap */
}

static void odom_turn_of_656_counts_is_5_degrees(void)
{
	struct oa_odom_cfg c = geometry();
	struct oa_pose p;

	/* right +656, left -656: 2 * 16.016 mm / 367 mm = 0.087279 rad = 910.35 bam */
	oa_odom_reset(&p);
	OA_CHECK_EQ(oa_odom_update(&p, &c, 656, -656), 0);
	OA_CHECK_EQ(p.heading_bam, 910);
	OA_CHECK_EQ(p.x_um, 0);
	OA_CHECK_EQ(p.y_um, 0);
	/* the right turn is the mirror */
	OA_CHECK_EQ(oa_odom_update(&p, &c, -656, 656), 0);
	OA_CHECK_EQ(p.heading_bam, 0);
}

static void odom_advance_at_5_degrees_matches_the_sine(void)
{
	struct oa_odom_cfg c = geometry();
	struct oa_pose p;

	oa_odom_reset(&p);
	OA_CHECK_EQ(oa_odom_update(&p, &c, 2048, 2048), 0);
	OA_CHECK_EQ(p.x_um, 50000);
	OA_CHECK_EQ(p.y_um, 0);
	p.heading_bam = 910; /* 4.9988 deg: 50 mm * sin = 4356.7 um, cos: 49809.8 um */
	OA_CHECK_EQ(oa_odom_update(&p, &c, 2048, 2048), 0);
	CHECK_NEAR(p.y_um, 4357, 6);
	CHECK_NEAR(p.x_um, 50000 + 49810, 6);
	/* 4356.7 um = 22.31 u: the thesis table's 22 for one advance at 5 degrees */
	OA_CHECK_EQ(oa_odom_y_u(&p), 22);
	p.heading_bam = -910;
	OA_CHECK_EQ(oa_odom_update(&p, &c, 2048, 2048), 0);
	CHECK_NEAR(p.y_um, 0, 6);
}

static void odom_unequal_wheels_turn_the_heading(void)
{
	struct oa_odom_cfg c = geometry();
	struct oa_pose p;

	/* right 20 counts more: 0.48828 mm / 367 mm = 1.33046e-3 rad = 13.88 bam; distance
	 * (2068 + 2048) / 2 counts = 50.244 mm, at mid heading 6.94 bam: y = 33.4 um */
	oa_odom_reset(&p);
	OA_CHECK_EQ(oa_odom_update(&p, &c, 2068, 2048), 0);
	OA_CHECK_EQ(p.heading_bam, 14);
	CHECK_NEAR(p.x_um, 50244, 1);
	CHECK_NEAR(p.y_um, 33, 2);
}

static void odom_y_in_u_rounds_and_saturates(void)
{
	struct oa_pose p = {0, 50000, 0};

	OA_CHECK_EQ(oa_odom_y_u(&p), 256);
	p.y_um = -25000;
	OA_CHECK_EQ(oa_odom_y_u(&p), -128);
	p.y_um = 100; /* 0.512 u */
	OA_CHECK_EQ(oa_odom_y_u(&p), 1);
	p.y_um = 10000000; /* 10 m = 51200 u */
	OA_CHECK_EQ(oa_odom_y_u(&p), 32767);
	p.y_um = -10000000;
	OA_CHECK_EQ(oa_odom_y_u(&p), -32768);
}

static void odom_turn_and_advance_counts_invert_the_update(void)
{
	struct oa_odom_cfg c = geometry();

	/* 910 bam * 2 pi / 65536 * 183.5 mm * 40.96 counts/mm = 655.75 */
	OA_CHECK_EQ(oa_odom_turn_counts(&c, 910), 656);
	OA_CHECK_EQ(oa_odom_turn_counts(&c, -910), -656);
	/* 90 degrees: pi / 2 * 183.5 * 40.96 = 11806.4 */
	OA_CHECK_EQ(oa_odom_turn_counts(&c, 16384), 11806);
	OA_CHECK_EQ(oa_odom_advance_counts(&c, 50000), 2048);
	OA_CHECK_EQ(oa_odom_advance_counts(&c, -1000), -41); /* 40.96 */
}

static void odom_refuses_counts_beyond_24_bits_and_saturates(void)
{
	struct oa_odom_cfg c = geometry();
	struct oa_pose p = {0, INT32_MAX - 10, 4096};

	OA_CHECK_EQ(oa_odom_update(&p, &c, 8388608L, 0), -OA_EINVAL);
	OA_CHECK_EQ(p.y_um, INT32_MAX - 10);
	OA_CHECK_EQ(oa_odom_update(&p, &c, 2048, 2048), -OA_ERANGE);
	OA_CHECK_EQ(p.y_um, INT32_MAX);
}

static void odom_cfg_ranges(void)
{
	struct oa_odom_cfg c = geometry();

	OA_CHECK_EQ(oa_odom_cfg_check(&c), 0);
	c.counts_per_m = OA_ODOM_COUNTS_PER_M_MIN - 1;
	OA_CHECK_EQ(oa_odom_cfg_check(&c), -OA_EINVAL);
	c = geometry();
	c.track_um = OA_ODOM_TRACK_UM_MAX + 1;
	OA_CHECK_EQ(oa_odom_cfg_check(&c), -OA_EINVAL);
	OA_CHECK_EQ(oa_odom_cfg_check(NULL), -OA_EINVAL);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"odom_sine_matches_hand_values", odom_sine_matches_hand_values},
	    {"odom_turn_of_656_counts_is_5_degrees", odom_turn_of_656_counts_is_5_degrees},
	    {"odom_advance_at_5_degrees_matches_the_sine",
	     odom_advance_at_5_degrees_matches_the_sine},
	    {"odom_unequal_wheels_turn_the_heading", odom_unequal_wheels_turn_the_heading},
	    {"odom_y_in_u_rounds_and_saturates", odom_y_in_u_rounds_and_saturates},
	    {"odom_turn_and_advance_counts_invert_the_update",
	     odom_turn_and_advance_counts_invert_the_update},
	    {"odom_refuses_counts_beyond_24_bits_and_saturates",
	     odom_refuses_counts_beyond_24_bits_and_saturates},
	    {"odom_cfg_ranges", odom_cfg_ranges},
	};
	return oa_test_run("odom", cases, OA_TEST_COUNT(cases));
}
