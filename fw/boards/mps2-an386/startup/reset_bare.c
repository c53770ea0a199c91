/*
 * Reset for the firmware image: no C library. Copies .data, zeroes .bss, runs main and ends
 * the simulation with main's status (semihosting; on hardware main never returns).
 */
#include "semihost.h"
#include "startup.h"

int main(void);

void Reset_Handler(void)
{
	oa_board_copy_data();
	for (uint32_t *p = __bss_start__; p < __bss_end__;) {
		*p++ = 0u;
	}
	oa_semihost_exit(main());
}
