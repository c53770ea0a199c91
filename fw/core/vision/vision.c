/*
 * Vision pipeline (thesis chapters 5 and 6, appendix 3 routines average, lpf, locatepeaks,
 * parse/extfeat/testfeat, contaction, learn). See oa/vision.h for the contract.
 */
#include "oa/vision.h"

#include <stddef.h>

#include "oa/err.h"

#define VISION_LAST_COL (OA_VISION_WIDTH - 1u)

void oa_vision_cfg_default(struct oa_vision_cfg *cfg)
{
	cfg->row0 = OA_VISION_ROW0_DEFAULT;
	cfg->rows_log2 = OA_VISION_ROWS_LOG2_DEFAULT;
	cfg->filter_shift = OA_VISION_FILTER_SHIFT_DEFAULT;
	cfg->grouping = OA_VISION_GROUPING_SLIDING;
	/* The listing's EPROM defaults (setup: f1min 2, f1max 6, f2min 2, f2max 6, f3min 4,
	 * f3max 18h). */
	cfg->tmpl.t1_min_px = 2u;
	cfg->tmpl.t1_max_px = 6u;
	cfg->tmpl.t2_min_px = 2u;
	cfg->tmpl.t2_max_px = 6u;
	cfg->tmpl.t3_min_px = 4u;
	cfg->tmpl.t3_max_px = 24u;
	cfg->min_contrast_grey = 0u;
	cfg->left_col = OA_VISION_LEFT_COL_DEFAULT;
	cfg->right_col = OA_VISION_RIGHT_COL_DEFAULT;
	cfg->centre_side = OA_VISION_SIDE_LEFT;
	cfg->learn_last_col = OA_VISION_LEARN_LAST_COL_DEFAULT;
	cfg->learn_first_col = OA_VISION_LEARN_FIRST_COL_DEFAULT;
}

int oa_vision_template_check(const struct oa_vision_template *tmpl)
{
	if (tmpl->t1_min_px > tmpl->t1_max_px || tmpl->t2_min_px > tmpl->t2_max_px ||
	    tmpl->t3_min_px > tmpl->t3_max_px) {
		return -OA_EINVAL;
	}
	return 0;
}

int oa_vision_cfg_check(const struct oa_vision_cfg *cfg)
{
	if (cfg->rows_log2 > OA_VISION_ROWS_LOG2_MAX ||
	    cfg->filter_shift > OA_VISION_FILTER_SHIFT_MAX) {
		return -OA_EINVAL;
	}
	if ((uint32_t)cfg->row0 + (1u << cfg->rows_log2) > OA_VISION_HEIGHT) {
		return -OA_EINVAL;
	}
	if (cfg->grouping != OA_VISION_GROUPING_SLIDING &&
	    cfg->grouping != OA_VISION_GROUPING_LISTING) {
		return -OA_EINVAL;
	}
	if (cfg->centre_side != OA_VISION_SIDE_LEFT && cfg->centre_side != OA_VISION_SIDE_RIGHT &&
	    cfg->centre_side != OA_VISION_SIDE_NONE) {
		return -OA_EINVAL;
	}
	if (cfg->left_col > cfg->right_col || cfg->learn_first_col > cfg->learn_last_col) {
		return -OA_EINVAL;
	}
	return oa_vision_template_check(&cfg->tmpl);
}

int oa_vision_init(struct oa_vision *v, const struct oa_vision_cfg *cfg)
{
	int err = oa_vision_cfg_check(cfg);

	if (err != 0) {
		return err;
	}
	v->cfg = cfg;
	v->tmpl = cfg->tmpl;
	v->scans = 0u;
	return 0;
}

int oa_vision_set_template(struct oa_vision *v, const struct oa_vision_template *tmpl)
{
	int err = oa_vision_template_check(tmpl);

	if (err != 0) {
		return err;
	}
	v->tmpl = *tmpl;
	return 0;
}

