/* SAFE's final approach and wire search (oa/approach.h) against a small world: the vehicle's
 * true pose moved by the commanded wheel counts with the world's own geometry (a track 1 %
 * wider than the firmware believes, so its odometry is wrong), and a pick-up 300 mm ahead of
 * the axle that sees the wire (y = 0) within +-100 mm. */
#include <stddef.h>

#include "oa/approach.h"
#include "oa/err.h"
#include "oa/odom.h"
#include "oa_test.h"

#define RANGE_UM  100000
#define PICKUP_MM 300

struct world {
	struct oa_pose truth;	 /* the vehicle's true pose */
	struct oa_pose believed; /* the firmware's odometry */
	struct oa_odom_cfg geo;	 /* the world's geometry */
	struct oa_odom_cfg fw;	 /* the firmware's geometry */
	bool wire_missing;	 /* the pick-up never sees the wire */
	/* counts each wheel turns beyond every command (the HCTL-1100s settle within their
	 * tolerance of the target, either side): read back, so in the odometry too */
	int32_t overshoot_counts;
	int moves;
	int32_t min_y_um, max_y_um; /* extremes of the true y */
	/* extremes of the true lateral reach of the 1.0 x 0.5 m body pivoting at its centre
	 * (500 |sin h| + 250 cos h either side of the pivot), after each move */
	int32_t min_reach_um, max_reach_um;
};

static void world_init(struct world *w, int32_t y_um, int32_t heading_bam)
{
	oa_odom_cfg_default(&w->fw);
	w->geo = w->fw;
	w->geo.track_um = 370670; /* 1 % wider: every turn is 1 % short */
	oa_odom_reset(&w->truth);
	w->truth.y_um = y_um;
	w->truth.heading_bam = heading_bam;
	oa_odom_reset(&w->believed);
	w->believed.heading_bam = heading_bam;
	w->wire_missing = false;
	w->overshoot_counts = 0;
	w->moves = 0;
	w->min_y_um = y_um;
	w->min_reach_um = y_um;
	w->max_reach_um = y_um;
	w->max_y_um = y_um;
}

static struct oa_approach_reading pickup(const struct world *w)
{
	struct oa_approach_reading r;
	int32_t y =
	    w->truth.y_um + (int32_t)((int64_t)PICKUP_MM * 1000 *
				      oa_odom_sin_q15(w->truth.heading_bam) / OA_ODOM_Q15_ONE);

	r.detected = !w->wire_missing && y <= RANGE_UM && y >= -RANGE_UM;
	r.offset_mm = (int16_t)(r.detected ? y / 1000 : 0);
	return r;
}

/* Steps of 1 ms until DONE or FAILED (or the step budget); moves finish at once. */
static enum oa_approach_cmd run(struct world *w, struct oa_approach *ap, int max_steps)
{
	struct oa_approach_in in;
	struct oa_approach_out out;
	bool moved = false;
	int t;

	for (t = 1; t <= max_steps; t++) {
		in.now_us = (uint32_t)t * 1000u;
		in.move_done = moved;
		in.pose = w->believed;
		in.reading = pickup(w);
		moved = false;
		OA_CHECK_EQ(oa_approach_step(ap, &in, &out), 0);
		if (out.cmd == OA_APPROACH_CMD_MOVE) {
			int32_t rc = out.right_counts;
			int32_t lc = out.left_counts;

			rc += rc > 0 ? w->overshoot_counts : rc < 0 ? -w->overshoot_counts : 0;
			lc += lc > 0 ? w->overshoot_counts : lc < 0 ? -w->overshoot_counts : 0;
			(void)oa_odom_update(&w->truth, &w->geo, rc, lc);
			(void)oa_odom_update(&w->believed, &w->fw, rc, lc);
			if (w->truth.y_um < w->min_y_um) {
				w->min_y_um = w->truth.y_um;
			}
			if (w->truth.y_um > w->max_y_um) {
				w->max_y_um = w->truth.y_um;
			}
			{
				int32_t sn = oa_odom_sin_q15(w->truth.heading_bam);
				int32_t r = (int32_t)((500000 * (int64_t)(sn < 0 ? -sn : sn) +
						       250000 * (int64_t)oa_odom_cos_q15(
								    w->truth.heading_bam)) /
						      OA_ODOM_Q15_ONE);

				if (w->truth.y_um + r > w->max_reach_um) {
					w->max_reach_um = w->truth.y_um + r;
				}
				if (w->truth.y_um - r < w->min_reach_um) {
					w->min_reach_um = w->truth.y_um - r;
				}
			}
			w->moves++;
			moved = true;
		} else if (out.cmd == OA_APPROACH_CMD_DONE || out.cmd == OA_APPROACH_CMD_FAILED) {
			return out.cmd;
		}
	}
	return OA_APPROACH_CMD_WAIT;
}

