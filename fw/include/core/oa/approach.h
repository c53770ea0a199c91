/**
 * @file
 * @brief SAFE's final approach and bounded wire search: after RECOVER ends (the avoidance
 *        machine's DONE) and before the drives go back to the host, find the guide wire with
 *        the host's guidance sensor and null the lateral offset.
 *
 * The thesis hands the drives back as soon as dead reckoning says the vehicle is within
 * `allowable` of the path. Dead reckoning cannot see a wheel-diameter mismatch or slip, so
 * the vehicle may be tens of millimetres off, or beyond the pick-up's range (the host is then
 * stranded). With ::OA_AVOID_MODE_SAFE the supervisor runs this machine instead:
 *
 * 1. Settle (oa_approach_cfg::settle_us after the last move), then take
 *    oa_approach_cfg::samples readings of the guidance sensor, one every
 *    oa_approach_cfg::sample_us (at most one per step).
 * 2. Wire detected in every sample: the axle's lateral offset is estimated as
 *    y = mean(offset) - pickup_ahead * sin(heading) (the pick-up sits ahead of the axle).
 *    The heading is the odometry's (oa/odom.h) plus a bias measured by the heading
 *    calibration: the odometry cannot see a wheel-diameter mismatch, which turns the true
 *    heading by a degree or two over a manoeuvre, and 300 mm * sin(1 degree) is 5 mm. The
 *    calibration is a straight advance of oa_approach_cfg::calib_mm between two rounds of
 *    samples (made first, once, when |mean offset| <= #OA_APPROACH_CALIB_OFFSET_MM): the true
 *    heading is asin(change of the offset / calib_mm), taken as the small angle.
 *    Within oa_approach_cfg::tolerance_mm, with |heading| <= oa_approach_cfg::heading_tol_bam
 *    and the calibration made: finished, hand back. Otherwise one correction: a turn on the
 *    spot to heading -sign(y) * angle_deg, an advance of |y| / sin(angle_deg), a turn back to
 *    heading 0 (or, when y is already within the tolerance, the turn to heading 0 alone);
 *    then sample again. After oa_approach_cfg::max_moves corrections (the calibration is
 *    one) the drives go back with the wire detected, whatever the remaining offset.
 * 3. Wire not detected in every sample: one search leg, a lateral shift (the same three
 *    moves at oa_approach_cfg::search_angle_deg) to the next of the odometry offsets +s, -s,
 *    +2s, -2s, ... (s = oa_approach_cfg::search_step_mm; + is left) from where dead reckoning
 *    puts the wire, each clipped to the aisle limits given at start; then sample again. After
 *    oa_approach_cfg::search_legs legs without the wire: FAILED
 *    (::OA_APPROACH_FAIL_WIRE_NOT_FOUND): the supervisor stops, keeps the drives and raises
 *    a halt event. The drives are never given back without the wire detected.
 *
 * Moves are given as counts of each wheel (right = motor A, left = motor B) for a
 * trapezoidal move of the HCTL-1100s; turns are computed from the odometry's geometry
 * (oa_odom_turn_counts()), advances with oa_odom_advance_counts().
 *
 * The machine does not scan for obstacles: the search stays within the aisle limits and the
 * bumper stays in force above it.
 */
#ifndef OA_APPROACH_H
#define OA_APPROACH_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/odom.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Largest oa_approach_cfg::pickup_ahead_mm. */
#define OA_APPROACH_PICKUP_MM_MAX 2000u
/** @brief Largest oa_approach_cfg::samples (least 1). */
#define OA_APPROACH_SAMPLES_MAX 64u
/** @brief Largest oa_approach_cfg::tolerance_mm (least 1). */
#define OA_APPROACH_TOLERANCE_MM_MAX 50u
/** @brief Largest oa_approach_cfg::angle_deg and oa_approach_cfg::search_angle_deg (least 1). */
#define OA_APPROACH_ANGLE_DEG_MAX 60u
/** @brief Largest oa_approach_cfg::max_moves (least 1). */
#define OA_APPROACH_MOVES_MAX 50u
/** @brief Largest oa_approach_cfg::search_step_mm (least 10). */
#define OA_APPROACH_SEARCH_STEP_MM_MAX 2000u
/** @brief Largest oa_approach_cfg::search_legs. */
#define OA_APPROACH_SEARCH_LEGS_MAX 20u
/** @brief Largest oa_approach_cfg::heading_tol_bam (5 degrees). */
#define OA_APPROACH_HEADING_TOL_MAX OA_ODOM_BAM_PER_STEP
/** @brief Largest oa_approach_cfg::settle_us. */
#define OA_APPROACH_SETTLE_US_MAX 2000000u
/** @brief Largest oa_approach_cfg::sample_us. */
#define OA_APPROACH_SAMPLE_US_MAX 1000000u
/** @brief The least angle of a search leg, degrees (a leg of 300 mm across is 1.16 m long;
 *         the approach does not scan, so a leg stays short). */
