/**
 * @file
 * @brief Vision pipeline: letterbox average, recursive low-pass, turning points, code
 *        features T1-T3, template test, code map and calibration (thesis chapters 5, 6).
 *
 * Integer only, on caller-owned buffers, no I/O: the core computes on what its caller hands
 * it. A scan of the frame store (oa_framestore_scan() in oa/framestore.h, a driver) reads the
 * letterbox rows one line at a time and adds each with oa_vision_letterbox_add(), so no
 * 256 x 256 frame is ever held in RAM: the whole scan works in the 256-byte arrays of
 * `struct oa_vision_result` (about 0.9 KiB) and a few bytes of stack.
 *
 * Pipeline, per frame (all arrays are indexed by image column 0..255):
 * 1. letterbox: `average[c] = (sum of N rows from row0) >> log2(N)`, N a power of two;
 * 2. low-pass: `y[c] = (x[c] + (2^k - 1) * y[c-1]) >> k`, `y[-1] = 0` (k = 2: the thesis'
 *    `(x + 3y) >> 2`, time constant 3 samples);
 * 3. turning points for c = 2..253 with the thesis' strict rule (see oa_vision_turning());
 * 4. groups max, min, max, min -> T1 = min1 - max1, T2 = max2 - min1, T3 = min2 - max2
 *    (column differences); a group inside the template is a code, marked at max2's column;
 * 5. code map: leftmost and rightmost code columns -> left / centre / right flags.
 *
 * Column differences and columns are plain pixel counts (`_px`, `_col`); grey levels are the
 * camera's 8-bit values (`_grey`, 0 black .. 255 white).
 */
#ifndef OA_VISION_H
#define OA_VISION_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/memspace.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Pixels per image line and lines per frame. */
#define OA_VISION_WIDTH 256u
/** @brief Lines per frame (rows 0..255, row 0 at the top). */
#define OA_VISION_HEIGHT 256u
/** @brief First column at which a turning point can be marked (needs x[c-2]). */
#define OA_VISION_TURN_FIRST_COL 2u
/** @brief Last column at which a turning point can be marked (needs x[c+2]). */
#define OA_VISION_TURN_LAST_COL 253u
/**
 * @brief Capacity of oa_vision_result::code_cols.
 *
 * Two distinct code columns are maxima with a minimum strictly between them, so they lie at
 * least 2 columns apart inside 4..253: at most 125 codes fit in a line.
 */
#define OA_VISION_MAX_CODES 128u

/** @brief Default first letterbox row: the listing reads from 7B00h, rows 246..253. */
#define OA_VISION_ROW0_DEFAULT 246u
/** @brief Default log2 of the number of letterbox rows (8 rows). */
#define OA_VISION_ROWS_LOG2_DEFAULT 3u
/** @brief Largest log2 of the letterbox row count (256 rows); checked by oa_vision_cfg_check(). */
#define OA_VISION_ROWS_LOG2_MAX 8u
/** @brief Largest low-pass shift k (a larger one could overflow the 16-bit accumulator). */
#define OA_VISION_FILTER_SHIFT_MAX 8u
/** @brief Default low-pass shift k: `y = (x + 3y) >> 2`. */
#define OA_VISION_FILTER_SHIFT_DEFAULT 2u
/** @brief Default left threshold: leftmost code column below 85 (55h) -> from the left. */
#define OA_VISION_LEFT_COL_DEFAULT 85u
/** @brief Default right threshold: rightmost code column at or above 170 (AAh) -> from right. */
#define OA_VISION_RIGHT_COL_DEFAULT 170u
/** @brief Default last column of a group used for calibration (the listing's 239). */
#define OA_VISION_LEARN_LAST_COL_DEFAULT 239u
/**
 * @brief Default first column where calibration starts looking for groups: 0, the whole
 *        letterbox (keeps every recorded calibration and replay as it was).
 */
#define OA_VISION_LEARN_FIRST_COL_DEFAULT 0u
/**
 * @brief The listing's first calibration column: its learn loop reads the peaks array from
 *        the 7640h pointer, column 40h = 64 of the line at 7600h.
 */
#define OA_VISION_LEARN_FIRST_COL_LISTING 64u
/** @brief Number of frames a calibration averages (sum >> 3). */
#define OA_VISION_LEARN_FRAMES 8u

/** @brief Marker of one column in oa_vision_result::turning. */
enum oa_vision_turn {
	OA_VISION_TURN_NONE = 0, /**< neither a minimum nor a maximum */
	OA_VISION_TURN_MIN = 1,	 /**< a local minimum of the filtered line */
	OA_VISION_TURN_MAX = 2,	 /**< a local maximum of the filtered line */
};

