/*
 * The supervisor (listing: `initial`, `learnseq`, `aroundag`, the scan loop `oa#1`,
 * `triplescan`, `obstav` with its entry and exit code, `turnleft`, `turnright`,
 * `straightmove`), as one non-blocking state machine. See oa/app.h for the sequence.
 */
#include "oa/app.h"

#include <string.h>

#include "oa/err.h"

#define MAX_KEYS_PER_STEP 16

/* --- configuration --------------------------------------------------------------------- */

void oa_app_cfg_default(struct oa_app_cfg *cfg)
{
	static const struct oa_hctl_cfg hctl = OA_HCTL_CFG_LISTING;

	memset(cfg, 0, sizeof(*cfg));
	oa_vision_cfg_default(&cfg->vision);
	oa_avoid_cfg_default(&cfg->avoid);
	cfg->hctl = hctl;
	cfg->motion.turn_counts = 0x290;
	cfg->motion.turn_right_extra_counts = 0x28;
	cfg->motion.turn_left_extra_counts = 0;
	cfg->motion.advance_counts = 0x800;
	oa_poll_cfg_default(&cfg->poll);
	cfg->move_timeout_us = 10000000u;
	cfg->frame_timeout_us = 1000000u;
	cfg->settle_frames = 1u;
	cfg->boot_dialogue = true;
	cfg->nul_delimiter = true;
}

static bool in_range(int32_t v, int32_t lo, int32_t hi)
{
	return v >= lo && v <= hi;
}

