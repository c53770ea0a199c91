/*
 * The one record format of what the unit keeps (fw/app private): the settings record
 * (oa/settings.h) and the non-volatile page (oa/nvstore.h) are both
 *
 *   magic 'O' + kind byte, version, body length N, N body bytes, CRC-16/CCITT-FALSE
 *   (oa_settings_crc16()) over the 4 + N bytes before it, high byte first,
 *
 * and both carry the learned template as six bytes T1min, T1max, T2min, T2max, T3min, T3max.
 * The callers place their own body bytes and extra tail; this packs the frame around them.
 */
#ifndef OA_APP_RECORD_H
#define OA_APP_RECORD_H

#include <stddef.h>
#include <stdint.h>

#include "oa/vision.h"

/* Bytes before the body: magic, kind, version, body length. */
#define OA_RECORD_HEAD 4u
/* Bytes of a packed template. */
#define OA_RECORD_TEMPLATE 6u

/*
 * Writes the head of a record of `kind`, `version` and `body_len` body bytes (already at
 * rec[OA_RECORD_HEAD..]) and the CRC after the body.
 */
void oa_record_seal(uint8_t *rec, uint8_t kind, uint8_t version, uint8_t body_len);

/*
 * Checks a record's magic, kind, body length and CRC (not its version: the callers differ in
 * what another version means). Returns 0 when they hold, -OA_EBADMSG when not.
 */
int oa_record_check(const uint8_t *rec, uint8_t kind, uint8_t body_len);

/* The six template bytes at `at`. */
void oa_record_put_template(uint8_t *at, const struct oa_vision_template *t);
void oa_record_get_template(const uint8_t *at, struct oa_vision_template *t);

#endif