#define OA_APPROACH_SEARCH_MIN_DEG 15u
/**
 * @brief A search target clipped to the aisle is clipped this much further inside, um: where
 *        a leg ends (the odometry's pose after it, a few mm from the plan: the turns' and
 *        advances' count tolerance) must still let the next leg start; clipped exactly to the
 *        margin, half of the ends lay just outside it and the search stopped there.
 */
#define OA_APPROACH_CLIP_SLACK_UM 20000
/** @brief Largest oa_approach_cfg::search_clearance_mm, body_pivot_end_mm, body_width_mm. */
#define OA_APPROACH_BODY_MM_MAX 2000u
/** @brief Largest oa_approach_cfg::calib_mm. */
#define OA_APPROACH_CALIB_MM_MAX 2000u
/** @brief The heading calibration is made only with |mean offset| within this, mm (so that
 *         the wire stays in the pick-up's range over the advance); beyond, a shift first. */
#define OA_APPROACH_CALIB_OFFSET_MM 50
/** @brief Longest advance of one move, um: a longer one is made in pieces (400 mm is 16384
 *         counts, about 4.5 s at the listing's trapezoid, within the 10 s move timeout). */
#define OA_APPROACH_ADVANCE_PIECE_UM 400000
/** @brief Largest |offset_mm| of a reading the machine accepts as detected. */
#define OA_APPROACH_OFFSET_MM_MAX 1000

/** @brief Configuration (settings `approach_*`, `search_*`); see oa_approach_cfg_default(). */
struct oa_approach_cfg {
	uint16_t pickup_ahead_mm; /**< the pick-up's distance ahead of the axle, mm, 0..2000 */
	uint8_t samples;	  /**< readings averaged per decision, 1..64 */
	uint8_t tolerance_mm;	  /**< finished within this lateral offset, mm, 1..50 */
	uint8_t angle_deg;	  /**< heading of a correction's advance, degrees, 1..60 */
	uint8_t max_moves;	  /**< corrections before handing back anyway, 1..50 */
	uint16_t search_step_mm;  /**< lateral step of the search, mm, 10..2000 */
	uint8_t search_legs;	  /**< search legs before FAILED, 0..20 */
	uint8_t search_angle_deg; /**< heading of a search leg's advance, degrees, 1..60 */
	/** the search's clearance from the aisle edges, mm, 0..2000 (100: the search runs
	 * only when dead reckoning is over 100 mm off; see oa_approach_search_margin_um()) */
	uint16_t search_clearance_mm;
	/** the pivot (the wheels' axle) to the farther end of the body, mm, 0..2000 (500) */
	uint16_t body_pivot_end_mm;
	/** the body's width, mm, 0..2000 (500) */
	uint16_t body_width_mm;
	uint16_t heading_tol_bam; /**< finished within this |heading|, 1/65536 turn, 0..910 */
	uint32_t settle_us;	  /**< wait after a move before sampling, us, 0..2000000 */
	uint32_t sample_us;	  /**< least interval between two samples, us, 0..1000000
				       (the simulated pick-up: a new sample every 20 ms) */
	uint16_t calib_mm;	  /**< heading calibration: straight advance between two
				       rounds, mm, 0..2000 (0 = none: the odometry's heading) */
};