int oa_app_cfg_check(const struct oa_app_cfg *cfg)
{
	const struct oa_motion_cfg *m;

	if (cfg == NULL || oa_vision_cfg_check(&cfg->vision) != 0 ||
	    oa_avoid_cfg_check(&cfg->avoid) != 0) {
		return -OA_EINVAL;
	}
	m = &cfg->motion;
	if (!in_range(m->turn_counts, 1, 65535) || !in_range(m->advance_counts, 1, 1000000) ||
	    !in_range(m->turn_right_extra_counts, -4096, 4096) ||
	    !in_range(m->turn_left_extra_counts, -4096, 4096) ||
	    m->turn_counts + m->turn_right_extra_counts < 1 ||
	    m->turn_counts + m->turn_left_extra_counts < 1) {
		return -OA_EINVAL;
	}
	if (cfg->hctl.accel_q8_8 > 0x7FFFu || cfg->hctl.max_vel_counts > 0x7Fu ||
	    cfg->hctl.tolerance_counts == 0u || (cfg->hctl.status & 0xF8u) != 0u) {
		return -OA_EINVAL;
	}
	if (cfg->move_timeout_us < 1u || cfg->move_timeout_us > 0x7FFFFFFFu ||
	    cfg->frame_timeout_us < 1u || cfg->frame_timeout_us > 0x7FFFFFFFu ||
	    cfg->settle_frames > 10u) {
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
    FIELD("enough_advances", avoid.enough_advances, U, 1, 1000,
	  "ADVANCEAGV: advances that pass an obstacle (listing 36)"),
    FIELD("aisle_limit_u", avoid.aisle_limit_u, U, 1, 32000,
	  "largest |deviation| while advancing, u = 50/256 mm (listing 4095)"),
    FIELD("allowable_u", avoid.allowable_u, U, 1, 32000,
	  "RECOVER ends below this |deviation|, u (listing 80)"),
    FIELD("max_turn_steps", avoid.max_turn_steps, U, 1, 18,
	  "TURNAGV limit on |heading|, 5 degree steps (18 = 90 degrees)"),
    FIELD("margin_turns", avoid.margin_turns, U, 0, 18, "turns after the view clears (2)"),
    FIELD("pass_check_advances", avoid.pass_check_advances, U, 0, 255,
	  "advances before an opposite-side obstacle means cannot pass (4)"),
    FIELD("apriori_side", avoid.apriori_side, I, -1, 1,
	  "side for centre or full-view obstacles: -1 left, 1 right"),
    FIELD("recovery_policy", avoid.policy, I, 0, 1, "RECOVER at err 0: 0 THESIS turns, 1 HOLD"),
    FIELD("recovery_table", avoid.table, I, 0, 1, "0 the listing's table, 1 the hyperbola"),
    FIELD("turn_counts", motion.turn_counts, I, 1, 65535, "TURN per wheel, counts (656)"),
    FIELD("turn_right_extra_counts", motion.turn_right_extra_counts, I, -4096, 4096,
	  "added to a right turn, counts (40)"),
    FIELD("turn_left_extra_counts", motion.turn_left_extra_counts, I, -4096, 4096,
	  "added to a left turn, counts (0)"),
    FIELD("advance_counts", motion.advance_counts, I, 1, 1000000,
	  "ADVANCE per wheel, counts (2048 = 50 mm)"),
    FIELD("poll_early_exit", poll.early_exit, B, 0, 1, "decide the poll once 2 scans agree"),
    FIELD("move_timeout_us", move_timeout_us, U, 1, 0x7FFFFFFF,
	  "a move slower than this is a fault, us"),
    FIELD("frame_timeout_us", frame_timeout_us, U, 1, 0x7FFFFFFF,
	  "no frame for this long while scanning is a fault, us"),
    FIELD("settle_frames", settle_frames, U, 0, 10, "frames skipped after a move"),
    FIELD("boot_dialogue", boot_dialogue, B, 0, 1, "learning-sequence offer at reset"),
    FIELD("nul_delimiter", nul_delimiter, B, 0, 1, "0 byte after each message (listing)"),
    FIELD("vision_row0", vision.row0, U, 0, 255, "first letterbox row (246)"),
    FIELD("vision_rows_log2", vision.rows_log2, U, 0, 8, "log2 of letterbox rows (3)"),
    FIELD("vision_filter_shift", vision.filter_shift, U, 0, 8, "low-pass shift (2)"),
    FIELD("vision_min_contrast_grey", vision.min_contrast_grey, U, 0, 255,
	  "least group contrast, grey levels (0 = off)"),
    FIELD("vision_left_col", vision.left_col, U, 0, 255, "from-left threshold column (85)"),
    FIELD("vision_right_col", vision.right_col, U, 0, 255, "from-right threshold column (170)"),
    FIELD("vision_centre_side", vision.centre_side, I, 0, 2,
	  "mid view also sets: 0 left, 1 right, 2 neither"),
    FIELD("vision_learn_last_col", vision.learn_last_col, U, 0, 255,
	  "calibration uses groups up to this column (239)"),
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
    FIELD("hctl_accel_q8_8", hctl.accel_q8_8, U, 0, 0x7FFF, "trapezoid acceleration, 8.8 (1)"),
    FIELD("hctl_max_vel_counts", hctl.max_vel_counts, U, 0, 0x7F,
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

/* --- names ------------------------------------------------------------------------------ */

const char *oa_app_state_name(enum oa_app_state state)
{
	switch (state) {
	case OA_APP_STATE_OFFER:
		return "offer";
	case OA_APP_STATE_POSITION:
		return "position";
	case OA_APP_STATE_LEARN:
		return "learn";
	case OA_APP_STATE_PRESS_C:
		return "press_c";
	case OA_APP_STATE_SCAN:
		return "scan";
	case OA_APP_STATE_POLL:
		return "poll";
	case OA_APP_STATE_MOVING:
		return "moving";
	case OA_APP_STATE_SETTLE:
		return "settle";
	case OA_APP_STATE_MOVE_POLL:
		return "move_poll";
	case OA_APP_STATE_HALTED:
		return "halted";
	case OA_APP_STATE_FAULT:
		return "fault";
	default:
		return "unknown";
	}
}

const char *oa_app_event_text(enum oa_app_event event)
{
	switch (event) {
	case OA_APP_EVENT_NONE:
		return "none";
	case OA_APP_EVENT_RUNNING:
		return "scan loop running, host has the drives";
	case OA_APP_EVENT_LEARNED:
		return "template learned";
	case OA_APP_EVENT_LEARN_FAILED:
		return "calibration rejected, defaults kept";
	case OA_APP_EVENT_OBSTACLE:
		return "obstacle detected, drives taken, vehicle stopped";
	case OA_APP_EVENT_POLL_REJECTED:
		return "poll rejected the detection, drives given back";
	case OA_APP_EVENT_AVOIDING:
		return "poll confirmed, avoidance started";
	case OA_APP_EVENT_DONE:
		return "back on the path, drives given back";
	case OA_APP_EVENT_FAILED_TURN:
		return "FAILED DURING TURN, stopped, drives kept";
	case OA_APP_EVENT_FAILED_ADVANCE:
		return "FAILED DURING ADVANCE, stopped, drives kept";
	case OA_APP_EVENT_FAULT_MOVE:
		return "fault: move not finished in time, stopped, drives kept";
	case OA_APP_EVENT_FAULT_FRAME:
		return "fault: no new frame in time, stopped, drives kept";
	case OA_APP_EVENT_FAULT_IO:
		return "fault: motor controller or frame store error, stopped, drives kept";
	case OA_APP_EVENT_RESUMED:
		return "operator continued, drives given back";
	default:
		return "unknown";
	}
}

/* --- accessors -------------------------------------------------------------------------- */

enum oa_app_state oa_app_get_state(const struct oa_app *app)
{
	return app->state;
}

const struct oa_vision_result *oa_app_last_scan(const struct oa_app *app)
{
	return &app->scan;
}

const struct oa_avoid *oa_app_avoid(const struct oa_app *app)
{
	return &app->avoid;
}

const struct oa_app_counts *oa_app_get_counts(const struct oa_app *app)
{
	return &app->counts;
}

const struct oa_vision_template *oa_app_template(const struct oa_app *app)
{
	return &app->vision.tmpl;
}

const struct oa_poll *oa_app_poll(const struct oa_app *app)
{
	return &app->poll;
}

enum oa_app_event oa_app_last_event(const struct oa_app *app, uint32_t *seq)
{
	if (seq != NULL) {
		*seq = app->event_seq;
	}
	return app->event;
}

int oa_app_last_fault(const struct oa_app *app)
{
	return app->fault_err;
}

bool oa_app_has_drives(const struct oa_app *app)
{
	return oa_hctl_has_drives(&app->hctl);
}

int oa_app_load_settings(struct oa_app *app, const uint8_t *buf, size_t len)
{
	struct oa_settings s;
	int rc;

	if (app == NULL || buf == NULL) {
		return -OA_EINVAL;
	}
	rc = oa_settings_unpack(buf, len, &s);
	if (rc != 0) {
		return rc;
	}
	return oa_vision_set_template(&app->vision, &s.tmpl) == 0 ? 0 : -OA_EBADMSG;
}

int oa_app_save_settings(const struct oa_app *app, uint8_t buf[OA_SETTINGS_SIZE])
{
	struct oa_settings s;

	if (app == NULL || buf == NULL) {
		return -OA_EINVAL;
	}
	s.tmpl = app->vision.tmpl;
	return oa_settings_pack(&s, buf);
}

/* --- helpers ---------------------------------------------------------------------------- */

static void emit(struct oa_app *app, enum oa_app_event ev)
{
	app->event = ev;
	app->event_seq++;
}

static bool elapsed(uint32_t now_us, uint32_t since_us, uint32_t limit_us)
{
	return (uint32_t)(now_us - since_us) >= limit_us;
}

static struct oa_avoid_scan scan_flags(const struct oa_vision_result *r)
{
	struct oa_avoid_scan s;

	s.detected = r->detected;
	s.left = r->left;
	s.centre = r->centre;
	s.right = r->right;
	return s;
}

static void report(struct oa_app *app)
{
	const struct oa_avoid *sm = &app->avoid;
	struct oa_term_report r;

	r.turnslog = sm->nav.heading_steps;
	r.howmanysofar = sm->howmanysofar;
	r.deviation_u = sm->nav.deviation_u;
	r.destheta_deg = sm->destheta_deg;
	r.errtheta_deg = sm->errtheta_deg;
	r.canpass = sm->canpass;
	r.passedyet = sm->passedyet;
	r.lor_right = sm->side == OA_SIDE_RIGHT;
	r.from_left = app->scan.left;
	r.from_centre = app->scan.centre;
	r.from_right = app->scan.right;
	oa_term_report(&app->term, &r);
}

static void enter(struct oa_app *app, enum oa_app_state state, uint32_t now_us)
{
	app->state = state;
	app->since_us = now_us;
}

/* A safe stop: both motors to zero velocity, the drives kept (taken if the host had them). */
static void fault(struct oa_app *app, enum oa_app_event ev, int err, uint32_t now_us)
{
	if (!oa_hctl_has_drives(&app->hctl)) {
		(void)oa_hctl_take_drives(&app->hctl);
	}
	(void)oa_hctl_stop(&app->hctl);
	app->fault_err = err;
	app->counts.faults++;
	emit(app, ev);
	oa_term_message(&app->term, OA_TERM_MSG_FAULT);
	oa_term_message(&app->term, OA_TERM_MSG_PRESS_C);
	enter(app, OA_APP_STATE_FAULT, now_us);
}

/* "System Now Using Defaults": the configuration's template, whatever was learned or loaded. */
static void use_defaults(struct oa_app *app)
{
	(void)oa_vision_set_template(&app->vision, &app->cfg->vision.tmpl);
}

static void offer(struct oa_app *app, uint32_t now_us)
{
	oa_term_message(&app->term, OA_TERM_MSG_OFFER);
	/* the listing's `mov sbuf,#0` after m1: one more 0 byte */
	if (app->cfg->nul_delimiter) {
		oa_term_putc(&app->term, 0u);
	}
	enter(app, OA_APP_STATE_OFFER, now_us);
}

/* Stop both motors in proportional velocity mode, hand the drives to the host, report @p ev
 * and scan; a controller error is a fault instead. */
static void hand_back(struct oa_app *app, enum oa_app_event ev, uint32_t now_us)
{
	int rc = oa_hctl_stop(&app->hctl);

	if (rc == 0) {
		rc = oa_hctl_give_back_drives(&app->hctl);
	}
	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return;
	}
	emit(app, ev);
	enter(app, OA_APP_STATE_SCAN, now_us);
}

/* The listing after 'C': take the drives, reset and configure the controllers, then hand
 * back as above. */
static void start_running(struct oa_app *app, uint32_t now_us)
{
	int rc = oa_hctl_take_drives(&app->hctl);

	if (rc == 0) {
		rc = oa_hctl_configure_both(&app->hctl);
	}
	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return;
	}
	hand_back(app, OA_APP_EVENT_RUNNING, now_us);
}

/* TURN and ADVANCE as appendix 3: positions reset, relative trapezoidal moves. Motor A is the
 * right wheel, B the left; a right turn drives the right wheel back and the left forward. */
static int start_move(struct oa_app *app, enum oa_avoid_cmd cmd)
{
	const struct oa_motion_cfg *m = &app->cfg->motion;
	int32_t c;

	switch (cmd) {
	case OA_AVOID_CMD_TURN_RIGHT:
		c = m->turn_counts + m->turn_right_extra_counts;
		return oa_hctl_move_trapezoid(&app->hctl, -c, c);
	case OA_AVOID_CMD_TURN_LEFT:
		c = m->turn_counts + m->turn_left_extra_counts;
		return oa_hctl_move_trapezoid(&app->hctl, c, -c);
	case OA_AVOID_CMD_ADVANCE:
		return oa_hctl_move_trapezoid(&app->hctl, m->advance_counts, m->advance_counts);
	default:
		return -OA_EINVAL;
	}
}

static void announce_phase(struct oa_app *app)
{
	enum oa_avoid_phase ph = app->avoid.phase;

	if (ph == app->shown_phase) {
		return;
	}
	if (ph == OA_AVOID_PHASE_TURN) {
		oa_term_message(&app->term, OA_TERM_MSG_TURNING);
	} else if (ph == OA_AVOID_PHASE_ADVANCE) {
		oa_term_message(&app->term, OA_TERM_MSG_PROCEEDING);
	}
	app->shown_phase = ph;
}

/* One decision of the avoidance with the scan after the last move (or the poll's). */
static void decide(struct oa_app *app, const struct oa_avoid_scan *scan, uint32_t now_us)
{
	struct oa_avoid_in in;
	struct oa_avoid_out out;
	int rc;

	in.scan = *scan;
	in.move_done = true;
	if (oa_avoid_step(&app->avoid, &in, &out) != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		return;
	}
	announce_phase(app);
	switch (out.cmd) {
	case OA_AVOID_CMD_TURN_LEFT:
	case OA_AVOID_CMD_TURN_RIGHT:
	case OA_AVOID_CMD_ADVANCE:
		rc = start_move(app, out.cmd);
		if (rc != 0) {
			fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
			return;
		}
		app->move = out.cmd;
		enter(app, OA_APP_STATE_MOVING, now_us);
		return;
	case OA_AVOID_CMD_DONE:
		report(app);
		oa_term_message(&app->term, OA_TERM_MSG_HANDED_BACK);
		hand_back(app, OA_APP_EVENT_DONE, now_us);
		return;
	case OA_AVOID_CMD_FAILED: {
		bool turn = oa_avoid_fail_is_turn(out.fail);
		rc = oa_hctl_stop(&app->hctl);
		oa_term_message(&app->term,
				turn ? OA_TERM_MSG_TURN_FAIL : OA_TERM_MSG_ADVANCE_FAIL);
		report(app);
		oa_term_message(&app->term, OA_TERM_MSG_PRESS_C);
		emit(app, turn ? OA_APP_EVENT_FAILED_TURN : OA_APP_EVENT_FAILED_ADVANCE);
		enter(app, OA_APP_STATE_HALTED, now_us);
		if (rc != 0) {
			fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		}
		return;
	}
	case OA_AVOID_CMD_STOP:
	case OA_AVOID_CMD_WAIT:
	default:
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		return;
	}
}

/* --- keys ------------------------------------------------------------------------------- */

static void on_key(struct oa_app *app, uint8_t c, uint32_t now_us)
{
	switch (app->state) {
	case OA_APP_STATE_OFFER:
		oa_term_putc(&app->term, c); /* echo */
		if (c == (uint8_t)'Q') {
			use_defaults(app);
			oa_term_message(&app->term, OA_TERM_MSG_ABORTED);
			oa_term_message(&app->term, OA_TERM_MSG_PRESS_C);
			enter(app, OA_APP_STATE_PRESS_C, now_us);
		} else {
			oa_term_message(&app->term, OA_TERM_MSG_POSITION);
			enter(app, OA_APP_STATE_POSITION, now_us);
		}
		return;
	case OA_APP_STATE_POSITION:
		oa_term_putc(&app->term, c);
		if (c == (uint8_t)'C') {
			oa_vision_learn_begin(&app->learn);
			enter(app, OA_APP_STATE_LEARN, now_us);
		} else {
			use_defaults(app);
			oa_term_message(&app->term, OA_TERM_MSG_ABORTED);
			oa_term_message(&app->term, OA_TERM_MSG_PRESS_C);
			enter(app, OA_APP_STATE_PRESS_C, now_us);
		}
		return;
	case OA_APP_STATE_PRESS_C:
		if (c == (uint8_t)'C') {
			start_running(app, now_us);
		} else {
			offer(app, now_us);
		}
		return;
	case OA_APP_STATE_HALTED:
	case OA_APP_STATE_FAULT:
		if (c == (uint8_t)'C') {
			app->fault_err = 0;
			hand_back(app, OA_APP_EVENT_RESUMED, now_us);
		} else {
			/* re-initialise: the host keeps no drives until 'C' again */
			offer(app, now_us);
		}
		return;
	case OA_APP_STATE_SCAN:
		if (c == (uint8_t)'R') {
			report(app);
		}
		return;
	case OA_APP_STATE_LEARN:
	case OA_APP_STATE_POLL:
	case OA_APP_STATE_MOVING:
	case OA_APP_STATE_SETTLE:
	case OA_APP_STATE_MOVE_POLL:
		return; /* ignored: garbage on the line does nothing */
	default:
		/* a state outside the enum (corrupt RAM): a safe stop, recorded */
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		return;
	}
}

/* --- states that scan ------------------------------------------------------------------- */

/* Scan a frame if one is ready: 1 scanned, 0 none yet, or a fault raised (-1). */
static int try_scan(struct oa_app *app, uint32_t now_us)
{
	int rc = oa_framestore_scan(&app->vision, &app->board.fs, &app->scan);

	if (rc == -OA_EAGAIN) {
		if (elapsed(now_us, app->since_us, app->cfg->frame_timeout_us)) {
			fault(app, OA_APP_EVENT_FAULT_FRAME, -OA_ETIMEDOUT, now_us);
			return -1;
		}
		return 0;
	}
	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return -1;
	}
	app->counts.scans++;
	app->since_us = now_us; /* the frame watchdog restarts with every frame */
	return 1;
}