/** @brief Where the next group of max, min, max, min starts. */
enum oa_vision_grouping {
	/**
	 * Every maximum starts a group, so a code is found whatever the phase of the line's
	 * first maximum (the default; beyond the 8031 listing).
	 */
	OA_VISION_GROUPING_SLIDING = 0,
	/**
	 * The 8031 listing's `extfeat`: the next group starts with the first maximum after the
	 * group's second maximum. Groups never overlap, so a code is found in one phase only.
	 */
	OA_VISION_GROUPING_LISTING = 1,
};

/** @brief The side an obstacle seen only in mid view is reported on (the a-priori side). */
enum oa_vision_side {
	/** Centre also sets `left` (the listing), so the default avoidance is to the right. */
	OA_VISION_SIDE_LEFT = 0,
	/** Centre also sets `right`, so the default avoidance is to the left. */
	OA_VISION_SIDE_RIGHT = 1,
	/** Centre sets neither; the caller decides. */
	OA_VISION_SIDE_NONE = 2,
};

/**
 * @brief The feature template: inclusive ranges of T1, T2, T3 in pixels.
 *
 * A group is a code when `t1_min <= T1 <= t1_max && t2_min <= T2 <= t2_max &&
 * t3_min <= T3 <= t3_max`. Valid when every min <= its max. Defaults when not learned (the
 * listing's EPROM values): T1 [2,6], T2 [2,6], T3 [4,24].
 */
struct oa_vision_template {
	uint8_t t1_min_px; /**< least T1 (first maximum to first minimum), pixels */
	uint8_t t1_max_px; /**< greatest T1, pixels */
	uint8_t t2_min_px; /**< least T2 (first minimum to second maximum), pixels */
	uint8_t t2_max_px; /**< greatest T2, pixels */
	uint8_t t3_min_px; /**< least T3 (second maximum to second minimum), pixels */
	uint8_t t3_max_px; /**< greatest T3, pixels */
};

/**
 * @brief Read-only configuration of the vision pipeline (defaults: oa_vision_cfg_default()).
 *
 * Checked by oa_vision_cfg_check(); every function taking a configuration rejects an invalid
 * one with -OA_EINVAL before touching its outputs.
 */
struct oa_vision_cfg {
	uint16_t row0;	      /**< first letterbox row, 0..255; row0 + N <= 256 */
	uint8_t rows_log2;    /**< log2 of the letterbox row count N, 0..8 (N = 1..256) */
	uint8_t filter_shift; /**< low-pass shift k, 0..8 (0 passes the average through) */
	enum oa_vision_grouping grouping; /**< where groups start (default SLIDING) */
	struct oa_vision_template tmpl;	  /**< template until one is learned or set */
	/**
	 * Least contrast of a group, grey levels: the lower filtered grey of its two maxima
	 * minus the higher of its two minima must be at least this for the group to count.
	 * 0 (the default, and the thesis) disables the test. Beyond the thesis: it rejects
	 * low-contrast noise that happens to have the code's spacing.
	 */
	uint8_t min_contrast_grey;
	uint8_t left_col;  /**< leftmost code column < left_col -> from the left (85) */
	uint8_t right_col; /**< rightmost code column >= right_col -> from the right (170) */
	enum oa_vision_side centre_side; /**< flag also set for a mid-view obstacle (LEFT) */
	uint8_t learn_last_col;		 /**< calibration uses groups ending at or before (239) */
	/**
	 * First column of the calibration's window: groups are searched from this column on
	 * (0, the default; OA_VISION_LEARN_FIRST_COL_LISTING = 64 the listing's); at most
	 * learn_last_col.
	 */
	uint8_t learn_first_col;
};

/** @brief One group of turning points max1, min1, max2, min2 and its features. */
struct oa_vision_group {
	uint8_t max1_col; /**< column of the first maximum */
	uint8_t min1_col; /**< column of the first minimum after max1 */
	uint8_t max2_col; /**< column of the first maximum after min1: where a code is marked */
	uint8_t min2_col; /**< column of the first minimum after max2 */
	uint8_t t1_px;	  /**< T1 = min1_col - max1_col, pixels (1..251) */
	uint8_t t2_px;	  /**< T2 = max2_col - min1_col, pixels */
	uint8_t t3_px;	  /**< T3 = min2_col - max2_col, pixels */
	int16_t contrast_grey; /**< min(f[max1], f[max2]) - max(f[min1], f[min2]), may be < 0 */
};

