/**
 * @file
 * @brief Dead reckoning during an avoidance: heading in 5 degree steps and deviation in u.
 *
 * When the avoidance starts, heading and deviation are zeroed (the thesis' "zero vector",
 * section 8.2). Each TURN changes the heading by one step of 5 degrees (+ anticlockwise, the
 * listing's `turnslog`); each ADVANCE of 50 mm adds 256 * sin(heading) to the deviation, read
 * from ::oa_lut_sin_x256 and signed by the heading, exactly as the listing's `getdeviation`.
 *
 * Units: `heading_steps` counts 5 degree steps, + anticlockwise (to the left of the path);
 * `deviation_u` is in u = ADVANCE / 256 = 50 mm / 256 = 0.195 mm, + to the left of the path.
 */
#ifndef OA_NAV_H
#define OA_NAV_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Largest |heading| the sine table covers: 18 steps = 90 degrees. */
#define OA_NAV_MAX_HEADING_STEPS 18

/** @brief Dead-reckoning state, owned by the caller. */
struct oa_nav {
	int16_t heading_steps; /**< heading in 5 degree steps, + anticlockwise, -18..18 */
	int16_t deviation_u;   /**< deviation from the path in u, + to the left */
};

/**
 * @brief Zero heading and deviation (the start of an avoidance).
 * @param[out] nav the state to reset.
 */
void oa_nav_reset(struct oa_nav *nav);

/**
 * @brief Account for one TURN of 5 degrees.
 * @param[in,out] nav the state.
 * @param[in] anticlockwise true for a left (+5 degree) turn, false for a right (-5) turn.
 * @retval 0 the heading changed by one step.
 * @retval -OA_ERANGE the turn would leave -18..18 steps (more than 90 degrees); the heading
 *         is left unchanged.
 */
int oa_nav_turn(struct oa_nav *nav, bool anticlockwise);

/**
 * @brief Account for one ADVANCE: deviation += sign(heading) * 256 * sin(|heading| * 5 deg).
 *
 * Overflow: the sum is formed in 32 bits and saturates at INT16_MIN / INT16_MAX instead of
 * wrapping (the 8031's two-byte sum would wrap).
 *
 * @param[in,out] nav the state.
 * @retval 0 the deviation was updated.
 * @retval -OA_ERANGE the deviation saturated at the int16 limit.
 * @retval -OA_EINVAL the heading is outside -18..18 steps; nothing changed.
 */
int oa_nav_advance(struct oa_nav *nav);

/**
 * @brief Deviation gained by one ADVANCE at a heading.
 * @param[in] heading_steps heading in 5 degree steps, -18..18.
 * @return the signed gain in u (-255..255); 0 for a heading outside -18..18.
 */
int16_t oa_nav_advance_gain_u(int16_t heading_steps);

#ifdef __cplusplus
}
#endif

#endif /* OA_NAV_H */
