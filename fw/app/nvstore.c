/* The non-volatile page's layout (oa/nvstore.h). */
#include "oa/nvstore.h"

#include <stddef.h>

#include "oa/err.h"
#include "oa/settings.h"

#define MAGIC0	 0x4Fu /* 'O' */
#define MAGIC1	 0x4Eu /* 'N' */
#define BODY	 8u
#define CRC_AT	 12u
#define RESERVED 11u

int oa_nv_pack(const struct oa_nv *nv, uint8_t page[OA_NVPAGE_SIZE])
{
	uint16_t crc;

	if (nv == NULL || page == NULL || oa_vision_template_check(&nv->tmpl) != 0) {
		return -OA_EINVAL;
	}
	page[0] = MAGIC0;
	page[1] = MAGIC1;
	page[2] = OA_NV_VERSION;
	page[3] = BODY;
	page[4] = nv->avoiding ? OA_NV_FLAG_AVOIDING : 0u;
	page[5] = nv->tmpl.t1_min_px;
	page[6] = nv->tmpl.t1_max_px;
	page[7] = nv->tmpl.t2_min_px;
	page[8] = nv->tmpl.t2_max_px;
	page[9] = nv->tmpl.t3_min_px;
	page[10] = nv->tmpl.t3_max_px;
	page[RESERVED] = 0u;
	crc = oa_settings_crc16(page, CRC_AT);
	page[CRC_AT] = (uint8_t)(crc >> 8);
	page[CRC_AT + 1u] = (uint8_t)(crc & 0xFFu);
	page[14] = 0xFFu;
	page[15] = 0xFFu;
	return 0;
}

enum oa_nv_status oa_nv_unpack(const uint8_t page[OA_NVPAGE_SIZE], struct oa_nv *nv)
{
	struct oa_nv out;
	uint16_t crc;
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
	if (page[0] != MAGIC0 || page[1] != MAGIC1 || page[3] != BODY) {
		return OA_NV_CORRUPT;
	}
	crc = oa_settings_crc16(page, CRC_AT);
	if (page[CRC_AT] != (uint8_t)(crc >> 8) || page[CRC_AT + 1u] != (uint8_t)(crc & 0xFFu)) {
		return OA_NV_CORRUPT;
	}
	if (page[2] != OA_NV_VERSION) {
		return OA_NV_OTHER_VERSION;
	}
	if ((page[4] & (uint8_t)~OA_NV_FLAG_AVOIDING) != 0u || page[RESERVED] != 0u) {
		return OA_NV_CORRUPT;
	}
	out.avoiding = (page[4] & OA_NV_FLAG_AVOIDING) != 0u;
	out.tmpl.t1_min_px = page[5];
	out.tmpl.t1_max_px = page[6];
	out.tmpl.t2_min_px = page[7];
	out.tmpl.t2_max_px = page[8];
	out.tmpl.t3_min_px = page[9];
	out.tmpl.t3_max_px = page[10];
	if (oa_vision_template_check(&out.tmpl) != 0) {
		return OA_NV_CORRUPT;
	}
	*nv = out;
	return OA_NV_OK;
}
