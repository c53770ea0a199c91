/*
 * Frame-store driver: the letterbox of one frame, taken through the board's
 * struct oa_framestore_ops into the caller's result, and the vision core's pipeline on it.
 * See oa/framestore.h for the contract.
 */
#include "oa/framestore.h"

#include "oa/err.h"

int oa_framestore_letterbox_lines(void *ctx, oa_framestore_line_fn read_line, uint16_t row0,
				  uint8_t rows_log2, OA_XDATA struct oa_vision_result *out)
{
	uint_fast16_t rows = (uint_fast16_t)(1u << rows_log2);
	uint_fast16_t r;

	oa_vision_letterbox_begin(out);
	for (r = 0u; r < rows; r++) {
		int err =
		    read_line(ctx, (uint16_t)(row0 + r), out->turning, (uint16_t)OA_VISION_WIDTH);

		if (err != 0) {
			return err;
		}
		oa_vision_letterbox_add(out, out->turning);
	}
	oa_vision_letterbox_end(out, rows_log2);
	return 0;
}

int oa_framestore_scan(struct oa_vision *v, const struct oa_framestore *fs,
		       OA_XDATA struct oa_vision_result *out)
{
	const struct oa_vision_cfg *cfg = v->cfg;
	/* The configuration is the caller's and may have changed since init: check it before
	 * it sizes the reads. */
	int err = oa_vision_cfg_check(cfg);

	if (err != 0) {
		return err;
	}
	err = fs->ops->freeze(fs->ctx);
	if (err == -OA_EAGAIN) {
		return err;
	}
	if (err != 0) {
		return -OA_EIO;
	}
	err = fs->ops->read_letterbox(fs->ctx, cfg->row0, cfg->rows_log2, out);
	fs->ops->release(fs->ctx);
	if (err != 0) {
		return -OA_EIO;
	}
	return oa_vision_scan_finish(v, out);
}
