/*
 * The supervisor's configuration: defaults, the check (each module's own check plus the
 * supervisor's few ranges; every range has its one source in the module's header), and the
 * registry of fields settable by name (the harness's `overrides.fw`). See oa/app.h.
 */
#include <string.h>

#include "oa/app.h"
#include "oa/err.h"

void oa_app_cfg_default(struct oa_app_cfg *cfg)
{
	static const struct oa_hctl_cfg hctl = OA_HCTL_CFG_LISTING;

	memset(cfg, 0, sizeof(*cfg));
	oa_vision_cfg_default(&cfg->vision);
	oa_avoid_cfg_default(&cfg->avoid);
	cfg->hctl = hctl;
	oa_motion_cfg_default(&cfg->motion);
	oa_poll_cfg_default(&cfg->poll);
	oa_detect_cfg_default(&cfg->detect);
	cfg->move_timeout_us = 10000000u;
	cfg->frame_timeout_us = 100000u; /* four frame periods */
	cfg->settle_frames = 1u;
	cfg->boot_dialogue = true;
	cfg->nul_delimiter = true;
	oa_odom_cfg_default(&cfg->odom);
	cfg->odometry = false;
	oa_approach_cfg_default(&cfg->approach);
	cfg->final_approach = true;
	cfg->recover_wire_fix_mm = OA_APP_WIRE_FIX_MM_DEFAULT;
}

int oa_app_cfg_check(const struct oa_app_cfg *cfg)
{
	if (cfg == NULL || oa_vision_cfg_check(&cfg->vision) != 0 ||
	    oa_avoid_cfg_check(&cfg->avoid) != 0 || oa_motion_cfg_check(&cfg->motion) != 0 ||
	    oa_hctl_cfg_check(&cfg->hctl) != 0 || oa_detect_cfg_check(&cfg->detect) != 0 ||
	    oa_odom_cfg_check(&cfg->odom) != 0 || oa_approach_cfg_check(&cfg->approach) != 0) {
		return -OA_EINVAL;
	}
	if (cfg->move_timeout_us < 1u || cfg->move_timeout_us > OA_APP_TIMEOUT_US_MAX ||
	    cfg->frame_timeout_us < 1u || cfg->frame_timeout_us > OA_APP_TIMEOUT_US_MAX ||
	    cfg->settle_frames > OA_APP_SETTLE_FRAMES_MAX) {
		return -OA_EINVAL;
	}
	return 0;
}

#define FIELD(nm, member, ty, lo, hi, d)                                                           \
	{                                                                                          \
		nm, (uint16_t)offsetof(struct oa_app_cfg, member),                                 \
		    (uint8_t)sizeof(((struct oa_app_cfg *)0)->member), ty, lo, hi, d               \
	}
#define U OA_APP_FIELD_UINT
#define I OA_APP_FIELD_INT
#define B OA_APP_FIELD_BOOL

