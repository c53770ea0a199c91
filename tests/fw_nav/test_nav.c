/* Dead reckoning and the generated tables. Golden values are hand computed from the listing
 * (appendix 3) and from 256 * sin(5k degrees). */
#include "oa/err.h"
#include "oa/lut.h"
#include "oa/nav.h"
#include "oa_test.h"

static void nav_reset_zeroes_heading_and_deviation(void)
{
	struct oa_nav nav = {7, -300};

	oa_nav_reset(&nav);
	OA_CHECK_EQ(nav.heading_steps, 0);
	OA_CHECK_EQ(nav.deviation_u, 0);
}

static void nav_turn_left_is_positive_right_is_negative(void)
{
	struct oa_nav nav;

	oa_nav_reset(&nav);
	OA_CHECK_EQ(oa_nav_turn(&nav, true), 0);
	OA_CHECK_EQ(nav.heading_steps, 1);
	OA_CHECK_EQ(oa_nav_turn(&nav, false), 0);
	OA_CHECK_EQ(oa_nav_turn(&nav, false), 0);
	OA_CHECK_EQ(nav.heading_steps, -1);
}

static void nav_turn_beyond_90_degrees_is_refused(void)
{
	struct oa_nav nav = {18, 0};

	OA_CHECK_EQ(oa_nav_turn(&nav, true), -OA_ERANGE);
	OA_CHECK_EQ(nav.heading_steps, 18);
	nav.heading_steps = -18;
	OA_CHECK_EQ(oa_nav_turn(&nav, false), -OA_ERANGE);
	OA_CHECK_EQ(nav.heading_steps, -18);
	OA_CHECK_EQ(oa_nav_turn(&nav, true), 0);
	OA_CHECK_EQ(nav.heading_steps, -17);
}

static void nav_advance_at_zero_heading_keeps_deviation(void)
{
	struct oa_nav nav = {0, 123};

	OA_CHECK_EQ(oa_nav_advance(&nav), 0);
	OA_CHECK_EQ(nav.deviation_u, 123);
}

static void nav_advance_adds_signed_sine_of_heading(void)
{
	/* 256 sin 5 = 22.3, 256 sin 30 = 128, 256 sin 90 = 256 -> 255 (byte). */
	struct oa_nav nav = {1, 0};

	OA_CHECK_EQ(oa_nav_advance(&nav), 0);
	OA_CHECK_EQ(nav.deviation_u, 22);
	nav.heading_steps = -6;
	OA_CHECK_EQ(oa_nav_advance(&nav), 0);
	OA_CHECK_EQ(nav.deviation_u, 22 - 128);
	nav.heading_steps = 18;
	OA_CHECK_EQ(oa_nav_advance(&nav), 0);
	OA_CHECK_EQ(nav.deviation_u, 22 - 128 + 255);
}

static void nav_advance_gain_matches_hand_values(void)
{
	/* round(256 sin(5k)): 20 deg 87.56 -> 88, 45 deg 181.02 -> 181, 85 deg 255.03 -> 255 */
	OA_CHECK_EQ(oa_nav_advance_gain_u(4), 88);
	OA_CHECK_EQ(oa_nav_advance_gain_u(-9), -181);
	OA_CHECK_EQ(oa_nav_advance_gain_u(17), 255);
	OA_CHECK_EQ(oa_nav_advance_gain_u(0), 0);
	OA_CHECK_EQ(oa_nav_advance_gain_u(19), 0);
	OA_CHECK_EQ(oa_nav_advance_gain_u(-19), 0);
}

