/* Stages 1-3 of the vision pipeline: letterbox average, low-pass, turning points. */
#include "oa/err.h"
#include "oa/vision.h"
#include "oa_test.h"

#define W OA_VISION_WIDTH

static uint8_t lines[256u * W]; /* up to 256 lines: the rows_log2 = 8 edge */
static uint8_t avg[W], y[W], tp[W];

static void fill(uint8_t *p, uint32_t n, uint8_t v)
{
	memset(p, v, n);
}

static void vision_average_all_zero_and_all_255_do_not_overflow(void)
{
	uint32_t c;

	fill(lines, 8u * W, 0u);
	OA_CHECK_EQ(oa_vision_average(lines, 3u, avg), 0);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(avg[c], 0);
	}
	fill(lines, 8u * W, 255u);
	OA_CHECK_EQ(oa_vision_average(lines, 3u, avg), 0);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(avg[c], 255);
	}
	/* 256 lines of 255: sum 65280, >> 8 = 255. */
	fill(lines, 256u * W, 255u);
	OA_CHECK_EQ(oa_vision_average(lines, 8u, avg), 0);
	OA_CHECK_EQ(avg[0], 255);
	OA_CHECK_EQ(avg[255], 255);
}

static void vision_average_truncates_the_mean_of_8_rows(void)
{
	uint32_t r;

	fill(lines, 8u * W, 0u);
	/* column 0: rows 0..7 = 0,10,...,70 -> 280 >> 3 = 35 */
	/* column 1: seven 1s and one 0 -> 7 >> 3 = 0 (truncated, not rounded) */
	/* column 2: 255 in row 7 only -> 255 >> 3 = 31 */
	for (r = 0; r < 8u; r++) {
		lines[r * W + 0u] = (uint8_t)(r * 10u);
		lines[r * W + 1u] = r < 7u ? 1u : 0u;
	}
	lines[7u * W + 2u] = 255u;
	OA_CHECK_EQ(oa_vision_average(lines, 3u, avg), 0);
	OA_CHECK_EQ(avg[0], 35);
	OA_CHECK_EQ(avg[1], 0);
	OA_CHECK_EQ(avg[2], 31);
	OA_CHECK_EQ(avg[3], 0);
}

static void vision_average_of_one_row_is_the_row(void)
{
	uint32_t c;

	for (c = 0; c < W; c++) {
		lines[c] = (uint8_t)c;
	}
	OA_CHECK_EQ(oa_vision_average(lines, 0u, avg), 0);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(avg[c], c);
	}
}

static void vision_average_rejects_more_than_256_rows(void)
{
	avg[0] = 77u;
	OA_CHECK_EQ(oa_vision_average(lines, 9u, avg), -OA_EINVAL);
	OA_CHECK_EQ(avg[0], 77);
}

static void vision_lowpass_step_follows_the_recurrence_and_settles_below_255(void)
{
	/* y = (255 + 3y) >> 2 from y = 0, by hand: 63, 111, 147, 174, 194, 209, 220, 228 ...
	 * fixed point 252 ((255 + 756) >> 2 = 252). */
	static const uint8_t expect[8] = {63, 111, 147, 174, 194, 209, 220, 228};
	uint32_t c;

	fill(avg, W, 255u);
	OA_CHECK_EQ(oa_vision_lowpass(avg, 2u, y), 0);
	for (c = 0; c < 8u; c++) {
		OA_CHECK_EQ(y[c], expect[c]);
	}
	OA_CHECK_EQ(y[255], 252);
	fill(avg, W, 0u);
	OA_CHECK_EQ(oa_vision_lowpass(avg, 2u, y), 0);
	OA_CHECK_EQ(y[0], 0);
	OA_CHECK_EQ(y[255], 0);
}

static void vision_lowpass_spike_decays_by_three_quarters(void)
{
	/* x[10] = 200: y[10] = 50, y[11] = 150 >> 2 = 37, y[12] = 111 >> 2 = 27,
	 * y[13] = 81 >> 2 = 20, y[9] = 0. */
	fill(avg, W, 0u);
	avg[10] = 200u;
	OA_CHECK_EQ(oa_vision_lowpass(avg, 2u, y), 0);
	OA_CHECK_EQ(y[9], 0);
	OA_CHECK_EQ(y[10], 50);
	OA_CHECK_EQ(y[11], 37);
	OA_CHECK_EQ(y[12], 27);
	OA_CHECK_EQ(y[13], 20);
}