static void step_learn(struct oa_app *app, uint32_t now_us)
{
	struct oa_vision_template tmpl;
	uint8_t px[6];

	if (try_scan(app, now_us) != 1) {
		return;
	}
	(void)oa_vision_learn_add(&app->learn, &app->cfg->vision, &app->scan);
	if (app->learn.frames < OA_VISION_LEARN_FRAMES) {
		return;
	}
	if (oa_vision_learn_finish(&app->learn, &tmpl) == 0 &&
	    oa_vision_set_template(&app->vision, &tmpl) == 0) {
		px[0] = tmpl.t1_min_px;
		px[1] = tmpl.t1_max_px;
		px[2] = tmpl.t2_min_px;
		px[3] = tmpl.t2_max_px;
		px[4] = tmpl.t3_min_px;
		px[5] = tmpl.t3_max_px;
		oa_term_learned(&app->term, px);
		emit(app, OA_APP_EVENT_LEARNED);
	} else {
		use_defaults(app);
		oa_term_message(&app->term, OA_TERM_MSG_LEARN_FAILED);
		emit(app, OA_APP_EVENT_LEARN_FAILED);
	}
	oa_term_message(&app->term, OA_TERM_MSG_PRESS_C);
	enter(app, OA_APP_STATE_PRESS_C, now_us);
}