/**
 * @brief What one scan found. Caller-owned; every field is written by a successful scan.
 *
 * During oa_framestore_scan() the `filtered` and `turning` arrays also serve as the letterbox's
 * scratch (high bytes of the column sums, and the line buffer), so a scan needs no RAM beyond
 * this struct.
 */
struct oa_vision_result {
	uint8_t average[OA_VISION_WIDTH];	/**< letterbox mean per column, grey levels */
	uint8_t filtered[OA_VISION_WIDTH];	/**< low-pass output per column, grey levels */
	uint8_t turning[OA_VISION_WIDTH];	/**< enum oa_vision_turn per column */
	uint8_t code_cols[OA_VISION_MAX_CODES]; /**< columns with a code, ascending, unique */
	uint8_t code_count;			/**< valid entries of code_cols (0..125) */
	uint8_t leftmost_col;  /**< smallest code column; 255 when code_count == 0 */
	uint8_t rightmost_col; /**< greatest code column; 0 when code_count == 0 */
	bool left;	       /**< obstacle from the left (or mid view, a-priori side left) */
	bool centre;	       /**< obstacle in mid view: neither left nor right threshold met */
	bool right;	       /**< obstacle from the right (or mid view, a-priori side right) */
	bool detected;	       /**< at least one code (code_count > 0) */
};

/** @brief Run-time state of the vision unit. Caller-owned; initialise with oa_vision_init(). */
struct oa_vision {
	const struct oa_vision_cfg *cfg; /**< configuration, owned by the caller, not copied */
	struct oa_vision_template tmpl;	 /**< template in force (cfg's until learned or set) */
	uint32_t scans;			 /**< completed scans since init (wraps at 2^32) */
};

/**
 * @brief Calibration (the learn sequence) in progress. Caller-owned; start with
 *        oa_vision_learn_begin().
 *
 * Each frame contributes the min and max of T1, T2, T3 over its groups with `T1 < T3 &&
 * T2 < T3` that start at or after `learn_first_col` and end at or before `learn_last_col`
 * (the learning window); the eight frames' minima and maxima are
 * averaged with 16-bit sums (`sum >> 3`, no overflow: 8 * 255 < 2^16).
 */
struct oa_vision_learn {
	uint16_t sum_min_px[3]; /**< sums of the per-frame minima of T1, T2, T3 */
	uint16_t sum_max_px[3]; /**< sums of the per-frame maxima of T1, T2, T3 */
	uint8_t frames;		/**< frames added, 0..OA_VISION_LEARN_FRAMES */
	uint8_t empty_frames;	/**< frames added in which no usable group was seen */
};

/**
 * @brief Fill a configuration with the thesis' defaults.
 * @param[out] cfg rows 246..253 (8 rows), k = 2, SLIDING grouping, template T1 [2,6],
 *                 T2 [2,6], T3 [4,24], no contrast test, thresholds 85 and 170, mid view
 *                 reported as from the left, calibration up to column 239.
 */
void oa_vision_cfg_default(struct oa_vision_cfg *cfg);

/**
 * @brief Check a template.
 * @param[in] tmpl template to check.
 * @retval 0 every min <= its max.
 * @retval -OA_EINVAL a min above its max.
 */
int oa_vision_template_check(const struct oa_vision_template *tmpl);

/**
 * @brief Check a configuration against the ranges documented in struct oa_vision_cfg.
 * @param[in] cfg configuration to check.
 * @retval 0 valid.
 * @retval -OA_EINVAL letterbox outside the frame, rows_log2 or filter_shift above 8, an
 *         unknown enum value, an invalid template, or left_col > right_col.
 */
int oa_vision_cfg_check(const struct oa_vision_cfg *cfg);

/**
 * @brief Initialise the run-time state.
 * @param[out] v   state to initialise; its template becomes cfg's.
 * @param[in]  cfg configuration; must outlive @p v.
 * @retval 0 done.
 * @retval -OA_EINVAL invalid configuration (@p v untouched).
 */
int oa_vision_init(struct oa_vision *v, const struct oa_vision_cfg *cfg);

/**
 * @brief Replace the template in force (after a calibration or from stored settings).
 * @param[in,out] v    state.
 * @param[in]     tmpl new template.
 * @retval 0 done.
 * @retval -OA_EINVAL invalid template; the previous one stays in force.
 */
int oa_vision_set_template(struct oa_vision *v, const struct oa_vision_template *tmpl);

/**
 * @brief Start a letterbox accumulation: clear the 16-bit column sums.
 *
 * The sums live in the result itself: low bytes in `acc->average`, high bytes in
 * `acc->filtered`; `acc->turning` is free to hold the line being added. Sequence:
 * oa_vision_letterbox_begin(), N times oa_vision_letterbox_add(), oa_vision_letterbox_end(),
 * then oa_vision_scan_finish().
 * @param[out] acc result used as the accumulator.
 */
