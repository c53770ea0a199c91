#include "oa/poll.h"

void oa_poll_cfg_default(struct oa_poll_cfg *cfg)
{
	cfg->early_exit = false;
}

void oa_poll_begin(struct oa_poll *poll)
{
	poll->scans = 0;
	poll->positives = 0;
	poll->last.detected = false;
	poll->last.left = false;
	poll->last.centre = false;
	poll->last.right = false;
}

static enum oa_poll_result decided(const struct oa_poll *poll, bool early_exit)
{
	uint8_t negatives = (uint8_t)(poll->scans - poll->positives);

	if (poll->positives >= 2u) {
		return (poll->scans >= OA_POLL_SCANS || early_exit) ? OA_POLL_POSITIVE
								    : OA_POLL_PENDING;
	}
	if (negatives >= 2u) {
		return (poll->scans >= OA_POLL_SCANS || early_exit) ? OA_POLL_NEGATIVE
								    : OA_POLL_PENDING;
	}
	return OA_POLL_PENDING;
}

enum oa_poll_result oa_poll_add(struct oa_poll *poll, const struct oa_poll_cfg *cfg,
				const struct oa_avoid_scan *scan)
{
	enum oa_poll_result r = decided(poll, true);

	if (r != OA_POLL_PENDING && (cfg->early_exit || poll->scans >= OA_POLL_SCANS)) {
		return r;
	}
	poll->scans++;
	if (scan->detected) {
		poll->positives++;
		poll->last = *scan;
	}
	return decided(poll, cfg->early_exit);
}

const struct oa_avoid_scan *oa_poll_scan(const struct oa_poll *poll)
{
	return &poll->last;
}