static uint8_t obstacle_code(const struct oa_vision_result *r)
{
	return (uint8_t)((r->left ? 1u : 0u) | (r->centre ? 2u : 0u) | (r->right ? 4u : 0u));
}

static void step_scan(struct oa_app *app, uint32_t now_us)
{
	struct oa_avoid_scan s;
	int rc;

	if (try_scan(app, now_us) != 1 || !app->scan.detected) {
		return;
	}
	/* first positive scan: take the drives, stop both motors, confirm */
	rc = oa_hctl_take_drives(&app->hctl);
	if (rc == 0) {
		rc = oa_hctl_stop(&app->hctl);
	}
	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return;
	}
	app->counts.detections++;
	oa_term_message(&app->term, OA_TERM_MSG_OBST_CODE);
	oa_term_hex(&app->term, obstacle_code(&app->scan));
	emit(app, OA_APP_EVENT_OBSTACLE);
	s = scan_flags(&app->scan);
	oa_poll_begin(&app->poll);
	(void)oa_poll_add(&app->poll, &app->cfg->poll, &s);
	enter(app, OA_APP_STATE_POLL, now_us);
}

static void step_poll(struct oa_app *app, uint32_t now_us, bool after_move)
{
	static const struct oa_avoid_scan clear = {false, false, false, false};
	struct oa_avoid_scan s;
	enum oa_poll_result r;

	if (try_scan(app, now_us) != 1) {
		return;
	}
	s = scan_flags(&app->scan);
	r = oa_poll_add(&app->poll, &app->cfg->poll, &s);
	if (r == OA_POLL_PENDING) {
		return;
	}
	if (after_move) {
		decide(app, r == OA_POLL_POSITIVE ? oa_poll_scan(&app->poll) : &clear, now_us);
		return;
	}
	if (r == OA_POLL_NEGATIVE) {
		app->counts.polls_rejected++;
		hand_back(app, OA_APP_EVENT_POLL_REJECTED, now_us);
		return;
	}
	app->counts.avoidances++;
	oa_term_message(&app->term, OA_TERM_MSG_HELLO);
	emit(app, OA_APP_EVENT_AVOIDING);
	oa_avoid_start(&app->avoid);
	app->shown_phase = OA_AVOID_PHASE_IDLE;
	decide(app, oa_poll_scan(&app->poll), now_us);
}

