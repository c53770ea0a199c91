/**
 * @file
 * @brief The ops table of the host's guidance sensor (the wire pick-up), as the board gives
 *        the unit a reading of it.
 *
 * A wire-guided AGV's host follows the guide wire with a pick-up that measures the lateral
 * offset of the wire within a small range (the simulated host: +-100 mm, 300 mm ahead of the
 * drive axle). The unit reads the same signal through its board (a tap on the host's
 * interface) to find the wire again before it hands the drives back (oa/approach.h).
 */
#ifndef OA_GUIDANCE_H
#define OA_GUIDANCE_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Operations of the guidance sensor. */
struct oa_guidance_ops {
	/**
	 * @brief Read the sensor's newest sample.
	 * @param[in,out] ctx the board's state (struct oa_guidance::ctx).
	 * @param[out] detected true while the wire is within the pick-up's range.
	 * @param[out] offset_mm the pick-up's lateral offset from the wire, mm, + when the
	 *             pick-up is left of the wire; meaningful only when detected.
	 * @retval 0 read.
	 * @retval -OA_EIO the sensor could not be read (taken as not detected).
	 */
	int (*read)(void *ctx, bool *detected, int16_t *offset_mm);
};

/** @brief The guidance sensor: its ops and the board's state for them. */
struct oa_guidance {
	const struct oa_guidance_ops *ops; /**< the operations; NULL = the board has none */
	void *ctx;			   /**< passed to every operation */
};

#ifdef __cplusplus
}
#endif

#endif /* OA_GUIDANCE_H */