static void vision_lowpass_shift_zero_copies_and_shift_nine_is_rejected(void)
{
	uint32_t c;

	for (c = 0; c < W; c++) {
		avg[c] = (uint8_t)(255u - c);
	}
	OA_CHECK_EQ(oa_vision_lowpass(avg, 0u, y), 0);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(y[c], 255u - c);
	}
	OA_CHECK_EQ(oa_vision_lowpass(avg, 9u, y), -OA_EINVAL);
}

static void vision_lowpass_shift_one_halves(void)
{
	/* k = 1: y = (x + y) >> 1 on 255: 127, 191, 223, 239. */
	fill(avg, W, 255u);
	OA_CHECK_EQ(oa_vision_lowpass(avg, 1u, y), 0);
	OA_CHECK_EQ(y[0], 127);
	OA_CHECK_EQ(y[1], 191);
	OA_CHECK_EQ(y[2], 223);
	OA_CHECK_EQ(y[3], 239);
}

static void vision_turning_marks_strict_maximum_of_a_spike(void)
{
	uint32_t c;

	fill(y, W, 0u);
	y[10] = 100u;
	oa_vision_turning(y, tp);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(tp[c], c == 10u ? OA_VISION_TURN_MAX : OA_VISION_TURN_NONE);
	}
}

static void vision_turning_marks_strict_minimum_of_a_dip(void)
{
	fill(y, W, 50u);
	y[100] = 10u;
	oa_vision_turning(y, tp);
	OA_CHECK_EQ(tp[100], OA_VISION_TURN_MIN);
	OA_CHECK_EQ(tp[98], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[102], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[99], OA_VISION_TURN_NONE);
}

static void vision_turning_flat_runs_are_neither(void)
{
	uint32_t c;

	/* All equal: nothing. A plateau of 5 at 100 on 0: its ends compare equal with the
	 * plateau two columns in, so the strict rule marks none (the listing's >= would mark
	 * columns 10..14 as maxima). */
	fill(y, W, 128u);
	oa_vision_turning(y, tp);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(tp[c], OA_VISION_TURN_NONE);
	}
	fill(y, W, 0u);
	fill(&y[10], 5u, 100u);
	oa_vision_turning(y, tp);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(tp[c], OA_VISION_TURN_NONE);
	}
	fill(y, W, 255u);
	oa_vision_turning(y, tp);
	OA_CHECK_EQ(tp[128], OA_VISION_TURN_NONE);
}

static void vision_turning_two_column_plateau_gives_two_maxima(void)
{
	fill(y, W, 0u);
	y[10] = 100u;
	y[11] = 100u;
	oa_vision_turning(y, tp);
	OA_CHECK_EQ(tp[9], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[10], OA_VISION_TURN_MAX);
	OA_CHECK_EQ(tp[11], OA_VISION_TURN_MAX);
	OA_CHECK_EQ(tp[12], OA_VISION_TURN_NONE);
}

static void vision_turning_points_at_columns_2_and_253(void)
{
	fill(y, W, 50u);
	y[2] = 90u;   /* > y[0], y[4]: maximum at the first column allowed */
	y[253] = 10u; /* < y[251], y[255]: minimum at the last column allowed */
	y[1] = 200u;  /* would be a maximum, but column 1 is never tested */
	y[254] = 0u;  /* would be a minimum, but column 254 is never tested */
	oa_vision_turning(y, tp);
	OA_CHECK_EQ(tp[2], OA_VISION_TURN_MAX);
	OA_CHECK_EQ(tp[253], OA_VISION_TURN_MIN);
	OA_CHECK_EQ(tp[0], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[1], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[254], OA_VISION_TURN_NONE);
	OA_CHECK_EQ(tp[255], OA_VISION_TURN_NONE);
	/* column 3 compares with y[1] = 200 and y[5] = 50: 50 < 200 but not < 50: none */
	OA_CHECK_EQ(tp[3], OA_VISION_TURN_NONE);
}

