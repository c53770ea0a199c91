/* Stages 4-5: groups, template test, contrast, grouping modes and the code map. The turning
 * arrays are written by hand, so every T1, T2, T3 below is a column difference. */
#include "oa/err.h"
#include "oa/vision.h"
#include "oa_test.h"

#define W OA_VISION_WIDTH

static struct oa_vision_result r;
static struct oa_vision_cfg cfg;

static void clear(void)
{
	memset(&r, 0, sizeof(r));
	memset(r.filtered, 100, W);
	oa_vision_cfg_default(&cfg);
}

static void mark(uint32_t col, enum oa_vision_turn kind)
{
	r.turning[col] = (uint8_t)kind;
}

/* max a, min b, max c, min d */
static void group(uint32_t a, uint32_t b, uint32_t c, uint32_t d)
{
	mark(a, OA_VISION_TURN_MAX);
	mark(b, OA_VISION_TURN_MIN);
	mark(c, OA_VISION_TURN_MAX);
	mark(d, OA_VISION_TURN_MIN);
}

static void run(void)
{
	oa_vision_codes(&cfg, &cfg.tmpl, &r);
	oa_vision_code_map(&cfg, &r);
}

static void vision_group_measures_t1_t2_t3_as_column_differences(void)
{
	struct oa_vision_group g;

	clear();
	group(10, 13, 16, 24);
	OA_CHECK_EQ(oa_vision_group_at(r.turning, r.filtered, 0, &g), 0);
	OA_CHECK_EQ(g.max1_col, 10);
	OA_CHECK_EQ(g.min1_col, 13);
	OA_CHECK_EQ(g.max2_col, 16);
	OA_CHECK_EQ(g.min2_col, 24);
	OA_CHECK_EQ(g.t1_px, 3);
	OA_CHECK_EQ(g.t2_px, 3);
	OA_CHECK_EQ(g.t3_px, 8);
	/* starting past the first maximum finds the group of the next one: there is none */
	OA_CHECK_EQ(oa_vision_group_at(r.turning, r.filtered, 11, &g), -OA_ERANGE);
}

static void vision_group_skips_extra_turning_points_of_the_wrong_kind(void)
{
	struct oa_vision_group g;

	/* a minimum before the first maximum and a second minimum before max2 are skipped:
	 * the search is "next maximum", "next minimum", ... */
	clear();
	mark(5, OA_VISION_TURN_MIN);
	group(10, 13, 16, 24);
	mark(14, OA_VISION_TURN_MIN);
	OA_CHECK_EQ(oa_vision_group_at(r.turning, r.filtered, 0, &g), 0);
	OA_CHECK_EQ(g.max1_col, 10);
	OA_CHECK_EQ(g.min1_col, 13);
	OA_CHECK_EQ(g.max2_col, 16);
}

static void vision_code_is_marked_at_the_second_maximum(void)
{
	clear();
	group(10, 13, 16, 24); /* 3, 3, 8: inside [2,6] [2,6] [4,24] */
	run();
	OA_CHECK_EQ(r.code_count, 1);
	OA_CHECK_EQ(r.code_cols[0], 16);
	OA_CHECK(r.detected);
}

static void vision_template_bounds_are_inclusive(void)
{
	/* T1 = 2 and 6 are in, 1 and 7 are out; T3 = 4 and 24 in, 3 and 25 out. */
	static const struct {
		uint8_t t1, t2, t3;
		bool code;
	} cases[] = {
	    {2, 2, 4, true},  {6, 6, 24, true}, {1, 3, 8, false}, {7, 3, 8, false},
	    {3, 1, 8, false}, {3, 7, 8, false}, {3, 3, 3, false}, {3, 3, 25, false},
	};
	uint32_t i;

	for (i = 0; i < sizeof(cases) / sizeof(cases[0]); i++) {
		uint32_t a = 20;
		uint32_t b = a + cases[i].t1;
		uint32_t c = b + cases[i].t2;
		uint32_t d = c + cases[i].t3;

		clear();
		group(a, b, c, d);
		run();
		OA_CHECK_EQ(r.code_count, cases[i].code ? 1 : 0);
	}
}

static void vision_group_cut_off_by_the_end_of_the_line_is_not_a_code(void)
{
	struct oa_vision_group g;

	/* max 240, min 243, max 246 and no minimum after it: 3, 3, (none) */
	clear();
	mark(240, OA_VISION_TURN_MAX);
	mark(243, OA_VISION_TURN_MIN);
	mark(246, OA_VISION_TURN_MAX);
	OA_CHECK_EQ(oa_vision_group_at(r.turning, r.filtered, 0, &g), -OA_ERANGE);
	run();
	OA_CHECK_EQ(r.code_count, 0);
	OA_CHECK(!r.detected);
	/* completed at the last turning column 253 it is a code: T3 = 7 */
	mark(253, OA_VISION_TURN_MIN);
	run();
	OA_CHECK_EQ(r.code_count, 1);
	OA_CHECK_EQ(r.code_cols[0], 246);
}

