/* A core file that reaches a driver: must not compile (probe-expects: oa/hctl1100.h ). */
#include "oa/hctl1100.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return 0;
}