int oa_vision_average(const OA_XDATA uint8_t *lines, uint8_t rows_log2, OA_XDATA uint8_t *average)
{
	/* With eight rows or more, eight rows a step: every offset a constant, so the
	 * Cortex-M4 loads with immediate offsets and the 8031 adds a constant to DPTR's high
	 * byte. Fewer rows: one row a step. All in one loop, no call per column (SDCC's
	 * reentrant calls cost more than the column's eight reads). */
	uint8_t by8 = rows_log2 >= 3u;
	uint8_t steps;
	uint8_t c = 0u;

	if (rows_log2 > OA_VISION_ROWS_LOG2_MAX) {
		return -OA_EINVAL;
	}
	steps = (uint8_t)(by8 ? 1u << (rows_log2 - 3u) : 1u << rows_log2); /* 1..32 */
	/* Column by column (256, an 8-bit counter that wraps to 0); sum >> rows_log2 <= 255. */
	do {
		const OA_XDATA uint8_t *p = lines + c;
		uint_fast16_t sum = 0u; /* <= 256 * 255 = 65280: 16 bits suffice */
		uint_fast8_t n = steps;

		if (by8) {
			do {
				sum = (uint_fast16_t)(sum + p[0] + p[256] + p[512] + p[768] +
						      p[1024] + p[1280] + p[1536] + p[1792]);
				p += 8u * OA_VISION_WIDTH;
			} while (--n != 0u);
		} else {
			do {
				sum = (uint_fast16_t)(sum + *p);
				p += OA_VISION_WIDTH;
			} while (--n != 0u);
		}
		average[c] = (uint8_t)(sum >> rows_log2);
		c++;
	} while (c != 0u);
	return 0;
}

int oa_vision_lowpass(const OA_XDATA uint8_t *x, uint8_t shift, OA_XDATA uint8_t *y)
{
	uint8_t prev = 0u; /* y[-1] = 0 */
	uint8_t gain;
	uint_fast16_t c;

	if (shift > OA_VISION_FILTER_SHIFT_MAX) {
		return -OA_EINVAL;
	}
	gain = (uint8_t)((1u << shift) - 1u); /* 2^k - 1 <= 255 */
	for (c = 0u; c < OA_VISION_WIDTH; c++) {
		/*
		 * x + (2^k - 1) * prev <= 255 * 2^k <= 65280 for k <= 8, so 16 bits suffice; the
		 * result is <= max(x, prev). prev * gain is an 8 x 8 bit product of two bytes
		 * (MUL AB on the 8031) that never overflows even a 16-bit int: gain <= 127 for
		 * k <= 7, and for k = 8 prev stays 0 (x >> 8 = 0).
		 */
		uint_fast16_t acc = (uint_fast16_t)(x[c] + (uint_fast16_t)(prev * gain));

		prev = (uint8_t)(acc >> shift);
		y[c] = prev;
	}
	return 0;
}

void oa_vision_turning(const OA_XDATA uint8_t *x, OA_XDATA uint8_t *turning)
{
	uint_fast16_t c;

	turning[0] = (uint8_t)OA_VISION_TURN_NONE;
	turning[1] = (uint8_t)OA_VISION_TURN_NONE;
	turning[OA_VISION_TURN_LAST_COL + 1u] = (uint8_t)OA_VISION_TURN_NONE;
	turning[OA_VISION_TURN_LAST_COL + 2u] = (uint8_t)OA_VISION_TURN_NONE;
	for (c = OA_VISION_TURN_FIRST_COL; c <= OA_VISION_TURN_LAST_COL; c++) {
		uint8_t m = x[c];
		uint8_t l = x[c - 2u];
		uint8_t t = (uint8_t)OA_VISION_TURN_NONE;

		if (m < l) {
			if (m < x[c + 2u]) {
				t = (uint8_t)OA_VISION_TURN_MIN;
			}
		} else if (m > l && m > x[c + 2u]) {
			t = (uint8_t)OA_VISION_TURN_MAX;
		}
		turning[c] = t;
	}
}

/* First column >= from marked kind; OA_VISION_WIDTH or more when the line ends first. */
static uint_fast16_t vision_next(const OA_XDATA uint8_t *turning, uint_fast16_t from, uint8_t kind)
{
	while (from < OA_VISION_WIDTH && turning[from] != kind) {
		from++;
	}
	return from;
}

