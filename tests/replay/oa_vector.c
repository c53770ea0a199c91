#include "oa_vector.h"

uint32_t oa_vector_get_u32(const uint8_t *p)
{
	return (uint32_t)p[0] | ((uint32_t)p[1] << 8) | ((uint32_t)p[2] << 16) |
	       ((uint32_t)p[3] << 24);
}

void oa_vector_put_u32(uint8_t *p, uint32_t v)
{
	p[0] = (uint8_t)(v & 0xffu);
	p[1] = (uint8_t)((v >> 8) & 0xffu);
	p[2] = (uint8_t)((v >> 16) & 0xffu);
	p[3] = (uint8_t)((v >> 24) & 0xffu);
}

void oa_vector_decode(const uint8_t raw[OA_VECTOR_RECORD_LEN], struct oa_vector_record *r)
{
	r->kind = raw[0];
	r->port = raw[1];
	r->value = raw[2];
	r->row = (uint16_t)(raw[4] | (raw[5] << 8));
	r->len = (uint16_t)(raw[6] | (raw[7] << 8));
	r->result = (int32_t)oa_vector_get_u32(raw + 8);
	r->now_us = oa_vector_get_u32(raw + 12);
}

void oa_vector_encode(const struct oa_vector_record *r, uint8_t raw[OA_VECTOR_RECORD_LEN])
{
	raw[0] = r->kind;
	raw[1] = r->port;
	raw[2] = r->value;
	raw[3] = 0u;
	raw[4] = (uint8_t)(r->row & 0xffu);
	raw[5] = (uint8_t)(r->row >> 8);
	raw[6] = (uint8_t)(r->len & 0xffu);
	raw[7] = (uint8_t)(r->len >> 8);
	oa_vector_put_u32(raw + 8, (uint32_t)r->result);
	oa_vector_put_u32(raw + 12, r->now_us);
}
