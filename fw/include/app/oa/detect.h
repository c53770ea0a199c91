/**
 * @file
 * @brief Fault detectors of the supervisor: frozen and implausible frames, encoder stall
 *        and jump (issue 14).
 *
 * Pure functions over caller-owned state; the supervisor (app.c) calls them with what it has
 * already read (the scan result, the actual positions oa_hctl_move_finished() read), so a
 * detector adds no bus or frame-store access of its own. Each returns a verdict; the
 * supervisor turns a verdict into a safe stop with its own event. The bounds are settings
 * (struct oa_detect_cfg, by name in the registry of app_cfg.c); 0 turns a detector off.
 */
#ifndef OA_DETECT_H
#define OA_DETECT_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/hctl1100.h"
#include "oa/vision.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Largest oa_detect_cfg::frozen_frames, oa_detect_cfg::frozen_moves and
 *         oa_detect_cfg::implausible_frames. */
#define OA_DETECT_FRAMES_MAX 100u
/** @brief Largest oa_detect_cfg::stall_us (least 1 when on). */
#define OA_DETECT_STALL_US_MAX 10000000u
/** @brief Largest oa_detect_cfg::jump_counts_per_ms. */
#define OA_DETECT_JUMP_COUNTS_MAX 0x7FFFu
/** @brief Largest oa_detect_cfg::stop_verify_us and oa_detect_cfg::step_watchdog_us (least
 *         1). */
#define OA_DETECT_TIME_US_MAX 10000000u
/** @brief Largest oa_detect_cfg::stop_vel_counts (the actual velocity is 16 bits). */
#define OA_DETECT_STOP_VEL_MAX 255u
/** @brief Largest oa_detect_cfg::noise_turning (columns 2..253 can turn). */
#define OA_DETECT_NOISE_TURNING_MAX 252u

/** @brief The detection bounds (defaults: oa_detect_cfg_default()). */
struct oa_detect_cfg {
	uint8_t frozen_frames;	    /**< SCAN: this many scans in a row with one letterbox
				       digest, each with structure, are a frozen camera; 0 off */
	uint8_t frozen_moves;	    /**< this many turns in a row after which the first frame's
				       digest equals the last one's before the turn; 0 off */
	uint8_t implausible_frames; /**< this many implausible scans in a row fault; 0 off */
	uint8_t dark_grey;	    /**< dark: the brightest letterbox column is at most this */
	uint8_t saturated_grey;	    /**< saturated: the darkest letterbox column is at least this */
	uint8_t noise_turning;	    /**< noise: at least this many turning points ... */
	uint8_t noise_swing_grey;   /**< ... with a mean |filtered[c] - filtered[c-2]| below this */
	/** ... and at least this: a real scene's many small turning points (sensor noise on a
	 *  faint code, swing 1 .. 5 grey) are not noise; uniform noise frames swing about 7.5 */
	uint8_t noise_swing_min_grey;
	uint32_t stall_us;	     /**< a wheel's actual position unchanged this long while its
					move runs is a stall; 0 off */
	uint16_t jump_counts_per_ms; /**< a wheel's position changing by more than this per
					elapsed ms (at least one ms) between two reads is a jump;
					0 off */
	bool hctl_verify;	     /**< read back every HCTL-1100 write that matters */
	uint8_t stop_vel_counts;     /**< a safe stop reads back stopped when both actual
					velocities are within this of 0, counts per sample */
	uint32_t stop_verify_us;     /**< ... within this time of the stop, else FAULT_STOP */
	uint32_t step_watchdog_us;   /**< a gap this long between two steps while scanning or
					manoeuvring is FAULT_WATCHDOG */
	/** a scan more than this after the one before (or after the supervisor began to wait
	    for a frame) is a slow frame; 0 off */
	uint32_t slow_frame_us;
	/** this many slow frames in a row are FAULT_SLOW (1..OA_DETECT_FRAMES_MAX) */
	uint8_t slow_frames;
	/** this many scans in a row whose letterbox digest equals the scan's before, whatever
	    they show and whether anything moves, are a frozen camera (FAULT_FROZEN): a camera
	    with temporal sensor noise never gives one frame twice; 0 off (the default: a
	    noiseless or unknown camera, where only the rules with structure apply) */
	uint8_t identical_frames;
	/** noise (with noise_turning .. noise_swing_min_grey; last here, where it needs no
	 *  padding): and the raw letterbox's mean |average[c] - average[c-1]| is at least this / 4
	 *  times that filtered swing (both over columns 2..255): the low-pass takes most of a
	 *  noise frame's column-to-column swing (raw / filtered 3.0 .. 5, about 29 / 7 grey) but
	 *  little of a code's, whose bars are several columns wide (1.2 .. 1.7 at any contrast,
	 *  with sensor noise); 0 leaves this condition out */
	uint8_t noise_raw_ratio_q2;
};

