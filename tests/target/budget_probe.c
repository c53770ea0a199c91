/*
 * Link probe for the firmware image's budget (ld/mps2_an386_fw.ld): FLASH_BYTES of constant
 * data and RAM_BYTES of zeroed data beside a minimal main. tests/target links it with the
 * image's linker script at sizes just over the budget and expects the linker to refuse.
 */
#include <stdint.h>

/* Not volatile: GCC places a const volatile object in .data (RAM), not in flash. */
const uint8_t probe_flash[FLASH_BYTES] = {1u};
volatile uint8_t probe_ram[RAM_BYTES];

int main(void)
{
	/* A run-time index keeps the whole of both arrays. */
	volatile uint32_t i = 0u;

	return probe_flash[i] + probe_ram[i];
}
