/**
 * @file
 * @brief SAFE's obstacle memory (issue 13): conservative footprints of what the letterbox has
 *        seen, in the avoidance's odometry frame, and the vehicle body against them.
 *
 * **Frame and units.** The odometry frame of one avoidance (oa/odom.h: zeroed when it
 * starts, x along the path, y + left); footprints are axis-aligned boxes in millimetres,
 * int16 (+-32.7 m: the pose's micrometres divided by 1000; an avoidance stays within a few
 * metres, coordinates beyond are clamped to +-::OA_FP_COORD_MM_MAX).
 *
 * **Optics** (install-time geometry of the design, DESIGN.md section 4; the harness's default
 * optics): the camera at the body's front edge (oa_fp_body::front_mm ahead of the pivot),
 * 256 columns over 45 degrees (focal length ::OA_FP_FOCAL_PX), so a code in column c at
 * forward distance d from the camera lies d * (255 - 2c) / (2 * 309) to the left of the axis;
 * a face shows the code only between ::OA_FP_NEAR_MM and ::OA_FP_FAR_MM ahead of the camera
 * (the lit band at the letterbox's height).
 *
 * **Footprint of one scan** (oa_fp_observe()): the four points at the leftmost and rightmost
 * code columns, at the near end of the scan's distance band and at its far end plus
 * oa_fp_body::depth_mm (the obstacle behind its face), bound a box; a box within
 * ::OA_FP_JOIN_MM of a remembered one is merged into it (union), otherwise it takes a free
 * slot, or with all ::OA_FP_MAX in use joins the last. Boxes only grow until oa_fp_reset().
 * The band is the caller's (oa/avoid.h: the far edge for a face that entered while advancing,
 * the whole band for one first seen after a turn).
 *
 * **Body check** (oa_fp_clear()): the body rectangle (front, rear of the pivot, width) is
 * sampled on a grid of ::OA_FP_STEP_MM (every point of the body within 36 mm of a sample);
 * the pose is clear when no sample lies within oa_fp_body::clearance_mm of a box (the box
 * grown by it). The caller checks the pose after a 5 degree turn and after the advance that
 * follows (the pose before the turn was checked before it): a corner of the 1.0 x 0.5 m body
 * moves 49 mm in a 5 degree turn, so every point of the swept outline is within 36 + 25 mm of
 * a checked sample, and a clearance of 100 mm keeps at least 39 mm from every box.
 */
#ifndef OA_FOOTPRINT_H
#define OA_FOOTPRINT_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/odom.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Remembered footprints at most. */
#define OA_FP_MAX 2u
/** @brief Largest |coordinate| of a footprint, mm. */
#define OA_FP_COORD_MM_MAX 30000
/** @brief Nearest forward distance from the camera at which a face shows the code, mm. */
#define OA_FP_NEAR_MM 650
/** @brief Farthest forward distance from the camera at which a face shows the code, mm. */
#define OA_FP_FAR_MM 1430
/** @brief A face that entered the view while advancing is within this of the far edge, mm. */
#define OA_FP_ENTER_MM 150
/** @brief Focal length of the 256-column, 45 degree view, pixels. */
#define OA_FP_FOCAL_PX 309
/** @brief A scan's box this close to a remembered one is the same obstacle, mm. */
#define OA_FP_JOIN_MM 300
/** @brief Grid spacing of the body samples, mm. */
#define OA_FP_STEP_MM 50
/** @brief Largest body dimension, clearance and depth settings, mm. */
#define OA_FP_MM_MAX 4000u

/** @brief The body and the clearance rule (settings `body_*_mm`, `clearance_mm`,
 * `obstacle_depth_mm`). */
struct oa_fp_body {
	uint16_t front_mm;     /**< pivot to the front edge (the camera), 0..4000 (500) */
	uint16_t rear_mm;      /**< pivot to the rear edge, 0..4000 (500) */
	uint16_t width_mm;     /**< body width, 0..4000 (500) */
	uint16_t clearance_mm; /**< kept from every footprint, 0..4000 (0: the gate is off) */
	uint16_t depth_mm;     /**< assumed depth behind a seen face, 0..4000 (300) */
};

/** @brief One footprint: an axis-aligned box, inclusive, mm. */
struct oa_fp_box {
	int16_t x0_mm; /**< nearest along the path */
	int16_t y0_mm; /**< rightmost */
	int16_t x1_mm; /**< farthest along the path */
	int16_t y1_mm; /**< leftmost */
};

/** @brief The obstacle memory of one avoidance, owned by the caller. */
struct oa_fp {
	struct oa_fp_box box[OA_FP_MAX]; /**< boxes 0 .. count - 1 are valid */
	uint8_t count;			 /**< boxes in use */
};

/**
 * @brief Forget every footprint (the start of an avoidance).
 * @param[out] fp the memory.
 */
void oa_fp_reset(struct oa_fp *fp);

/**
 * @brief Remember one scan's codes (columns @p lcol .. @p rcol), seen from @p pose with
 *        the face between @p near_mm and @p far_mm ahead of the camera.
 * @param[in,out] fp the memory.
 * @param[in] body the body settings (camera position, depth).
 * @param[in] pose the pivot's pose when the scan was taken.
 * @param[in] lcol leftmost code column, 0..255.
 * @param[in] rcol rightmost code column, 0..255.
 * @param[in] near_mm nearest forward distance of the face from the camera, mm.
 * @param[in] far_mm farthest, mm (>= near_mm).
 */
void oa_fp_observe(struct oa_fp *fp, const struct oa_fp_body *body, const struct oa_pose *pose,
		   uint8_t lcol, uint8_t rcol, int32_t near_mm, int32_t far_mm);

/**
 * @brief Whether the body at @p pose keeps oa_fp_body::clearance_mm from every footprint.
 * @param[in] fp the memory.
 * @param[in] body the body settings.
 * @param[in] pose the pivot's pose.
 * @return true when clear (always with clearance_mm 0 or no footprint).
 */
bool oa_fp_clear(const struct oa_fp *fp, const struct oa_fp_body *body, const struct oa_pose *pose);

#ifdef __cplusplus
}
#endif

#endif /* OA_FOOTPRINT_H */
