/*
 * The supervisor (listing: `initial`, `learnseq`, `aroundag`, the scan loop `oa#1`,
 * `triplescan`, `obstav` with its entry and exit code), as one non-blocking state machine.
 * See oa/app.h for the sequence. The moves `turnleft`, `turnright`, `straightmove` are
 * motion.c; the configuration and its by-name registry are app_cfg.c.
 */
#include "oa/app.h"

#include <string.h>

#include "oa/err.h"

#define MAX_KEYS_PER_STEP 16

/* The operator's clear sequence in FAULT / HALTED (oa_app::clear_stage). */
enum clear_stage {
	CLEAR_IDLE = 0, /* latched, nothing typed */
	CLEAR_R,	/* a lone 'R': the prompt follows once the line stays quiet */
	CLEAR_ASKED,	/* the prompt is shown, waiting for a lone 'Y' */
	CLEAR_Y,	/* a lone 'Y': cleared once the line stays quiet */
};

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
	case OA_APP_STATE_APPROACH:
		return "approach";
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
		return "operator cleared the latch, drives given back";
	case OA_APP_EVENT_FAULT_STOP:
		return "fault: drives not read back stopped, drives kept";
	case OA_APP_EVENT_FAULT_RESET:
		return "fault: reset during an avoidance, stopped, drives kept";
	case OA_APP_EVENT_NV_DEFAULTS:
		return "warning: settings page corrupt or of another version, defaults";
	case OA_APP_EVENT_FAULT_BUMPER:
		return "fault: bumper contact, stopped, drives kept";
	case OA_APP_EVENT_FAULT_WATCHDOG:
		return "fault: step loop stalled, stopped, drives kept";
	case OA_APP_EVENT_FAULT_FROZEN:
		return "fault: camera picture frozen, stopped, drives kept";
	case OA_APP_EVENT_FAULT_IMPLAUSIBLE:
		return "fault: implausible frames (dark, saturated or noise), stopped, drives kept";
	case OA_APP_EVENT_FAULT_STALL:
		return "fault: encoder still during a move, stopped, drives kept";
	case OA_APP_EVENT_FAULT_JUMP:
		return "fault: encoder jump, stopped, drives kept";
	case OA_APP_EVENT_FAULT_READBACK:
		return "fault: motor controller read back wrong, stopped, drives kept";
	case OA_APP_EVENT_FAILED_WIRE:
		return "FAILED: wire not found by the search, stopped, drives kept";
	case OA_APP_EVENT_FAULT_SLOW:
		return "fault: camera frames too slow, stopped, drives kept";
	default:
		return "unknown";
	}
}

