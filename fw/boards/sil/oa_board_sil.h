/**
 * @file
 * @brief The `sil` board: the firmware's HAL ops wired to the software-in-the-loop harness.
 *
 * The board holds no emulator code. Its PIA wraps a downstream `struct oa_pia` the harness
 * supplies and forwards every bus cycle to it (the 8255 emulator behind it drives the HCTL-1100
 * emulators; a replay serves the logged cycles instead), adding only the I/O tap; its frame
 * store is a 256 x 256 x 8-bit memory the harness captures camera frames into (a new frame
 * every 25 ms of simulated time, dropped while the firmware holds the store frozen, as the
 * digitiser of the 1992 unit did); its serial port is a pair of byte queues the runner fills
 * (scripted terminal input) and drains (firmware output).
 *
 * Every input and output crossing the board can be recorded through an optional I/O tap: each
 * PIA write and read with its value, each frame-store freeze, line read and release, each
 * serial byte in and out, and each firmware tick. A recording of the tap is enough to replay
 * the firmware alone, bit for bit, on the host or on a target.
 *
 * The board state is caller-owned (about 66 KB, mostly the frame store); no globals.
 */
#ifndef OA_BOARD_SIL_H
#define OA_BOARD_SIL_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/guidance.h"
#include "oa/hal.h"
#include "oa/input.h"
#include "oa/nvpage.h"

/** @brief Width and height of the frame store in pixels. */
#define OA_BOARD_SIL_FRAME_PX 256u
/** @brief Capacity of the receive queue (bytes the runner sends to the firmware). */
#define OA_BOARD_SIL_RX_SIZE 256u
/** @brief Capacity of the transmit queue (bytes the firmware sends, until drained). */
#define OA_BOARD_SIL_TX_SIZE 1024u

/** @brief What one I/O tap record describes. */
enum oa_board_sil_io_kind {
	OA_BOARD_SIL_IO_PIA_WRITE = 0, /**< firmware wrote `value` to PIA `port` */
	OA_BOARD_SIL_IO_PIA_READ = 1,  /**< firmware read `value` from PIA `port` */
	OA_BOARD_SIL_IO_FS_FREEZE = 2, /**< frame-store freeze; `result` is its return code */
	OA_BOARD_SIL_IO_FS_LINE =
	    3, /**< line read: `row`, `len`, `line` (NULL on error), `result` */
	OA_BOARD_SIL_IO_FS_RELEASE = 4, /**< frame-store release */
	OA_BOARD_SIL_IO_SERIAL_RX = 5,	/**< serial getc; `result` is the byte or -OA_EAGAIN */
	OA_BOARD_SIL_IO_SERIAL_TX = 6,	/**< serial putc of `value`; `result` its return code */
	OA_BOARD_SIL_IO_TICK = 7,     /**< the harness is about to step the firmware at `now_us` */
	OA_BOARD_SIL_IO_GUIDANCE = 8, /**< guidance read: `value` 1 when the wire is detected,
					 `result` the pick-up's offset, mm */
};

/** @brief One I/O tap record; fields that do not apply to the kind are 0 (or NULL). */
struct oa_board_sil_io {
	enum oa_board_sil_io_kind kind; /**< what happened */
	uint8_t port;			/**< PIA port (enum oa_pia_port value) */
	uint8_t value;			/**< byte written or read */
	uint16_t row;			/**< frame-store row, 0 = top */
	uint16_t len;			/**< pixels in `line` */
	const uint8_t *line;		/**< the pixels read; valid only during the callback */
	int32_t result;			/**< return code of the operation */
	uint32_t now_us;		/**< tick time, simulated microseconds (TICK only) */
};

/**
 * @brief The optional I/O tap: called for every record, in the order the firmware causes them.
 * @param[in] ctx the tap context given to oa_board_sil_init().
 * @param[in] io  the record; valid only during the call.
 */
typedef void (*oa_board_sil_tap_fn)(void *ctx, const struct oa_board_sil_io *io);

