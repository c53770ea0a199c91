/**
 * @file
 * @brief Frame-store driver: one scan of the video digitiser's store through
 *        `struct oa_framestore_ops` (freeze, read the letterbox lines, release), computed by
 *        the vision core (oa/vision.h) on the caller's result.
 *
 * The vision core does no I/O; this driver is the one place that reads letterbox lines from
 * the store. It reads exactly N = 2^`rows_log2` lines from `row0` into `out->turning` and adds
 * each with oa_vision_letterbox_add(), so a scan needs no RAM beyond
 * `struct oa_vision_result` and a few bytes of stack.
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
 * Non-blocking: when no new frame is ready it returns at once. Reads exactly N lines. The
 * frame store is released on every path after a successful freeze.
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
		       struct oa_vision_result *out);

#ifdef __cplusplus
}
#endif

#endif /* OA_FRAMESTORE_H */
