/* The non-volatile page's layout (oa/nvstore.h), in the record format of record.h. */
#include "oa/nvstore.h"

#include <stddef.h>

#include "oa/err.h"
#include "record.h"

#define KIND	 0x4Eu /* 'N' */
#define FLAGS	 OA_RECORD_HEAD
#define TEMPLATE (OA_RECORD_HEAD + 1u)
#define RESERVED (TEMPLATE + OA_RECORD_TEMPLATE)
#define BODY	 (1u + OA_RECORD_TEMPLATE + 1u) /* flags, template, reserved */
#define TAIL	 (OA_RECORD_HEAD + BODY + 2u)	/* after the CRC: erased bytes */

int oa_nv_pack(const struct oa_nv *nv, uint8_t page[OA_NVPAGE_SIZE])
{
	unsigned i;

	if (nv == NULL || page == NULL || oa_vision_template_check(&nv->tmpl) != 0) {
		return -OA_EINVAL;
	}
	page[FLAGS] = nv->avoiding ? OA_NV_FLAG_AVOIDING : 0u;
	oa_record_put_template(&page[TEMPLATE], &nv->tmpl);
	page[RESERVED] = 0u;
	oa_record_seal(page, KIND, OA_NV_VERSION, BODY);
	for (i = TAIL; i < OA_NVPAGE_SIZE; i++) {
		page[i] = 0xFFu;
	}
	return 0;
}

enum oa_nv_status oa_nv_unpack(const uint8_t page[OA_NVPAGE_SIZE], struct oa_nv *nv)
{
	struct oa_nv out;
	unsigned i, erased = 0u;

	if (page == NULL || nv == NULL) {
		return OA_NV_CORRUPT;
	}
	for (i = 0; i < OA_NVPAGE_SIZE; i++) {
		erased += page[i] == 0xFFu ? 1u : 0u;
	}
	if (erased == OA_NVPAGE_SIZE) {
		return OA_NV_ERASED;
	}
	if (oa_record_check(page, KIND, BODY) != 0) {
		return OA_NV_CORRUPT;
	}
	if (page[2] != OA_NV_VERSION) {
		return OA_NV_OTHER_VERSION;
	}
	if ((page[FLAGS] & (uint8_t)~OA_NV_FLAG_AVOIDING) != 0u || page[RESERVED] != 0u) {
		return OA_NV_CORRUPT;
	}
	out.avoiding = (page[FLAGS] & OA_NV_FLAG_AVOIDING) != 0u;
	oa_record_get_template(&page[TEMPLATE], &out.tmpl);
	if (oa_vision_template_check(&out.tmpl) != 0) {
		return OA_NV_CORRUPT;
	}
	*nv = out;
	return OA_NV_OK;
}
