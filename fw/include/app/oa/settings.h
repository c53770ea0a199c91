/**
 * @file
 * @brief CRC-checked persistence of what the unit learns at installation.
 *
 * The learned feature template is the one thing the unit finds out for itself (the learning
 * sequence at installation); everything else is the board's const configuration. A board
 * that has non-volatile storage saves the record after ::OA_APP_EVENT_LEARNED and loads it at
 * start-up with oa_app_load_settings(), so the unit need not be recalibrated after every
 * power cycle. The record: magic "OA", version, length, the six template bytes, CRC-16.
 *
 * CRC: CRC-16/CCITT-FALSE (polynomial 1021h, initial FFFFh, no reflection, no final xor;
 * check value 29B1h for "123456789"), over every byte before it, stored high byte first.
 */
#ifndef OA_SETTINGS_H
#define OA_SETTINGS_H

#include <stddef.h>
#include <stdint.h>

#include "oa/vision.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Size of a packed settings record, bytes. */
#define OA_SETTINGS_SIZE 12u

/** @brief Version written into the record; a record of another version is rejected. */
#define OA_SETTINGS_VERSION 1u

/** @brief What is persisted. */
struct oa_settings {
	struct oa_vision_template tmpl; /**< the learned feature template */
};

/**
 * @brief CRC-16/CCITT-FALSE of a buffer.
 * @param[in] data the bytes.
 * @param[in] len their number.
 * @return the CRC (FFFFh for an empty buffer).
 */
uint16_t oa_settings_crc16(const uint8_t *data, size_t len);

/**
 * @brief Pack settings into a record.
 * @param[in] s the settings.
 * @param[out] buf OA_SETTINGS_SIZE bytes.
 * @retval 0 packed.
 * @retval -OA_EINVAL a NULL argument, or a template with a min above its max.
 */
int oa_settings_pack(const struct oa_settings *s, uint8_t buf[OA_SETTINGS_SIZE]);

/**
 * @brief Unpack and check a record.
 * @param[in] buf the record as stored.
 * @param[in] len bytes available at @p buf.
 * @param[out] s the settings; written only on success.
 * @retval 0 valid record, @p s filled.
 * @retval -OA_EBADMSG wrong size, magic, version or CRC, or an invalid template (erased or
 *         corrupted storage); the caller keeps its defaults.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_settings_unpack(const uint8_t *buf, size_t len, struct oa_settings *s);

#ifdef __cplusplus
}
#endif

#endif /* OA_SETTINGS_H */