static const struct oa_app_cfg_field fields[] = {
    FIELD("enough_advances", avoid.enough_advances, U, 1, OA_AVOID_ENOUGH_ADVANCES_MAX,
	  "ADVANCEAGV: advances that pass an obstacle (listing 36)"),
    FIELD("aisle_limit_u", avoid.aisle_limit_u, U, 1, OA_AVOID_LIMIT_U_MAX,
	  "largest |deviation| while advancing, u = 50/256 mm (listing 4095)"),
    FIELD("allowable_u", avoid.allowable_u, U, 1, OA_AVOID_LIMIT_U_MAX,
	  "RECOVER ends below this |deviation|, u (listing 80)"),
    FIELD("max_turn_steps", avoid.max_turn_steps, U, 1, OA_NAV_MAX_HEADING_STEPS,
	  "TURNAGV limit on |heading|, 5 degree steps (18 = 90 degrees)"),
    FIELD("margin_turns", avoid.margin_turns, U, 0, OA_NAV_MAX_HEADING_STEPS,
	  "turns after the view clears (2)"),
    FIELD("pass_check_advances", avoid.pass_check_advances, U, 0, 255,
	  "advances before an opposite-side obstacle means cannot pass (4)"),
    FIELD("apriori_side", avoid.apriori_side, I, -1, 1,
	  "side for centre or full-view obstacles: -1 left, 1 right"),
    FIELD("recovery_policy", avoid.policy, I, 0, 1, "RECOVER at err 0: 0 THESIS turns, 1 HOLD"),
    FIELD("recovery_table", avoid.table, I, 0, 1, "0 the listing's table, 1 the hyperbola"),
    FIELD("policy", avoid.mode, I, 0, 1,
	  "0 THESIS (the listing as it is), 1 SAFE (per-side limits, other side; default)"),
    FIELD("aisle_limit_left_u", avoid.aisle_left_u, U, 0, OA_AVOID_LIMIT_U_MAX,
	  "SAFE: largest deviation to the left, u (0 = aisle_limit_u)"),
    FIELD("aisle_limit_right_u", avoid.aisle_right_u, U, 0, OA_AVOID_LIMIT_U_MAX,
	  "SAFE: largest deviation to the right, u (0 = aisle_limit_u)"),
    FIELD("side_room_margin_u", avoid.side_room_margin_u, U, 0, OA_AVOID_SIDE_MARGIN_U_MAX,
	  "SAFE: aisle limits choose the first side beyond this difference, u (256)"),
    FIELD("side_extent_margin_col", avoid.side_extent_margin_col, U, 0,
	  OA_AVOID_SIDE_MARGIN_COL_MAX,
	  "SAFE: code reach chooses the side beyond this, columns (16)"),
    FIELD("listing_order", avoid.listing_order, B, 0, 1,
	  "1: decide on the scan before each move (listing) (0)"),
    FIELD("recover_keep_side_u", avoid.recover_keep_side_u, U, 0, OA_AVOID_LIMIT_U_MAX,
	  "SAFE: RECOVER keeps its side for a new obstacle with this room left, u (2560)"),
    FIELD("recover_keep_back_u", avoid.recover_keep_back_u, U, 0, OA_AVOID_LIMIT_U_MAX,
	  "SAFE: ... and until it has come back this far in RECOVER, u (1792)"),
    FIELD("turn_counts", motion.turn_counts, I, 1, OA_MOTION_TURN_COUNTS_MAX,
	  "TURN per wheel, counts (656)"),
    FIELD("turn_right_extra_counts", motion.turn_right_extra_counts, I, -OA_MOTION_EXTRA_COUNTS_MAX,
	  OA_MOTION_EXTRA_COUNTS_MAX, "added to a right turn, counts (40)"),
    FIELD("turn_left_extra_counts", motion.turn_left_extra_counts, I, -OA_MOTION_EXTRA_COUNTS_MAX,
	  OA_MOTION_EXTRA_COUNTS_MAX, "added to a left turn, counts (0)"),
    FIELD("advance_counts", motion.advance_counts, I, 1, OA_MOTION_ADVANCE_COUNTS_MAX,
	  "ADVANCE per wheel, counts (2048 = 50 mm)"),
    FIELD("poll_early_exit", poll.early_exit, B, 0, 1, "decide the poll once 2 scans agree"),
    FIELD("move_timeout_us", move_timeout_us, U, 1, OA_APP_TIMEOUT_US_MAX,
	  "a move slower than this is a fault, us"),
    FIELD("frame_timeout_us", frame_timeout_us, U, 1, OA_APP_TIMEOUT_US_MAX,
	  "no frame for this long while scanning is a fault, us"),
    FIELD("settle_frames", settle_frames, U, 0, OA_APP_SETTLE_FRAMES_MAX,
	  "frames skipped after a move"),
    FIELD("boot_dialogue", boot_dialogue, B, 0, 1, "learning-sequence offer at reset"),
    FIELD("nul_delimiter", nul_delimiter, B, 0, 1, "0 byte after each message (listing)"),
    FIELD("frozen_frames", detect.frozen_frames, U, 0, OA_DETECT_FRAMES_MAX,
	  "scans in a row, one picture: frozen (4)"),
    FIELD("frozen_moves", detect.frozen_moves, U, 0, OA_DETECT_FRAMES_MAX,
	  "turns not changing the picture: frozen (1)"),
    FIELD("implausible_frames", detect.implausible_frames, U, 0, OA_DETECT_FRAMES_MAX,
	  "implausible scans in a row: fault (2)"),
    FIELD("dark_grey", detect.dark_grey, U, 0, 255, "dark: brightest column <= (8)"),
    FIELD("saturated_grey", detect.saturated_grey, U, 0, 255, "saturated: darkest column >= (248)"),
    FIELD("noise_turning", detect.noise_turning, U, 0, OA_DETECT_NOISE_TURNING_MAX,
	  "noise: turning points >= (100)"),
    FIELD("noise_swing_grey", detect.noise_swing_grey, U, 0, 255, "noise: and mean swing < (16)"),
    FIELD("noise_swing_min_grey", detect.noise_swing_min_grey, U, 0, 255,
	  "noise: and mean swing >= (6)"),
    FIELD("noise_raw_ratio_q2", detect.noise_raw_ratio_q2, U, 0, 255,
	  "noise: and raw swing >= this / 4 x swing (10)"),
    FIELD("stall_us", detect.stall_us, U, 0, OA_DETECT_STALL_US_MAX,
	  "encoder still in a move: stall, us (100000)"),
    FIELD("jump_counts_per_ms", detect.jump_counts_per_ms, U, 0, OA_DETECT_JUMP_COUNTS_MAX,
	  "encoder change per ms: jump (64)"),
    FIELD("hctl_verify", detect.hctl_verify, B, 0, 1, "read back HCTL-1100 writes (1)"),
    FIELD("stop_vel_counts", detect.stop_vel_counts, U, 0, OA_DETECT_STOP_VEL_MAX,
	  "stopped: |velocity| <= (0)"),
    FIELD("stop_verify_us", detect.stop_verify_us, U, 1, OA_DETECT_TIME_US_MAX,
	  "stop verified within, us (1000000)"),
    FIELD("step_watchdog_us", detect.step_watchdog_us, U, 1, OA_DETECT_TIME_US_MAX,
	  "step gap: fault, us (200000)"),
    FIELD("slow_frame_us", detect.slow_frame_us, U, 0, OA_DETECT_TIME_US_MAX,
	  "a scan more than this after the one before is slow, 0 off, us (40000)"),
    FIELD("slow_frames", detect.slow_frames, U, 1, OA_DETECT_FRAMES_MAX,
	  "slow scans in a row: fault (2)"),
    FIELD("identical_frames", detect.identical_frames, U, 0, OA_DETECT_FRAMES_MAX,
	  "scans in a row equal to the one before: frozen, 0 off (0)"),
    FIELD("odometry", odometry, B, 0, 1, "SAFE: RECOVER on the odometry's deviation (0)"),
    FIELD("odo_counts_per_m", odom.counts_per_m, I, OA_ODOM_COUNTS_PER_M_MIN,
	  OA_ODOM_COUNTS_PER_M_MAX, "counts per m of wheel travel (40960)"),
    FIELD("odo_track_um", odom.track_um, I, OA_ODOM_TRACK_UM_MIN, OA_ODOM_TRACK_UM_MAX,
	  "wheel track, um (367000)"),
    FIELD("final_approach", final_approach, B, 0, 1, "SAFE: find the wire before hand-back (1)"),
    FIELD("recover_wire_fix_mm", recover_wire_fix_mm, U, 0, OA_APPROACH_OFFSET_MM_MAX,
	  "SAFE: RECOVER takes the wire's offset when this far from its own, 0 off, mm (40)"),
    FIELD("approach_pickup_ahead_mm", approach.pickup_ahead_mm, U, 0, OA_APPROACH_PICKUP_MM_MAX,
	  "pick-up ahead of the axle, mm (300)"),
    FIELD("approach_samples", approach.samples, U, 1, OA_APPROACH_SAMPLES_MAX,
	  "guidance readings averaged (16)"),
    FIELD("approach_tolerance_mm", approach.tolerance_mm, U, 1, OA_APPROACH_TOLERANCE_MM_MAX,
	  "hand back within, mm (2)"),
    FIELD("approach_angle_deg", approach.angle_deg, U, 1, OA_APPROACH_ANGLE_DEG_MAX,
	  "correction heading, degrees (15)"),
    FIELD("approach_max_moves", approach.max_moves, U, 1, OA_APPROACH_MOVES_MAX,
	  "corrections at most (6)"),
    FIELD("approach_heading_tol_bam", approach.heading_tol_bam, U, 0, OA_APPROACH_HEADING_TOL_MAX,
	  "hand back within, 1/65536 turn (18)"),
    FIELD("approach_settle_us", approach.settle_us, U, 0, OA_APPROACH_SETTLE_US_MAX,
	  "settle after a move, us (100000)"),
    FIELD("approach_sample_us", approach.sample_us, U, 0, OA_APPROACH_SAMPLE_US_MAX,
	  "guidance sample interval, us (20000)"),
    FIELD("approach_calib_mm", approach.calib_mm, U, 0, OA_APPROACH_CALIB_MM_MAX,
	  "heading calibration advance, mm (300)"),
    FIELD("search_step_mm", approach.search_step_mm, U, 10, OA_APPROACH_SEARCH_STEP_MM_MAX,
	  "search lateral step, mm (150)"),
    FIELD("search_legs", approach.search_legs, U, 0, OA_APPROACH_SEARCH_LEGS_MAX,
	  "search legs, then halt (6)"),
    FIELD("search_angle_deg", approach.search_angle_deg, U, 1, OA_APPROACH_ANGLE_DEG_MAX,
	  "search leg heading, degrees (45)"),
    FIELD("search_clearance_mm", approach.search_clearance_mm, U, 0, OA_APPROACH_BODY_MM_MAX,
	  "search keeps this from aisle edges, mm (100)"),
    FIELD("body_pivot_end_mm", approach.body_pivot_end_mm, U, 0, OA_APPROACH_BODY_MM_MAX,
	  "pivot to the farther body end, mm (500)"),
    FIELD("body_width_mm", approach.body_width_mm, U, 0, OA_APPROACH_BODY_MM_MAX,
	  "body width, mm (500)"),
    FIELD("vision_row0", vision.row0, U, 0, 255, "first letterbox row (246)"),
    FIELD("vision_rows_log2", vision.rows_log2, U, 0, OA_VISION_ROWS_LOG2_MAX,
	  "log2 of letterbox rows (3)"),
    FIELD("vision_filter_shift", vision.filter_shift, U, 0, OA_VISION_FILTER_SHIFT_MAX,
	  "low-pass shift (2)"),
    FIELD("vision_min_contrast_grey", vision.min_contrast_grey, U, 0, 255,
	  "least group contrast, grey levels (0 = off)"),
    FIELD("vision_left_col", vision.left_col, U, 0, 255, "from-left threshold column (85)"),
    FIELD("vision_right_col", vision.right_col, U, 0, 255, "from-right threshold column (170)"),
    FIELD("vision_centre_side", vision.centre_side, I, 0, 2,
	  "mid view also sets: 0 left, 1 right, 2 neither"),
    FIELD("vision_learn_last_col", vision.learn_last_col, U, 0, 255,
	  "calibration uses groups up to this column (239)"),
    FIELD("vision_learn_first_col", vision.learn_first_col, U, 0, 255,
	  "calibration looks for groups from this column (0; the listing's 7640h: 64)"),
    FIELD("t1_min_px", vision.tmpl.t1_min_px, U, 0, 255, "default template T1 min, px (2)"),
    FIELD("t1_max_px", vision.tmpl.t1_max_px, U, 0, 255, "default template T1 max, px (6)"),
    FIELD("t2_min_px", vision.tmpl.t2_min_px, U, 0, 255, "default template T2 min, px (2)"),
    FIELD("t2_max_px", vision.tmpl.t2_max_px, U, 0, 255, "default template T2 max, px (6)"),
    FIELD("t3_min_px", vision.tmpl.t3_min_px, U, 0, 255, "default template T3 min, px (4)"),
    FIELD("t3_max_px", vision.tmpl.t3_max_px, U, 0, 255, "default template T3 max, px (24)"),
    FIELD("hctl_gain_k", hctl.gain_k, U, 0, 255, "filter gain K (5)"),
    FIELD("hctl_zero_a", hctl.zero_a, U, 0, 255, "filter zero A (229)"),
    FIELD("hctl_pole_b", hctl.pole_b, U, 0, 255, "filter pole B (64)"),
    FIELD("hctl_sample_timer", hctl.sample_timer, U, 0, 255, "sample timer T (32)"),
    FIELD("hctl_pwm_init", hctl.pwm_init, U, 0, 255, "PWM after reset (100)"),
    FIELD("hctl_accel_q8_8", hctl.accel_q8_8, U, 0, OA_HCTL_ACCEL_Q8_8_MAX,
	  "trapezoid acceleration, 8.8 (1)"),
    FIELD("hctl_max_vel_counts", hctl.max_vel_counts, U, 0, OA_HCTL_MAX_VEL_COUNTS_MAX,
	  "trapezoid maximum velocity, counts/sample (1)"),
    FIELD("hctl_tolerance_counts", hctl.tolerance_counts, U, 1, 65535,
	  "move finished within this many counts (64)"),
};

