/*
 * The golden-replay vector format (tests/replay/README.md): everything that crossed the
 * firmware's HAL in one run, in the order the firmware caused it, so that the firmware alone
 * can be re-run on another machine and checked bit for bit.
 *
 * File: an 8-byte magic "OAVEC1\0\0", a u32 count of configuration overrides, each a 32-byte
 * NUL-padded field name (oa_app_cfg_set()) and an i32 value, then records to the end of the
 * file. All integers little-endian. A record is 16 bytes:
 *   u8 kind (enum oa_vector_kind), u8 port, u8 value, u8 0, u16 row, u16 len, i32 result,
 *   u32 now_us
 * followed, for an OA_VECTOR_FS_LINE record with result 0, by `len` pixels.
 */
#ifndef OA_VECTOR_H
#define OA_VECTOR_H

#include <stdint.h>

#define OA_VECTOR_MAGIC		"OAVEC1\0\0"
#define OA_VECTOR_MAGIC_LEN	8u
#define OA_VECTOR_NAME_LEN	32u
#define OA_VECTOR_RECORD_LEN	16u
#define OA_VECTOR_MAX_OVERRIDES 16u

/* What a record describes; the values are those of the sil board's I/O tap. */
enum oa_vector_kind {
	OA_VECTOR_PIA_WRITE = 0,  /* firmware wrote value to PIA port (an output) */
	OA_VECTOR_PIA_READ = 1,	  /* firmware read value from PIA port (an input) */
	OA_VECTOR_FS_FREEZE = 2,  /* frame-store freeze; result is what it returned (input) */
	OA_VECTOR_FS_LINE = 3,	  /* line read of row, len pixels follow (input) */
	OA_VECTOR_FS_RELEASE = 4, /* frame-store release (output) */
	OA_VECTOR_SERIAL_RX = 5,  /* serial getc; result is the byte or -OA_EAGAIN (input) */
	OA_VECTOR_SERIAL_TX = 6,  /* serial putc of value; result what it returned (output) */
	OA_VECTOR_TICK = 7,	  /* the firmware was stepped at now_us */
	OA_VECTOR_GUIDANCE = 8,	  /* guidance read: value 1 when the wire is detected, result
				     the pick-up's offset in mm (input) */
};

struct oa_vector_record {
	uint8_t kind;
	uint8_t port;
	uint8_t value;
	uint16_t row;
	uint16_t len;
	int32_t result;
	uint32_t now_us;
};

/* Decodes a 16-byte record. */
void oa_vector_decode(const uint8_t raw[OA_VECTOR_RECORD_LEN], struct oa_vector_record *r);

/* Encodes a record into 16 bytes. */
void oa_vector_encode(const struct oa_vector_record *r, uint8_t raw[OA_VECTOR_RECORD_LEN]);

/* Little-endian helpers. */
uint32_t oa_vector_get_u32(const uint8_t *p);
void oa_vector_put_u32(uint8_t *p, uint32_t v);

#endif /* OA_VECTOR_H */
