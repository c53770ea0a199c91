/* The majority poll: all 8 patterns of three scans, with and without early exit. */
#include "oa/poll.h"
#include "oa_test.h"

static const struct oa_avoid_scan NEG = {false, false, false, false, 255, 0};
static const struct oa_avoid_scan POS_L = {true, true, false, false, 20, 60};
static const struct oa_avoid_scan POS_R = {true, false, false, true, 190, 230};

static void poll_two_of_three_for_all_eight_patterns(void)
{
	struct oa_poll_cfg cfg;
	struct oa_poll p;
	unsigned pattern;

	oa_poll_cfg_default(&cfg);
	OA_CHECK(!cfg.early_exit);
	for (pattern = 0; pattern < 8u; pattern++) {
		unsigned i, n = 0;
		enum oa_poll_result r = OA_POLL_PENDING;

		oa_poll_begin(&p);
		for (i = 0; i < 3u; i++) {
			bool pos = (pattern >> i) & 1u;
			/* always three scans: pending until the third */
			OA_CHECK_EQ(r, OA_POLL_PENDING);
			r = oa_poll_add(&p, &cfg, pos ? &POS_L : &NEG);
			n += pos ? 1u : 0u;
		}
		OA_CHECK_EQ(r, n >= 2u ? OA_POLL_POSITIVE : OA_POLL_NEGATIVE);
		OA_CHECK_EQ(p.scans, 3);
		OA_CHECK_EQ(p.positives, n);
	}
}

static void poll_early_exit_decides_when_two_agree(void)
{
	struct oa_poll_cfg cfg = {true};
	struct oa_poll p;
	unsigned pattern;

	for (pattern = 0; pattern < 8u; pattern++) {
		bool s0 = pattern & 1u, s1 = (pattern >> 1) & 1u, s2 = (pattern >> 2) & 1u;
		unsigned n = (unsigned)s0 + (unsigned)s1 + (unsigned)s2;
		enum oa_poll_result r;

		oa_poll_begin(&p);
		OA_CHECK_EQ(oa_poll_add(&p, &cfg, s0 ? &POS_L : &NEG), OA_POLL_PENDING);
		r = oa_poll_add(&p, &cfg, s1 ? &POS_L : &NEG);
		if (s0 == s1) {
			OA_CHECK_EQ(r, s0 ? OA_POLL_POSITIVE : OA_POLL_NEGATIVE);
			/* a third scan changes nothing */
			OA_CHECK_EQ(oa_poll_add(&p, &cfg, s2 ? &POS_L : &NEG), r);
			OA_CHECK_EQ(p.scans, 2);
		} else {
			OA_CHECK_EQ(r, OA_POLL_PENDING);
			r = oa_poll_add(&p, &cfg, s2 ? &POS_L : &NEG);
			OA_CHECK_EQ(r, n >= 2u ? OA_POLL_POSITIVE : OA_POLL_NEGATIVE);
		}
	}
}

static void poll_after_decision_ignores_more_scans(void)
{
	struct oa_poll_cfg cfg = {false};
	struct oa_poll p;

	oa_poll_begin(&p);
	(void)oa_poll_add(&p, &cfg, &NEG);
	(void)oa_poll_add(&p, &cfg, &NEG);
	OA_CHECK_EQ(oa_poll_add(&p, &cfg, &POS_L), OA_POLL_NEGATIVE);
	OA_CHECK_EQ(oa_poll_add(&p, &cfg, &POS_L), OA_POLL_NEGATIVE);
	OA_CHECK_EQ(p.scans, 3);
}

static void poll_reports_flags_of_last_positive_scan(void)
{
	struct oa_poll_cfg cfg = {false};
	struct oa_poll p;

	oa_poll_begin(&p);
	OA_CHECK(!oa_poll_scan(&p)->detected);
	(void)oa_poll_add(&p, &cfg, &POS_L);
	(void)oa_poll_add(&p, &cfg, &POS_R);
	OA_CHECK_EQ(oa_poll_add(&p, &cfg, &NEG), OA_POLL_POSITIVE);
	OA_CHECK(oa_poll_scan(&p)->detected);
	OA_CHECK(oa_poll_scan(&p)->right);
	OA_CHECK(!oa_poll_scan(&p)->left);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"poll_two_of_three_for_all_eight_patterns", poll_two_of_three_for_all_eight_patterns},
	    {"poll_early_exit_decides_when_two_agree", poll_early_exit_decides_when_two_agree},
	    {"poll_after_decision_ignores_more_scans", poll_after_decision_ignores_more_scans},
	    {"poll_reports_flags_of_last_positive_scan", poll_reports_flags_of_last_positive_scan},
	};
	return oa_test_run("poll", cases, OA_TEST_COUNT(cases));
}
