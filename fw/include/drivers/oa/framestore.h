/**
 * @file
 * @brief Frame-store driver: one scan of the video digitiser's store through
 *        `struct oa_framestore_ops` (freeze, take the letterbox, release), computed by the
 *        vision core (oa/vision.h) on the caller's result.
 *
 * The vision core does no I/O; this driver is the one place that asks the store for the
 * letterbox. The board's `read_letterbox` op writes the column means of the N = 2^`rows_log2`
 * rows from `row0` into `out->average` (using `out->filtered` and `out->turning` as scratch if
 * it must), so a scan needs no RAM beyond `struct oa_vision_result` and a few bytes of stack.
 * A board whose store delivers one line at a time implements the op with
 * oa_framestore_letterbox_lines().
 */
#ifndef OA_FRAMESTORE_H
#define OA_FRAMESTORE_H

#include "oa/hal.h"
#include "oa/vision.h"

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @brief Scan one frame: freeze the store, read the letterbox rows, release, run the
 *        pipeline with the template in force.
 *
 * Non-blocking: when no new frame is ready it returns at once. The frame store is released
 * on every path after a successful freeze.
 * @param[in,out] v   vision state (counts the scan).
 * @param[in]     fs  frame store to read.
 * @param[out]    out result; fully written on success, unspecified on error.
 * @retval 0 a new frame was scanned.
 * @retval -OA_EAGAIN no new frame yet (the store was not frozen); call again later.
 * @retval -OA_EIO the frame store failed to freeze or to deliver a line.
 * @retval -OA_EINVAL the configuration (changed since oa_vision_init()) is invalid; the frame
 *         store is not touched.
 */
int oa_framestore_scan(struct oa_vision *v, const struct oa_framestore *fs,
		       OA_XDATA struct oa_vision_result *out);

/**
 * @brief Reads one line of a frozen frame (a board's line source): @p len pixels of row
 *        @p row from column 0 into @p line.
 * @return 0, or a negative error code (the letterbox stops at the first one).
 */
typedef int (*oa_framestore_line_fn)(void *ctx, uint16_t row, uint8_t *line, uint16_t len);

/**
 * @brief The `read_letterbox` op over a line-by-line source: reads the N = 2^@p rows_log2
 *        rows from @p row0 in order, each whole (256 pixels) into `out->turning`, and sums
 *        them with oa_vision_letterbox_add() (then oa_vision_letterbox_end()).
 *
 * Reads exactly N lines and stops at the first that fails.
 * @param[in,out] ctx       passed to @p read_line.
 * @param[in]     read_line the board's line reader.
 * @param[in]     row0      first row.
 * @param[in]     rows_log2 log2 N, 0..8.
 * @param[out]    out       `average` written, `filtered` and `turning` overwritten.
 * @retval 0 done.
 * @retval other the failing line's code (`out->average` unspecified).
 */
int oa_framestore_letterbox_lines(void *ctx, oa_framestore_line_fn read_line, uint16_t row0,
				  uint8_t rows_log2, OA_XDATA struct oa_vision_result *out);

#ifdef __cplusplus
}
#endif

#endif /* OA_FRAMESTORE_H */
