/**
 * @file
 * @brief Odometry from what the wheels did: a pose dead-reckoned from the HCTL-1100s' actual
 *        wheel counts, in a finer integer frame than the thesis' 5 degree / 50 mm steps.
 *
 * The thesis' dead reckoning (oa/nav.h) counts nominal moves: every TURN is 5 degrees, every
 * ADVANCE 50 mm, and the deviation grows by the 8-bit sine table ::oa_lut_sin_x256. This
 * module integrates instead what each wheel actually turned, as read back from the
 * controllers after each move: the difference of the two wheels' travel gives the heading
 * change, their mean the distance; the position is integrated at the mid-move heading (exact
 * for a move of constant curvature to second order).
 *
 * Frame (zeroed when an avoidance starts, the thesis' "zero vector"): x along the path (the
 * wire) forward, y lateral, + to the left (as oa_nav::deviation_u), heading + anticlockwise
 * (towards the left).
 *
 * Units and scales:
 * - x, y: micrometres (int32_t): 1 um = 1/195.3 u; range +-2147 m, far beyond any aisle. The
 *   sums saturate at INT32_MIN / INT32_MAX (oa_odom_update() returns -OA_ERANGE).
 * - heading: binary angle, #OA_ODOM_BAM_PER_TURN = 65536 units per turn (0.0055 degree);
 *   held in int32_t, so it keeps whole turns (no wrap within +-32767 turns).
 * - wheel travel: quadrature counts; the geometry (struct oa_odom_cfg) converts them with
 *   counts per metre of wheel travel and the track (wheel-to-wheel distance) in micrometres.
 *
 * Sine and cosine: ::oa_odom_sin_q15() interpolates linearly in a generated 65-entry table of
 * round(32768 sin(k * 90 / 64 degrees)), k = 0..64 (one quarter turn); the interpolation
 * error is below 3 parts in 32768. Integer only, no float.
 *
 * Overflow: each update takes counts within the HCTL-1100's 24-bit range (|counts| <=
 * 2^23); products are formed in 64 bits (the quotients fit 32 bits for any such move) and
 * divided by oa_odom_div_round() (the heading change in two steps, by counts_per_m and by
 * track_um: within one unit of the exact rounded value).
 */
#ifndef OA_ODOM_H
#define OA_ODOM_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Binary-angle units per turn: heading 16384 = 90 degrees. */
#define OA_ODOM_BAM_PER_TURN 65536L
/** @brief Binary-angle units per 5 degree TURN step of the thesis (910.2, rounded). */
#define OA_ODOM_BAM_PER_STEP 910
/** @brief Least oa_odom_cfg::counts_per_m. */
#define OA_ODOM_COUNTS_PER_M_MIN 1000
/** @brief Largest oa_odom_cfg::counts_per_m. */
#define OA_ODOM_COUNTS_PER_M_MAX 1000000
/** @brief Least oa_odom_cfg::track_um (50 mm). */
#define OA_ODOM_TRACK_UM_MIN 50000
/** @brief Largest oa_odom_cfg::track_um (5 m). */
#define OA_ODOM_TRACK_UM_MAX 5000000
/** @brief Largest |counts| of one wheel in one update (the HCTL-1100's 24-bit range). */
#define OA_ODOM_COUNTS_MAX 8388607L
/** @brief One in Q15: sin(90 degrees) = 32768. */
#define OA_ODOM_Q15_ONE 32768

/** @brief Wheel geometry (settings `odo_counts_per_m`, `odo_track_um`). */
struct oa_odom_cfg {
	int32_t counts_per_m; /**< quadrature counts per metre of wheel travel, 1000..1000000
				   (the simulated vehicle: 40960 = 2048 counts per 50 mm) */
	int32_t track_um;     /**< distance between the wheels' contact points, um,
				   50000..5000000 (the simulated vehicle: 367000) */
};

/** @brief A pose in the avoidance frame (see the file comment for units). */
struct oa_pose {
	int32_t x_um;	     /**< along the path, um, + forward */
	int32_t y_um;	     /**< across the path, um, + to the left */
	int32_t heading_bam; /**< heading, 1/65536 turn, + anticlockwise */
};

/**
 * @brief Fill the geometry with the simulated vehicle's: 40960 counts per metre, track
 *        367 mm.
 * @param[out] cfg the geometry.
 */
void oa_odom_cfg_default(struct oa_odom_cfg *cfg);

/**
 * @brief Check a geometry.
 * @param[in] cfg the geometry.
 * @retval 0 both fields within their ranges.
 * @retval -OA_EINVAL NULL or a field out of range.
 */
int oa_odom_cfg_check(const struct oa_odom_cfg *cfg);

/**
 * @brief Zero the pose (the start of an avoidance).
 * @param[out] pose the pose.
 */
void oa_odom_reset(struct oa_pose *pose);

/**
 * @brief Account for one move from the wheels' actual counts.
 *
 * heading += (right - left) / track; distance = (right + left) / 2; x += distance *
 * cos(mid heading), y += distance * sin(mid heading), where mid heading = the heading before
 * the move + half its change.
 *
 * @param[in,out] pose the pose.
 * @param[in] cfg the geometry (checked by the caller).
 * @param[in] right_counts the right wheel's travel during the move, counts (motor A).
 * @param[in] left_counts the left wheel's travel during the move, counts (motor B).
 * @retval 0 updated.
 * @retval -OA_EINVAL |counts| beyond #OA_ODOM_COUNTS_MAX; nothing changed.
 * @retval -OA_ERANGE x or y saturated at the int32 limits.
 */
int oa_odom_update(struct oa_pose *pose, const struct oa_odom_cfg *cfg, int32_t right_counts,
		   int32_t left_counts);

/**
 * @brief Sine of a binary angle, Q15.
 * @param[in] bam the angle, 1/65536 turn (any value; taken modulo one turn).
 * @return sin in Q15, -32768..32768.
 */
int32_t oa_odom_sin_q15(int32_t bam);

/**
 * @brief Cosine of a binary angle, Q15.
 * @param[in] bam the angle, 1/65536 turn.
 * @return cos in Q15, -32768..32768.
 */
int32_t oa_odom_cos_q15(int32_t bam);

/**
 * @brief The pose's lateral deviation in the thesis' u (50 mm / 256), rounded, saturated.
 * @param[in] pose the pose.
 * @return y in u, INT16_MIN..INT16_MAX.
 */
int16_t oa_odom_y_u(const struct oa_pose *pose);

/**
 * @brief n / d rounded half away from zero, in integer steps (no 64-bit divide from the
 *        compiler's library).
 * @param[in] n the dividend.
 * @param[in] d the divisor, > 0.
 * @return the rounded quotient.
 */
int64_t oa_odom_div_round(int64_t n, uint32_t d);

/**
 * @brief Counts each wheel travels (right +, left -) for a turn on the spot.
 * @param[in] cfg the geometry.
 * @param[in] dheading_bam the heading change, 1/65536 turn, + anticlockwise; |value| <=
 *            32768 (half a turn).
 * @return the right wheel's counts (the left wheel's are its negation), rounded.
 */
int32_t oa_odom_turn_counts(const struct oa_odom_cfg *cfg, int32_t dheading_bam);

/**
 * @brief Counts both wheels travel for a straight advance.
 * @param[in] cfg the geometry.
 * @param[in] dist_um the distance, um, |value| <= 100 m.
 * @return the counts, rounded.
 */
int32_t oa_odom_advance_counts(const struct oa_odom_cfg *cfg, int32_t dist_um);

#ifdef __cplusplus
}
#endif

#endif /* OA_ODOM_H */
