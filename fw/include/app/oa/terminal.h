/**
 * @file
 * @brief The serial terminal: the listing's messages, byte for byte, over a non-blocking
 *        serial port.
 *
 * Every text the unit sends lives in this module (oa_term_text()). The listing (appendix 3)
 * sends each message with `sendmessage`, which ends it with a 0 byte on the line; that
 * delimiter is kept (configurable). Numbers go out as the listing's `convert` does: `$`, two
 * upper-case hex digits and a space per byte (`$FB ` for a heading of -5 steps).
 *
 * Output is queued in the caller-owned struct and drained by oa_term_flush() as fast as the
 * port accepts it; nothing waits. When the queue is full the rest of a message is dropped and
 * counted, never blocked on.
 */
#ifndef OA_TERMINAL_H
#define OA_TERMINAL_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/hal.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Size of the transmit queue, bytes (an AGV STATUS REPORT is about 300). */
#define OA_TERM_TX_SIZE 1024u

/** @brief The unit's messages; all but the last three are the listing's strings. */
enum oa_term_msg {
	OA_TERM_MSG_OFFER = 0,	   /**< m1: learning sequence offer */
	OA_TERM_MSG_ABORTED,	   /**< m2: learning sequence aborted, defaults */
	OA_TERM_MSG_POSITION,	   /**< m3: position the calibration object, press C */
	OA_TERM_MSG_LEARNED,	   /**< m4: learned feature parameters are */
	OA_TERM_MSG_T1MIN,	   /**< m4a */
	OA_TERM_MSG_T1MAX,	   /**< m4b */
	OA_TERM_MSG_T2MIN,	   /**< m4c */
	OA_TERM_MSG_T2MAX,	   /**< m4d */
	OA_TERM_MSG_T3MIN,	   /**< m4e */
	OA_TERM_MSG_T3MAX,	   /**< m4f */
	OA_TERM_MSG_RUNNING,	   /**< m5: system is now running */
	OA_TERM_MSG_PRESS_C,	   /**< m7: press C to continue, other key re-initialises */
	OA_TERM_MSG_HELLO,	   /**< hellomess: now doing obstacle avoidance */
	OA_TERM_MSG_TURNING,	   /**< turned: AGV is now turning to avoid obstacle */
	OA_TERM_MSG_PROCEEDING,	   /**< proceed: AGV is now proceeding past obstacle */
	OA_TERM_MSG_OBST_CODE,	   /**< obstdet: obstacle detected code */
	OA_TERM_MSG_TURN_FAIL,	   /**< turnfail: FAILED DURING TURN */
	OA_TERM_MSG_ADVANCE_FAIL,  /**< advfail: FAILED DURING ADVANCE */
	OA_TERM_MSG_REPORT_TITLE,  /**< reporttitle + turnsmade (one message in the listing) */
	OA_TERM_MSG_ADVANCES_MADE, /**< advancesmade */
	OA_TERM_MSG_DEVIATION,	   /**< deviat */
	OA_TERM_MSG_DESIRED_THETA, /**< dest */
	OA_TERM_MSG_ERROR_ANGLE,   /**< errt */
	OA_TERM_MSG_CANPASS,	   /**< passornot */
	OA_TERM_MSG_PASSEDYET,	   /**< passedornot */
	OA_TERM_MSG_LOR,	   /**< leftright */
	OA_TERM_MSG_FROM_LEFT,	   /**< leftdetected */
	OA_TERM_MSG_FROM_CENTRE,   /**< centredetected */
	OA_TERM_MSG_FROM_RIGHT,	   /**< rightdetected */
	OA_TERM_MSG_TRUE,	   /**< truthhood */
	OA_TERM_MSG_FALSE,	   /**< falsehood */
	OA_TERM_MSG_LEARN_FAILED,  /**< not in the listing: calibration rejected */
	OA_TERM_MSG_FAULT,	   /**< not in the listing: a fault stopped the vehicle */
	OA_TERM_MSG_HANDED_BACK,   /**< not in the listing: drives given back to the host */
	OA_TERM_MSG_LATCHED,	   /**< not in the listing: latched, how to clear it */
	OA_TERM_MSG_CLEAR_ASK,	   /**< not in the listing: the clear prompt, before the cause */
	OA_TERM_MSG_CLEAR_YN,	   /**< not in the listing: the clear prompt, after the cause */
	OA_TERM_MSG_NOT_CLEARED,   /**< not in the listing: clear cancelled, still latched */
	OA_TERM_MSG_STOP_FAILED,   /**< not in the listing: drives not read back stopped */
	OA_TERM_MSG_NV_DEFAULTS,   /**< not in the listing: settings page invalid, defaults */
	OA_TERM_MSG_BUMPER,	   /**< not in the listing: bumper contact, cannot clear */
	OA_TERM_MSG_COUNT,	   /**< number of messages (not a message) */
};