static int32_t abs32(int32_t v)
{
	return v < 0 ? -v : v;
}

static void approach_nulls_a_30_mm_offset(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	oa_approach_cfg_default(&cfg);
	OA_CHECK_EQ(oa_approach_cfg_check(&cfg), 0);
	world_init(&w, 30000, 0);
	oa_approach_start(&ap, &cfg, &w.fw, 1000000, -1000000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 60000), OA_APPROACH_CMD_DONE);
	/* within the 2 mm tolerance plus the reading's 1 mm rounding */
	OA_CHECK(abs32(w.truth.y_um) <= 3000);
	OA_CHECK(w.moves >= 3);
	OA_CHECK(abs32(w.believed.heading_bam) <= (int32_t)cfg.heading_tol_bam);
}

static void approach_accounts_for_the_pickup_ahead_of_the_axle(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	/* heading 2 degrees (364 bam), axle on the wire: the pick-up reads 300 sin 2 = 10.5 mm;
	 * nulling the reading alone would leave the axle 10 mm right of the wire */
	oa_approach_cfg_default(&cfg);
	world_init(&w, 0, 364);
	oa_approach_start(&ap, &cfg, &w.fw, 1000000, -1000000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 60000), OA_APPROACH_CMD_DONE);
	OA_CHECK(abs32(w.truth.y_um) <= 3000);
}

static void approach_measures_a_heading_the_odometry_cannot_see(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	/* true heading 1.5 degrees (273 bam), the odometry believes 0 (a wheel mismatch turned
	 * it unseen), axle 20 mm left: the pick-up reads 20 + 300 sin 1.5 = 27.9 mm. With the
	 * odometry's heading alone the axle would end 7.9 mm right of the wire; the
	 * calibration advance measures the heading from the change of the offset */
	oa_approach_cfg_default(&cfg);
	world_init(&w, 20000, 273);
	w.believed.heading_bam = 0;
	oa_approach_start(&ap, &cfg, &w.fw, 1000000, -1000000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 60000), OA_APPROACH_CMD_DONE);
	OA_CHECK(ap.bias_valid);
	/* the reading's 1 mm resolution over the 300 mm advance: +-0.2 degree (36 bam) */
	OA_CHECK(ap.heading_bias_bam >= 273 - 40 && ap.heading_bias_bam <= 273 + 40);
	OA_CHECK(abs32(w.truth.heading_bam) <= 40);
	OA_CHECK(abs32(w.truth.y_um) <= 3000);
}

/* The search cases: the default configuration but a clearance of 150 mm (the hand values
 * of these cases are worked for it; the default is 100), a world with no wire in range. */
static void search_without_the_wire(struct oa_approach_cfg *cfg, struct world *w)
{
	oa_approach_cfg_default(cfg);
	cfg->search_clearance_mm = 150u;
	world_init(w, 0, 0);
	w->wire_missing = true;
}