static void step_moving(struct oa_app *app, uint32_t now_us)
{
	bool finished = false;
	int rc = oa_hctl_move_finished(&app->hctl, &finished);

	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return;
	}
	if (!finished) {
		if (elapsed(now_us, app->since_us, app->cfg->move_timeout_us)) {
			fault(app, OA_APP_EVENT_FAULT_MOVE, -OA_ETIMEDOUT, now_us);
		}
		return;
	}
	if (app->move == OA_AVOID_CMD_ADVANCE) {
		app->counts.advances++;
	} else {
		app->counts.turns++;
	}
	app->settle_left = app->cfg->settle_frames;
	enter(app, app->settle_left > 0u ? OA_APP_STATE_SETTLE : OA_APP_STATE_MOVE_POLL, now_us);
	oa_poll_begin(&app->poll);
}

static void step_settle(struct oa_app *app, uint32_t now_us)
{
	if (try_scan(app, now_us) != 1) {
		return;
	}
	if (--app->settle_left == 0u) {
		enter(app, OA_APP_STATE_MOVE_POLL, now_us);
	}
}

/* --- entry points ----------------------------------------------------------------------- */

int oa_app_init(struct oa_app *app, const struct oa_app_cfg *cfg, const struct oa_app_board *board)
{
	if (app == NULL || board == NULL || oa_app_cfg_check(cfg) != 0) {
		return -OA_EINVAL;
	}
	memset(app, 0, sizeof(*app));
	app->cfg = cfg;
	app->board = *board;
	app->scan.leftmost_col = 255u;
	if (oa_vision_init(&app->vision, &cfg->vision) != 0 ||
	    oa_hctl_init(&app->hctl, &board->pia, &cfg->hctl) != 0 ||
	    oa_avoid_init(&app->avoid, &cfg->avoid) != 0) {
		return -OA_EINVAL;
	}
	oa_term_init(&app->term, &board->serial, cfg->nul_delimiter);
	oa_poll_begin(&app->poll);
	app->shown_phase = OA_AVOID_PHASE_IDLE;
	app->event = OA_APP_EVENT_NONE;
	if (cfg->boot_dialogue) {
		offer(app, 0u);
	} else {
		oa_term_message(&app->term, OA_TERM_MSG_RUNNING);
		app->state = OA_APP_STATE_PRESS_C; /* started on the first step */
	}
	return 0;
}

