/* The supervisor on the fake board (fake_board.h) with the clock a test steps it on, and the
 * few steps and read-outs the latch and non-volatile page tests share. */
#ifndef FW_APP_FAKE_UNIT_H
#define FW_APP_FAKE_UNIT_H

#include "fake_board.h"

#include <stdbool.h>
#include <stdint.h>

struct fake_unit {
	struct oa_app_cfg cfg;
	struct oa_app app;
	struct fake_pia pia;
	struct fake_serial ser;
	struct fake_fs fs;
	uint32_t now; /* the supervisor's clock, microseconds */
};

/* now += dt_us, then one step of the supervisor at it (a failing step fails the test). */
void fake_unit_step_us(struct fake_unit *u, uint32_t dt_us);

/* One byte from the terminal, then fake_unit_step_us(dt_us). */
void fake_unit_key_after(struct fake_unit *u, char c, uint32_t dt_us);

/* A frame of view `v` ready in the frame store, then 25 ms (one frame period). */
void fake_unit_frame(struct fake_unit *u, enum fake_view v);

/* Whether the host holds the drives (the bus mux line on port C). */
bool fake_unit_host_has_drives(const struct fake_unit *u);

/* Whether the unit has sent `text` on the serial line since the fake was reset. */
bool fake_unit_tx_contains(const struct fake_unit *u, const char *text);

#endif /* FW_APP_FAKE_UNIT_H */