void oa_vision_letterbox_begin(OA_XDATA struct oa_vision_result *acc);

/**
 * @brief Add one line of 256 pixels to the letterbox column sums (byte add with carry).
 * @param[in,out] acc  accumulator started by oa_vision_letterbox_begin().
 * @param[in]     line 256 grey levels; may be `acc->turning`, the buffer a frame-store scan
 *                     reads each line into (no other member of `acc` may hold it).
 */
void oa_vision_letterbox_add(OA_XDATA struct oa_vision_result *acc, const OA_XDATA uint8_t *line);

/**
 * @brief End a letterbox accumulation: `average[c] = sum[c] >> rows_log2`, truncated.
 * @param[in,out] acc       accumulator holding the sums of 2^rows_log2 lines.
 * @param[in]     rows_log2 log2 of the number of lines added, 0..8.
 */
void oa_vision_letterbox_end(OA_XDATA struct oa_vision_result *acc, uint8_t rows_log2);

/**
 * @brief Run the pipeline after the letterbox on `out->average` with the configuration and
 *        template in force, and count the scan.
 * @param[in,out] v   state (counts the scan on success).
 * @param[in,out] out result: `average` in, every other member out.
 * @retval 0 done.
 * @retval -OA_EINVAL the configuration is invalid.
 */
int oa_vision_scan_finish(struct oa_vision *v, OA_XDATA struct oa_vision_result *out);

/**
 * @brief Average N consecutive lines column by column (the letterbox).
 *
 * `average[c] = (sum_{r<N} lines[r * 256 + c]) >> rows_log2`, summed in 16 bits (no
 * overflow: 256 * 255 < 2^16), truncated like the listing's shift.
 * @param[in]  lines     N = 2^rows_log2 lines of 256 pixels each, contiguous.
 * @param[in]  rows_log2 log2 N, 0..8.
 * @param[out] average   256 grey levels.
 * @retval 0 done.
 * @retval -OA_EINVAL rows_log2 above 8.
 */
int oa_vision_average(const OA_XDATA uint8_t *lines, uint8_t rows_log2, OA_XDATA uint8_t *average);

/**
 * @brief Recursive low-pass along the line: `y[c] = (x[c] + (2^k - 1) * y[c-1]) >> k`,
 *        `y[-1] = 0`.
 *
 * Scaling: the accumulator is 16 bits wide at most (2^k * 255 <= 65280 for k <= 8); y never
 * exceeds max(x), so it stays in 0..255 without saturation. Truncating shift, as the listing:
 * on a constant input y settles up to 2^k - 1 below it (252 for 255 with k = 2), and for
 * k = 8 it never rises from 0.
 * @param[in]  x     256 grey levels.
 * @param[in]  shift k, 0..8 (k = 0 copies x).
 * @param[out] y     256 grey levels; may not alias @p x.
 * @retval 0 done.
 * @retval -OA_EINVAL shift above 8.
 */
int oa_vision_lowpass(const OA_XDATA uint8_t *x, uint8_t shift, OA_XDATA uint8_t *y);

/**
 * @brief Mark turning points with the thesis' strict rule (section 5.3).
 *
 * For c = 2..253: a minimum when `x[c] < x[c-2] && x[c] < x[c+2]`, else a maximum when
 * `x[c] > x[c-2] && x[c] > x[c+2]`, else none; columns 0, 1, 254, 255 are none. A flat run
 * is neither (the 8031 listing's `>=` for maxima would mark it as maxima).
 * @param[in]  x       256 filtered grey levels.
 * @param[out] turning 256 enum oa_vision_turn values; may not alias @p x.
 */
void oa_vision_turning(const OA_XDATA uint8_t *x, OA_XDATA uint8_t *turning);

/**
 * @brief Find the group whose first maximum is the first maximum at or after a column.
 * @param[in]  turning  256 enum oa_vision_turn values.
 * @param[in]  filtered 256 filtered grey levels (for the contrast).
 * @param[in]  from_col column to start searching at, 0..255.
 * @param[out] group    the group; written only when one is complete.
 * @retval 0 a complete group was found.
 * @retval -OA_ERANGE no maximum at or after @p from_col, or the line ends before the group's
 *         fourth point (a group cut off by the end of the line is never a code).
 */
int oa_vision_group_at(const OA_XDATA uint8_t *turning, const OA_XDATA uint8_t *filtered,
		       uint8_t from_col, struct oa_vision_group *group);