/** @brief Board state; caller-owned, initialised by oa_board_sil_init(). */
struct oa_board_sil {
	struct oa_pia downstream; /**< the PIA the board wraps: the 8255 emulator's, not owned */
	oa_board_sil_tap_fn tap;  /**< I/O tap, or NULL */
	void *tap_ctx;		  /**< passed to the tap */
	uint8_t store[OA_BOARD_SIL_FRAME_PX * OA_BOARD_SIL_FRAME_PX]; /**< the frame store */
	bool fresh;			  /**< a frame was captured since the last freeze */
	bool frozen;			  /**< the firmware holds the store */
	bool has_frame;			  /**< at least one frame was ever captured */
	uint32_t frames_captured;	  /**< frames written into the store */
	uint32_t frames_dropped;	  /**< frames offered while frozen (not captured) */
	uint8_t rx[OA_BOARD_SIL_RX_SIZE]; /**< receive queue storage */
	uint16_t rx_head;		  /**< next byte the firmware reads */
	uint16_t rx_count;		  /**< bytes waiting */
	uint8_t tx[OA_BOARD_SIL_TX_SIZE]; /**< transmit queue storage */
	uint16_t tx_head;		  /**< next byte the runner drains */
	uint16_t tx_count;		  /**< bytes waiting */
	uint8_t nv[OA_NVPAGE_SIZE];	  /**< the emulated flash page (FFh = erased) */
	uint32_t nv_writes;		  /**< page writes (erase + program) so far */
	bool bumper;			  /**< the bumper's contact is made */
	bool wire_detected;		  /**< guidance: the wire is within the pick-up's range */
	int16_t wire_offset_mm;		  /**< guidance: the pick-up's offset from the wire, mm,
					       + when left of it */
	bool drive_power;		  /**< the drive-power relay is closed (energised; false
					       at init: the drives unpowered until the firmware
					       closes it) */
	uint32_t relay_writes;		  /**< writes to the relay so far */
};

/**
 * @brief Initialise the board: empty frame store (no frame yet), empty serial queues.
 * @param[out] b       the board.
 * @param[in]  downstream the PIA behind the board's (the 8255 emulator's; copied): its ops
 *                        and both their entry points non-NULL.
 * @param[in]  tap     the I/O tap, or NULL for none.
 * @param[in]  tap_ctx passed to @p tap.
 * @retval 0 initialised.
 * @retval -OA_EINVAL @p b or @p downstream is NULL, or one of its ops is NULL.
 */
int oa_board_sil_init(struct oa_board_sil *b, const struct oa_pia *downstream,
		      oa_board_sil_tap_fn tap, void *tap_ctx);

/**
 * @brief The board's PIA, for the firmware's HCTL-1100 driver.
 * @param[in] b the board.
 * @return a PIA whose ops forward to the downstream PIA (and the tap); ctx is @p b.
 */
struct oa_pia oa_board_sil_pia(struct oa_board_sil *b);

/**
 * @brief The board's frame store, for the firmware's vision.
 * @param[in] b the board.
 * @return a frame store whose ops read the captured frame; ctx is @p b.
 */
struct oa_framestore oa_board_sil_framestore(struct oa_board_sil *b);

/**
 * @brief Read part of one line of the frozen frame, as the frame store's `read_letterbox` op
 *        reads each of its rows (the same FS_LINE tap record), for tests and tools that look
 *        at a few pixels.
 * @param[in]  b    the board.
 * @param[in]  row  frame row, 0..255.
 * @param[out] line @p len pixels from column 0.
 * @param[in]  len  pixels, at most 256.
 * @return 0, -OA_EINVAL for a row or length outside the frame, -OA_EIO when no frame is frozen.
 */
int oa_board_sil_read_line(struct oa_board_sil *b, uint16_t row, uint8_t *line, uint16_t len);

/**
 * @brief The board's serial port, for the firmware's terminal.
 * @param[in] b the board.
 * @return a serial port on the board's queues; ctx is @p b.
 */
struct oa_serial oa_board_sil_serial(struct oa_board_sil *b);

/**
 * @brief The board's emulated flash page, for the firmware's settings and its
 *        "avoidance in progress" flag (oa_app_use_nvpage()).
 *
 * Erased (all FFh) at oa_board_sil_init(); it keeps its bytes over a new oa_app_init() on the
 * same board, as a flash page keeps them over a reset of the unit. A write erases the page
 * and programs it at once.
 * @param[in] b the board.
 * @return a page on oa_board_sil::nv; ctx is @p b.
 */
struct oa_nvpage oa_board_sil_nvpage(struct oa_board_sil *b);