/** @brief What a frame check found. */
enum oa_detect_frame {
	OA_DETECT_FRAME_OK = 0,	   /**< nothing (or not yet enough in a row) */
	OA_DETECT_FRAME_FROZEN,	   /**< the same picture while the vehicle moves */
	OA_DETECT_FRAME_DARK,	   /**< implausible: all dark */
	OA_DETECT_FRAME_SATURATED, /**< implausible: all saturated */
	OA_DETECT_FRAME_NOISE,	   /**< implausible: noise, not a picture */
};

/** @brief What an encoder check found. */
enum oa_detect_enc {
	OA_DETECT_ENC_OK = 0, /**< nothing */
	OA_DETECT_ENC_STALL,  /**< a wheel did not move while its move ran */
	OA_DETECT_ENC_JUMP,   /**< a wheel moved further than it physically can */
};

/** @brief Detector state, caller-owned (inside struct oa_app). */
struct oa_detect {
	uint32_t digest;			/**< digest (FNV-1a) of the last scan's letterbox */
	uint32_t move_digest;			/**< digest of the last scan before the move */
	uint8_t same_frames;			/**< scans in a row with one digest (SCAN) */
	uint8_t same_moves;			/**< moves in a row that changed nothing */
	uint8_t bad_frames;			/**< implausible scans in a row */
	uint8_t bad_kind;			/**< enum oa_detect_frame of the last of them */
	bool moved;				/**< a turn finished since move_digest */
	bool turning;				/**< the move running is a turn */
	bool seen_change;			/**< SCAN: the picture has changed since the scan
						   loop (re)started: the host is driving */
	bool have_digest;			/**< digest holds a scan */
	int32_t pos_counts[OA_HCTL_NUM_MOTORS]; /**< positions at the last read */
	uint32_t changed_us[OA_HCTL_NUM_MOTORS]; /**< when each last changed */
	uint32_t read_us;			 /**< when they were read */
	uint8_t turning_count;			 /**< turning points of the last scan */
	uint8_t swing_grey;			 /**< its mean |filtered[c] - filtered[c-2]| */
	/** its mean |average[c] - average[c-1]| (columns 2..255) */
	uint8_t raw_swing_grey;
	uint8_t wheel; /**< the wheel of the last encoder verdict: 0 right (A),
			  1 left (B) */
	/** scans in a row equal to the one before (oa_detect_cfg::identical_frames) */
	uint8_t same_any;
	/** slow frames in a row (oa_detect_cfg::slow_frames) */
	uint8_t slow_count;
};

/**
 * @brief Fill the detection bounds with their defaults.
 * @param[out] cfg frozen 4 frames / 1 move, implausible 2 frames (dark 8, saturated 248,
 *             noise 100 turning points, a filtered swing of 6 .. 15, a raw one at least 2.5
 *             times it), stall 100 ms, jump 64 counts per * ms,
 * HCTL read-back on, a stop verified at velocity 0 within 1 s, a step watchdog of 200 ms,
 *             slow frames more than 40 ms apart, 2 in a row (the camera's 25 ms, one frame
 *             lost is no fault), identical frames off.
 */
void oa_detect_cfg_default(struct oa_detect_cfg *cfg);

/**
 * @brief Check the bounds.
 * @param[in] cfg the bounds.
 * @retval 0 valid.
 * @retval -OA_EINVAL out of range, or NULL.
 */
int oa_detect_cfg_check(const struct oa_detect_cfg *cfg);