/**
 * @brief Test a group against the template and the configured least contrast.
 * @param[in] cfg   configuration (its min_contrast_grey).
 * @param[in] tmpl  template.
 * @param[in] group group to test.
 * @return true when T1, T2, T3 lie inside the template and, if min_contrast_grey > 0, the
 *         group's contrast is at least min_contrast_grey.
 */
bool oa_vision_group_is_code(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
			     const struct oa_vision_group *group);

/**
 * @brief Stage 4: group the turning points and mark every group inside the template.
 *
 * SLIDING tries a group at every maximum; LISTING starts the next group at the first maximum
 * after the current group's second maximum. Codes are marked at the group's second maximum.
 * @param[in]     cfg  configuration (grouping, contrast); not checked here.
 * @param[in]     tmpl template.
 * @param[in,out] r    `turning` and `filtered` in; `code_cols` and `code_count` out.
 */
void oa_vision_codes(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
		     OA_XDATA struct oa_vision_result *r);

/**
 * @brief Stage 5: the code map, from the code columns to the region flags.
 *
 * leftmost < left_col -> `left`; rightmost >= right_col -> `right` (both for a full view);
 * neither -> `centre`, plus the flag of the a-priori side (centre_side).
 * @param[in]     cfg configuration (thresholds, centre side); not checked here.
 * @param[in,out] r   `code_cols` and `code_count` in; `leftmost_col`, `rightmost_col`,
 *                    `left`, `centre`, `right`, `detected` out.
 */
void oa_vision_code_map(const struct oa_vision_cfg *cfg, OA_XDATA struct oa_vision_result *r);

/**
 * @brief Run stages 2 to 5 on a letterbox average already in `r->average`.
 *
 * Pure: no I/O. Used by oa_vision_scan_finish(), by `oa-sil detect` and by the tests.
 * @param[in]     cfg  configuration (filter shift, grouping, contrast, code map).
 * @param[in]     tmpl template to test groups against.
 * @param[in,out] r    `average` in; every other field out.
 * @retval 0 done.
 * @retval -OA_EINVAL invalid configuration or template (@p r untouched).
 */
int oa_vision_process(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
		      OA_XDATA struct oa_vision_result *r);

/**
 * @brief Run the whole pipeline on raw letterbox lines held in memory.
 * @param[in]  cfg   configuration; its rows_log2 gives the number of lines N (row0 unused:
 *                   @p lines already starts at the first letterbox row).
 * @param[in]  tmpl  template.
 * @param[in]  lines N lines of 256 pixels, contiguous.
 * @param[out] r     result.
 * @retval 0 done.
 * @retval -OA_EINVAL invalid configuration or template.
 */
int oa_vision_process_lines(const struct oa_vision_cfg *cfg, const struct oa_vision_template *tmpl,
			    const OA_XDATA uint8_t *lines, OA_XDATA struct oa_vision_result *r);

/**
 * @brief Start a calibration; any earlier one is discarded.
 * @param[out] learn calibration state.
 */
void oa_vision_learn_begin(struct oa_vision_learn *learn);

/**
 * @brief Add one processed frame (a result of oa_framestore_scan() or oa_vision_process()) to a
 *        calibration.
 * @param[in,out] learn calibration state.
 * @param[in]     cfg   configuration (grouping, contrast, learn_last_col).
 * @param[in]     frame processed frame (its `turning` and `filtered`).
 * @retval 0 frame added (a frame without any usable group counts too, and fails the finish).
 * @retval -OA_EBUSY already OA_VISION_LEARN_FRAMES frames; call oa_vision_learn_finish().
 * @retval -OA_EINVAL invalid configuration.
 */
int oa_vision_learn_add(struct oa_vision_learn *learn, const struct oa_vision_cfg *cfg,
			const OA_XDATA struct oa_vision_result *frame);

/**
 * @brief Finish a calibration: average the eight frames' minima and maxima.
 * @param[in]  learn calibration state with OA_VISION_LEARN_FRAMES frames.
 * @param[out] tmpl  learned template; written only on success, so passing the template in
 *                   force (`&v->tmpl`) keeps it on any error.
 * @retval 0 learned.
 * @retval -OA_EAGAIN fewer than OA_VISION_LEARN_FRAMES frames added.
 * @retval -OA_EDOM rejected: a frame saw no usable group (a feature never seen), or an
 *         averaged min above its max.
 */
int oa_vision_learn_finish(const struct oa_vision_learn *learn, struct oa_vision_template *tmpl);

#ifdef __cplusplus
}
#endif

#endif /* OA_VISION_H */
