/*
 * Stack depth of one firmware step, measured by the replay. The target provides a probe that
 * paints the stack below the caller and finds the deepest word overwritten
 * (tests/target/stack_probe_cortex_m.c); the host build links stack_probe_none.c (returns 0).
 */
#ifndef OA_STACK_PROBE_H
#define OA_STACK_PROBE_H

#include <stdint.h>

/* Paints the stack region below the caller with a known pattern. */
void replay_stack_paint(void);

/* Bytes of stack below the caller's frame overwritten since the last paint (0 = no probe). */
uint32_t replay_stack_used(void);

#endif /* OA_STACK_PROBE_H */
