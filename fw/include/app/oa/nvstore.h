/**
 * @file
 * @brief The layout of the non-volatile page (oa/nvpage.h): what survives a reset.
 *
 * 16 bytes: magic "ON", version ::OA_NV_VERSION, body length 8, flags (bit 0: an avoidance was
 * in progress, ::OA_NV_FLAG_AVOIDING), the six template bytes T1min..T3max, one reserved 0
 * byte, CRC-16/CCITT-FALSE (oa_settings_crc16()) over bytes 0..11 high byte first, two FFh.
 * An erased page (all FFh) is a first start; anything else that fails the checks is corrupt,
 * and a page of another version is not read (the unit falls back to its defaults).
 */
#ifndef OA_NVSTORE_H
#define OA_NVSTORE_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/nvpage.h"
#include "oa/vision.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Version of the page layout written; another version is ::OA_NV_OTHER_VERSION. */
#define OA_NV_VERSION 2u
/** @brief Flag: an avoidance was in progress (set when it starts, cleared when it ends). */
#define OA_NV_FLAG_AVOIDING 0x01u

/** @brief What the page holds. */
struct oa_nv {
	struct oa_vision_template tmpl; /**< the template in force when written */
	bool avoiding;			/**< an avoidance was in progress */
};

/** @brief What oa_nv_unpack() found. */
enum oa_nv_status {
	OA_NV_OK = 0,	     /**< a valid page of this version */
	OA_NV_ERASED,	     /**< all FFh: never written (first start) */
	OA_NV_CORRUPT,	     /**< bad magic, length, CRC or template */
	OA_NV_OTHER_VERSION, /**< a valid magic and length but another layout version */
};

/**
 * @brief Pack @p nv into a page image.
 * @param[in] nv what to store (its template must pass oa_vision_template_check()).
 * @param[out] page ::OA_NVPAGE_SIZE bytes.
 * @retval 0 packed.
 * @retval -OA_EINVAL a NULL argument or an invalid template.
 */
int oa_nv_pack(const struct oa_nv *nv, uint8_t page[OA_NVPAGE_SIZE]);

/**
 * @brief Check and unpack a page image.
 * @param[in] page ::OA_NVPAGE_SIZE bytes as read.
 * @param[out] nv filled only for ::OA_NV_OK.
 * @return what the page is (::OA_NV_CORRUPT for a NULL argument).
 */
enum oa_nv_status oa_nv_unpack(const uint8_t page[OA_NVPAGE_SIZE], struct oa_nv *nv);

#ifdef __cplusplus
}
#endif

#endif /* OA_NVSTORE_H */