/** @brief Terminal state, owned by the caller. */
struct oa_terminal {
	struct oa_serial serial;     /**< the port (copied at init) */
	bool nul_delimiter;	     /**< end each message with a 0 byte, as the listing */
	uint16_t head;		     /**< next byte to send */
	uint16_t count;		     /**< bytes queued */
	uint32_t dropped;	     /**< bytes dropped because the queue was full */
	uint8_t tx[OA_TERM_TX_SIZE]; /**< the transmit queue (ring) */
};

/** @brief What the AGV STATUS REPORT shows (the listing's `report`). */
struct oa_term_report {
	int16_t turnslog;      /**< heading, 5 degree steps, + anticlockwise */
	uint16_t howmanysofar; /**< advances since ADVANCEAGV began (low byte is shown) */
	int16_t deviation_u;   /**< deviation, u (two bytes, high first) */
	int16_t destheta_deg;  /**< desired heading, degrees (low byte) */
	int16_t errtheta_deg;  /**< heading error, degrees (low byte) */
	bool canpass;	       /**< the listing's canpass */
	bool passedyet;	       /**< the listing's passedyet */
	bool lor_right;	       /**< lor: true when passing on the right */
	bool from_left;	       /**< last scan: obstfromleft */
	bool from_centre;      /**< last scan: obstfromcentre */
	bool from_right;       /**< last scan: obstfromright */
};

/**
 * @brief Initialise a terminal on a serial port; the queue is empty.
 * @param[out] t the state.
 * @param[in] serial the port (copied; its ops must outlive @p t).
 * @param[in] nul_delimiter true to end each message with a 0 byte as the listing does.
 */
void oa_term_init(struct oa_terminal *t, const struct oa_serial *serial, bool nul_delimiter);

/**
 * @brief The bytes of a message, without the delimiter.
 * @param[in] msg the message.
 * @return a constant NUL-terminated string; "" for a value outside the enum.
 */
const char *oa_term_text(enum oa_term_msg msg);

/**
 * @brief Queue a message (and the 0 delimiter when configured).
 * @param[in,out] t the terminal.
 * @param[in] msg the message.
 */
void oa_term_message(struct oa_terminal *t, enum oa_term_msg msg);

/**
 * @brief Queue a byte as the listing's `convert`: `$`, two hex digits, a space.
 * @param[in,out] t the terminal.
 * @param[in] value the byte.
 */
void oa_term_hex(struct oa_terminal *t, uint8_t value);

/**
 * @brief Queue one raw byte (the echo of a key).
 * @param[in,out] t the terminal.
 * @param[in] c the byte.
 */
void oa_term_putc(struct oa_terminal *t, uint8_t c);

/**
 * @brief Queue TRUE or FALSE as the listing's `sendboolean`.
 * @param[in,out] t the terminal.
 * @param[in] value the flag.
 */
void oa_term_bool(struct oa_terminal *t, bool value);

/**
 * @brief Queue the AGV STATUS REPORT.
 * @param[in,out] t the terminal.
 * @param[in] r the values, in the listing's order.
 */
void oa_term_send_report(struct oa_terminal *t, const struct oa_term_report *r);

/**
 * @brief Queue the learned feature parameters (m4, m4a..m4f with the values, m5).
 * @param[in,out] t the terminal.
 * @param[in] t_px the template as six bytes: T1min, T1max, T2min, T2max, T3min, T3max.
 */
void oa_term_learned(struct oa_terminal *t, const uint8_t t_px[6]);

/**
 * @brief Queue a zero-terminated text as it is (no delimiter).
 * @param[in,out] t the terminal.
 * @param[in] s the text.
 */
void oa_term_puts(struct oa_terminal *t, const char *s);

/**
 * @brief Send queued bytes until the port is full or the queue is empty.
 * @param[in,out] t the terminal.
 * @return the number of bytes still queued.
 */
uint16_t oa_term_flush(struct oa_terminal *t);

/**
 * @brief Read one received byte.
 * @param[in,out] t the terminal.
 * @return the byte (0..255), or -OA_EAGAIN when none is waiting.
 */
int oa_term_getc(struct oa_terminal *t);

#ifdef __cplusplus
}
#endif

#endif /* OA_TERMINAL_H */