/*
 * A code whose period holds two narrow bars then a long gap: bar A max, min 2 later, bar B
 * max 2 later, long-gap min 6 later, next A 6 later (period 16). In phase (from A):
 * T1 = 2, T2 = 2, T3 = 6 -> code at B. Out of phase (from B): T1 = 6, T2 = 6, T3 = 2 -> not.
 * The line's first maximum is a B bar at column 20 (the A before it is cut off by the
 * left edge of the light).
 */
static void phase_line(void)
{
	uint32_t a;

	clear();
	mark(20, OA_VISION_TURN_MAX); /* B */
	mark(26, OA_VISION_TURN_MIN); /* long gap */
	for (a = 32; a + 10 <= 253; a += 16) {
		group(a, a + 2, a + 4, a + 10);
	}
}

static void vision_listing_grouping_misses_a_code_out_of_phase(void)
{
	phase_line();
	cfg.grouping = OA_VISION_GROUPING_LISTING;
	run();
	/* groups (20,26,32,34) (36,42,48,50) ...: every one starts at a B bar */
	OA_CHECK_EQ(r.code_count, 0);
	OA_CHECK(!r.detected);
}

static void vision_sliding_grouping_finds_the_code_listing_misses(void)
{
	uint32_t i;

	phase_line();
	cfg.grouping = OA_VISION_GROUPING_SLIDING;
	run();
	/* every A at 32 + 16 i whose group ends by 253 (a + 10 <= 253: i = 0..13) is a code
	 * at a + 4 */
	OA_CHECK_EQ(r.code_count, 14);
	for (i = 0; i < 14u && i < r.code_count; i++) {
		OA_CHECK_EQ(r.code_cols[i], 36 + 16 * i);
	}
	OA_CHECK(r.detected);
}

static void vision_listing_grouping_finds_the_code_in_phase(void)
{
	uint32_t a;

	clear();
	for (a = 32; a + 10 <= 253; a += 16) {
		group(a, a + 2, a + 4, a + 10);
	}
	cfg.grouping = OA_VISION_GROUPING_LISTING;
	run();
	OA_CHECK_EQ(r.code_count, 14);
	OA_CHECK_EQ(r.code_cols[0], 36);
}

static void vision_sliding_reports_a_shared_second_maximum_once(void)
{
	/* max 10, max 11, min 13, max 16, min 24: groups from 10 (3,3,8) and 11 (2,3,8) both
	 * mark 16 */
	clear();
	group(10, 13, 16, 24);
	mark(11, OA_VISION_TURN_MAX);
	run();
	OA_CHECK_EQ(r.code_count, 1);
	OA_CHECK_EQ(r.code_cols[0], 16);
}

static void vision_min_contrast_rejects_a_weak_group(void)
{
	clear();
	group(10, 13, 16, 24);
	r.filtered[10] = 100;
	r.filtered[16] = 90;
	r.filtered[13] = 40;
	r.filtered[24] = 50;
	/* contrast = min(100, 90) - max(40, 50) = 40 */
	cfg.min_contrast_grey = 40;
	run();
	OA_CHECK_EQ(r.code_count, 1);
	cfg.min_contrast_grey = 41;
	run();
	OA_CHECK_EQ(r.code_count, 0);
}

static void vision_min_contrast_zero_keeps_the_thesis_rule(void)
{
	struct oa_vision_group g;

	/* a negative contrast (maxima darker than minima on a slope) still counts at 0 */
	clear();
	group(10, 13, 16, 24);
	r.filtered[10] = 10;
	r.filtered[16] = 10;
	r.filtered[13] = 40;
	r.filtered[24] = 50;
	OA_CHECK_EQ(oa_vision_group_at(r.turning, r.filtered, 0, &g), 0);
	OA_CHECK_EQ(g.contrast_grey, -40);
	cfg.min_contrast_grey = 0;
	run();
	OA_CHECK_EQ(r.code_count, 1);
}

/* Codes at the given columns, straight into the code list. */
static void codes_at(const uint8_t *cols, uint8_t n)
{
	clear();
	memcpy(r.code_cols, cols, n);
	r.code_count = n;
	oa_vision_code_map(&cfg, &r);
}

static void vision_code_map_left_boundary_is_85(void)
{
	static const uint8_t at84[] = {84, 120};
	static const uint8_t at85[] = {85, 120};

	codes_at(at84, 2);
	OA_CHECK(r.left && !r.centre && !r.right);
	OA_CHECK_EQ(r.leftmost_col, 84);
	OA_CHECK_EQ(r.rightmost_col, 120);
	codes_at(at85, 2);
	/* mid view: centre, plus left as the a-priori side */
	OA_CHECK(r.centre && r.left && !r.right);
}

static void vision_code_map_right_boundary_is_170(void)
{
	static const uint8_t at169[] = {100, 169};
	static const uint8_t at170[] = {100, 170};

	codes_at(at169, 2);
	OA_CHECK(r.centre && r.left && !r.right);
	codes_at(at170, 2);
	OA_CHECK(r.right && !r.centre && !r.left);
	OA_CHECK_EQ(r.rightmost_col, 170);
}

