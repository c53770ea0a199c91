/*
 * libFuzzer target: the vision pipeline on arbitrary configuration and pixels.
 *
 * Input: 12 configuration bytes, then pixel bytes (repeated cyclically to fill the letterbox
 * rows). Checks, besides ASan/UBSan: an invalid configuration is rejected with -OA_EINVAL;
 * every output invariant of oa/vision.h holds; the streamed scan through a frame-store fake
 * gives exactly the result of the in-memory pipeline; calibration never yields min > max.
 */
#include <stddef.h>
#include <stdint.h>
#include <string.h>

#include "oa/err.h"
#include "oa/framestore.h"
#include "oa/vision.h"

#define CHECK(c)                                                                                   \
	do {                                                                                       \
		if (!(c)) {                                                                        \
			__builtin_trap();                                                          \
		}                                                                                  \
	} while (0)

struct fuzz_store {
	const uint8_t *px;
	size_t n;
	int frozen;
};

static uint8_t pixel(const struct fuzz_store *s, uint32_t row, uint32_t col)
{
	return s->n == 0 ? 0u : s->px[((size_t)row * OA_VISION_WIDTH + col) % s->n];
}

static int fs_freeze(void *ctx)
{
	((struct fuzz_store *)ctx)->frozen = 1;
	return 0;
}

static int fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct fuzz_store *s = ctx;
	uint32_t c;

	CHECK(s->frozen == 1);
	CHECK(row < OA_VISION_HEIGHT && len == OA_VISION_WIDTH);
	for (c = 0; c < len; c++) {
		line[c] = pixel(s, row, c);
	}
	return 0;
}

static void fs_release(void *ctx)
{
	((struct fuzz_store *)ctx)->frozen = 0;
}

/* The letterbox op over the line reader above, as a line-by-line store implements it. */
static int fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
			     struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, fs_read_line, row0, rows_log2, out);
}

static const struct oa_framestore_ops fuzz_ops = {fs_freeze, fs_read_letterbox, fs_release};

static void check_result(const struct oa_vision_cfg *cfg, const struct oa_vision_result *r)
{
	uint32_t c;
	uint8_t peak = 0;

	for (c = 0; c < OA_VISION_WIDTH; c++) {
		peak = r->average[c] > peak ? r->average[c] : peak;
		CHECK(r->filtered[c] <= peak);
		CHECK(r->turning[c] <= OA_VISION_TURN_MAX);
	}
	CHECK(r->turning[0] == 0 && r->turning[1] == 0 && r->turning[254] == 0 &&
	      r->turning[255] == 0);
	CHECK(r->code_count <= 125u);
	for (c = 0; c < r->code_count; c++) {
		CHECK(r->turning[r->code_cols[c]] == OA_VISION_TURN_MAX);
		CHECK(c == 0 || r->code_cols[c] > r->code_cols[c - 1]);
	}
	CHECK(r->detected == (r->code_count > 0));
	if (r->detected) {
		CHECK(r->left || r->right || r->centre);
		CHECK(r->leftmost_col <= r->rightmost_col);
		if (r->centre) {
			CHECK(r->leftmost_col >= cfg->left_col &&
			      r->rightmost_col < cfg->right_col);
		}
	} else {
		CHECK(!r->left && !r->right && !r->centre);
	}
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
	static uint8_t lines[OA_VISION_WIDTH * OA_VISION_HEIGHT];
	static struct oa_vision_result a, b;
	struct oa_vision_cfg cfg;
	struct oa_vision v;
	struct oa_vision_learn learn;
	struct oa_vision_template t;
	struct fuzz_store store;
	struct oa_framestore fs = {&fuzz_ops, &store};
	uint32_t rows, r, c;
	int err;

	if (size < 12) {
		return 0;
	}
	oa_vision_cfg_default(&cfg);
	cfg.grouping = (enum oa_vision_grouping)(data[0] & 1u);
	cfg.centre_side = (enum oa_vision_side)((data[0] >> 1) & 3u);
	cfg.filter_shift = (uint8_t)(data[0] >> 4);
	cfg.rows_log2 = (uint8_t)(data[1] & 0x0fu);
	cfg.min_contrast_grey = data[2];
	memcpy(&cfg.tmpl, &data[3], 6);
	cfg.left_col = data[9];
	cfg.right_col = data[10];
	cfg.row0 = data[11];
	store.px = data + 12;
	store.n = size - 12;
	store.frozen = 0;

	if (oa_vision_cfg_check(&cfg) != 0) {
		CHECK(oa_vision_init(&v, &cfg) == -OA_EINVAL);
		CHECK(oa_vision_process_lines(&cfg, &cfg.tmpl, lines, &a) == -OA_EINVAL);
		return 0;
	}
	rows = 1u << cfg.rows_log2;
	for (r = 0; r < rows; r++) {
		for (c = 0; c < OA_VISION_WIDTH; c++) {
			lines[r * OA_VISION_WIDTH + c] = pixel(&store, cfg.row0 + r, c);
		}
	}
	CHECK(oa_vision_process_lines(&cfg, &cfg.tmpl, lines, &a) == 0);
	check_result(&cfg, &a);

	/* differential: streamed scan == in-memory pipeline */
	CHECK(oa_vision_init(&v, &cfg) == 0);
	CHECK(oa_framestore_scan(&v, &fs, &b) == 0);
	CHECK(store.frozen == 0);
	CHECK(memcmp(a.average, b.average, sizeof(a.average)) == 0);
	CHECK(memcmp(a.filtered, b.filtered, sizeof(a.filtered)) == 0);
	CHECK(memcmp(a.turning, b.turning, sizeof(a.turning)) == 0);
	CHECK(a.code_count == b.code_count);
	CHECK(memcmp(a.code_cols, b.code_cols, a.code_count) == 0);
	CHECK(a.left == b.left && a.right == b.right && a.centre == b.centre);

	/* calibration on the same frame eight times */
	oa_vision_learn_begin(&learn);
	for (r = 0; r < OA_VISION_LEARN_FRAMES; r++) {
		CHECK(oa_vision_learn_add(&learn, &cfg, &a) == 0);
	}
	CHECK(oa_vision_learn_add(&learn, &cfg, &a) == -OA_EBUSY);
	t = v.tmpl;
	err = oa_vision_learn_finish(&learn, &t);
	if (err == 0) {
		CHECK(oa_vision_template_check(&t) == 0);
		CHECK(t.t1_min_px < t.t3_max_px && t.t2_min_px < t.t3_max_px);
	} else {
		CHECK(err == -OA_EDOM);
		CHECK(memcmp(&t, &v.tmpl, sizeof(t)) == 0);
	}
	return 0;
}
