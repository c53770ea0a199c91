/**
 * @file
 * @brief Hardware abstraction: the only way the firmware reaches hardware.
 *
 * Each interface is a table of function pointers plus an opaque context. A board (real
 * hardware, the SIL harness, or a unit-test fake) provides one `const` ops table per
 * interface. No operation blocks: an operation that cannot complete now says so with
 * `-OA_EAGAIN` and the caller tries again on a later step.
 */
#ifndef OA_HAL_H
#define OA_HAL_H

#include <stdint.h>

#include "oa/pia.h"    /* struct oa_pia_ops, enum oa_pia_port, struct oa_pia */
#include "oa/vision.h" /* struct oa_vision_result, OA_XDATA */

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @brief Frame store operations (the video digitiser's 256 x 256 x 8-bit memory).
 *
 * The firmware freezes the store, takes the letterbox of the frozen frame (the column means
 * of a few consecutive rows) and releases it so the digitiser can capture again. No whole
 * frame is ever held in RAM: the board sums the rows where they are (a memory-mapped store
 * column by column with oa_vision_average(), a line-by-line source with
 * oa_framestore_letterbox_lines() of oa/framestore.h).
 */
struct oa_framestore_ops {
	/**
	 * @brief Freeze the newest complete frame for reading.
	 * @param[in,out] ctx the board's frame store state (struct oa_framestore::ctx).
	 * @return 0 when a frame newer than the last one released is frozen, -OA_EAGAIN when no
	 *         new frame has been captured yet, -OA_EIO on a digitiser fault.
	 */
	int (*freeze)(void *ctx);
	/**
	 * @brief The letterbox of the frozen frame: for every column c = 0..255,
	 *        `out->average[c] = (sum of pixel(row, c) for row0 <= row < row0 + 2^rows_log2)
	 *        >> rows_log2` (truncated; the sums fit 16 bits), as oa_vision_average() computes
	 *        it on the rows laid out one after the other.
	 * @param[in,out] ctx the board's frame store state (struct oa_framestore::ctx).
	 * @param[in] row0 first row, 0 = top; row0 + 2^rows_log2 <= 256.
	 * @param[in] rows_log2 log2 of the number of rows, 0..8.
	 * @param[out] out `average` written; `filtered` and `turning` may be used as scratch
	 *             (overwritten), every other member untouched.
	 * @return 0, or -OA_EINVAL when the rows are outside the frame, -OA_EIO when no frame is
	 *         frozen or a row could not be read (`out->average` is then unspecified).
	 */
	int (*read_letterbox)(void *ctx, uint16_t row0, uint8_t rows_log2,
			      OA_XDATA struct oa_vision_result *out);
	/**
	 * @brief Release the frozen frame; the digitiser captures again.
	 * @param[in,out] ctx the board's frame store state (struct oa_framestore::ctx).
	 */
	void (*release)(void *ctx);
};

/** @brief Byte-wide serial port (the terminal line), non-blocking in both directions. */
struct oa_serial_ops {
	/**
	 * @brief Take the next received byte, without waiting.
	 * @param[in,out] ctx the board's serial state (struct oa_serial::ctx).
	 * @return the next received byte (0..255), or -OA_EAGAIN when none is waiting.
	 */
	int (*getc)(void *ctx);
	/**
	 * @brief Queue one byte for sending, without waiting.
	 * @param[in,out] ctx the board's serial state (struct oa_serial::ctx).
	 * @param[in] c the byte, 0..255.
	 * @return 0 when @p c was queued for sending, -OA_EAGAIN when the transmitter is full.
	 */
	int (*putc)(void *ctx, uint8_t c);
};

/** @brief A frame store instance: its ops and the board's context for them. */
struct oa_framestore {
	const struct oa_framestore_ops *ops; /**< operations, owned by the board */
	void *ctx;			     /**< board or emulator state passed to each op */
};

/** @brief A serial port instance: its ops and the board's context for them. */
struct oa_serial {
	const struct oa_serial_ops *ops; /**< operations, owned by the board */
	void *ctx;			 /**< board or emulator state passed to each op */
};

#ifdef __cplusplus
}
#endif

#endif /* OA_HAL_H */