/** @brief One reading of the guidance sensor (the host's wire pick-up). */
struct oa_approach_reading {
	bool detected;	   /**< the wire is within the pick-up's range */
	int16_t offset_mm; /**< the pick-up's lateral offset from the wire, mm, + when the
				pick-up is left of the wire (valid when detected) */
};

/** @brief Why the approach failed. */
enum oa_approach_fail {
	OA_APPROACH_FAIL_NONE = 0,	     /**< not failed */
	OA_APPROACH_FAIL_WIRE_NOT_FOUND = 1, /**< the search ended without the wire */
	OA_APPROACH_FAIL_INTERNAL = 2,	     /**< corrupt state (never expected) */
};

/** @brief What the supervisor is to do after a step. */
enum oa_approach_cmd {
	OA_APPROACH_CMD_WAIT = 0,   /**< nothing new: step again */
	OA_APPROACH_CMD_MOVE = 1,   /**< start the move in oa_approach_out */
	OA_APPROACH_CMD_DONE = 2,   /**< the wire is detected and nulled: hand back */
	OA_APPROACH_CMD_FAILED = 3, /**< stop and keep the drives: oa_approach_out::fail */
};

/** @brief Input of one step. */
struct oa_approach_in {
	uint32_t now_us;		    /**< the step's time, us */
	bool move_done;			    /**< the move last commanded has finished */
	struct oa_pose pose;		    /**< the odometry pose (after the finished move) */
	struct oa_approach_reading reading; /**< this step's guidance reading */
};

/** @brief Output of one step. */
struct oa_approach_out {
	enum oa_approach_cmd cmd;   /**< what to do */
	int32_t right_counts;	    /**< MOVE: right wheel (motor A), counts */
	int32_t left_counts;	    /**< MOVE: left wheel (motor B), counts */
	enum oa_approach_fail fail; /**< FAILED: why */
};

/** @brief Maximum moves of one plan (turn, advance, turn back). */
#define OA_APPROACH_PLAN_MAX 3u

/** @brief State, owned by the caller; read for telemetry, change only through the functions. */
struct oa_approach {
	const struct oa_approach_cfg *cfg;		/**< configuration, not copied */
	const struct oa_odom_cfg *odom;			/**< wheel geometry, not copied */
	uint8_t state;					/**< private: the machine's state */
	uint8_t plan_len;				/**< moves in the plan */
	uint8_t plan_next;				/**< next move of the plan */
	int32_t plan_heading_bam[OA_APPROACH_PLAN_MAX]; /**< per move: heading to turn to */
	int32_t plan_advance_um[OA_APPROACH_PLAN_MAX];	/**< per move: advance (0 = turn) */
	uint8_t nsamples;				/**< samples taken in this round */
	bool all_detected;	    /**< every sample of this round saw the wire */
	int32_t sum_mm;		    /**< sum of this round's offsets, mm */
	uint8_t moves;		    /**< corrections made */
	uint8_t legs;		    /**< search legs made */
	uint32_t since_us;	    /**< when the last move finished (settling) */
	uint32_t sample_at_us;	    /**< when the last sample was taken */
	int32_t left_limit_um;	    /**< search: largest y, um */
	int32_t right_limit_um;	    /**< search: least y (negative), um */
	int32_t last_y_um;	    /**< the last estimate of the axle's offset, um */
	bool calibrating;	    /**< the plan is the heading calibration's advance */
	bool piece_left;	    /**< the advance running has pieces still to go */
	bool bias_valid;	    /**< heading_bias_bam has been measured */
	int32_t heading_bias_bam;   /**< true heading - odometry heading, 1/65536 turn */
	int32_t cal_mean_um;	    /**< calibration: the mean offset before the advance */
	int32_t cal_heading_bam;    /**< calibration: the odometry heading during it */
	enum oa_approach_fail fail; /**< why FAILED */
};

/**
 * @brief Fill a configuration: pick-up 300 mm ahead, 16 samples, 2 mm, 15 degrees, 6
 *        corrections, search steps of 150 mm at 45 degrees, 6 legs, heading within
 *        0.1 degree (18), settle 100 ms, a sample every 20 ms, calibration
 *        advance 300 mm, search clearance 100 mm.
 * @param[out] cfg the configuration.
 */
