/*
 * Unit-test images: the whole of mps2-an386's SSRAM (tests carry newlib's stdio and their
 * fixtures). rdimon's crt0 moves the stack to the top of the 16 MiB PSRAM that QEMU reports
 * through SYS_HEAPINFO, so the reservation here is nominal.
 */
MEMORY
{
	FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 4M
	RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4M
}
OA_STACK_SIZE = 4K;
INCLUDE sections.ld