#undef U
#undef I
#undef B

const struct oa_app_cfg_field *oa_app_cfg_fields(size_t *count)
{
	*count = sizeof(fields) / sizeof(fields[0]);
	return fields;
}

static bool name_eq(const char *a, const char *b)
{
	while (*a != '\0' && *a == *b) {
		a++;
		b++;
	}
	return *a == *b;
}

static const struct oa_app_cfg_field *find_field(const char *name)
{
	size_t i;

	for (i = 0; i < sizeof(fields) / sizeof(fields[0]); i++) {
		if (name_eq(fields[i].name, name)) {
			return &fields[i];
		}
	}
	return NULL;
}

static int32_t field_read(const struct oa_app_cfg *cfg, const struct oa_app_cfg_field *f)
{
	const uint8_t *p = (const uint8_t *)cfg + f->offset;

	if (f->size == 1u) {
		uint8_t v;
		memcpy(&v, p, 1);
		return f->type == OA_APP_FIELD_INT ? (int32_t)(int8_t)v : (int32_t)v;
	}
	if (f->size == 2u) {
		uint16_t v;
		memcpy(&v, p, 2);
		return f->type == OA_APP_FIELD_INT ? (int32_t)(int16_t)v : (int32_t)v;
	}
	{
		uint32_t v;
		memcpy(&v, p, 4);
		return (int32_t)v;
	}
}