static void vision_turning_zigzag_of_period_4(void)
{
	uint32_t c;

	/* 0,0,9,9 repeated: columns with 9 have 0 two away on both sides -> maxima; columns
	 * with 0 have 9 on both sides -> minima (inside 2..253). */
	for (c = 0; c < W; c++) {
		y[c] = (c & 2u) ? 9u : 0u;
	}
	oa_vision_turning(y, tp);
	for (c = 2; c <= 253u; c++) {
		OA_CHECK_EQ(tp[c], (c & 2u) ? OA_VISION_TURN_MAX : OA_VISION_TURN_MIN);
	}
}

/*
 * Every row count 1..256: the column-by-column letterbox (oa_vision_average(), eight rows a
 * step from 8 rows on) and the line-by-line one (oa_vision_letterbox_add(), what a
 * line-by-line frame store uses) both equal the plain mean computed here, on noise with
 * every grey level and on the all-255 edge.
 */
static void vision_average_and_line_by_line_letterbox_equal_the_mean_for_every_row_count(void)
{
	static struct oa_vision_result acc;
	uint32_t state = 1992u;
	uint32_t i;
	uint8_t k;
	int fill_255;

	for (fill_255 = 0; fill_255 < 2; fill_255++) {
		for (i = 0; i < 256u * W; i++) {
			state = state * 1103515245u + 12345u;
			lines[i] = fill_255 ? 255u : (uint8_t)(state >> 16);
		}
		for (k = 0; k <= OA_VISION_ROWS_LOG2_MAX; k++) {
			uint32_t rows = 1u << k;
			uint32_t c;
			uint32_t r;

			OA_CHECK_EQ(oa_vision_average(lines, k, avg), 0);
			oa_vision_letterbox_begin(&acc);
			for (r = 0; r < rows; r++) {
				memcpy(acc.turning, &lines[r * W], W);
				oa_vision_letterbox_add(&acc, acc.turning);
			}
			oa_vision_letterbox_end(&acc, k);
			for (c = 0; c < W; c++) {
				uint32_t sum = 0;

				for (r = 0; r < rows; r++) {
					sum += lines[r * W + c];
				}
				OA_CHECK_EQ(avg[c], sum >> k);
				OA_CHECK_EQ(acc.average[c], sum >> k);
			}
		}
	}
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"vision_average_all_zero_and_all_255_do_not_overflow",
	     vision_average_all_zero_and_all_255_do_not_overflow},
	    {"vision_average_truncates_the_mean_of_8_rows",
	     vision_average_truncates_the_mean_of_8_rows},
	    {"vision_average_of_one_row_is_the_row", vision_average_of_one_row_is_the_row},
	    {"vision_average_rejects_more_than_256_rows",
	     vision_average_rejects_more_than_256_rows},
	    {"vision_average_and_line_by_line_letterbox_equal_the_mean_for_every_row_count",
	     vision_average_and_line_by_line_letterbox_equal_the_mean_for_every_row_count},
	    {"vision_lowpass_step_follows_the_recurrence_and_settles_below_255",
	     vision_lowpass_step_follows_the_recurrence_and_settles_below_255},
	    {"vision_lowpass_spike_decays_by_three_quarters",
	     vision_lowpass_spike_decays_by_three_quarters},
	    {"vision_lowpass_shift_zero_copies_and_shift_nine_is_rejected",
	     vision_lowpass_shift_zero_copies_and_shift_nine_is_rejected},
	    {"vision_lowpass_shift_one_halves", vision_lowpass_shift_one_halves},
	    {"vision_turning_marks_strict_maximum_of_a_spike",
	     vision_turning_marks_strict_maximum_of_a_spike},
	    {"vision_turning_marks_strict_minimum_of_a_dip",
	     vision_turning_marks_strict_minimum_of_a_dip},
	    {"vision_turning_flat_runs_are_neither", vision_turning_flat_runs_are_neither},
	    {"vision_turning_two_column_plateau_gives_two_maxima",
	     vision_turning_two_column_plateau_gives_two_maxima},
	    {"vision_turning_points_at_columns_2_and_253",
	     vision_turning_points_at_columns_2_and_253},
	    {"vision_turning_zigzag_of_period_4", vision_turning_zigzag_of_period_4},
	};
	return oa_test_run("vision_stages", cases, OA_TEST_COUNT(cases));
}
