/*
 * The firmware image, held to the product's budget: 16 KiB of flash and 4 KiB of RAM
 * (data + bss + a 1 KiB stack). mps2-an386 has 4 MiB of SSRAM at both addresses; using only
 * the budget's share of it makes the linker, not a reviewer, reject an image that grows
 * beyond it.
 */
MEMORY
{
	FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 16K
	RAM (rwx) : ORIGIN = 0x20000000, LENGTH = 4K
}
OA_STACK_SIZE = 1K;
INCLUDE sections.ld
