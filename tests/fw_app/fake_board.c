#include "fake_board.h"

/* HCTL-1100 registers (data sheet addresses), typed here from appendix 4/5 */
#define R_STATUS    0x07
#define R_ACT_MSB   0x12
#define R_ACT_MID   0x13
#define R_ACT_LSB   0x14
#define R_FINAL_LSB 0x29
#define R_FINAL_MID 0x2A
#define R_FINAL_MSB 0x2B

struct oa_app_board fake_board_reset(struct fake_pia *pia, struct fake_serial *ser,
				     struct fake_fs *fs)
{
	struct oa_app_board b;

	fake_pia_reset(pia);
	fake_serial_reset(ser);
	fake_fs_reset(fs);
	b.pia = fake_pia_bind(pia);
	b.fs = fake_fs_bind(fs);
	b.serial = fake_serial_bind(ser);
	return b;
}

void fake_board_finish_move(struct fake_pia *pia)
{
	int chip;

	for (chip = 0; chip < 2; chip++) {
		pia->regs[chip][R_ACT_LSB] = pia->regs[chip][R_FINAL_LSB];
		pia->regs[chip][R_ACT_MID] = pia->regs[chip][R_FINAL_MID];
		pia->regs[chip][R_ACT_MSB] = pia->regs[chip][R_FINAL_MSB];
		pia->regs[chip][R_STATUS] &= (uint8_t)~0x10u;
	}
}

bool fake_board_wrote_any(const struct fake_pia *pia, uint8_t reg)
{
	int i;

	for (i = 0; i < pia->n_tx; i++) {
		if (!pia->tx[i].is_read && pia->tx[i].reg == reg) {
			return true;
		}
	}
	return false;
}