static void nav_advance_saturates_instead_of_wrapping(void)
{
	struct oa_nav nav = {18, INT16_MAX - 100};

	OA_CHECK_EQ(oa_nav_advance(&nav), -OA_ERANGE);
	OA_CHECK_EQ(nav.deviation_u, INT16_MAX);
	nav.heading_steps = -18;
	nav.deviation_u = INT16_MIN + 254;
	OA_CHECK_EQ(oa_nav_advance(&nav), -OA_ERANGE);
	OA_CHECK_EQ(nav.deviation_u, INT16_MIN);
	/* one LSB inside the range is still exact */
	nav.deviation_u = INT16_MIN + 255;
	OA_CHECK_EQ(oa_nav_advance(&nav), 0);
	OA_CHECK_EQ(nav.deviation_u, INT16_MIN);
}

static void nav_advance_with_corrupt_heading_is_refused(void)
{
	struct oa_nav nav = {40, 5};

	OA_CHECK_EQ(oa_nav_advance(&nav), -OA_EINVAL);
	OA_CHECK_EQ(nav.deviation_u, 5);
}

static void lut_thesis_table_matches_listing_boundaries(void)
{
	const struct oa_lut_recovery *t = &oa_lut_recovery_thesis;

	OA_CHECK_EQ(oa_lut_recovery_steps(t, 0), 0);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 1), 1);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 151), 1);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 152), 2);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 167), 2);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 168), 3);
	/* The listing's 15 degree rows hold nine bytes each: 168..255 are all 15 degrees. */
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 247), 3);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 248), 3);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 255), 3);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 256), 4);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 12 * 256 - 1), 4);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 12 * 256), 8);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 32768), 8);
}

static void lut_hyperbola_table_is_monotonic_and_capped(void)
{
	const struct oa_lut_recovery *t = &oa_lut_recovery_hyperbola;
	uint8_t prev = 0;
	uint32_t u;

	OA_CHECK_EQ(oa_lut_recovery_steps(t, 0), 0);
	OA_CHECK_EQ(oa_lut_recovery_steps(t, 1), 1);
	for (u = 0; u <= 32768u; u += 7u) {
		uint8_t s = oa_lut_recovery_steps(t, (uint16_t)u);
		OA_CHECK(s >= prev);
		OA_CHECK(s <= 8);
		prev = s;
	}
	OA_CHECK_EQ(prev, 8);
}

static void lut_sine_table_has_listing_end_points(void)
{
	OA_CHECK_EQ(OA_LUT_SIN_N, 19);
	OA_CHECK_EQ(oa_lut_sin_x256[0], 0);
	OA_CHECK_EQ(oa_lut_sin_x256[1], 22);
	OA_CHECK_EQ(oa_lut_sin_x256[6], 128);
	OA_CHECK_EQ(oa_lut_sin_x256[18], 255);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"nav_reset_zeroes_heading_and_deviation", nav_reset_zeroes_heading_and_deviation},
	    {"nav_turn_left_is_positive_right_is_negative",
	     nav_turn_left_is_positive_right_is_negative},
	    {"nav_turn_beyond_90_degrees_is_refused", nav_turn_beyond_90_degrees_is_refused},
	    {"nav_advance_at_zero_heading_keeps_deviation",
	     nav_advance_at_zero_heading_keeps_deviation},
	    {"nav_advance_adds_signed_sine_of_heading", nav_advance_adds_signed_sine_of_heading},
	    {"nav_advance_gain_matches_hand_values", nav_advance_gain_matches_hand_values},
	    {"nav_advance_saturates_instead_of_wrapping",
	     nav_advance_saturates_instead_of_wrapping},
	    {"nav_advance_with_corrupt_heading_is_refused",
	     nav_advance_with_corrupt_heading_is_refused},
	    {"lut_thesis_table_matches_listing_boundaries",
	     lut_thesis_table_matches_listing_boundaries},
	    {"lut_hyperbola_table_is_monotonic_and_capped",
	     lut_hyperbola_table_is_monotonic_and_capped},
	    {"lut_sine_table_has_listing_end_points", lut_sine_table_has_listing_end_points},
	};
	return oa_test_run("nav", cases, OA_TEST_COUNT(cases));
}
