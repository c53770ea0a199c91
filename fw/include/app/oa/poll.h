/**
 * @file
 * @brief The majority poll (thesis section 6.3): act on an obstacle only when at least 2 of
 *        3 consecutive scans see it.
 *
 * On a first positive scan the supervisor takes the drives, stops the vehicle and scans two
 * more frames; the poll decides on the three. With `early_exit` the decision is taken as soon
 * as it is certain (two positives, or two negatives), which needs only two frames when the
 * first two agree.
 */
#ifndef OA_POLL_H
#define OA_POLL_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/avoid.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Number of scans of a full poll. */
#define OA_POLL_SCANS 3u

/** @brief Poll configuration. */
struct oa_poll_cfg {
	bool early_exit; /**< decide as soon as 2 scans agree (default false: always 3) */
};

/** @brief What the poll has decided so far. */
enum oa_poll_result {
	OA_POLL_PENDING = 0,  /**< needs another scan */
	OA_POLL_POSITIVE = 1, /**< at least 2 of 3 scans saw an obstacle */
	OA_POLL_NEGATIVE = 2, /**< at most 1 of 3 scans saw an obstacle */
};

/** @brief Poll state, owned by the caller. */
struct oa_poll {
	uint8_t scans;		   /**< scans added since oa_poll_begin(), 0..3 */
	uint8_t positives;	   /**< of which detected an obstacle */
	struct oa_avoid_scan last; /**< the last positive scan (its region flags) */
};

/**
 * @brief Fill a poll configuration with the defaults (no early exit).
 * @param[out] cfg the configuration.
 */
void oa_poll_cfg_default(struct oa_poll_cfg *cfg);

/**
 * @brief Start a poll.
 * @param[out] poll the state.
 */
void oa_poll_begin(struct oa_poll *poll);

/**
 * @brief Add a scan and decide if possible.
 *
 * After a decision, further scans are ignored and the decision is returned again until
 * oa_poll_begin().
 *
 * @param[in,out] poll the state.
 * @param[in] cfg configuration.
 * @param[in] scan the scan's result.
 * @return the decision, or ::OA_POLL_PENDING when another scan is needed.
 */
enum oa_poll_result oa_poll_add(struct oa_poll *poll, const struct oa_poll_cfg *cfg,
				const struct oa_avoid_scan *scan);

/**
 * @brief Region flags of a positive poll: those of its last positive scan.
 * @param[in] poll the state.
 * @return the flags (all false before any positive scan); owned by @p poll.
 */
const struct oa_avoid_scan *oa_poll_scan(const struct oa_poll *poll);

#ifdef __cplusplus
}
#endif

#endif /* OA_POLL_H */
