/* A core file that reaches the app: must not compile (probe-expects: oa/app.h ). */
#include "oa/app.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return 0;
}
