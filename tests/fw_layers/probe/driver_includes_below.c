/* Control: a driver including core and driver headers builds. */
#include "oa/err.h"
#include "oa/framestore.h"
#include "oa/hal.h"
#include "oa/hctl1100.h"
#include "oa/pia.h"
#include "oa/vision.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return -OA_EINVAL;
}
