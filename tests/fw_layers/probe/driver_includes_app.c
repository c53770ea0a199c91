/* A driver that reaches the app: must not compile (probe-expects: oa/terminal.h ). */
#include "oa/terminal.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return 0;
}
