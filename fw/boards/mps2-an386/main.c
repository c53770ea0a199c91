/*
 * The firmware image's main loop: set up the board, then step the supervisor from the tick,
 * for ever. The supervisor never waits, so the loop runs as fast as the core allows; every
 * timing decision uses the microsecond clock passed in.
 */
#include "board.h"

int main(void)
{
	static struct oa_board b;
	static struct oa_app_cfg cfg;
	static struct oa_app app;
	struct oa_app_board board;
	struct oa_nvpage nv;
	struct oa_input bumper;
	struct oa_output relay;
	struct oa_guidance guidance;

	oa_board_init(&b, &board);
	oa_app_cfg_default(&cfg);
	cfg.detect.identical_frames = 2u; /* a CCD's sensor noise: no frame comes twice */
	if (oa_app_init(&app, &cfg, &board) != 0) {
		return 1;
	}
	nv = oa_board_nvpage(&b);
	(void)oa_app_use_nvpage(&app, &nv);
	bumper = oa_board_bumper(&b);
	(void)oa_app_use_bumper(&app, &bumper);
	relay = oa_board_drive_relay(&b);
	(void)oa_app_use_drive_relay(&app, &relay);
	/* the hardware watchdog: a step loop that hangs (no kick for OA_BOARD_WDOG_TIMEOUT_US)
	 * traps in the NMI */
	oa_board_watchdog_start(&b, OA_BOARD_WDOG_TIMEOUT_US);
	guidance = oa_board_guidance(&b);
	(void)oa_app_use_guidance(&app, &guidance);
	for (;;) {
		(void)oa_app_step(&app, oa_board_now_us(&b));
		oa_board_watchdog_kick(&b);
	}
}