/**
 * @brief The board's bumper input, for oa_app_use_bumper().
 * @param[in] b the board.
 * @return an input that reads oa_board_sil::bumper; ctx is @p b.
 */
struct oa_input oa_board_sil_bumper(struct oa_board_sil *b);

/**
 * @brief Make or break the bumper's contact (the harness' world does, on a collision).
 * @param[in,out] b the board.
 * @param[in] active true: contact.
 */
void oa_board_sil_set_bumper(struct oa_board_sil *b, bool active);

/**
 * @brief The board's drive-power relay output, for oa_app_use_drive_relay(). Not on the I/O
 *        tap (like the bumper): recorded replay vectors keep their records.
 * @param[in] b the board.
 * @return an output that sets oa_board_sil::drive_power; ctx is @p b.
 */
struct oa_output oa_board_sil_drive_relay(struct oa_board_sil *b);

/**
 * @brief The board's guidance-sensor input (the host's wire pick-up), for
 *        oa_app_use_guidance().
 * @param[in] b the board.
 * @return a sensor that reads oa_board_sil::wire_detected and oa_board_sil::wire_offset_mm;
 *         ctx is @p b.
 */
struct oa_guidance oa_board_sil_guidance(struct oa_board_sil *b);

/**
 * @brief Set the guidance sensor's reading (the harness does, every step, from the host's
 *        pick-up model).
 * @param[in,out] b the board.
 * @param[in] detected the wire is within the pick-up's range.
 * @param[in] offset_mm the pick-up's lateral offset from the wire, mm, + when left of it.
 */
void oa_board_sil_set_guidance(struct oa_board_sil *b, bool detected, int16_t offset_mm);

/**
 * @brief Offer a new camera frame to the digitiser (the harness calls this every 25 ms).
 * @param[in,out] b  the board.
 * @param[in]     px 256 x 256 pixels, row-major, row 0 at the top.
 * @retval 0 captured: the next freeze gets it.
 * @retval -OA_EBUSY the firmware holds the store frozen; the frame is dropped.
 * @retval -OA_EINVAL @p b or @p px is NULL.
 */
int oa_board_sil_capture(struct oa_board_sil *b, const uint8_t *px);

/**
 * @brief Offer a new camera frame of which only rows @p row0 .. @p row0 + @p rows - 1 can differ
 *        from the store: the digitiser writes those rows and leaves the others as they are.
 *        The store then holds what oa_board_sil_capture() of @p px would have left in it
 *        provided every other row of @p px equals the store's (the harness's camera renders
 *        only the letterbox rows: copying them alone saves 64 KB of copying per frame).
 * @param[in,out] b    the board.
 * @param[in]     px   256 x 256 pixels, row-major, row 0 at the top.
 * @param[in]     row0 the first row written.
 * @param[in]     rows how many rows are written.
 * @retval 0 captured: the next freeze gets it.
 * @retval -OA_EBUSY the firmware holds the store frozen; the frame is dropped.
 * @retval -OA_EINVAL @p b or @p px is NULL, or the rows reach past the frame's last row.
 */
int oa_board_sil_capture_rows(struct oa_board_sil *b, const uint8_t *px, uint16_t row0,
			      uint16_t rows);

/**
 * @brief Tell whether the firmware holds the frame store frozen.
 * @param[in] b the board.
 * @return true while frozen (a capture would be dropped).
 */
bool oa_board_sil_is_frozen(const struct oa_board_sil *b);

/**
 * @brief Queue one byte for the firmware to receive (scripted terminal input).
 * @param[in,out] b the board.
 * @param[in]     c the byte.
 * @retval 0 queued.
 * @retval -OA_EAGAIN the receive queue is full.
 */
int oa_board_sil_serial_feed(struct oa_board_sil *b, uint8_t c);

/**
 * @brief Take the oldest byte the firmware sent.
 * @param[in,out] b the board.
 * @return the byte (0..255), or -OA_EAGAIN when none is waiting.
 */
int oa_board_sil_serial_take(struct oa_board_sil *b);

/**
 * @brief Record a firmware tick on the tap; call just before each firmware step.
 * @param[in] b      the board.
 * @param[in] now_us the simulated time passed to the step, microseconds.
 */
void oa_board_sil_tick(struct oa_board_sil *b, uint32_t now_us);

#endif /* OA_BOARD_SIL_H */