static uint8_t vision_u8_min(uint8_t a, uint8_t b)
{
	return a < b ? a : b;
}

static uint8_t vision_u8_max(uint8_t a, uint8_t b)
{
	return a > b ? a : b;
}

/* The group of the four columns max1 < min1 < max2 < min2 (all inside the line). */
static void vision_group_fill(struct oa_vision_group *group, const OA_XDATA uint8_t *filtered,
			      uint8_t max1, uint8_t min1, uint8_t max2, uint8_t min2)
{
	/* Increasing columns 0..255, so every difference fits a byte. */
	group->max1_col = max1;
	group->min1_col = min1;
	group->max2_col = max2;
	group->min2_col = min2;
	group->t1_px = (uint8_t)(min1 - max1);
	group->t2_px = (uint8_t)(max2 - min1);
	group->t3_px = (uint8_t)(min2 - max2);
	group->contrast_grey = (int16_t)((int)vision_u8_min(filtered[max1], filtered[max2]) -
					 (int)vision_u8_max(filtered[min1], filtered[min2]));
}

int oa_vision_group_at(const OA_XDATA uint8_t *turning, const OA_XDATA uint8_t *filtered,
		       uint8_t from_col, struct oa_vision_group *group)
{
	/* Each search starts after the one before; a search past the line's end stays there. */
	uint_fast16_t max1 = vision_next(turning, from_col, (uint8_t)OA_VISION_TURN_MAX);
	uint_fast16_t min1 = vision_next(turning, max1 + 1u, (uint8_t)OA_VISION_TURN_MIN);
	uint_fast16_t max2 = vision_next(turning, min1 + 1u, (uint8_t)OA_VISION_TURN_MAX);
	uint_fast16_t min2 = vision_next(turning, max2 + 1u, (uint8_t)OA_VISION_TURN_MIN);

	if (min2 >= OA_VISION_WIDTH) {
		return -OA_ERANGE;
	}
	vision_group_fill(group, filtered, (uint8_t)max1, (uint8_t)min1, (uint8_t)max2,
			  (uint8_t)min2);
	return 0;
}

static bool vision_in(uint8_t v, uint8_t lo, uint8_t hi)
{
	return lo <= v && v <= hi;
}

bool oa_vision_group_is_code(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
			     const struct oa_vision_group *group)
{
	if (!vision_in(group->t1_px, tmpl->t1_min_px, tmpl->t1_max_px) ||
	    !vision_in(group->t2_px, tmpl->t2_min_px, tmpl->t2_max_px) ||
	    !vision_in(group->t3_px, tmpl->t3_min_px, tmpl->t3_max_px)) {
		return false;
	}
	/* Beyond the thesis: 0 disables the test, so the default behaves as the listing. */
	if (cfg->min_contrast_grey > 0u && group->contrast_grey < (int16_t)cfg->min_contrast_grey) {
		return false;
	}
	return true;
}

/*
 * Where the group after the one starting at max1 (ending in g) starts searching: SLIDING at
 * the next maximum after max1, LISTING after the group's second maximum (extfeat keeps the
 * second maximum's address, and fnp increments before it reads).
 */
static uint_fast16_t vision_next_from(enum oa_vision_grouping grouping,
				      const struct oa_vision_group *g)
{
	if (grouping == OA_VISION_GROUPING_LISTING) {
		return (uint_fast16_t)(g->max2_col + 1u);
	}
	return (uint_fast16_t)(g->max1_col + 1u);
}

/*
 * The code map (contaction): leftmost and rightmost code columns, then the flags. The listing
 * sets from-left and stops, so a view full of code reports left only; here both thresholds
 * are tested, so a full view reports left and right (the listing's header comment lists
 * "5 or 7 if obstacle is filling field of view", i.e. both bits).
 */