static void vision_code_map_full_view_sets_left_and_right(void)
{
	static const uint8_t full[] = {40, 100, 200};

	codes_at(full, 3);
	OA_CHECK(r.left && r.right && !r.centre);
	OA_CHECK(r.detected);
}

static void vision_code_map_centre_side_is_configurable(void)
{
	static const uint8_t mid[] = {128};

	oa_vision_cfg_default(&cfg);
	cfg.centre_side = OA_VISION_SIDE_RIGHT;
	memset(&r, 0, sizeof(r));
	r.code_cols[0] = mid[0];
	r.code_count = 1;
	oa_vision_code_map(&cfg, &r);
	OA_CHECK(r.centre && r.right && !r.left);
	cfg.centre_side = OA_VISION_SIDE_NONE;
	oa_vision_code_map(&cfg, &r);
	OA_CHECK(r.centre && !r.right && !r.left);
}

static void vision_code_map_no_code_clears_every_flag(void)
{
	clear();
	r.left = r.right = r.centre = r.detected = true;
	r.code_count = 0;
	oa_vision_code_map(&cfg, &r);
	OA_CHECK(!r.left && !r.right && !r.centre && !r.detected);
	OA_CHECK_EQ(r.leftmost_col, 255);
	OA_CHECK_EQ(r.rightmost_col, 0);
}

static void vision_process_rejects_a_template_with_min_above_max(void)
{
	struct oa_vision_template t;

	clear();
	t = cfg.tmpl;
	t.t2_min_px = 7;
	t.t2_max_px = 6;
	r.code_count = 99;
	OA_CHECK_EQ(oa_vision_process(&cfg, &t, &r), -OA_EINVAL);
	OA_CHECK_EQ(r.code_count, 99);
	OA_CHECK_EQ(oa_vision_template_check(&t), -OA_EINVAL);
}

static void vision_cfg_check_rejects_a_letterbox_outside_the_frame(void)
{
	oa_vision_cfg_default(&cfg);
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), 0);
	cfg.row0 = 248; /* rows 248..255 */
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), 0);
	cfg.row0 = 249; /* would need row 256 */
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), -OA_EINVAL);
	cfg.row0 = 0;
	cfg.rows_log2 = 8;
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), 0);
	cfg.rows_log2 = 9;
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), -OA_EINVAL);
	oa_vision_cfg_default(&cfg);
	cfg.left_col = 171;
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), -OA_EINVAL);
	oa_vision_cfg_default(&cfg);
	cfg.grouping = (enum oa_vision_grouping)7;
	OA_CHECK_EQ(oa_vision_cfg_check(&cfg), -OA_EINVAL);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"vision_group_measures_t1_t2_t3_as_column_differences",
	     vision_group_measures_t1_t2_t3_as_column_differences},
	    {"vision_group_skips_extra_turning_points_of_the_wrong_kind",
	     vision_group_skips_extra_turning_points_of_the_wrong_kind},
	    {"vision_code_is_marked_at_the_second_maximum",
	     vision_code_is_marked_at_the_second_maximum},
	    {"vision_template_bounds_are_inclusive", vision_template_bounds_are_inclusive},
	    {"vision_group_cut_off_by_the_end_of_the_line_is_not_a_code",
	     vision_group_cut_off_by_the_end_of_the_line_is_not_a_code},
	    {"vision_listing_grouping_misses_a_code_out_of_phase",
	     vision_listing_grouping_misses_a_code_out_of_phase},
	    {"vision_sliding_grouping_finds_the_code_listing_misses",
	     vision_sliding_grouping_finds_the_code_listing_misses},
	    {"vision_listing_grouping_finds_the_code_in_phase",
	     vision_listing_grouping_finds_the_code_in_phase},
	    {"vision_sliding_reports_a_shared_second_maximum_once",
	     vision_sliding_reports_a_shared_second_maximum_once},
	    {"vision_min_contrast_rejects_a_weak_group", vision_min_contrast_rejects_a_weak_group},
	    {"vision_min_contrast_zero_keeps_the_thesis_rule",
	     vision_min_contrast_zero_keeps_the_thesis_rule},
	    {"vision_code_map_left_boundary_is_85", vision_code_map_left_boundary_is_85},
	    {"vision_code_map_right_boundary_is_170", vision_code_map_right_boundary_is_170},
	    {"vision_code_map_full_view_sets_left_and_right",
	     vision_code_map_full_view_sets_left_and_right},
	    {"vision_code_map_centre_side_is_configurable",
	     vision_code_map_centre_side_is_configurable},
	    {"vision_code_map_no_code_clears_every_flag",
	     vision_code_map_no_code_clears_every_flag},
	    {"vision_process_rejects_a_template_with_min_above_max",
	     vision_process_rejects_a_template_with_min_above_max},
	    {"vision_cfg_check_rejects_a_letterbox_outside_the_frame",
	     vision_cfg_check_rejects_a_letterbox_outside_the_frame},
	};
	return oa_test_run("vision_codes", cases, OA_TEST_COUNT(cases));
}