static void field_write(struct oa_app_cfg *cfg, const struct oa_app_cfg_field *f, int32_t value)
{
	uint8_t *p = (uint8_t *)cfg + f->offset;

	if (f->type == OA_APP_FIELD_BOOL) {
		bool b = value != 0;
		memcpy(p, &b, sizeof(b));
	} else if (f->size == 1u) {
		uint8_t v = (uint8_t)((uint32_t)value & 0xFFu);
		memcpy(p, &v, 1);
	} else if (f->size == 2u) {
		uint16_t v = (uint16_t)((uint32_t)value & 0xFFFFu);
		memcpy(p, &v, 2);
	} else {
		uint32_t v = (uint32_t)value;
		memcpy(p, &v, 4);
	}
}

int oa_app_cfg_set(struct oa_app_cfg *cfg, const char *name, int32_t value)
{
	const struct oa_app_cfg_field *f;
	int32_t old;

	if (cfg == NULL || name == NULL) {
		return -OA_EINVAL;
	}
	f = find_field(name);
	if (f == NULL) {
		return -OA_EINVAL;
	}
	if (value < f->min || value > f->max) {
		return -OA_ERANGE;
	}
	old = field_read(cfg, f);
	field_write(cfg, f, value);
	if (oa_app_cfg_check(cfg) != 0) {
		/* in range for the field but not valid with the rest (an enum hole, a template
		 * min above its max, a letterbox off the frame): refuse, as out of range */
		field_write(cfg, f, old);
		return -OA_ERANGE;
	}
	return 0;
}

int oa_app_cfg_get(const struct oa_app_cfg *cfg, const char *name, int32_t *value)
{
	const struct oa_app_cfg_field *f;

	if (cfg == NULL || name == NULL || value == NULL) {
		return -OA_EINVAL;
	}
	f = find_field(name);
	if (f == NULL) {
		return -OA_EINVAL;
	}
	*value = field_read(cfg, f);
	return 0;
}
