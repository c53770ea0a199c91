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

#include "oa/pia.h" /* struct oa_pia_ops, enum oa_pia_port, struct oa_pia */

#ifdef __cplusplus
extern "C" {
#endif

/**
 * @brief Frame store operations (the video digitiser's 256 x 256 x 8-bit memory).
 *
 * The firmware freezes the store, reads the lines it needs one by one, and releases it so the
 * digitiser can capture again. Lines are streamed: no whole frame is ever held in RAM.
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
	 * @brief Copy row @p row (0 = top) of the frozen frame, @p len pixels from column 0, to
	 *        @p line.
	 * @param[in,out] ctx the board's frame store state (struct oa_framestore::ctx).
	 * @param[in] row frame row, 0..255 (0 = top).
	 * @param[out] line @p len pixels, 8-bit grey levels 0..255.
	 * @param[in] len pixels to copy from column 0, at most 256.
	 * @return 0, or -OA_EINVAL when the row or length is outside the frame, -OA_EIO when no
	 *         frame is frozen.
	 */
	int (*read_line)(void *ctx, uint16_t row, uint8_t *line, uint16_t len);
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
