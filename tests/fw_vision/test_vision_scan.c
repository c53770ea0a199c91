/* oa_framestore_scan through a fake frame store: the freeze / read / release sequence, -EAGAIN
 * when no frame is new, errors, and that the streamed letterbox equals the plain mean. */
#include "oa/err.h"
#include "oa/framestore.h"
#include "oa/vision.h"
#include "oa_test.h"

#define W	  OA_VISION_WIDTH
#define MAX_CALLS 64

enum call { CALL_FREEZE = 1, CALL_READ = 2, CALL_RELEASE = 3 };

/* Fake frame store (fff-style call history): pixels come from a formula, not a frame. */
struct fake_fs {
	int freeze_ret;
	int read_fail_at; /* index of the read that fails, -1 never */
	int reads;
	int n;
	enum call calls[MAX_CALLS];
	uint16_t rows[MAX_CALLS];
};

static uint8_t fake_px(uint32_t row, uint32_t col)
{
	return (uint8_t)((row * 37u + col * 11u + (row ^ col)) & 0xffu);
}

static void record(struct fake_fs *f, enum call c, uint16_t row)
{
	if (f->n < MAX_CALLS) {
		f->calls[f->n] = c;
		f->rows[f->n] = row;
		f->n++;
	}
}

static int fake_freeze(void *ctx)
{
	struct fake_fs *f = ctx;

	record(f, CALL_FREEZE, 0);
	return f->freeze_ret;
}

static int fake_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct fake_fs *f = ctx;
	uint32_t c;

	record(f, CALL_READ, row);
	if (f->reads++ == f->read_fail_at) {
		return -OA_EIO;
	}
	if (row >= 256u || len > 256u) {
		return -OA_EINVAL;
	}
	for (c = 0; c < len; c++) {
		line[c] = fake_px(row, c);
	}
	return 0;
}

static void fake_release(void *ctx)
{
	record(ctx, CALL_RELEASE, 0);
}

/* The letterbox op over the line reader above, as a line-by-line store implements it. */
static int fake_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
			       struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, fake_read_line, row0, rows_log2, out);
}

static const struct oa_framestore_ops fake_ops = {fake_freeze, fake_read_letterbox, fake_release};

static struct fake_fs fake;
static struct oa_framestore fs = {&fake_ops, &fake};
static struct oa_vision_cfg cfg;
static struct oa_vision v;
static struct oa_vision_result out;

static void setup(void)
{
	memset(&fake, 0, sizeof(fake));
	fake.read_fail_at = -1;
	oa_vision_cfg_default(&cfg);
}

static void vision_scan_returns_eagain_without_reading_when_no_new_frame(void)
{
	setup();
	fake.freeze_ret = -OA_EAGAIN;
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), -OA_EAGAIN);
	OA_CHECK_EQ(fake.n, 1);
	OA_CHECK_EQ(fake.calls[0], CALL_FREEZE);
	OA_CHECK_EQ(v.scans, 0);
}

static void vision_scan_freezes_reads_rows_246_to_253_then_releases(void)
{
	uint32_t i;

	setup();
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), 0);
	OA_CHECK_EQ(fake.n, 10);
	OA_CHECK_EQ(fake.calls[0], CALL_FREEZE);
	for (i = 0; i < 8u; i++) {
		OA_CHECK_EQ(fake.calls[1 + i], CALL_READ);
		OA_CHECK_EQ(fake.rows[1 + i], 246 + i);
	}
	OA_CHECK_EQ(fake.calls[9], CALL_RELEASE);
	OA_CHECK_EQ(v.scans, 1);
}

static void vision_scan_streamed_letterbox_equals_the_plain_mean(void)
{
	uint32_t c, r;

	setup();
	cfg.row0 = 100;
	cfg.rows_log2 = 5; /* 32 rows: sums up to 8160 need the high byte */
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), 0);
	for (c = 0; c < W; c++) {
		uint32_t sum = 0;

		for (r = 100; r < 132u; r++) {
			sum += fake_px(r, c);
		}
		OA_CHECK_EQ(out.average[c], sum / 32u);
	}
	OA_CHECK_EQ(fake.n, 34);
}

static void vision_scan_releases_the_store_when_a_read_fails(void)
{
	setup();
	fake.read_fail_at = 3;
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), -OA_EIO);
	OA_CHECK_EQ(fake.n, 6); /* freeze, 4 reads, release */
	OA_CHECK_EQ(fake.calls[5], CALL_RELEASE);
	OA_CHECK_EQ(v.scans, 0);
}

static void vision_scan_reports_a_freeze_fault_as_eio_without_release(void)
{
	setup();
	fake.freeze_ret = -OA_EIO;
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), -OA_EIO);
	OA_CHECK_EQ(fake.n, 1);
}

static void vision_scan_single_row_at_the_top(void)
{
	uint32_t c;

	setup();
	cfg.row0 = 0;
	cfg.rows_log2 = 0;
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), 0);
	OA_CHECK_EQ(fake.rows[1], 0);
	for (c = 0; c < W; c++) {
		OA_CHECK_EQ(out.average[c], fake_px(0, c));
	}
}

static void vision_init_rejects_an_invalid_cfg_and_leaves_state(void)
{
	setup();
	v.scans = 1234;
	cfg.row0 = 250;
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), -OA_EINVAL);
	OA_CHECK_EQ(v.scans, 1234);
}

static void vision_scan_rejects_a_cfg_made_invalid_after_init_without_io(void)
{
	setup();
	OA_CHECK_EQ(oa_vision_init(&v, &cfg), 0);
	cfg.rows_log2 = 200; /* the caller's cfg, edited after init */
	OA_CHECK_EQ(oa_framestore_scan(&v, &fs, &out), -OA_EINVAL);
	OA_CHECK_EQ(fake.n, 0);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"vision_scan_returns_eagain_without_reading_when_no_new_frame",
	     vision_scan_returns_eagain_without_reading_when_no_new_frame},
	    {"vision_scan_freezes_reads_rows_246_to_253_then_releases",
	     vision_scan_freezes_reads_rows_246_to_253_then_releases},
	    {"vision_scan_streamed_letterbox_equals_the_plain_mean",
	     vision_scan_streamed_letterbox_equals_the_plain_mean},
	    {"vision_scan_releases_the_store_when_a_read_fails",
	     vision_scan_releases_the_store_when_a_read_fails},
	    {"vision_scan_reports_a_freeze_fault_as_eio_without_release",
	     vision_scan_reports_a_freeze_fault_as_eio_without_release},
	    {"vision_scan_single_row_at_the_top", vision_scan_single_row_at_the_top},
	    {"vision_init_rejects_an_invalid_cfg_and_leaves_state",
	     vision_init_rejects_an_invalid_cfg_and_leaves_state},
	    {"vision_scan_rejects_a_cfg_made_invalid_after_init_without_io",
	     vision_scan_rejects_a_cfg_made_invalid_after_init_without_io},
	};
	return oa_test_run("vision_scan", cases, OA_TEST_COUNT(cases));
}