/**
 * @brief Check a new scan.
 *
 * Implausible: every scan. Frozen: with oa_detect_cfg::identical_frames, that many scans
 * in a row each equal to the scan before (any picture, any state); in the scan loop (@p
 * host_moving), once the picture has changed since the loop (re)started (the host is driving, not
 * standing), a run of oa_detect_cfg::frozen_frames scans with one digest of the letterbox means,
 * each with at least two turning points (a flat picture cannot show motion); after a turn
 * (oa_detect_move_end()) the first scan compared with the last before it
 * (oa_detect_move_begin()), when it has structure.
 * @param[in,out] d state.
 * @param[in] cfg bounds.
 * @param[in] r the scan.
 * @param[in] host_moving the host drives (the scan loop): count frames in a row.
 * @return the verdict.
 */
enum oa_detect_frame oa_detect_scan(struct oa_detect *d, const struct oa_detect_cfg *cfg,
				    const struct oa_vision_result *r, bool host_moving);

/**
 * @brief Check the time a scan's frame took: more than oa_detect_cfg::slow_frame_us since the
 *        scan before (or since the wait for a frame began) is slow; oa_detect_cfg::slow_frames
 *        slow ones in a row are a camera delivering too slowly.
 * @param[in,out] d state.
 * @param[in] cfg bounds.
 * @param[in] period_us time since the scan before, or since the wait began.
 * @return true: too slow (FAULT_SLOW).
 */
bool oa_detect_frame_period(struct oa_detect *d, const struct oa_detect_cfg *cfg,
			    uint32_t period_us);

/**
 * @brief A move starts: positions reset to 0 by the driver, the picture before it kept.
 * @param[in,out] d state.
 * @param[in] now_us the clock.
 * @param[in] turn the move is a TURN (an ADVANCE along a straight edge can leave the
 *            picture as it was: only turns are checked for a frozen picture).
 */
void oa_detect_move_begin(struct oa_detect *d, uint32_t now_us, bool turn);

/**
 * @brief A move ended: after a turn, the next scan with structure is compared with the
 *        picture before it.
 * @param[in,out] d state.
 */
void oa_detect_move_end(struct oa_detect *d);

/**
 * @brief Check the actual positions read while a move runs.
 * @param[in,out] d state.
 * @param[in] cfg bounds.
 * @param[in] pos_counts both actual positions just read (right, left).
 * @param[in] now_us the clock.
 * @return the verdict (oa_detect::wheel names the wheel). A jump is checked first; a stall
 *         only matters while the move has not finished (the caller's decision).
 */
enum oa_detect_enc oa_detect_positions(struct oa_detect *d, const struct oa_detect_cfg *cfg,
				       const int32_t pos_counts[OA_HCTL_NUM_MOTORS],
				       uint32_t now_us);

/**
 * @brief Read back the configuration oa_hctl_configure_both() wrote: filter K, B, A, the
 *        sample timer and the status bits 3-0 of both chips.
 * @param[in,out] h the driver (holds the drives).
 * @retval 0 every register reads what was written.
 * @retval -OA_EBADMSG a register reads otherwise.
 * @retval -OA_EBUSY the host holds the drives (nothing read).
 */
int oa_detect_hctl_config(struct oa_hctl *h);

/**
 * @brief Read back the trapezoid move oa_hctl_move_trapezoid() wrote: acceleration,
 *        maximum velocity and final position of both chips.
 * @param[in,out] h the driver (holds the drives).
 * @retval 0 every register reads what was written.
 * @retval -OA_EBADMSG a register reads otherwise.
 * @retval -OA_EBUSY the host holds the drives (nothing read).
 */
int oa_detect_hctl_move(struct oa_hctl *h);

/**
 * @brief Read back a stop (oa_hctl_stop()) on one chip: command velocity R23H/R24H 0 and the
 *        status's profile flag F0 clear.
 * @param[in,out] h the driver (holds the drives).
 * @param[in] m the chip.
 * @retval 0 stopped as written.
 * @retval -OA_EBADMSG the chip reads otherwise.
 * @retval -OA_EBUSY the host holds the drives (nothing read).
 */
int oa_detect_hctl_stopped(struct oa_hctl *h, enum oa_hctl_motor m);

#ifdef __cplusplus
}
#endif

#endif /* OA_DETECT_H */