static void approach_without_the_wire_searches_within_the_aisle_and_fails(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	search_without_the_wire(&cfg, &w);
	/* aisle limits (the pivot's) 900 mm left, 600 mm right, so edges at 1150 and -850: a
	 * leg must start and end m(a) inside them (45 degrees 430.3 mm, 15 degrees 270.9, the
	 * least): legs +150, -150, +300 at 45 degrees, -300 and +450 at 15, -329.1 (the target
	 * clipped) at 15 */
	oa_approach_start(&ap, &cfg, &w.fw, 900000, -600000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 600000), OA_APPROACH_CMD_FAILED);
	OA_CHECK_EQ(ap.fail, OA_APPROACH_FAIL_WIRE_NOT_FOUND);
	OA_CHECK_EQ(ap.legs, cfg.search_legs);
	/* a turn, an advance (over 400 mm in pieces: up to 8 at 15 degrees) and a turn back a
	 * leg; the true y (4 % for the world's geometry) and the body's reach keep the
	 * clearance from both edges */
	OA_CHECK(w.moves <= 10 * (int)cfg.search_legs);
	OA_CHECK(w.moves >= 6);
	OA_CHECK(w.max_y_um <= 450000 + 18000);
	OA_CHECK(w.max_y_um >= 450000 - 18000);
	OA_CHECK(w.min_y_um >= -329100 - 20000);
	OA_CHECK(w.min_y_um <= -300000);
	OA_CHECK(w.max_reach_um <= 1150000 - 150000 + 20000);
	OA_CHECK(w.min_reach_um >= -850000 + 150000 - 20000);
	/* a wall 0.4 m beside the body on the right (limit -400 mm): the first leg at 30
	 * degrees (45 needs 430.3 > 400), the next from +150 to -129.1 (clipped) at 15 */
	world_init(&w, 0, 0);
	w.wire_missing = true;
	oa_approach_start(&ap, &cfg, &w.fw, 1500000, -400000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 600000), OA_APPROACH_CMD_FAILED);
	OA_CHECK(w.min_reach_um >= -650000 + 150000 - 20000);
	OA_CHECK(w.min_y_um <= -100000);
	/* no leg fits at all (150 mm either side, 15 degrees needs 270.9): the search ends
	 * without a move */
	world_init(&w, 0, 0);
	w.wire_missing = true;
	oa_approach_start(&ap, &cfg, &w.fw, 150000, -150000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 600000), OA_APPROACH_CMD_FAILED);
	OA_CHECK_EQ(w.moves, 0);
	/* once failed it stays failed */
	{
		struct oa_approach_in in = {0u, false, {0, 0, 0}, {true, 0}};
		struct oa_approach_out out;

		OA_CHECK_EQ(oa_approach_step(&ap, &in, &out), 0);
		OA_CHECK_EQ(out.cmd, OA_APPROACH_CMD_FAILED);
	}
}

static void approach_search_goes_on_after_a_clipped_leg(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	/* the wall case above (right limit -400 mm, clearance 150 mm: legs +150 at 30 degrees,
	 * then -129.1 clipped at 15), the wheels turning 48 counts (1.2 mm) past every command:
	 * the clipped leg ends a little further right than planned. Its target is clipped
	 * OA_APPROACH_CLIP_SLACK_UM (20 mm) inside the margin, so the next legs still start
	 * there and all six are run; clipped exactly to the margin, the search stopped after
	 * the second leg ("no leg fits where the vehicle is") */
	search_without_the_wire(&cfg, &w);
	w.overshoot_counts = 48;
	oa_approach_start(&ap, &cfg, &w.fw, 1500000, -400000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 900000), OA_APPROACH_CMD_FAILED);
	OA_CHECK_EQ(ap.fail, OA_APPROACH_FAIL_WIRE_NOT_FOUND);
	OA_CHECK_EQ(ap.legs, cfg.search_legs);
	/* the body still keeps the clearance from the right edge (-650 mm) */
	OA_CHECK(w.min_reach_um >= -650000 + 150000 - 20000);
}

static void approach_search_finds_a_wire_200_mm_off(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct world w;

	/* the vehicle 200 mm right of the wire (out of range); dead reckoning thinks 0: the
	 * first leg (+150 mm) brings the wire into range, then the approach nulls it */
	oa_approach_cfg_default(&cfg);
	world_init(&w, -200000, 0);
	oa_approach_start(&ap, &cfg, &w.fw, 1000000, -1000000, 0u);
	OA_CHECK_EQ(run(&w, &ap, 600000), OA_APPROACH_CMD_DONE);
	OA_CHECK_EQ(ap.legs, 1);
	OA_CHECK(abs32(w.truth.y_um) <= 3000);
}

static void approach_needs_every_sample_detected(void)
{
	struct oa_approach_cfg cfg;
	struct oa_approach ap;
	struct oa_approach_in in = {0u, false, {0, 0, 0}, {true, 0}};
	struct oa_approach_out out;
	struct oa_odom_cfg geo;
	int i;

	/* 16 samples at 20 ms after the 100 ms settle; one of them (in 200..224 ms) not detected:
	 * a search leg (a move), not a hand-back */
	oa_approach_cfg_default(&cfg);
	oa_odom_cfg_default(&geo);
	oa_approach_start(&ap, &cfg, &geo, 1000000, -1000000, 0u);
	for (i = 0; i <= 100 + 16 * 20; i++) {
		in.now_us = (uint32_t)i * 1000u;
		in.reading.detected = i < 200 || i >= 225;
		OA_CHECK_EQ(oa_approach_step(&ap, &in, &out), 0);
		OA_CHECK(out.cmd != OA_APPROACH_CMD_DONE);
		if (out.cmd == OA_APPROACH_CMD_MOVE) {
			break;
		}
	}
	OA_CHECK_EQ(out.cmd, OA_APPROACH_CMD_MOVE);
	OA_CHECK_EQ(ap.legs, 1);
}

