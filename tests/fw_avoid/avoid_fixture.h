/* The avoidance machine under test, shared by test_avoid.c (THESIS) and test_avoid_safe.c
 * (SAFE): the configuration and the machine each test starts from, and one step of it with
 * the scan it sees. Each test file is its own executable, so these statics are one per test
 * program; setup() in each file picks the policy. */
#ifndef OA_TEST_AVOID_FIXTURE_H
#define OA_TEST_AVOID_FIXTURE_H

#include "oa/avoid.h"
#include "oa_test.h"

/* flags (detected, from left, centre, from right), then the code columns (leftmost,
 * rightmost) */
static const struct oa_avoid_scan CLEAR = {false, false, false, false, 255, 0};
static const struct oa_avoid_scan LEFT = {true, true, false, false, 20, 60};
static const struct oa_avoid_scan RIGHT = {true, false, false, true, 190, 230};
/* mid view, reaching 28 columns left of centre and 23 right: balanced within 16 */
static const struct oa_avoid_scan CENTRE = {true, false, true, false, 100, 150};

static struct oa_avoid_cfg cfg;
static struct oa_avoid sm;

/* The default configuration with the given policy. */
static void setup_mode(enum oa_avoid_mode mode)
{
	oa_avoid_cfg_default(&cfg);
	cfg.mode = mode;
}

/* A fresh machine from cfg, started as on a confirmed detection. */
static void begin(void)
{
	OA_CHECK_EQ(oa_avoid_init(&sm, &cfg), 0);
	oa_avoid_start(&sm);
}

/* One step with `scan` (and whether the last move finished); the command it gives. */
static struct oa_avoid_out step(struct oa_avoid_scan scan, bool done)
{
	struct oa_avoid_in in;
	struct oa_avoid_out out = {OA_AVOID_CMD_STOP, OA_AVOID_FAIL_NONE};

	in.scan = scan;
	in.move_done = done;
	OA_CHECK_EQ(oa_avoid_step(&sm, &in, &out), 0);
	return out;
}

#endif
