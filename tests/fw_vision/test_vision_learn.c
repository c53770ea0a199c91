/* Calibration (the learn sequence): per-frame min/max of T1..T3 over in-phase groups up to
 * column 239, averaged over 8 frames with 16-bit sums; rejection keeps the old template. */
#include "oa/err.h"
#include "oa/vision.h"
#include "oa_test.h"

static struct oa_vision_result r;
static struct oa_vision_cfg cfg;
static struct oa_vision_learn learn;

static void clear(void)
{
	memset(&r, 0, sizeof(r));
}

static void group(uint32_t a, uint32_t t1, uint32_t t2, uint32_t t3)
{
	r.turning[a] = OA_VISION_TURN_MAX;
	r.turning[a + t1] = OA_VISION_TURN_MIN;
	r.turning[a + t1 + t2] = OA_VISION_TURN_MAX;
	r.turning[a + t1 + t2 + t3] = OA_VISION_TURN_MIN;
}

/* The six values of a template, T1 min, max, T2 min, max, T3 min, max, in px. */
#define CHECK_TEMPLATE(t, t1min, t1max, t2min, t2max, t3min, t3max)                                \
	do {                                                                                       \
		OA_CHECK_EQ((t).t1_min_px, t1min);                                                 \
		OA_CHECK_EQ((t).t1_max_px, t1max);                                                 \
		OA_CHECK_EQ((t).t2_min_px, t2min);                                                 \
		OA_CHECK_EQ((t).t2_max_px, t2max);                                                 \
		OA_CHECK_EQ((t).t3_min_px, t3min);                                                 \
		OA_CHECK_EQ((t).t3_max_px, t3max);                                                 \
	} while (0)

static void setup(void)
{
	oa_vision_cfg_default(&cfg);
	oa_vision_learn_begin(&learn);
}

static void vision_learn_averages_eight_frames_of_min_and_max(void)
{
	struct oa_vision_template t = {0, 0, 0, 0, 0, 0};
	uint32_t f;

	setup();
	/* Frames 0..3: groups (2,3,8) and (3,2,10) -> T1 [2,3], T2 [2,3], T3 [8,10].
	 * Frames 4..7: groups (3,3,9) only     -> T1 [3,3], T2 [3,3], T3 [9,9].
	 * Sums: T1 min 4*2+4*3 = 20 -> 2, T1 max 4*3+4*3 = 24 -> 3, T2 the same,
	 * T3 min 4*8+4*9 = 68 -> 8, T3 max 4*10+4*9 = 76 -> 9 (76 >> 3 = 9.5 truncated). */
	for (f = 0; f < 8u; f++) {
		clear();
		if (f < 4u) {
			group(20, 2, 3, 8);
			group(60, 3, 2, 10);
		} else {
			group(20, 3, 3, 9);
		}
		OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), 0);
	CHECK_TEMPLATE(t, 2, 3, 2, 3, 8, 9);
}

static void vision_learn_ignores_groups_out_of_phase_and_past_column_239(void)
{
	struct oa_vision_template t = {0, 0, 0, 0, 0, 0};
	uint32_t f;

	setup();
	for (f = 0; f < 8u; f++) {
		clear();
		group(20, 3, 3, 8);   /* used */
		group(40, 8, 3, 4);   /* T1 >= T3: ignored */
		group(60, 3, 9, 5);   /* T2 >= T3: ignored */
		group(80, 5, 5, 5);   /* T1 = T3: ignored (strict) */
		group(220, 2, 2, 15); /* ends at 239: used */
		group(241, 2, 2, 6);  /* ends at 251, past 239: ignored */
		OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), 0);
	CHECK_TEMPLATE(t, 2, 3, 2, 3, 8, 15);
}

static void vision_learn_sums_do_not_wrap_past_255(void)
{
	struct oa_vision_template t = {0, 0, 0, 0, 0, 0};
	uint32_t f;

	/* T3 = 40 in every frame: sum 320 -> 40. An 8-bit sum (the listing's addc) would give
	 * (320 - 256) >> 3 = 8. */
	setup();
	for (f = 0; f < 8u; f++) {
		clear();
		group(20, 30, 35, 40);
		OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), 0);
	CHECK_TEMPLATE(t, 30, 30, 35, 35, 40, 40);
}

static void vision_learn_frame_without_a_group_is_rejected_and_template_kept(void)
{
	struct oa_vision v;
	struct oa_vision_template before;
	uint32_t f;

	setup();
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	before = v.tmpl;
	for (f = 0; f < 8u; f++) {
		clear();
		if (f != 5u) {
			group(20, 3, 3, 8);
		}
		OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	OA_CHECK_EQ(learn.empty_frames, 1);
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &v.tmpl), -OA_EDOM);
	OA_CHECK(memcmp(&before, &v.tmpl, sizeof(before)) == 0);
}