const char *oa_app_cause_name(enum oa_app_event cause)
{
	switch (cause) {
	case OA_APP_EVENT_FAILED_TURN:
		return "FAILED DURING TURN";
	case OA_APP_EVENT_FAILED_ADVANCE:
		return "FAILED DURING ADVANCE";
	case OA_APP_EVENT_FAULT_MOVE:
		return "fault: move timeout";
	case OA_APP_EVENT_FAULT_FRAME:
		return "fault: no frame";
	case OA_APP_EVENT_FAULT_IO:
		return "fault: bus or driver error";
	case OA_APP_EVENT_FAULT_STOP:
		return "fault: stop not verified";
	case OA_APP_EVENT_FAULT_RESET:
		return "fault: reset during avoidance";
	case OA_APP_EVENT_FAULT_BUMPER:
		return "fault: bumper";
	case OA_APP_EVENT_FAULT_WATCHDOG:
		return "fault: step watchdog";
	case OA_APP_EVENT_FAULT_FROZEN:
		return "fault: frozen frame";
	case OA_APP_EVENT_FAULT_IMPLAUSIBLE:
		return "fault: implausible frame";
	case OA_APP_EVENT_FAULT_STALL:
		return "fault: encoder stall";
	case OA_APP_EVENT_FAULT_JUMP:
		return "fault: encoder jump";
	case OA_APP_EVENT_FAULT_READBACK:
		return "fault: HCTL read-back";
	case OA_APP_EVENT_FAILED_WIRE:
		return "FAILED: wire not found";
	case OA_APP_EVENT_FAULT_SLOW:
		return "fault: slow frames";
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

enum oa_app_event oa_app_latch_cause(const struct oa_app *app)
{
	return app->latch_cause;
}

const struct oa_detect *oa_app_detect(const struct oa_app *app)
{
	return &app->det;
}

bool oa_app_stop_verified(const struct oa_app *app)
{
	return app->stop_verified;
}

const struct oa_approach *oa_app_approach(const struct oa_app *app)
{
	return &app->approach;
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

/* Write the page: the template in force and whether an avoidance is in progress. A write
 * error is not a fault (it must not stop a vehicle that is fine); the flag in RAM follows. */
static void nv_save(struct oa_app *app, bool avoiding)
{
	struct oa_nv nv;
	uint8_t page[OA_NVPAGE_SIZE];

	app->nv_avoiding = avoiding;
	if (app->nv.ops == NULL) {
		return;
	}
	nv.tmpl = app->vision.tmpl;
	nv.avoiding = avoiding;
	if (oa_nv_pack(&nv, page) == 0) {
		(void)app->nv.ops->write(app->nv.ctx, page, (uint16_t)OA_NVPAGE_SIZE);
	}
}

enum oa_nv_status oa_app_use_nvpage(struct oa_app *app, const struct oa_nvpage *nv)
{
	uint8_t page[OA_NVPAGE_SIZE];
	struct oa_nv got;
	enum oa_nv_status st;

	if (app == NULL || nv == NULL || nv->ops == NULL) {
		return OA_NV_CORRUPT;
	}
	app->nv = *nv;
	st = nv->ops->read(nv->ctx, page, (uint16_t)OA_NVPAGE_SIZE) == 0 ? oa_nv_unpack(page, &got)
									 : OA_NV_CORRUPT;
	if (st == OA_NV_OK) {
		if (oa_vision_set_template(&app->vision, &got.tmpl) != 0) {
			st = OA_NV_CORRUPT;
		} else if (got.avoiding) {
			app->nv_avoiding = true;
			app->reset_latch = true;
			(void)oa_hctl_take_drives(
			    &app->hctl); /* at once: not the host's to drive */
		}
	}
	if (st == OA_NV_CORRUPT || st == OA_NV_OTHER_VERSION) {
		emit(app, OA_APP_EVENT_NV_DEFAULTS);
		oa_term_message(&app->term, OA_TERM_MSG_NV_DEFAULTS);
	}
	return st;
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
	s.leftmost_col = r->leftmost_col;
	s.rightmost_col = r->rightmost_col;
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
	oa_term_send_report(&app->term, &r);
}

/* The drive-power relay: true closes it (the drives powered), false opens it. */
static void drive_power(struct oa_app *app, bool on)
{
	if (app->relay.ops != NULL) {
		(void)app->relay.ops->write(app->relay.ctx, on);
	}
}

static void enter(struct oa_app *app, enum oa_app_state state, uint32_t now_us)
{
	app->state = state;
	app->since_us = now_us;
}

/* Both motors to proportional velocity 0, each whatever the other's bus did: the first
 * error, or 0. */
static int stop_both(struct oa_app *app)
{
	int ra = oa_hctl_start_prop_velocity(&app->hctl, OA_HCTL_MOTOR_A, 0);
	int rb = oa_hctl_start_prop_velocity(&app->hctl, OA_HCTL_MOTOR_B, 0);

	return ra != 0 ? ra : rb;
}

/* Latch @p state for @p cause: the stop just commanded (its result @p stop_rc) is read back
 * from the next step on; the clear sequence starts from nothing. */
static void latch(struct oa_app *app, enum oa_app_state state, enum oa_app_event cause, int stop_rc,
		  uint32_t now_us)
{
	app->latch_cause = cause;
	app->stop_err = stop_rc;
	app->stop_us = now_us;
	app->stop_verified = false;
	app->stop_reported = false;
	app->clear_stage = (uint8_t)CLEAR_IDLE;
	oa_term_message(&app->term, OA_TERM_MSG_LATCHED);
	enter(app, state, now_us);
}

/* A safe stop: both motors to zero velocity, the drives kept (taken if the host had them),
 * latched until the operator's clear sequence. */
static void fault(struct oa_app *app, enum oa_app_event ev, int err, uint32_t now_us)
{
	int rc;

	if (!oa_hctl_has_drives(&app->hctl)) {
		(void)oa_hctl_take_drives(&app->hctl);
	}
	rc = stop_both(app);
	app->fault_err = err;
	app->counts.faults++;
	emit(app, ev);
	oa_term_message(&app->term, OA_TERM_MSG_FAULT);
	oa_term_puts(&app->term, oa_app_cause_name(ev)); /* the named cause */
	latch(app, OA_APP_STATE_FAULT, ev, rc, now_us);
}

/* A driver error as a fault: a register read back other than written is named so. */
static void io_fault(struct oa_app *app, int rc, uint32_t now_us)
{
	fault(app, rc == -OA_EBADMSG ? OA_APP_EVENT_FAULT_READBACK : OA_APP_EVENT_FAULT_IO, rc,
	      now_us);
}

/* The stop just written read back on both chips (when verifying): 0 or an error. */
static int verify_stop(struct oa_app *app)
{
	int rc = 0;

	if (app->cfg->detect.hctl_verify) {
		rc = oa_detect_hctl_stopped(&app->hctl, OA_HCTL_MOTOR_A);
		if (rc == 0) {
			rc = oa_detect_hctl_stopped(&app->hctl, OA_HCTL_MOTOR_B);
		}
	}
	return rc;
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
		rc = verify_stop(app);
	}
	if (rc == 0) {
		rc = oa_hctl_give_back_drives(&app->hctl);
	}
	if (rc != 0) {
		io_fault(app, rc, now_us);
		return;
	}
	/* the drives' power with the drives: the relay is open only in a latch, whose one way
	 * out is the clear sequence's hand-back; the first hand-back (RUNNING) closes it */
	drive_power(app, true);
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
	if (rc == 0 && app->cfg->detect.hctl_verify) {
		rc = oa_detect_hctl_config(&app->hctl);
	}
	if (rc != 0) {
		io_fault(app, rc, now_us);
		return;
	}
	hand_back(app, OA_APP_EVENT_RUNNING, now_us);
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

/* SAFE, after a move finished: dead-reckon from the actual positions the driver read when it
 * saw the move finished (counts since the move began; no further bus cycle, so the bus
 * traffic is the same as without odometry). */
static void odometry_after_move(struct oa_app *app)
{
	if (app->cfg->avoid.mode == OA_AVOID_MODE_SAFE) {
		(void)oa_odom_update(&app->pose, &app->cfg->odom,
				     app->hctl.actual_counts[OA_HCTL_MOTOR_A],
				     app->hctl.actual_counts[OA_HCTL_MOTOR_B]);
	}
}

/* Back on the path: the report, the drives to the host, the page's flag cleared. */
static void finish_avoidance(struct oa_app *app, uint32_t now_us)
{
	report(app);
	oa_term_message(&app->term, OA_TERM_MSG_HANDED_BACK);
	hand_back(app, OA_APP_EVENT_DONE, now_us);
	if (app->state == OA_APP_STATE_SCAN) {
		nv_save(app, false);
	}
}

/* SAFE with the final approach on and a guidance sensor on the board. */
static bool use_approach(const struct oa_app *app)
{
	return app->cfg->avoid.mode == OA_AVOID_MODE_SAFE && app->cfg->final_approach &&
	       app->guidance.ops != NULL && app->guidance.ops->read != NULL;
}

/* u (50 mm / 256) to um. */
static int32_t u_to_um(uint16_t u)
{
	return (int32_t)(((uint32_t)u * 50000u + 128u) / 256u);
}

static void start_approach(struct oa_app *app, uint32_t now_us)
{
	const struct oa_avoid_cfg *av = &app->cfg->avoid;

	oa_approach_start(&app->approach, &app->cfg->approach, &app->cfg->odom,
			  u_to_um(oa_avoid_side_limit_u(av, OA_SIDE_LEFT)),
			  -u_to_um(oa_avoid_side_limit_u(av, OA_SIDE_RIGHT)), now_us);
	app->approach_moving = false;
	app->approach_settling = false;
	enter(app, OA_APP_STATE_APPROACH, now_us);
}

/* APPROACH, every step: the move's completion (and its odometry), a guidance reading, one
 * step of the approach machine, and what it says: a move, the hand-back, or a halt. */
static void step_approach(struct oa_app *app, uint32_t now_us)
{
	struct oa_approach_in in;
	struct oa_approach_out out;
	int rc;

	in.move_done = false;
	if (app->approach_moving && !app->approach_settling) {
		bool finished = false;

		rc = oa_hctl_move_finished(&app->hctl, &finished);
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
		/* "finished" is within tolerance_counts of the target: the wheels settle for
		 * settle_us before their positions are read back for the odometry (a small move
		 * may be reported finished before it has begun) */
		app->approach_settling = true;
		app->since_us = now_us;
		return;
	}
	if (app->approach_moving) {
		int32_t right = 0;
		int32_t left = 0;

		if (!elapsed(now_us, app->since_us, app->cfg->approach.settle_us)) {
			return;
		}
		rc = oa_hctl_read_actual_position(&app->hctl, OA_HCTL_MOTOR_A, &right);
		if (rc == 0) {
			rc = oa_hctl_read_actual_position(&app->hctl, OA_HCTL_MOTOR_B, &left);
		}
		if (rc != 0) {
			fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
			return;
		}
		(void)oa_odom_update(&app->pose, &app->cfg->odom, right, left);
		app->approach_moving = false;
		app->approach_settling = false;
		in.move_done = true;
	}
	in.now_us = now_us;
	in.pose = app->pose;
	in.reading.detected = false;
	in.reading.offset_mm = 0;
	if (app->guidance.ops->read(app->guidance.ctx, &in.reading.detected,
				    &in.reading.offset_mm) != 0) {
		in.reading.detected = false; /* unreadable: not detected */
	}
	(void)oa_approach_step(&app->approach, &in, &out);
	switch (out.cmd) {
	case OA_APPROACH_CMD_WAIT:
		return;
	case OA_APPROACH_CMD_MOVE:
		rc = oa_hctl_move_trapezoid(&app->hctl, out.right_counts, out.left_counts);
		if (rc != 0) {
			fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
			return;
		}
		app->approach_moving = true;
		app->since_us = now_us;
		return;
	case OA_APPROACH_CMD_DONE:
		finish_avoidance(app, now_us);
		return;
	case OA_APPROACH_CMD_FAILED:
	default:
		rc = stop_both(app);
		oa_term_puts(&app->term, "\r\nFAILED: WIRE NOT FOUND");
		report(app);
		emit(app, OA_APP_EVENT_FAILED_WIRE);
		latch(app, OA_APP_STATE_HALTED, OA_APP_EVENT_FAILED_WIRE, rc, now_us);
		if (rc != 0) {
			fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		}
		return;
	}
}

/* RECOVER, before a decision: the wire in the pick-up's range, where the pick-up puts the axle
 * recover_wire_fix_mm or more from dead reckoning's deviation, puts that deviation (and the
 * pose's y) there. Dead reckoning is 0.1 m or more off after a long detour (a wheel-diameter
 * mismatch, slip); trusting it, RECOVER carries the vehicle across the wire towards what lies
 * on the far side. */
static void wire_fix(struct oa_app *app)
{
	bool detected = false;
	int16_t offset_mm = 0;
	int32_t y_um;
	int32_t diff_um;

	if (app->avoid.phase != OA_AVOID_PHASE_RECOVER ||
	    app->guidance.ops->read(app->guidance.ctx, &detected, &offset_mm) != 0 || !detected ||
	    offset_mm > OA_APPROACH_OFFSET_MM_MAX || offset_mm < -OA_APPROACH_OFFSET_MM_MAX) {
		return;
	}
	y_um = oa_approach_axle_offset_um(&app->cfg->approach, (int32_t)offset_mm * 1000,
					  app->pose.heading_bam);
	/* u to um: 50 mm / 256 = 195.3125 um */
	diff_um = y_um - (int32_t)app->avoid.nav.deviation_u * 50000 / 256;
	if (diff_um < 0) {
		diff_um = -diff_um;
	}
	if (diff_um < (int32_t)app->cfg->recover_wire_fix_mm * 1000) {
		return;
	}
	app->pose.y_um = y_um;
	oa_avoid_fix_deviation(&app->avoid, oa_odom_y_u(&app->pose));
}

/* One decision of the avoidance with the scan after the last move (or the poll's). */
static void decide(struct oa_app *app, const struct oa_avoid_scan *scan, uint32_t now_us)
{
	struct oa_avoid_in in;
	struct oa_avoid_out out;
	int rc;

	in.scan = *scan;
	in.move_done = true;
	if (app->cfg->recover_wire_fix_mm != 0u && use_approach(app)) {
		wire_fix(app);
	}
	if (app->cfg->avoid.mode == OA_AVOID_MODE_SAFE && app->cfg->odometry) {
		oa_avoid_set_pose(&app->avoid, &app->pose);
	}
	if (oa_avoid_step(&app->avoid, &in, &out) != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		return;
	}
	announce_phase(app);
	switch (out.cmd) {
	case OA_AVOID_CMD_TURN_LEFT:
	case OA_AVOID_CMD_TURN_RIGHT:
	case OA_AVOID_CMD_ADVANCE:
		rc = oa_motion_start(&app->hctl, &app->cfg->motion, out.cmd);
		if (rc == 0 && app->cfg->detect.hctl_verify) {
			rc = oa_detect_hctl_move(&app->hctl);
		}
		if (rc != 0) {
			io_fault(app, rc, now_us);
			return;
		}
		oa_detect_move_begin(&app->det, now_us, out.cmd != OA_AVOID_CMD_ADVANCE);
		app->move = out.cmd;
		enter(app, OA_APP_STATE_MOVING, now_us);
		return;
	case OA_AVOID_CMD_DONE:
		if (use_approach(app)) {
			start_approach(app, now_us);
			return;
		}
		finish_avoidance(app, now_us);
		return;
	case OA_AVOID_CMD_FAILED: {
		bool turn = oa_avoid_fail_is_turn(out.fail);
		enum oa_app_event ev =
		    turn ? OA_APP_EVENT_FAILED_TURN : OA_APP_EVENT_FAILED_ADVANCE;
		rc = stop_both(app);
		oa_term_message(&app->term,
				turn ? OA_TERM_MSG_TURN_FAIL : OA_TERM_MSG_ADVANCE_FAIL);
		report(app);
		emit(app, ev);
		latch(app, OA_APP_STATE_HALTED, ev, rc, now_us);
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

/* --- the latch ---------------------------------------------------------------------------- */

static void not_cleared(struct oa_app *app)
{
	oa_term_message(&app->term, OA_TERM_MSG_NOT_CLEARED);
	app->clear_stage = (uint8_t)CLEAR_IDLE;
}

/* A byte while latched. Only a lone 'R' (quiet line before it) starts the sequence, only a
 * lone 'Y' answers the prompt; any other byte after the 'R' cancels. Nothing else happens:
 * no byte re-initialises, none reaches the drives. */
static void latched_key(struct oa_app *app, uint8_t c)
{
	switch ((enum clear_stage)app->clear_stage) {
	case CLEAR_IDLE:
		if (c == (uint8_t)'R' && app->rx_quiet) {
			app->clear_stage = (uint8_t)CLEAR_R;
		}
		return;
	case CLEAR_R:
		app->clear_stage = (uint8_t)CLEAR_IDLE; /* not a lone key: noise */
		return;
	case CLEAR_ASKED:
		if (c == (uint8_t)'Y' && app->rx_quiet) {
			app->clear_stage = (uint8_t)CLEAR_Y;
		} else {
			not_cleared(app);
		}
		return;
	case CLEAR_Y:
	default:
		not_cleared(app);
		return;
	}
}

/* The stop's write read back from one chip: command velocity R23H/R24H = 0, F0 clear. */
static bool command_reads_zero(struct oa_app *app, enum oa_hctl_motor m)
{
	return oa_detect_hctl_stopped(&app->hctl, m) == 0;
}

/* Read the stop back: the command velocity written to both chips, then both actual
 * velocities. 0: the commands read 0 and both velocities are within the bound; 1: the
 * commands read 0, a wheel still turns (slowing down); -1: a chip did not take the stop (its
 * command reads otherwise, or a read failed). */
static int drives_read_stopped(struct oa_app *app)
{
	int16_t va = 0, vb = 0;
	int lim = (int)app->cfg->detect.stop_vel_counts;

	if (!command_reads_zero(app, OA_HCTL_MOTOR_A) ||
	    !command_reads_zero(app, OA_HCTL_MOTOR_B)) {
		return -1;
	}
	if (oa_hctl_read_actual_velocity(&app->hctl, OA_HCTL_MOTOR_A, &va) != 0 ||
	    oa_hctl_read_actual_velocity(&app->hctl, OA_HCTL_MOTOR_B, &vb) != 0) {
		return -1;
	}
	return va >= -lim && va <= lim && vb >= -lim && vb <= lim ? 0 : 1;
}

/* A verified stop leaves both chips in Init/Idle with a motor command of 0 (0 V): the closed
 * loop no longer holds the wheels at zero velocity, so an encoder that fails later (noisy
 * counts) cannot drive a wheel again. The worm drives cannot be back-driven, so the stopped
 * vehicle stays where it is. The host re-initialises both chips when it gets the drives. */
static int idle_both(struct oa_app *app)
{
	int rc = oa_hctl_init_idle(&app->hctl, OA_HCTL_MOTOR_A);

	if (rc == 0) {
		rc = oa_hctl_init_idle(&app->hctl, OA_HCTL_MOTOR_B);
	}
	if (rc == 0) {
		rc = oa_hctl_set_motor_command(&app->hctl, OA_HCTL_MOTOR_A, 0);
	}
	if (rc == 0) {
		rc = oa_hctl_set_motor_command(&app->hctl, OA_HCTL_MOTOR_B, 0);
	}
	return rc;
}

/* FAULT / HALTED, every step: keep the drives, read the stop back until both drives are
 * still (a stop not read back within OA_APP_STOP_VERIFY_US is a fault of its own, and the
 * stop is commanded again every step until it reads back), open the drive-power relay once
 * the drives are still, at once when a chip does not take the stop, or at that fault, and
 * run the clear sequence's timers. */
static void step_latched(struct oa_app *app, uint32_t now_us)
{
	if (!oa_hctl_has_drives(&app->hctl)) {
		(void)oa_hctl_take_drives(&app->hctl);
	}
	if (!app->stop_verified) {
		int st = app->stop_err == 0 ? drives_read_stopped(app) : -1;

		if (st == 0) {
			app->stop_err = idle_both(app);
			app->stop_verified = app->stop_err == 0;
		} else {
			app->stop_err = stop_both(app);
			if (!app->stop_reported &&
			    elapsed(now_us, app->stop_us, app->cfg->detect.stop_verify_us)) {
				app->stop_reported = true;
				app->counts.faults++;
				app->latch_cause = OA_APP_EVENT_FAULT_STOP;
				if (app->stop_err != 0) {
					app->fault_err = app->stop_err;
				}
				emit(app, OA_APP_EVENT_FAULT_STOP);
				oa_term_message(&app->term, OA_TERM_MSG_STOP_FAILED);
				app->state = OA_APP_STATE_FAULT;
			}
		}
		if (st != 1 || app->stop_reported) {
			drive_power(app, false); /* still, or a wheel only the power can stop */
		}
	}
	switch ((enum clear_stage)app->clear_stage) {
	case CLEAR_R:
		if (elapsed(now_us, app->last_rx_us, OA_APP_CLEAR_QUIET_US)) {
			oa_term_puts(&app->term, oa_term_text(OA_TERM_MSG_CLEAR_ASK));
			oa_term_puts(&app->term, oa_app_cause_name(app->latch_cause));
			oa_term_message(&app->term, OA_TERM_MSG_CLEAR_YN);
			app->clear_stage = (uint8_t)CLEAR_ASKED;
			app->clear_us = now_us;
		}
		return;
	case CLEAR_ASKED:
		if (elapsed(now_us, app->clear_us, OA_APP_CLEAR_PROMPT_US)) {
			not_cleared(app);
		}
		return;
	case CLEAR_Y:
		if (!elapsed(now_us, app->last_rx_us, OA_APP_CLEAR_QUIET_US)) {
			return;
		}
		if (!app->stop_verified || app->bumper_active) {
			oa_term_message(&app->term, app->bumper_active ? OA_TERM_MSG_BUMPER
								       : OA_TERM_MSG_STOP_FAILED);
			not_cleared(app);
			return;
		}
		app->fault_err = 0;
		app->latch_cause = OA_APP_EVENT_NONE;
		app->clear_stage = (uint8_t)CLEAR_IDLE;
		if (app->nv_avoiding) {
			nv_save(app, false); /* the operator has taken charge of the vehicle */
		}
		hand_back(app, OA_APP_EVENT_RESUMED, now_us);
		return;
	case CLEAR_IDLE:
	default:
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
		latched_key(app, c);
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
	case OA_APP_STATE_APPROACH:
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
	bool watch = app->state != OA_APP_STATE_LEARN;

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
	/* the frame's period: since the scan before, or since the wait for it began */
	if (watch && oa_detect_frame_period(&app->det, &app->cfg->detect, now_us - app->since_us)) {
		fault(app, OA_APP_EVENT_FAULT_SLOW, -OA_ETIMEDOUT, now_us);
		return -1;
	}
	app->since_us = now_us; /* the frame watchdog restarts with every frame */
	if (watch) {
		enum oa_detect_frame v = oa_detect_scan(&app->det, &app->cfg->detect, &app->scan,
							app->state == OA_APP_STATE_SCAN);

		if (v != OA_DETECT_FRAME_OK) {
			fault(app,
			      v == OA_DETECT_FRAME_FROZEN ? OA_APP_EVENT_FAULT_FROZEN
							  : OA_APP_EVENT_FAULT_IMPLAUSIBLE,
			      -OA_EBADMSG, now_us);
			return -1;
		}
	}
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
		nv_save(app, app->nv_avoiding);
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
	if (rc == 0) {
		rc = verify_stop(app);
	}
	if (rc != 0) {
		io_fault(app, rc, now_us);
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
	static const struct oa_avoid_scan clear = {false, false, false, false, 255u, 0u};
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
	nv_save(app, true);
	oa_avoid_start(&app->avoid);
	oa_odom_reset(&app->pose);
	app->shown_phase = OA_AVOID_PHASE_IDLE;
	decide(app, oa_poll_scan(&app->poll), now_us);
}

static void step_moving(struct oa_app *app, uint32_t now_us)
{
	bool finished = false;
	int rc = oa_hctl_move_finished(&app->hctl, &finished);
	enum oa_detect_enc v;

	if (rc != 0) {
		fault(app, OA_APP_EVENT_FAULT_IO, rc, now_us);
		return;
	}
	/* the positions move_finished() has just read: no bus access of its own */
	v = oa_detect_positions(&app->det, &app->cfg->detect, app->hctl.actual_counts, now_us);
	if (v == OA_DETECT_ENC_JUMP || (v == OA_DETECT_ENC_STALL && !finished)) {
		fault(app,
		      v == OA_DETECT_ENC_JUMP ? OA_APP_EVENT_FAULT_JUMP : OA_APP_EVENT_FAULT_STALL,
		      -OA_EIO, now_us);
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
	oa_detect_move_end(&app->det);
	odometry_after_move(app);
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

int oa_app_use_guidance(struct oa_app *app, const struct oa_guidance *guidance)
{
	if (app == NULL || guidance == NULL) {
		return -OA_EINVAL;
	}
	app->guidance = *guidance;
	return 0;
}

int oa_app_use_drive_relay(struct oa_app *app, const struct oa_output *relay)
{
	if (app == NULL || relay == NULL) {
		return -OA_EINVAL;
	}
	app->relay = *relay;
	return 0;
}

int oa_app_use_bumper(struct oa_app *app, const struct oa_input *bumper)
{
	if (app == NULL || bumper == NULL) {
		return -OA_EINVAL;
	}
	app->bumper = *bumper;
	return 0;
}

static bool latched_state(enum oa_app_state st)
{
	return st == OA_APP_STATE_FAULT || st == OA_APP_STATE_HALTED;
}

/* States in which a stalled loop leaves the vehicle unwatched: the host drives blind, or
 * the unit manoeuvres. */
static bool watched_state(enum oa_app_state st)
{
	return st == OA_APP_STATE_SCAN || st == OA_APP_STATE_POLL || st == OA_APP_STATE_MOVING ||
	       st == OA_APP_STATE_SETTLE || st == OA_APP_STATE_MOVE_POLL ||
	       st == OA_APP_STATE_APPROACH;
}

/* The levels above the avoidance, first in every step: the bumper, the loop's watchdog. */
static void guard(struct oa_app *app, uint32_t now_us)
{
	bool stalled = watched_state(app->state) &&
		       elapsed(now_us, app->last_step_us, app->cfg->detect.step_watchdog_us);

	app->last_step_us = now_us;
	if (app->bumper.ops != NULL) {
		bool active = true;
		int rc = app->bumper.ops->read(app->bumper.ctx, &active);

		app->bumper_active = rc != 0 || active;
		if (app->bumper_active && !latched_state(app->state)) {
			oa_term_message(&app->term, OA_TERM_MSG_BUMPER);
			fault(app, OA_APP_EVENT_FAULT_BUMPER, rc, now_us);
			return;
		}
	}
	if (stalled) {
		fault(app, OA_APP_EVENT_FAULT_WATCHDOG, -OA_ETIMEDOUT, now_us);
	}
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
		if (app->reset_latch) {
			/* reset mid-avoidance: controllers reset and stopped, latched */
			int rc = oa_hctl_take_drives(&app->hctl);

			if (rc == 0) {
				rc = oa_hctl_configure_both(&app->hctl);
			}
			fault(app, OA_APP_EVENT_FAULT_RESET, rc, now_us);
		} else if (!app->cfg->boot_dialogue) {
			start_running(app, now_us);
		}
		app->last_step_us = now_us;
	}
	guard(app, now_us);
	for (i = 0; i < MAX_KEYS_PER_STEP; i++) {
		c = oa_term_getc(&app->term);
		if (c < 0) {
			break;
		}
		/* a key of the clear sequence must be a lone keystroke: quiet line before it */
		app->rx_quiet =
		    !app->rx_seen || elapsed(now_us, app->last_rx_us, OA_APP_CLEAR_QUIET_US);
		app->rx_seen = true;
		app->last_rx_us = now_us;
		on_key(app, (uint8_t)c, now_us);
	}
	switch (app->state) {
	case OA_APP_STATE_OFFER:
	case OA_APP_STATE_POSITION:
	case OA_APP_STATE_PRESS_C:
		break; /* waiting for a key */
	case OA_APP_STATE_HALTED:
	case OA_APP_STATE_FAULT:
		step_latched(app, now_us);
		break;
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
	case OA_APP_STATE_APPROACH:
		step_approach(app, now_us);
		break;
	default:
		fault(app, OA_APP_EVENT_FAULT_IO, -OA_EINVAL, now_us);
		break;
	}
	(void)oa_term_flush(&app->term);
	return 0;
}
