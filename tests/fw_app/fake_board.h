/* The supervisor's whole board made of fakes: the fake 8255 (tests/fw_hctl) with its two
 * HCTL-1100 register files, the fake serial port and the fake frame store. Shared by the
 * supervisor test and its soak. */
#ifndef FW_APP_FAKE_BOARD_H
#define FW_APP_FAKE_BOARD_H

#include "fake_pia.h"
#include "fakes.h"
#include "oa/app.h"

#include <stdbool.h>
#include <stdint.h>

/* Reset the three fakes and bind them into a board for oa_app_init. */
struct oa_app_board fake_board_reset(struct fake_pia *pia, struct fake_serial *ser,
				     struct fake_fs *fs);

/* Both fake chips reach their final position: actual := final (R29H..R2BH copied to
 * R12H..R14H) and the profile-in-progress flag (status bit 4) clears. */
void fake_board_finish_move(struct fake_pia *pia);

/* Whether either chip was written register `reg` (any value) since pia->n_tx was zeroed. */
bool fake_board_wrote_any(const struct fake_pia *pia, uint8_t reg);

#endif /* FW_APP_FAKE_BOARD_H */
