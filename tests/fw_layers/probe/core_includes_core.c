/* Control: a core file including core headers builds. */
#include "oa/avoid.h"
#include "oa/err.h"
#include "oa/lut.h"
#include "oa/nav.h"
#include "oa/vision.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return -OA_EINVAL;
}