void oa_approach_cfg_default(struct oa_approach_cfg *cfg);

/**
 * @brief Check a configuration.
 * @param[in] cfg the configuration.
 * @retval 0 valid.
 * @retval -OA_EINVAL NULL or a field out of range.
 */
int oa_approach_cfg_check(const struct oa_approach_cfg *cfg);

/**
 * @brief The axle's lateral offset from the wire, from the pick-up's: y = pickup -
 *        oa_approach_cfg::pickup_ahead_mm * sin(heading) (the pick-up sits ahead of the axle).
 * @param[in] cfg configuration (the pick-up's distance ahead).
 * @param[in] pickup_um the pick-up's offset from the wire, um, + left; |value| <= 2^21.
 * @param[in] heading_bam the heading, 1/65536 turn, + anticlockwise.
 * @return the axle's offset, um, + left (within 2^21 + 2 * 10^6).
 */
int32_t oa_approach_axle_offset_um(const struct oa_approach_cfg *cfg, int32_t pickup_um,
				   int32_t heading_bam);

/**
 * @brief How far inside the aisle limits a search leg at @p angle_deg must start and end:
 *        the body's lateral reach at that angle beyond its half width, plus
 *        oa_approach_cfg::search_clearance_mm.
 *
 * The aisle limits are the pivot's (edge - half width); a body with oa_approach_cfg::
 * body_pivot_end_mm (L) from the pivot to its farther end and oa_approach_cfg::body_width_mm
 * (W), turned to the search angle a, reaches L sin a + W / 2 cos a to the side, and the turn on
 * the spot at a leg's start swings the other end as far to the other side.
 * A leg that starts and ends this much inside both limits keeps the clearance from both
 * aisle edges (1.0 x 0.5 m body pivoting at its centre, 45 degrees, 150 mm: 430 mm). Each
 * leg takes the steepest of search_angle_deg, 5 degrees less, ... down to
 * ::OA_APPROACH_SEARCH_MIN_DEG at which both where the vehicle is and the leg's target fit;
 * at that least angle (15 degrees: 270.9 mm) the target is clipped to fit;
 * when not even the start fits, the search ends (::OA_APPROACH_FAIL_WIRE_NOT_FOUND) rather
 * than swing the body into an edge.
 * The clearance is against dead reckoning's error: the search runs only when the wire is out
 * of the pick-up's range, i.e. when dead reckoning is more than that range (100 mm) off.
 *
 * @param[in] cfg configuration (clearance, body).
 * @param[in] angle_deg the leg's angle, degrees, 0..90.
 * @return the margin, um (>= the clearance).
 */
int32_t oa_approach_search_margin_um(const struct oa_approach_cfg *cfg, uint32_t angle_deg);

/**
 * @brief Start the approach (the avoidance machine has just returned DONE).
 * @param[out] ap the state.
 * @param[in] cfg configuration (checked), outlives @p ap.
 * @param[in] odom wheel geometry (checked), outlives @p ap.
 * @param[in] left_limit_um the search's largest y (left), um, >= 0.
 * @param[in] right_limit_um the search's least y (right), um, <= 0.
 * @param[in] now_us the time; the first samples are taken after oa_approach_cfg::settle_us.
 */
void oa_approach_start(struct oa_approach *ap, const struct oa_approach_cfg *cfg,
		       const struct oa_odom_cfg *odom, int32_t left_limit_um,
		       int32_t right_limit_um, uint32_t now_us);

/**
 * @brief One step: settle, sample, decide, or wait for the move commanded.
 * @param[in,out] ap the state.
 * @param[in] in this step's time, move status, pose and reading.
 * @param[out] out what to do.
 * @retval 0 @p out is valid.
 * @retval -OA_EINVAL a NULL argument.
 */
int oa_approach_step(struct oa_approach *ap, const struct oa_approach_in *in,
		     struct oa_approach_out *out);

/**
 * @brief Name a failure reason for reports.
 * @param[in] fail the reason.
 * @return "none", "wire_not_found", "internal", or "unknown".
 */
const char *oa_approach_fail_name(enum oa_approach_fail fail);

#ifdef __cplusplus
}
#endif

#endif /* OA_APPROACH_H */
