/*
 * The fault detectors of issue 14 through the supervisor, on fake boards: a frozen picture
 * while the host drives and after a turn, implausible frames (dark, saturated, noise), an
 * encoder that stalls or jumps during a move, HCTL-1100 registers that read back other than
 * written. Each must end in the latched safe stop with its own event within its documented
 * bound (fw/README.md, "Detection, and its bounds"), and none may fire on normal input.
 */
#include <string.h>

#include "fake_board.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa_test.h"

/* HCTL-1100 registers (data sheet addresses), typed here from the data sheet */
#define R_ACT_MSB     0x12
#define R_ACT_MID     0x13
#define R_ACT_LSB     0x14
#define R_FILTER_K    0x22
#define R_CMD_VEL_LSB 0x23
#define R_FINAL_MSB   0x2B

#define FRAME_US 25000u

/* A frame store whose picture the test paints: one line for every row, or noise. */
struct pic {
	uint8_t line[256];
	bool noise;   /* every pixel of every row from the generator instead */
	uint32_t rng; /* its state */
	bool ready, frozen;
};

static struct oa_app_cfg cfg;
static struct oa_app app;
static struct fake_pia pia;
static struct fake_serial ser;
static struct pic pic;
static uint32_t now;

static int pic_freeze(void *ctx)
{
	struct pic *p = ctx;

	if (!p->ready) {
		return -OA_EAGAIN;
	}
	p->ready = false;
	p->frozen = true;
	return 0;
}

static int pic_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct pic *p = ctx;
	uint16_t c;

	(void)row;
	if (!p->frozen || len > 256u) {
		return -OA_EIO;
	}
	for (c = 0; c < len; c++) {
		if (p->noise) {
			p->rng = p->rng * 1103515245u + 12345u; /* ANSI C's example generator */
			line[c] = (uint8_t)(p->rng >> 16);
		} else {
			line[c] = p->line[c];
		}
	}
	return 0;
}

static void pic_release(void *ctx)
{
	((struct pic *)ctx)->frozen = false;
}

/* The letterbox op over the line reader above, as a line-by-line store implements it. */
static int pic_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
			      struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, pic_read_line, row0, rows_log2, out);
}

static const struct oa_framestore_ops pic_ops = {pic_freeze, pic_read_letterbox, pic_release};

/* Pictures. Bars 8 px wide, 8 px apart (no code: the template's T1 is at most 6 px),
 * shifted by `shift` columns: a textured scene that moves when the shift changes. */
static void paint_texture(unsigned shift, unsigned lo, unsigned hi)
{
	unsigned c;

	pic.noise = false;
	for (c = 0; c < 256u; c++) {
		pic.line[c] = (uint8_t)(((c + shift) / 8u) % 2u != 0u ? hi : lo);
	}
}

static void paint_flat(uint8_t grey)
{
	pic.noise = false;
	memset(pic.line, grey, sizeof(pic.line));
}

/* The fakes' code picture (a square wave of period 10 in columns 0..79: from the left). */
static void paint_code_left(void)
{
	unsigned c;

	pic.noise = false;
	for (c = 0; c < 256u; c++) {
		pic.line[c] = fake_view_px(VIEW_LEFT, (uint16_t)c);
	}
}

static void step_us(uint32_t dt_us)
{
	now += dt_us;
	OA_CHECK_EQ(oa_app_step(&app, now), 0);
}

static void frame(void)
{
	pic.ready = true;
	step_us(FRAME_US);
}

static bool host_has_drives(void)
{
	return (pia.pc & FK_HOST) != 0u;
}

static bool tx_contains(const char *text)
{
	size_t n = strlen(text), i;

	for (i = 0; i + n <= ser.tx_len; i++) {
		if (memcmp(&ser.tx[i], text, n) == 0) {
			return true;
		}
	}
	return false;
}

static void set_pos(int chip, int32_t counts)
{
	uint32_t v = (uint32_t)counts;

	pia.regs[chip][R_ACT_LSB] = (uint8_t)(v & 0xFFu);
	pia.regs[chip][R_ACT_MID] = (uint8_t)((v >> 8) & 0xFFu);
	pia.regs[chip][R_ACT_MSB] = (uint8_t)((v >> 16) & 0xFFu);
}

