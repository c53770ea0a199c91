/*
 * Stack probe for the replay on the Cortex-M4: paints 8 KiB below the caller's stack pointer
 * with a pattern before a firmware step, and afterwards finds the deepest word that no longer
 * holds it. The result is the stack the step used below the replay's main loop, exact to a
 * word, provided no step goes deeper than 8 KiB (then it reports the whole 8 KiB).
 */
#include "stack_probe.h"

#define PROBE_BYTES 8192u
#define PROBE_FILL  0xA5C35A3Cu

static uintptr_t probe_top;

static uintptr_t current_sp(void)
{
	uintptr_t sp;

	__asm__ volatile("mov %0, sp" : "=r"(sp));
	return sp;
}

void replay_stack_paint(void)
{
	/* Everything below this function's own frame is free; start 64 bytes lower still. */
	uintptr_t top = current_sp() - 64u;
	volatile uint32_t *p = (volatile uint32_t *)(top - PROBE_BYTES);

	for (uint32_t i = 0; i < PROBE_BYTES / 4u; i++) {
		p[i] = PROBE_FILL;
	}
	/* The caller's frame ends about where this function's began. */
	probe_top = top + 64u;
}

uint32_t replay_stack_used(void)
{
	const volatile uint32_t *p = (const volatile uint32_t *)(probe_top - 64u - PROBE_BYTES);
	uint32_t i = 0;

	while (i < PROBE_BYTES / 4u && p[i] == PROBE_FILL) {
		i++;
	}
	return (uint32_t)(probe_top - (uintptr_t)&p[i]);
}