int oa_app_step(struct oa_app *app, uint32_t now_us)
{
	int i, c;

	if (app == NULL) {
		return -OA_EINVAL;
	}
	if (!app->started) {
		/* the clock starts now: every wait begun at init counts from here */
		app->started = true;
		app->since_us = now_us;
		if (!app->cfg->boot_dialogue) {
			start_running(app, now_us);
		}
	}
	for (i = 0; i < MAX_KEYS_PER_STEP; i++) {
		c = oa_term_getc(&app->term);
		if (c < 0) {
			break;
		}
		on_key(app, (uint8_t)c, now_us);
	}
	switch (app->state) {
	case OA_APP_STATE_OFFER:
	case OA_APP_STATE_POSITION:
	case OA_APP_STATE_PRESS_C:
	case OA_APP_STATE_HALTED:
	case OA_APP_STATE_FAULT:
		break; /* waiting for a key */
	case OA_APP_STATE_LEARN:
		step_learn(app, now_us);
		break;
	case OA_APP_STATE_SCAN:
		step_scan(app, now_us);
		break;
	case OA_APP_STATE_POLL:
		step_poll(app, now_us, false);
		break;
	case OA_APP_STATE_MOVING:
		step_moving(app, now_us);
		break;
	case OA_APP_STATE_SETTLE:
		step_settle(app, now_us);
		break;
	case OA_APP_STATE_MOVE_POLL:
		step_poll(app, now_us, true);
		break;
	default:
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		break;
	}
	(void)oa_term_flush(&app->term);
	return 0;
}