void oa_vision_code_map(const struct oa_vision_cfg *cfg, OA_XDATA struct oa_vision_result *r)
{
	r->detected = r->code_count > 0u;
	r->left = false;
	r->centre = false;
	r->right = false;
	if (!r->detected) {
		r->leftmost_col = (uint8_t)VISION_LAST_COL;
		r->rightmost_col = 0u;
		return;
	}
	r->leftmost_col = r->code_cols[0];
	r->rightmost_col = r->code_cols[r->code_count - 1u];
	r->left = r->leftmost_col < cfg->left_col;
	r->right = r->rightmost_col >= cfg->right_col;
	if (!r->left && !r->right) {
		r->centre = true;
		if (cfg->centre_side == OA_VISION_SIDE_LEFT) {
			r->left = true;
		} else if (cfg->centre_side == OA_VISION_SIDE_RIGHT) {
			r->right = true;
		}
	}
}

void oa_vision_codes(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
		     OA_XDATA struct oa_vision_result *r)
{
	struct oa_vision_group g;
	uint_fast16_t from = 0u;

	r->code_count = 0u;
	while (from < OA_VISION_WIDTH &&
	       oa_vision_group_at(r->turning, r->filtered, (uint8_t)from, &g) == 0) {
		if (oa_vision_group_is_code(cfg, tmpl, &g)) {
			/* Sliding groups from neighbouring maxima can share a second maximum;
			 * max2 never decreases, so duplicates are adjacent. */
			bool dup =
			    r->code_count > 0u && r->code_cols[r->code_count - 1u] == g.max2_col;

			if (!dup && r->code_count < OA_VISION_MAX_CODES) {
				r->code_cols[r->code_count] = g.max2_col;
				r->code_count++;
			}
		}
		from = vision_next_from(cfg->grouping, &g);
	}
}

int oa_vision_process(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
		      OA_XDATA struct oa_vision_result *r)
{
	int err = oa_vision_cfg_check(cfg);

	if (err == 0) {
		err = oa_vision_template_check(tmpl);
	}
	if (err != 0) {
		return err;
	}
	(void)oa_vision_lowpass(r->average, cfg->filter_shift, r->filtered);
	oa_vision_turning(r->filtered, r->turning);
	oa_vision_codes(cfg, tmpl, r);
	oa_vision_code_map(cfg, r);
	return 0;
}

int oa_vision_process_lines(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
			    const OA_XDATA uint8_t *lines, OA_XDATA struct oa_vision_result *r)
{
	int err = oa_vision_cfg_check(cfg);

	if (err == 0) {
		err = oa_vision_template_check(tmpl);
	}
	if (err != 0) {
		return err;
	}
	(void)oa_vision_average(lines, cfg->rows_log2, r->average);
	return oa_vision_process(cfg, tmpl, r);
}

/*
 * Letterbox accumulation, one line at a time. The column sums are 16 bits wide
 * (256 * 255 < 2^16): the low byte accumulates in acc->average and the high byte in
 * acc->filtered, while the line being added may sit in acc->turning. All three are
 * overwritten by the later stages, so a scan needs no RAM beyond the result.
 */
void oa_vision_letterbox_begin(OA_XDATA struct oa_vision_result *acc)
{
	uint_fast16_t c;

	for (c = 0u; c < OA_VISION_WIDTH; c++) {
		acc->average[c] = 0u;
		acc->filtered[c] = 0u;
	}
}

void oa_vision_letterbox_add(OA_XDATA struct oa_vision_result *restrict acc,
			     const OA_XDATA uint8_t *restrict line)
{
	uint_fast16_t c;

	/* restrict: line is not written here (it may be acc->turning), so compilers may add
	 * many columns at once (SSE2 at gcc -O2: 16). */
	for (c = 0u; c < OA_VISION_WIDTH; c++) {
		/* byte add with carry into the high byte: cheap on 8-bit cores */
		uint_fast16_t sum = (uint_fast16_t)(acc->average[c] + line[c]);

		acc->average[c] = (uint8_t)(sum & 0xffu);
		acc->filtered[c] = (uint8_t)(acc->filtered[c] + (sum >> 8));
	}
}

void oa_vision_letterbox_end(OA_XDATA struct oa_vision_result *restrict acc, uint8_t rows_log2)
{
	uint_fast16_t c;

	for (c = 0u; c < OA_VISION_WIDTH; c++) {
		uint_fast16_t sum =
		    (uint_fast16_t)(((uint_fast16_t)acc->filtered[c] << 8) | acc->average[c]);

		acc->average[c] = (uint8_t)(sum >> rows_log2);
	}
}

