/* The settings record and the one record format it shares with the non-volatile page. */
#include "oa/settings.h"

#include "oa/err.h"
#include "record.h"

#define RECORD_MAGIC 0x4Fu /* 'O', every record */
#define KIND	     0x41u /* 'A', the settings record */
#define BODY	     OA_RECORD_TEMPLATE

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

void oa_record_seal(uint8_t *rec, uint8_t kind, uint8_t version, uint8_t body_len)
{
	const size_t crc_at = OA_RECORD_HEAD + (size_t)body_len;
	uint16_t crc;

	rec[0] = RECORD_MAGIC;
	rec[1] = kind;
	rec[2] = version;
	rec[3] = body_len;
	crc = oa_settings_crc16(rec, crc_at);
	rec[crc_at] = (uint8_t)(crc >> 8);
	rec[crc_at + 1u] = (uint8_t)(crc & 0xFFu);
}

int oa_record_check(const uint8_t *rec, uint8_t kind, uint8_t body_len)
{
	const size_t crc_at = OA_RECORD_HEAD + (size_t)body_len;
	uint16_t crc;

	if (rec[0] != RECORD_MAGIC || rec[1] != kind || rec[3] != body_len) {
		return -OA_EBADMSG;
	}
	crc = oa_settings_crc16(rec, crc_at);
	if (rec[crc_at] != (uint8_t)(crc >> 8) || rec[crc_at + 1u] != (uint8_t)(crc & 0xFFu)) {
		return -OA_EBADMSG;
	}
	return 0;
}

void oa_record_put_template(uint8_t *at, const struct oa_vision_template *t)
{
	at[0] = t->t1_min_px;
	at[1] = t->t1_max_px;
	at[2] = t->t2_min_px;
	at[3] = t->t2_max_px;
	at[4] = t->t3_min_px;
	at[5] = t->t3_max_px;
}

void oa_record_get_template(const uint8_t *at, struct oa_vision_template *t)
{
	t->t1_min_px = at[0];
	t->t1_max_px = at[1];
	t->t2_min_px = at[2];
	t->t2_max_px = at[3];
	t->t3_min_px = at[4];
	t->t3_max_px = at[5];
}

int oa_settings_pack(const struct oa_settings *s, uint8_t buf[OA_SETTINGS_SIZE])
{
	if (s == NULL || buf == NULL || oa_vision_template_check(&s->tmpl) != 0) {
		return -OA_EINVAL;
	}
	oa_record_put_template(&buf[OA_RECORD_HEAD], &s->tmpl);
	oa_record_seal(buf, KIND, OA_SETTINGS_VERSION, BODY);
	return 0;
}

int oa_settings_unpack(const uint8_t *buf, size_t len, struct oa_settings *s)
{
	struct oa_settings out;

	if (buf == NULL || s == NULL) {
		return -OA_EINVAL;
	}
	if (len < OA_SETTINGS_SIZE || oa_record_check(buf, KIND, BODY) != 0 ||
	    buf[2] != OA_SETTINGS_VERSION) {
		return -OA_EBADMSG;
	}
	oa_record_get_template(&buf[OA_RECORD_HEAD], &out.tmpl);
	if (oa_vision_template_check(&out.tmpl) != 0) {
		return -OA_EBADMSG;
	}
	*s = out;
	return 0;
}