static void approach_cfg_ranges(void)
{
	struct oa_approach_cfg cfg;

	oa_approach_cfg_default(&cfg);
	cfg.samples = 0u;
	OA_CHECK_EQ(oa_approach_cfg_check(&cfg), -OA_EINVAL);
	oa_approach_cfg_default(&cfg);
	cfg.angle_deg = OA_APPROACH_ANGLE_DEG_MAX + 1u;
	OA_CHECK_EQ(oa_approach_cfg_check(&cfg), -OA_EINVAL);
	oa_approach_cfg_default(&cfg);
	cfg.search_step_mm = 9u;
	OA_CHECK_EQ(oa_approach_cfg_check(&cfg), -OA_EINVAL);
	OA_CHECK_EQ(oa_approach_cfg_check(NULL), -OA_EINVAL);
	OA_CHECK_EQ(oa_approach_step(NULL, NULL, NULL), -OA_EINVAL);
}

/* The search's margin inside the aisle limits, by hand: L sin a + W / 2 cos a - W / 2 + c. */
static void search_margin_is_the_body_reach_plus_clearance(void)
{
	struct oa_approach_cfg c;
	int32_t m;

	oa_approach_cfg_default(&c);
	OA_CHECK_EQ(c.search_clearance_mm, 100);
	/* the hand values below are worked for 150 mm */
	c.search_clearance_mm = 150u;
	OA_CHECK_EQ(c.body_pivot_end_mm, 500);
	OA_CHECK_EQ(c.body_width_mm, 500);
	/* 500 sin 45 + 250 cos 45 - 250 + 150 = 430.33 mm */
	m = oa_approach_search_margin_um(&c, 45u);
	OA_CHECK(m >= 430230 && m <= 430430);
	/* 60 degrees: 433.01 + 125.00 - 250 + 150 = 458.01 mm; 5 degrees: 43.58 + 249.05 - 250
	 * + 150 = 192.63 mm */
	m = oa_approach_search_margin_um(&c, 60u);
	OA_CHECK(m >= 457910 && m <= 458110);
	m = oa_approach_search_margin_um(&c, 5u);
	OA_CHECK(m >= 192530 && m <= 192730);
	/* a point body: the clearance alone */
	c.body_pivot_end_mm = 0u;
	c.body_width_mm = 0u;
	OA_CHECK_EQ(oa_approach_search_margin_um(&c, 45u), 150000);
	c.search_clearance_mm = 2001u;
	OA_CHECK_EQ(oa_approach_cfg_check(&c), -OA_EINVAL);
	oa_approach_cfg_default(&c);
	c.body_width_mm = 2001u;
	OA_CHECK_EQ(oa_approach_cfg_check(&c), -OA_EINVAL);
	oa_approach_cfg_default(&c);
	c.body_pivot_end_mm = 2000u;
	OA_CHECK_EQ(oa_approach_cfg_check(&c), 0);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"approach_nulls_a_30_mm_offset", approach_nulls_a_30_mm_offset},
	    {"approach_accounts_for_the_pickup_ahead_of_the_axle",
	     approach_accounts_for_the_pickup_ahead_of_the_axle},
	    {"approach_measures_a_heading_the_odometry_cannot_see",
	     approach_measures_a_heading_the_odometry_cannot_see},
	    {"approach_without_the_wire_searches_within_the_aisle_and_fails",
	     approach_without_the_wire_searches_within_the_aisle_and_fails},
	    {"approach_search_goes_on_after_a_clipped_leg",
	     approach_search_goes_on_after_a_clipped_leg},
	    {"approach_search_finds_a_wire_200_mm_off", approach_search_finds_a_wire_200_mm_off},
	    {"approach_needs_every_sample_detected", approach_needs_every_sample_detected},
	    {"approach_cfg_ranges", approach_cfg_ranges},
	    {"search_margin_is_the_body_reach_plus_clearance",
	     search_margin_is_the_body_reach_plus_clearance},
	};
	return oa_test_run("approach", cases, OA_TEST_COUNT(cases));
}
