/**
 * @file
 * @brief Generated look-up tables: the sine table of dead reckoning and the recovery tables.
 *
 * Every table is written by `tools/gen_luts.py` into `fw/core/lut/` and never edited by hand;
 * the ctest `tools_gen_luts_up_to_date` regenerates them, fails when the committed files
 * differ, and recomputes each entry in double precision.
 */
#ifndef OA_LUT_H
#define OA_LUT_H

#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Number of entries of the sine table: headings 0, 5, ..., 90 degrees. */
#define OA_LUT_SIN_N 19u

/**
 * @brief Deviation gained by one ADVANCE at a heading of k * 5 degrees, in u (ADVANCE/256).
 *
 * Recipe: entry k = round(256 * sin(5k degrees)), clipped to 255 so that it fits a byte as in
 * the listing (0, 22, 44, ..., 255; the 8031 table of appendix 3 is at most 1 below these).
 */
extern const uint8_t oa_lut_sin_x256[OA_LUT_SIN_N];

/** @brief One segment of a recovery table: a desired heading for a band of deviations. */
struct oa_lut_recovery_seg {
	uint16_t max_dev_u;    /**< last |deviation| in u (inclusive) the segment covers */
	uint8_t heading_steps; /**< desired |heading| in 5 degree steps for that band */
};

/**
 * @brief A recovery table: desired |heading| as a function of |deviation|.
 *
 * Segments are sorted by `max_dev_u`, strictly increasing; the last one ends at 32768 so
 * that every |deviation| of an int16 is covered.
 */
struct oa_lut_recovery {
	const struct oa_lut_recovery_seg *segs; /**< the segments, owned by the table */
	uint8_t n;				/**< number of segments, at least 1 */
};

/**
 * @brief The listing's table (appendix 3, `ltdestheta` and the code of RECOVER around it).
 *
 * 0 degrees at |deviation| 0, 5 degrees to 151 u, 10 to 167 u, 15 to 255 u, 20 degrees up to
 * 12 * 256 - 1 u (high byte below 12) and 40 degrees beyond. The listing's byte table has 19
 * rows of eight 5s (the first starting with 0), two rows of eight 10s and ten rows of NINE 15s:
 * 258 bytes, so every low byte 168..255 reads 15 degrees (its last two bytes are never read).
 * An earlier transcription counted eight 15s a row and gave 248..255 u 20 degrees; the
 * independent transcription in tests/vectors/ltdestheta_appendix3.txt is what the tests check.
 */
extern const struct oa_lut_recovery oa_lut_recovery_thesis;

/**
 * @brief The table generated from the hyperbolic approach path y = c / x.
 *
 * Recipe: with y = |deviation| in metres (1 u = 0.05 / 256 m), the slope of the path is
 * y^2 / c, so the desired heading is atan(y^2 / c) rounded to the nearest 5 degrees, at least
 * one step for any y > 0 (so that a vehicle off the path always turns towards it) and at most
 * the cap. The parameters c (m^2) and the cap (steps) are in the file's header comment.
 */
extern const struct oa_lut_recovery oa_lut_recovery_hyperbola;

/**
 * @brief Look up the desired |heading| for a |deviation|.
 * @param[in] table a recovery table (segments sorted, last one ending at or above 32768).
 * @param[in] dev_abs_u |deviation| in u, 0..32768.
 * @return desired |heading| in 5 degree steps; the last segment's value beyond the table.
 */
uint8_t oa_lut_recovery_steps(const struct oa_lut_recovery *table, uint16_t dev_abs_u);

#ifdef __cplusplus
}
#endif

#endif /* OA_LUT_H */
