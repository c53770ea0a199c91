/**
 * @file
 * @brief The motion primitives TURN and ADVANCE (appendix 3's `turnleft`, `turnright`,
 *        `straightmove`): relative trapezoidal moves of both wheels through the HCTL-1100
 *        driver, and the ranges of their configuration.
 *
 * Motor A is the right wheel, B the left; a right turn drives the right wheel back and the
 * left forward. Positions are reset by the driver before each move; completion is
 * oa_hctl_move_finished().
 */
#ifndef OA_MOTION_H
#define OA_MOTION_H

#include <stdint.h>

#include "oa/avoid.h"
#include "oa/hctl1100.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Largest oa_motion_cfg::turn_counts (least: 1). */
#define OA_MOTION_TURN_COUNTS_MAX 65535
/** @brief Largest magnitude of oa_motion_cfg::turn_right_extra_counts and _left_. */
#define OA_MOTION_EXTRA_COUNTS_MAX 4096
/** @brief Largest oa_motion_cfg::advance_counts (least: 1). */
#define OA_MOTION_ADVANCE_COUNTS_MAX 1000000

/** @brief Motion primitives in encoder counts (appendix 3's constants). */
struct oa_motion_cfg {
	int32_t turn_counts;		 /**< TURN: each wheel, counts; listing 290h, 1..65535 */
	int32_t turn_right_extra_counts; /**< added to both wheels on a right turn; listing 28h */
	int32_t turn_left_extra_counts;	 /**< added to both wheels on a left turn; listing 0 */
	int32_t advance_counts;		 /**< ADVANCE: both wheels, counts; listing 800h */
};

/**
 * @brief Fill a configuration with the listing's values: TURN 290h (+28h on right turns),
 *        ADVANCE 800h.
 * @param[out] m configuration.
 */
void oa_motion_cfg_default(struct oa_motion_cfg *m);

/**
 * @brief Check a configuration: the one place its ranges are tested.
 * @param[in] m configuration.
 * @retval 0 valid.
 * @retval -OA_EINVAL a count outside its range, or a turn of less than 1 count with its
 *         extra counts added.
 */
int oa_motion_cfg_check(const struct oa_motion_cfg *m);

/**
 * @brief Start one move: TURN_LEFT, TURN_RIGHT or ADVANCE (oa_hctl_move_trapezoid()).
 * @param[in,out] hctl the driver (holding the drives).
 * @param[in]     m    configuration.
 * @param[in]     cmd  the move.
 * @retval 0 started.
 * @retval -OA_EINVAL @p cmd is not a move.
 * @return otherwise the driver's error.
 */
int oa_motion_start(struct oa_hctl *hctl, const struct oa_motion_cfg *m, enum oa_avoid_cmd cmd);

#ifdef __cplusplus
}
#endif

#endif /* OA_MOTION_H */
