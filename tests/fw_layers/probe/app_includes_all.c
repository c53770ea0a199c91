/* Control: an app file including headers of every layer builds. */
#include "oa/app.h"
#include "oa/err.h"
#include "oa/hctl1100.h"
#include "oa/poll.h"
#include "oa/settings.h"
#include "oa/terminal.h"
#include "oa/vision.h"

int oa_layer_probe(void);

int oa_layer_probe(void)
{
	return -OA_EINVAL;
}
