#include "scan_run.h"

#include "oa/err.h"
#include "scan_frame.h"

static int scan_fs_freeze(void *ctx)
{
	struct scan_run *s = ctx;

	s->frames++;
	return 0;
}

/* The letterbox from the store's memory, column by column, as a memory-mapped board does. */
static int scan_fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
				  OA_XDATA struct oa_vision_result *out)
{
	struct scan_run *s = ctx;

	if (row0 < SCAN_FRAME_ROW0 || rows_log2 > 3u ||
	    row0 + (1u << rows_log2) > SCAN_FRAME_ROW0 + SCAN_FRAME_ROWS) {
		s->bad_rows++;
		return -OA_EINVAL;
	}
	return oa_vision_average(&scan_frame_lines[(uint16_t)(row0 - SCAN_FRAME_ROW0) * 256u],
				 rows_log2, out->average);
}

static void scan_fs_release(void *ctx)
{
	(void)ctx;
}

static const struct oa_framestore_ops scan_fs_ops = {
    scan_fs_freeze,
    scan_fs_read_letterbox,
    scan_fs_release,
};

int scan_run_init(struct scan_run *s)
{
	oa_vision_cfg_default(&s->cfg);
	s->fs.ops = &scan_fs_ops;
	s->fs.ctx = s;
	s->frames = 0u;
	s->bad_rows = 0u;
	return oa_vision_init(&s->vision, &s->cfg);
}

int scan_run_once(struct scan_run *s)
{
	/* s is in external data memory on the 8031 (the result fits nowhere else), so its result
	 * may be passed as the firmware's OA_XDATA pointer. */
	return oa_framestore_scan(&s->vision, &s->fs,
				  (OA_XDATA struct oa_vision_result *)&s->result);
}

static uint16_t scan_crc(uint16_t crc, const uint8_t *p, uint16_t n)
{
	uint16_t i;
	uint8_t b;

	for (i = 0u; i < n; i++) {
		crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)p[i] << 8));
		for (b = 0u; b < 8u; b++) {
			if ((crc & 0x8000u) != 0u) {
				crc = (uint16_t)((uint16_t)(crc << 1) ^ 0x1021u);
			} else {
				crc = (uint16_t)(crc << 1);
			}
		}
	}
	return crc;
}

uint16_t scan_run_digest(const struct oa_vision_result *r)
{
	uint8_t tail[7];
	uint16_t crc = 0xffffu;

	tail[0] = r->code_count;
	tail[1] = r->leftmost_col;
	tail[2] = r->rightmost_col;
	tail[3] = r->left ? 1u : 0u;
	tail[4] = r->centre ? 1u : 0u;
	tail[5] = r->right ? 1u : 0u;
	tail[6] = r->detected ? 1u : 0u;
	crc = scan_crc(crc, r->average, 256u);
	crc = scan_crc(crc, r->filtered, 256u);
	crc = scan_crc(crc, r->turning, 256u);
	crc = scan_crc(crc, r->code_cols, r->code_count);
	return scan_crc(crc, tail, 7u);
}

int scan_run_check(const struct scan_run *s)
{
	const struct oa_vision_result *r = &s->result;
	int bad = 0;

	if (scan_run_digest(r) != SCAN_EXPECT_DIGEST) {
		bad |= 1;
	}
	if (r->code_count != SCAN_EXPECT_CODE_COUNT || r->leftmost_col != SCAN_EXPECT_LEFTMOST ||
	    r->rightmost_col != SCAN_EXPECT_RIGHTMOST) {
		bad |= 2;
	}
	if (r->left != (SCAN_EXPECT_LEFT != 0) || r->centre != (SCAN_EXPECT_CENTRE != 0) ||
	    r->right != (SCAN_EXPECT_RIGHT != 0)) {
		bad |= 4;
	}
	if (s->bad_rows != 0u) {
		bad |= 8;
	}
	return bad;
}
