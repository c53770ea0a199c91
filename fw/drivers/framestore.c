/*
 * Frame-store driver: the letterbox lines of one frame, read through the board's
 * struct oa_framestore_ops into the caller's result and summed by the vision core.
 * See oa/framestore.h for the contract.
 */
#include "oa/framestore.h"

#include "oa/err.h"

/* N lines from row0, each read into out->turning and added to the column sums. */
static int framestore_read_letterbox(const struct oa_vision_cfg *cfg,
				     const struct oa_framestore *fs, struct oa_vision_result *out)
{
	uint_fast16_t rows = (uint_fast16_t)(1u << cfg->rows_log2);
	uint_fast16_t r;

	oa_vision_letterbox_begin(out);
	for (r = 0u; r < rows; r++) {
		uint16_t row = (uint16_t)(cfg->row0 + r);

		if (fs->ops->read_line(fs->ctx, row, out->turning, (uint16_t)OA_VISION_WIDTH) !=
		    0) {
			return -OA_EIO;
		}
		oa_vision_letterbox_add(out, out->turning);
	}
	oa_vision_letterbox_end(out, cfg->rows_log2);
	return 0;
}

int oa_framestore_scan(struct oa_vision *v, const struct oa_framestore *fs,
		       struct oa_vision_result *out)
{
	/* The configuration is the caller's and may have changed since init: check it before
	 * it sizes the reads. */
	int err = oa_vision_cfg_check(v->cfg);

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
	err = framestore_read_letterbox(v->cfg, fs, out);
	fs->ops->release(fs->ctx);
	if (err != 0) {
		return err;
	}
	return oa_vision_scan_finish(v, out);
}