int oa_vision_scan_finish(struct oa_vision *v, OA_XDATA struct oa_vision_result *out)
{
	int err = oa_vision_process(v->cfg, &v->tmpl, out);

	if (err != 0) {
		return err;
	}
	v->scans++;
	return 0;
}

void oa_vision_learn_begin(struct oa_vision_learn *learn)
{
	uint8_t i;

	for (i = 0u; i < 3u; i++) {
		learn->sum_min_px[i] = 0u;
		learn->sum_max_px[i] = 0u;
	}
	learn->frames = 0u;
	learn->empty_frames = 0u;
}

int oa_vision_learn_add(struct oa_vision_learn *learn, const struct oa_vision_cfg *cfg,
			const OA_XDATA struct oa_vision_result *frame)
{
	/* Per-frame extremes start as in the listing's learn loop: min 255, max 0. */
	uint8_t lo[3] = {0xffu, 0xffu, 0xffu};
	uint8_t hi[3] = {0u, 0u, 0u};
	struct oa_vision_group g;
	uint_fast16_t from;
	bool seen = false;
	uint8_t i;
	int err = oa_vision_cfg_check(cfg);

	if (err != 0) {
		return err;
	}
	from = cfg->learn_first_col; /* the learning window's first column */
	if (learn->frames >= OA_VISION_LEARN_FRAMES) {
		return -OA_EBUSY;
	}
	while (from < OA_VISION_WIDTH &&
	       oa_vision_group_at(frame->turning, frame->filtered, (uint8_t)from, &g) == 0 &&
	       g.min2_col <= cfg->learn_last_col) {
		/* The listing's filter: only groups in the code's phase (T3 the long gap). The
		 * contrast test (beyond the thesis) applies here as in detection. */
		bool usable = g.t1_px < g.t3_px && g.t2_px < g.t3_px &&
			      (cfg->min_contrast_grey == 0u ||
			       g.contrast_grey >= (int16_t)cfg->min_contrast_grey);

		if (usable) {
			uint8_t t[3] = {g.t1_px, g.t2_px, g.t3_px};

			for (i = 0u; i < 3u; i++) {
				lo[i] = vision_u8_min(lo[i], t[i]);
				hi[i] = vision_u8_max(hi[i], t[i]);
			}
			seen = true;
		}
		from = vision_next_from(cfg->grouping, &g);
	}
	if (seen) {
		/* 16-bit sums: 8 * 255 fits. (The listing adds into single bytes with addc and
		 * drops the carry, so its averages wrap once a sum passes 255.) */
		for (i = 0u; i < 3u; i++) {
			learn->sum_min_px[i] = (uint16_t)(learn->sum_min_px[i] + lo[i]);
			learn->sum_max_px[i] = (uint16_t)(learn->sum_max_px[i] + hi[i]);
		}
	} else {
		learn->empty_frames++;
	}
	learn->frames++;
	return 0;
}

int oa_vision_learn_finish(const struct oa_vision_learn *learn, struct oa_vision_template *tmpl)
{
	struct oa_vision_template t;

	if (learn->frames < OA_VISION_LEARN_FRAMES) {
		return -OA_EAGAIN;
	}
	if (learn->empty_frames > 0u) {
		return -OA_EDOM;
	}
	/* sum >> 3: the mean of eight values, truncated as the listing's divby8. */
	t.t1_min_px = (uint8_t)(learn->sum_min_px[0] >> 3);
	t.t2_min_px = (uint8_t)(learn->sum_min_px[1] >> 3);
	t.t3_min_px = (uint8_t)(learn->sum_min_px[2] >> 3);
	t.t1_max_px = (uint8_t)(learn->sum_max_px[0] >> 3);
	t.t2_max_px = (uint8_t)(learn->sum_max_px[1] >> 3);
	t.t3_max_px = (uint8_t)(learn->sum_max_px[2] >> 3);
	if (oa_vision_template_check(&t) != 0) {
		return -OA_EDOM;
	}
	*tmpl = t;
	return 0;
}
