#include "oa/settings.h"

#include "oa/err.h"

#define MAGIC0 0x4Fu /* 'O' */
#define MAGIC1 0x41u /* 'A' */
#define BODY   6u

uint16_t oa_settings_crc16(const uint8_t *data, size_t len)
{
	uint16_t crc = 0xFFFFu;
	size_t i;
	unsigned bit;

	for (i = 0; i < len; i++) {
		crc = (uint16_t)(crc ^ (uint16_t)((uint16_t)data[i] << 8));
		for (bit = 0; bit < 8u; bit++) {
			if ((crc & 0x8000u) != 0u) {
				crc = (uint16_t)((uint16_t)(crc << 1) ^ 0x1021u);
			} else {
				crc = (uint16_t)(crc << 1);
			}
		}
	}
	return crc;
}

int oa_settings_pack(const struct oa_settings *s, uint8_t buf[OA_SETTINGS_SIZE])
{
	uint16_t crc;

	if (s == NULL || buf == NULL || oa_vision_template_check(&s->tmpl) != 0) {
		return -OA_EINVAL;
	}
	buf[0] = MAGIC0;
	buf[1] = MAGIC1;
	buf[2] = OA_SETTINGS_VERSION;
	buf[3] = BODY;
	buf[4] = s->tmpl.t1_min_px;
	buf[5] = s->tmpl.t1_max_px;
	buf[6] = s->tmpl.t2_min_px;
	buf[7] = s->tmpl.t2_max_px;
	buf[8] = s->tmpl.t3_min_px;
	buf[9] = s->tmpl.t3_max_px;
	crc = oa_settings_crc16(buf, OA_SETTINGS_SIZE - 2u);
	buf[10] = (uint8_t)(crc >> 8);
	buf[11] = (uint8_t)(crc & 0xFFu);
	return 0;
}

int oa_settings_unpack(const uint8_t *buf, size_t len, struct oa_settings *s)
{
	struct oa_settings out;
	uint16_t crc;

	if (buf == NULL || s == NULL) {
		return -OA_EINVAL;
	}
	if (len < OA_SETTINGS_SIZE || buf[0] != MAGIC0 || buf[1] != MAGIC1 ||
	    buf[2] != OA_SETTINGS_VERSION || buf[3] != BODY) {
		return -OA_EBADMSG;
	}
	crc = oa_settings_crc16(buf, OA_SETTINGS_SIZE - 2u);
	if (buf[10] != (uint8_t)(crc >> 8) || buf[11] != (uint8_t)(crc & 0xFFu)) {
		return -OA_EBADMSG;
	}
	out.tmpl.t1_min_px = buf[4];
	out.tmpl.t1_max_px = buf[5];
	out.tmpl.t2_min_px = buf[6];
	out.tmpl.t2_max_px = buf[7];
	out.tmpl.t3_min_px = buf[8];
	out.tmpl.t3_max_px = buf[9];
	if (oa_vision_template_check(&out.tmpl) != 0) {
		return -OA_EBADMSG;
	}
	*s = out;
	return 0;
}