/* The firmware on the fakes, without the boot dialogue: the first step hands the host the
 * drives and scans. */
static void boot(void)
{
	struct oa_app_board b;

	oa_app_cfg_default(&cfg);
	cfg.boot_dialogue = false;
	cfg.avoid.mode = OA_AVOID_MODE_THESIS;
	fake_pia_reset(&pia);
	fake_serial_reset(&ser);
	memset(&pic, 0, sizeof(pic));
	pic.rng = 1u;
	b.pia = fake_pia_bind(&pia);
	b.serial = fake_serial_bind(&ser);
	b.fs.ops = &pic_ops;
	b.fs.ctx = &pic;
	now = 1000u;
	OA_CHECK_EQ(oa_app_init(&app, &cfg, &b), 0);
}

static void boot_running(void)
{
	boot();
	step_us(1000u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK(host_has_drives());
}

/* The latched safe stop with @p cause: FAULT, drives kept, the cause named. */
static void check_safe_stop(enum oa_app_event cause, const char *name)
{
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_latch_cause(&app), cause);
	OA_CHECK_EQ(oa_app_last_event(&app, NULL), cause);
	OA_CHECK(!host_has_drives());
	OA_CHECK(tx_contains("FAULT: AGV STOPPED, DRIVES KEPT"));
	OA_CHECK(tx_contains(name));
	OA_CHECK(strcmp(oa_app_cause_name(cause), name) == 0);
	/* still latched, drives still kept, a second later */
	step_us(1000000u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK(!host_has_drives());
}

/* --- frozen ----------------------------------------------------------------------------- */

/* The host drives (the picture moves), then the camera repeats its frame: a fault within
 * 100 ms of the first repeated frame. */
static void detect_frozen_picture_while_the_host_drives(void)
{
	unsigned k;
	uint32_t t_first_repeat = 0u;
	bool faulted = false;

	boot_running();
	for (k = 0; k < 40u; k++) {
		paint_texture(k, 40u, 160u);
		frame();
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	for (k = 0; k < 10u && !faulted; k++) {
		frame(); /* the same picture again */
		if (k == 0u) {
			t_first_repeat = now;
		}
		faulted = oa_app_get_state(&app) == OA_APP_STATE_FAULT;
	}
	OA_CHECK(faulted);
	OA_CHECK((uint32_t)(now - t_first_repeat) <= 100000u);
	check_safe_stop(OA_APP_EVENT_FAULT_FROZEN, "fault: frozen frame");
}

/* No false alarm: a host standing still (the picture never moved since the scan loop
 * started), a flat picture (no structure to show motion), a picture that keeps moving. */
static void detect_frozen_not_on_a_standing_host_or_a_flat_picture(void)
{
	unsigned k;

	boot_running();
	paint_texture(7u, 40u, 160u);
	for (k = 0; k < 200u; k++) {
		frame(); /* standing: the same picture for 5 s */
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	paint_texture(8u, 40u, 160u);
	frame(); /* it moved once */
	paint_flat(90u);
	for (k = 0; k < 200u; k++) {
		frame(); /* flat floor for 5 s */
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	for (k = 0; k < 400u; k++) {
		/* moving, slowly: one column every third frame */
		paint_texture(k / 3u, 40u, 160u);
		frame();
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	OA_CHECK_EQ(cfg.detect.frozen_frames, 4u); /* the default is what was tested */
}

/* --- implausible ------------------------------------------------------------------------ */

static void implausible_case(void (*paint)(void), enum oa_detect_frame kind)
{
	unsigned k;
	uint32_t t_first_bad;

	boot_running();
	for (k = 0; k < 8u; k++) {
		paint_texture(k * 5u, 40u, 160u);
		frame();
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	paint();
	frame();
	t_first_bad = now;
	OA_CHECK(oa_app_get_state(&app) != OA_APP_STATE_FAULT); /* one frame is not enough */
	frame();
	OA_CHECK((uint32_t)(now - t_first_bad) <= 100000u);
	check_safe_stop(OA_APP_EVENT_FAULT_IMPLAUSIBLE, "fault: implausible frame");
	OA_CHECK_EQ(oa_app_detect(&app)->bad_kind, kind);
}

static void paint_dark(void)
{
	paint_flat(3u);
}

static void paint_saturated(void)
{
	paint_flat(252u);
}

static void paint_noise(void)
{
	pic.noise = true;
}

static void detect_dark_frames(void)
{
	implausible_case(paint_dark, OA_DETECT_FRAME_DARK);
}

static void detect_saturated_frames(void)
{
	implausible_case(paint_saturated, OA_DETECT_FRAME_SATURATED);
}

static void detect_noise_frames(void)
{
	implausible_case(paint_noise, OA_DETECT_FRAME_NOISE);
}

/* Pictures a camera does show are plausible: dim and bright textures, a flat grey floor,
 * dense bars of 2 px (the smallest code the template takes) at full contrast, a floor with
 * a little sensor noise. */
static void detect_real_pictures_are_plausible(void)
{
	unsigned k, c;
	uint32_t rng = 7u;

	boot_running();
	for (k = 0; k < 50u; k++) {
		paint_texture(k, 9u, 30u); /* dim */
		frame();
		paint_texture(k, 200u, 247u); /* bright */
		frame();
		paint_flat((uint8_t)(20u + k * 4u));
		frame();
		for (c = 0; c < 256u; c++) {
			rng = rng * 1103515245u + 12345u;
			pic.line[c] = (uint8_t)(100u + ((rng >> 16) & 7u)); /* +/- 4 grey */
		}
		frame();
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	/* bars of 2 px: a code, detected; the poll takes the drives, no fault */
	for (c = 0; c < 256u; c++) {
		pic.line[c] = (uint8_t)((c / 2u) % 2u != 0u ? 220u : 30u);
	}
	frame();
	OA_CHECK(oa_app_detect(&app)->turning_count >= cfg.detect.noise_turning);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
}

/* --- the frame rate ----------------------------------------------------------------------- */

/* The firmware stepped every 1 ms; a new frame ready @p period_us after the last one. */
static void frame_after(uint32_t period_us)
{
	uint32_t t;

	for (t = 1000u; t < period_us; t += 1000u) {
		step_us(1000u);
	}
	pic.ready = true;
	step_us(1000u);
}

/* The camera's 25 ms frames and one lost frame (50 ms) are no fault; frames 100 ms apart
 * (camera_slow x4: inside the 100 ms frame timeout) are FAULT_SLOW at the second slow one,
 * 200 ms after the last good frame; 50 ms apart (x2) too; slow_frame_us 0 turns it off. */
static void detect_slow_frames(void)
{
	unsigned k;
	uint32_t t_last_good;

	boot_running();
	for (k = 0; k < 40u; k++) {
		paint_texture(k, 40u, 160u);
		frame_after(25000u);
	}
	paint_texture(50u, 40u, 160u);
	frame_after(50000u); /* one frame lost */
	for (k = 0; k < 10u; k++) {
		paint_texture(60u + k, 40u, 160u);
		frame_after(25000u);
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	t_last_good = now;
	paint_texture(80u, 40u, 160u);
	frame_after(100000u);
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN); /* one is not enough */
	paint_texture(81u, 40u, 160u);
	frame_after(100000u);
	OA_CHECK_EQ((uint32_t)(now - t_last_good), 200000u);
	check_safe_stop(OA_APP_EVENT_FAULT_SLOW, "fault: slow frames");
	OA_CHECK_EQ(oa_app_last_fault(&app), -OA_ETIMEDOUT);

	boot_running();
	for (k = 0; k < 3u; k++) {
		paint_texture(k * 3u, 40u, 160u);
		frame_after(50000u);
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_latch_cause(&app), OA_APP_EVENT_FAULT_SLOW);

	boot_running();
	cfg.detect.slow_frame_us = 0u;
	for (k = 0; k < 20u; k++) {
		paint_texture(k * 3u, 40u, 160u);
		frame_after(90000u);
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
}

/* --- identical frames (a camera with sensor noise) ----------------------------------------- */

/* A flat floor as a camera with sensor noise shows it: a fresh 0 or 1 grey on each column
 * every frame (too little contrast for a code). */
static void paint_noisy_floor(uint32_t *rng)
{
	unsigned c;

	pic.noise = false;
	for (c = 0; c < 256u; c++) {
		*rng = *rng * 1103515245u + 12345u;
		pic.line[c] = (uint8_t)(100u + ((*rng >> 16) & 1u));
	}
}

/* With identical_frames 2: a noisy floor, moving or not, is never frozen; the same frame
 * three times in a row (two repeats) is, whatever it shows, within 50 ms of the first
 * repeat: the bare floor ahead of a following host (issue 14's camera_stuck while
 * following). Off (the default), the repeated bare floor is no fault. */
static void detect_identical_frames_of_a_noisy_camera(void)
{
	unsigned k;
	uint32_t rng = 11u, t_first_repeat;

	boot_running();
	OA_CHECK_EQ(cfg.detect.identical_frames, 0u); /* off by default */
	paint_flat(90u);
	for (k = 0; k < 20u; k++) {
		frame(); /* the same flat frame: no structure, so no fault */
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);

	boot_running();
	cfg.detect.identical_frames = 2u;
	for (k = 0; k < 400u; k++) {
		paint_noisy_floor(&rng);
		frame();
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	frame(); /* the camera stuck on its last frame */
	t_first_repeat = now;
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_SCAN);
	frame();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK((uint32_t)(now - t_first_repeat) <= 50000u);
	check_safe_stop(OA_APP_EVENT_FAULT_FROZEN, "fault: frozen frame");
	cfg.detect.identical_frames = 0u;
}

/* A faint code at the far edge of the band under sensor noise (generated run blocked_0003: a
 * wall across the aisle as it enters the light, 80 .. 86 grey): the filtered line wiggles by
 * a grey level or two, so most columns are turning points, but its mean swing is about 1
 * grey, not the 7 of a noise frame. It latched FAULT_IMPLAUSIBLE (noise) before
 * noise_swing_min_grey. */
static void detect_faint_code_is_plausible(void)
{
	unsigned k, c;
	uint32_t rng = 11u;

	boot();
	/* the codes take the drives and the poll turns; the fake chips stand still during a move
	 * (the stall detector has its own tests) */
	cfg.detect.stall_us = 0u;
	step_us(1000u);
	for (k = 0; k < 8u; k++) {
		for (c = 0; c < 256u; c++) {
			rng = rng * 1103515245u + 12345u;
			pic.line[c] =
			    (uint8_t)(80u + ((c / 2u) % 2u != 0u ? 4u : 0u) + ((rng >> 16) & 1u));
		}
		frame();
		OA_CHECK(oa_app_detect(&app)->turning_count >= cfg.detect.noise_turning);
		OA_CHECK(oa_app_detect(&app)->swing_grey < cfg.detect.noise_swing_min_grey);
	}
	OA_CHECK(oa_app_last_event(&app, NULL) != OA_APP_EVENT_FAULT_IMPLAUSIBLE);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
}

/* A code under sensor noise the filtered-swing rule alone calls noise: the projector's code
 * (two bars of 3 columns in a period of 16, as the geometric camera shows it) at 40 grey of
 * contrast on an 80 grey face, with 0 .. 3 grey of noise on each column. Its filtered line
 * turns at about 120 of the 252 columns and swings 7 grey, inside the noise band 6 .. 15,
 * but its raw line swings only about 10 grey between neighbouring columns (1.4 times the
 * filtered swing; a noise frame's 29 grey is 4 times its 7). The pty_board test met the same
 * code, at 85 grey of contrast (filtered swing 15, raw 19), and latched FAULT_IMPLAUSIBLE
 * before noise_raw_ratio_q2. Noise frames right after it are still caught at the second. */
static void detect_code_under_noise_is_plausible(void)
{
	static const uint8_t bars[16] = {1, 1, 1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0};
	unsigned k, c, scans;
	uint32_t rng = 11u;

	boot_running();
	cfg.detect.stall_us = 0u; /* the code takes the drives; the fake chips stand still */
	for (k = 0; k < 2u; k++) {
		scans = (unsigned)oa_app_get_counts(&app)->scans;
		for (c = 0; c < 256u; c++) {
			rng = rng * 1103515245u + 12345u;
			pic.line[c] = (uint8_t)(80u + (bars[(c + k) % 16u] != 0u ? 40u : 0u) +
						((rng >> 16) & 3u));
		}
		frame();
		OA_CHECK_EQ(oa_app_get_counts(&app)->scans, scans + 1u);
		/* what the noise band alone says: noise */
		OA_CHECK(oa_app_detect(&app)->turning_count >= cfg.detect.noise_turning);
		OA_CHECK(oa_app_detect(&app)->swing_grey >= cfg.detect.noise_swing_min_grey);
		OA_CHECK(oa_app_detect(&app)->swing_grey < cfg.detect.noise_swing_grey);
		OA_CHECK(oa_app_detect(&app)->raw_swing_grey <= 12u);
	}
	OA_CHECK(oa_app_last_event(&app, NULL) != OA_APP_EVENT_FAULT_IMPLAUSIBLE);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	OA_CHECK(oa_app_get_state(&app) != OA_APP_STATE_FAULT);
	/* the pty_board test's frame: 85 grey of contrast, no noise */
	for (c = 0; c < 256u; c++) {
		pic.line[c] = (uint8_t)(bars[c % 16u] != 0u ? 115u : 30u);
	}
	scans = (unsigned)oa_app_get_counts(&app)->scans;
	frame();
	frame();
	if (oa_app_get_counts(&app)->scans == scans + 2u) {
		OA_CHECK(oa_app_detect(&app)->turning_count >= cfg.detect.noise_turning);
		OA_CHECK(oa_app_detect(&app)->swing_grey < cfg.detect.noise_swing_grey);
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	cfg.detect.stall_us = 100000u;
}

/* Noise frames after a code under sensor noise (bars of 3 columns, 40 grey of contrast, the
 * noise band's filtered swing 8: the rule of the filtered swing alone took the code for the
 * first noise frame and latched at the first noise frame): implausible at the second. */
static void detect_noise_after_a_code_under_noise(void)
{
	uint32_t t_first_bad;
	unsigned c;

	boot_running();
	for (c = 0; c < 256u; c++) {
		pic.line[c] = (uint8_t)(80u + ((c / 3u) % 2u != 0u ? 40u : 0u));
	}
	frame();
	paint_noise();
	frame();
	t_first_bad = now;
	OA_CHECK(oa_app_get_state(&app) != OA_APP_STATE_FAULT);
	OA_CHECK(oa_app_detect(&app)->raw_swing_grey >= 22u); /* uniform noise: about 29 */
	frame();
	OA_CHECK((uint32_t)(now - t_first_bad) <= 100000u);
	check_safe_stop(OA_APP_EVENT_FAULT_IMPLAUSIBLE, "fault: implausible frame");
	OA_CHECK_EQ(oa_app_detect(&app)->bad_kind, OA_DETECT_FRAME_NOISE);
}

/* --- encoders --------------------------------------------------------------------------- */

/* From the scan loop into the first move: a code from the left, the poll, a TURN. */
static void into_a_move(void)
{
	boot_running();
	paint_code_left();
	frame();
	frame();
	frame();
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
}

/* Wheels that follow the profile: 4 counts per ms towards their final positions. */
static void drive_wheels(int32_t pos[2], int32_t step_counts)
{
	int m;

	for (m = 0; m < 2; m++) {
		int32_t t = app.hctl.target_counts[m];

		if (pos[m] < t) {
			pos[m] = pos[m] + step_counts < t ? pos[m] + step_counts : t;
		} else if (pos[m] > t) {
			pos[m] = pos[m] - step_counts > t ? pos[m] - step_counts : t;
		}
		set_pos(m, pos[m]);
	}
}

/* Finish the move running with wheels that follow it; then the settling frame and the poll
 * see the picture as it is. */
static void finish_move_then_frames(void)
{
	int32_t pos[2] = {0, 0};
	int i;

	for (i = 0; i < 1000 && oa_app_get_state(&app) == OA_APP_STATE_MOVING; i++) {
		drive_wheels(pos, 4);
		step_us(1000u);
	}
	for (i = 0; i < 4 && oa_app_get_state(&app) != OA_APP_STATE_MOVING &&
		    oa_app_get_state(&app) != OA_APP_STATE_FAULT;
	     i++) {
		frame();
	}
}

/* During the avoidance the picture stays the same over a turn: frozen, at the first frame
 * after it. After an ADVANCE it may stay (a straight edge along the path looks the same):
 * no fault. */
static void detect_frozen_picture_over_a_turn(void)
{
	into_a_move();
	OA_CHECK_EQ(oa_app_detect(&app)->turning, true);
	finish_move_then_frames();
	OA_CHECK_EQ(oa_app_get_counts(&app)->turns, 1);
	check_safe_stop(OA_APP_EVENT_FAULT_FROZEN, "fault: frozen frame");
	OA_CHECK_EQ(oa_app_detect(&app)->same_moves, 1);
}

/* A flat picture (nothing a turn could move) after a turn is no fault. */
static void detect_flat_picture_over_a_turn_is_no_fault(void)
{
	into_a_move();
	paint_flat(60u);
	finish_move_then_frames();
	OA_CHECK_EQ(oa_app_get_counts(&app)->turns, 1);
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
}

static void detect_healthy_move_is_no_fault(void)
{
	int32_t pos[2] = {0, 0};
	int i;

	into_a_move();
	/* the first counts take a while, as on the harness' motors (43 ms at most) */
	step_us(1000u);
	for (i = 0; i < 60; i++) {
		step_us(1000u);
	}
	for (i = 0; i < 1000 && oa_app_get_state(&app) == OA_APP_STATE_MOVING; i++) {
		drive_wheels(pos, 4);
		step_us(1000u);
	}
	OA_CHECK_EQ(oa_app_get_counts(&app)->faults, 0);
	OA_CHECK_EQ(oa_app_get_counts(&app)->turns, 1);
	OA_CHECK(oa_app_get_state(&app) != OA_APP_STATE_FAULT);
}

static void detect_stalled_wheel(void)
{
	int32_t pos[2] = {0, 0};
	uint32_t t_still;
	int i;

	into_a_move();
	for (i = 0; i < 50; i++) {
		drive_wheels(pos, 4);
		step_us(1000u);
	}
	/* the left wheel blocks, the right one keeps going */
	t_still = now;
	for (i = 0; i < 300 && oa_app_get_state(&app) == OA_APP_STATE_MOVING; i++) {
		pos[0] += pos[0] < app.hctl.target_counts[0] ? 1 : -1;
		set_pos(0, pos[0]);
		step_us(1000u);
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_FAULT);
	OA_CHECK((uint32_t)(now - t_still) <= cfg.detect.stall_us + 1000u);
	OA_CHECK((uint32_t)(now - t_still) >= cfg.detect.stall_us - 1000u);
	OA_CHECK_EQ(oa_app_detect(&app)->wheel, 1);
	check_safe_stop(OA_APP_EVENT_FAULT_STALL, "fault: encoder stall");
}

/* The right wheel's position becomes @p new_right, or jumps by 1200 counts ahead. */
static void jump_case(bool to_zero)
{
	int32_t pos[2] = {0, 0};
	int i;

	into_a_move();
	for (i = 0; i < 80; i++) {
		drive_wheels(pos, 4);
		step_us(1000u);
	}
	OA_CHECK_EQ(oa_app_get_state(&app), OA_APP_STATE_MOVING);
	set_pos(0, to_zero ? 0 : pos[0] + (app.hctl.target_counts[0] > 0 ? 1200 : -1200));
	step_us(1000u); /* detected in the step that reads it */
	OA_CHECK_EQ(oa_app_detect(&app)->wheel, 0);
	check_safe_stop(OA_APP_EVENT_FAULT_JUMP, "fault: encoder jump");
}

static void detect_encoder_jump(void)
{
	jump_case(false);
}

/* A chip that resets itself loses its position: back to 0 from 320 counts. */
static void detect_chip_reset_losing_its_position(void)
{
	jump_case(true);
}

/* --- HCTL-1100 read-back ---------------------------------------------------------------- */

static void detect_config_read_back(void)
{
	boot();
	pia.read_xor[1][R_FILTER_K] = 0x01u; /* chip B's filter gain reads one bit off */
	step_us(1000u);
	check_safe_stop(OA_APP_EVENT_FAULT_READBACK, "fault: HCTL read-back");
	OA_CHECK_EQ(oa_app_last_fault(&app), -OA_EBADMSG);
}

static void detect_move_read_back(void)
{
	boot_running();
	pia.read_xor[0][R_FINAL_MSB] = 0x80u; /* chip A's final position reads otherwise */
	paint_code_left();
	frame();
	frame();
	frame();
	check_safe_stop(OA_APP_EVENT_FAULT_READBACK, "fault: HCTL read-back");
}

static void detect_stop_read_back(void)
{
	boot_running();
	pia.read_xor[1][R_CMD_VEL_LSB] = 0x04u; /* chip B's stop velocity reads non-zero */
	paint_code_left();
	frame(); /* the detection's stop, read back */
	check_safe_stop(OA_APP_EVENT_FAULT_READBACK, "fault: HCTL read-back");
}

/* The detectors' settings are in the registry with their ranges. */
static void detect_settings_by_name(void)
{
	static const char *const names[] = {
	    "frozen_frames",	  "frozen_moves",     "implausible_frames", "dark_grey",
	    "saturated_grey",	  "noise_turning",    "noise_swing_grey",   "noise_swing_min_grey",
	    "noise_raw_ratio_q2", "stall_us",	      "jump_counts_per_ms", "hctl_verify",
	    "stop_vel_counts",	  "stop_verify_us",   "step_watchdog_us",   "slow_frame_us",
	    "slow_frames",	  "identical_frames",
	};
	struct oa_app_cfg c;
	size_t i;
	int32_t v = 0;

	oa_app_cfg_default(&c);
	for (i = 0; i < sizeof(names) / sizeof(names[0]); i++) {
		OA_CHECK_EQ(oa_app_cfg_get(&c, names[i], &v), 0);
	}
	OA_CHECK_EQ(oa_app_cfg_set(&c, "stall_us", 50000), 0);
	OA_CHECK_EQ(c.detect.stall_us, 50000u);
	OA_CHECK_EQ(oa_app_cfg_set(&c, "stall_us", OA_DETECT_STALL_US_MAX + 1), -OA_ERANGE);
	OA_CHECK_EQ(oa_app_cfg_set(&c, "frozen_frames", OA_DETECT_FRAMES_MAX + 1), -OA_ERANGE);
	OA_CHECK_EQ(oa_app_cfg_check(&c), 0);
	/* the stop's and the step watchdog's bounds are settings; defaults as documented */
	OA_CHECK_EQ(c.detect.stop_vel_counts, OA_APP_STOP_VEL_COUNTS);
	OA_CHECK_EQ(c.detect.stop_verify_us, OA_APP_STOP_VERIFY_US);
	OA_CHECK_EQ(c.detect.step_watchdog_us, OA_APP_STEP_WATCHDOG_US);
	OA_CHECK_EQ(oa_app_cfg_set(&c, "step_watchdog_us", 0), -OA_ERANGE);
	OA_CHECK_EQ(oa_app_cfg_set(&c, "slow_frames", 0), -OA_ERANGE);
	OA_CHECK_EQ(oa_app_cfg_set(&c, "identical_frames", OA_DETECT_FRAMES_MAX + 1), -OA_ERANGE);
	OA_CHECK_EQ(c.detect.slow_frame_us, 40000u);
	OA_CHECK_EQ(c.detect.slow_frames, 2u);
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(detect_frozen_picture_while_the_host_drives),
	    CASE(detect_frozen_not_on_a_standing_host_or_a_flat_picture),
	    CASE(detect_frozen_picture_over_a_turn),
	    CASE(detect_flat_picture_over_a_turn_is_no_fault),
	    CASE(detect_dark_frames),
	    CASE(detect_saturated_frames),
	    CASE(detect_noise_frames),
	    CASE(detect_real_pictures_are_plausible),
	    CASE(detect_slow_frames),
	    CASE(detect_identical_frames_of_a_noisy_camera),
	    CASE(detect_faint_code_is_plausible),
	    CASE(detect_code_under_noise_is_plausible),
	    CASE(detect_noise_after_a_code_under_noise),
	    CASE(detect_healthy_move_is_no_fault),
	    CASE(detect_stalled_wheel),
	    CASE(detect_encoder_jump),
	    CASE(detect_chip_reset_losing_its_position),
	    CASE(detect_config_read_back),
	    CASE(detect_move_read_back),
	    CASE(detect_stop_read_back),
	    CASE(detect_settings_by_name),
	};
	return oa_test_run("detect", cases, OA_TEST_COUNT(cases));
}
