#include "stack_probe.h"

void replay_stack_paint(void)
{
}

uint32_t replay_stack_used(void)
{
	return 0u;
}
