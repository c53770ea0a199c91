/*
 * The board's hardware watchdog under QEMU (mps2-an386 emulates the CMSDK APB watchdog):
 * kicked, it stays quiet; a loop that stops kicking traps in the NMI (the vector table's
 * fault handler prints "FAULT: exception 02" and exits with 120) within the timeout. ctest
 * matches that line and fails on "still running".
 */
#include <stdio.h>

#include "board.h"

#define TIMEOUT_US 20000u

int main(void)
{
	static struct oa_board b;
	struct oa_app_board board;
	uint32_t t0;

	oa_board_init(&b, &board);
	printf("watchdog: started, %u us\n", (unsigned)TIMEOUT_US);
	oa_board_watchdog_start(&b, TIMEOUT_US);
	t0 = oa_board_now_us(&b);
	while ((uint32_t)(oa_board_now_us(&b) - t0) < 10u * TIMEOUT_US) {
		oa_board_watchdog_kick(&b);
	}
	printf("watchdog: kicked for %u us without a trap; the loop hangs now\n",
	       (unsigned)(10u * TIMEOUT_US));
	fflush(stdout);
	t0 = oa_board_now_us(&b);
	while ((uint32_t)(oa_board_now_us(&b) - t0) < 100u * TIMEOUT_US) {
		/* hung: no kick */
	}
	printf("still running after %u us without a kick\n", (unsigned)(100u * TIMEOUT_US));
	return 1;
}