static void vision_learn_needs_exactly_eight_frames(void)
{
	struct oa_vision_template t = {1, 2, 3, 4, 5, 6};
	uint32_t f;

	setup();
	clear();
	group(20, 3, 3, 8);
	for (f = 0; f < 7u; f++) {
		OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), -OA_EAGAIN);
	OA_CHECK_EQ(t.t1_min_px, 1);
	OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), -OA_EBUSY);
	OA_CHECK_EQ(learn.frames, 8);
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), 0);
	OA_CHECK_EQ(t.t1_min_px, 3);
	OA_CHECK_EQ(t.t3_max_px, 8);
}

static void vision_learn_begin_discards_an_earlier_calibration(void)
{
	struct oa_vision_template t;
	uint32_t f;

	setup();
	clear();
	group(20, 3, 3, 8);
	for (f = 0; f < 8u; f++) {
		(void)oa_vision_learn_add(&learn, &cfg, &r);
	}
	oa_vision_learn_begin(&learn);
	OA_CHECK_EQ(learn.frames, 0);
	OA_CHECK_EQ(learn.sum_min_px[0], 0);
	OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), -OA_EAGAIN);
}

static void vision_set_template_rejects_min_above_max_and_keeps_the_old(void)
{
	struct oa_vision v;
	struct oa_vision_template bad = {5, 4, 2, 6, 4, 24};
	struct oa_vision_template good = {3, 5, 3, 5, 6, 12};

	oa_vision_cfg_default(&cfg);
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_vision_set_template(&v, &bad), -OA_EINVAL);
	OA_CHECK_EQ(v.tmpl.t1_min_px, 2);
	OA_CHECK_EQ(v.tmpl.t1_max_px, 6);
	OA_CHECK_EQ(oa_vision_set_template(&v, &good), 0);
	OA_CHECK_EQ(v.tmpl.t3_max_px, 12);
}

/* The learning window's first column (vision_learn_first_col): 0 by default, the whole line;
 * the listing's 64 (its learn loop reads the peaks array from 7640h) leaves out a group whose
 * first maximum lies left of it. A first column past the last is rejected. */
static void vision_learn_window_starts_at_learn_first_col(void)
{
	struct oa_vision_template t = {0, 0, 0, 0, 0, 0};
	uint32_t f, pass;

	for (pass = 0; pass < 2u; pass++) {
		setup();
		if (pass == 1u) {
			cfg.learn_first_col = OA_VISION_LEARN_FIRST_COL_LISTING;
		}
		for (f = 0; f < 8u; f++) {
			clear();
			group(20, 3, 3, 8);  /* left of column 64 */
			group(70, 2, 2, 12); /* inside both windows */
			OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
		}
		OA_CHECK_EQ(oa_vision_learn_finish(&learn, &t), 0);
		if (pass == 0u) {
			CHECK_TEMPLATE(t, 2, 3, 2, 3, 8, 12);
		} else {
			CHECK_TEMPLATE(t, 2, 2, 2, 2, 12, 12);
		}
	}
	OA_CHECK_EQ(OA_VISION_LEARN_FIRST_COL_DEFAULT, 0);
	OA_CHECK_EQ(OA_VISION_LEARN_FIRST_COL_LISTING, 0x40);
	setup();
	cfg.learn_first_col = 240u; /* past learn_last_col 239 */
	OA_CHECK_EQ(oa_vision_learn_add(&learn, &cfg, &r), -OA_EINVAL);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"vision_learn_averages_eight_frames_of_min_and_max",
	     vision_learn_averages_eight_frames_of_min_and_max},
	    {"vision_learn_ignores_groups_out_of_phase_and_past_column_239",
	     vision_learn_ignores_groups_out_of_phase_and_past_column_239},
	    {"vision_learn_sums_do_not_wrap_past_255", vision_learn_sums_do_not_wrap_past_255},
	    {"vision_learn_frame_without_a_group_is_rejected_and_template_kept",
	     vision_learn_frame_without_a_group_is_rejected_and_template_kept},
	    {"vision_learn_needs_exactly_eight_frames", vision_learn_needs_exactly_eight_frames},
	    {"vision_learn_begin_discards_an_earlier_calibration",
	     vision_learn_begin_discards_an_earlier_calibration},
	    {"vision_set_template_rejects_min_above_max_and_keeps_the_old",
	     vision_set_template_rejects_min_above_max_and_keeps_the_old},
	    {"vision_learn_window_starts_at_learn_first_col",
	     vision_learn_window_starts_at_learn_first_col},
	};
	return oa_test_run("vision_learn", cases, OA_TEST_COUNT(cases));
}
