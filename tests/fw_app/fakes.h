/* Fakes of the serial port and the frame store for the supervisor's tests. */
#ifndef FW_APP_FAKES_H
#define FW_APP_FAKES_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "oa/hal.h"

#define FAKE_TX_MAX 8192
#define FAKE_RX_MAX 256

struct fake_serial {
	uint8_t rx[FAKE_RX_MAX];
	size_t rx_len, rx_pos;
	uint8_t tx[FAKE_TX_MAX];
	size_t tx_len;
	int tx_room; /* bytes putc accepts until refilled; < 0 unlimited */
};

void fake_serial_reset(struct fake_serial *s);
struct oa_serial fake_serial_bind(struct fake_serial *s);
void fake_serial_feed(struct fake_serial *s, const char *bytes, size_t n);
/* Compare the bytes sent since the last clear with want[0..n); prints a diff, counts a failure. */
void fake_serial_expect(struct fake_serial *s, const char *want, size_t n, const char *what);
void fake_serial_clear_tx(struct fake_serial *s);

/* What the next frame shows in the letterbox rows: a square wave of period 10 px over a band of
 * columns (a code there) on a dark floor, or the calibration board. */
enum fake_view {
	VIEW_CLEAR = 0,
	VIEW_LEFT,   /* columns 0..79 */
	VIEW_CENTRE, /* columns 90..159 */
	VIEW_RIGHT,  /* columns 180..255 */
	VIEW_BOARD,  /* the calibration board: bars 3 px, gap 3, bar 3, gap 7 */
};

struct fake_fs {
	bool ready;  /* a new frame waits to be frozen */
	bool frozen; /* frozen, not yet released */
	enum fake_view view;
	int freeze_err; /* returned by freeze when a frame is ready and this is non-zero */
	int freezes, releases, reads;
};

void fake_fs_reset(struct fake_fs *f);
struct oa_framestore fake_fs_bind(struct fake_fs *f);
uint8_t fake_view_px(enum fake_view v, uint16_t col);

#endif /* FW_APP_FAKES_H */
