#include "oa/err.h"

const char *oa_strerror(int err)
{
	switch (-err) {
	case 0:
		return "OK";
	case OA_EINVAL:
		return "EINVAL";
	case OA_EIO:
		return "EIO";
	case OA_EAGAIN:
		return "EAGAIN";
	case OA_ETIMEDOUT:
		return "ETIMEDOUT";
	case OA_ERANGE:
		return "ERANGE";
	case OA_EBUSY:
		return "EBUSY";
	case OA_EBADMSG:
		return "EBADMSG";
	case OA_EDOM:
		return "EDOM";
	default:
		return "EUNKNOWN";
	}
}
