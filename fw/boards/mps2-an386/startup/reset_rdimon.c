/*
 * Reset for the unit tests: copies .data, then hands over to newlib's rdimon crt0, which
 * zeroes .bss, asks the host for heap and stack (SYS_HEAPINFO), opens the semihosted stdio,
 * calls main and exits with its status.
 */
#include "startup.h"

void _start(void) __attribute__((noreturn));

void Reset_Handler(void)
{
	oa_board_copy_data();
	_start();
}
