/*
 * Fault detectors over what the supervisor has already read: the scan result (frozen and
 * implausible frames) and the actual positions of a running move (stall, jump). See
 * oa/detect.h and fw/README.md, "Detection, and its bounds".
 */
#include "oa/detect.h"

#include <stddef.h>

#include "oa/err.h"

void oa_detect_cfg_default(struct oa_detect_cfg *cfg)
{
	cfg->frozen_frames = 4u;
	cfg->frozen_moves = 1u;
	cfg->implausible_frames = 2u;
	cfg->dark_grey = 8u;
	cfg->saturated_grey = 248u;
	cfg->noise_turning = 100u;
	cfg->noise_swing_grey = 16u;
	cfg->noise_swing_min_grey = 6u;
	cfg->noise_raw_ratio_q2 = 10u;
	cfg->stall_us = 100000u;
	cfg->jump_counts_per_ms = 64u;
	cfg->hctl_verify = true;
	cfg->stop_vel_counts = 0u;
	cfg->stop_verify_us = 1000000u;
	cfg->step_watchdog_us = 200000u;
	cfg->slow_frame_us = 40000u;
	cfg->slow_frames = 2u;
	cfg->identical_frames = 0u;
}

int oa_detect_cfg_check(const struct oa_detect_cfg *cfg)
{
	if (cfg == NULL || cfg->frozen_frames > OA_DETECT_FRAMES_MAX ||
	    cfg->frozen_moves > OA_DETECT_FRAMES_MAX ||
	    cfg->implausible_frames > OA_DETECT_FRAMES_MAX ||
	    cfg->identical_frames > OA_DETECT_FRAMES_MAX || cfg->slow_frames < 1u ||
	    cfg->slow_frames > OA_DETECT_FRAMES_MAX || cfg->slow_frame_us > OA_DETECT_TIME_US_MAX ||
	    cfg->noise_turning > OA_DETECT_NOISE_TURNING_MAX ||
	    cfg->stall_us > OA_DETECT_STALL_US_MAX ||
	    cfg->jump_counts_per_ms > OA_DETECT_JUMP_COUNTS_MAX || cfg->stop_verify_us < 1u ||
	    cfg->stop_verify_us > OA_DETECT_TIME_US_MAX || cfg->step_watchdog_us < 1u ||
	    cfg->step_watchdog_us > OA_DETECT_TIME_US_MAX) {
		return -OA_EINVAL;
	}
	return 0;
}

/* One pass over the letterbox: digest of the means, their least and greatest value, the
 * turning points, the filtered line's mean swing over two columns and the raw line's between
 * neighbouring columns. */
static enum oa_detect_frame look(struct oa_detect *d, const struct oa_detect_cfg *cfg,
				 const struct oa_vision_result *r)
{
	uint32_t dig = 2166136261u; /* FNV-1a, 32 bits */
	uint32_t swing = 0u;
	uint32_t raw = 0u;
	uint_fast16_t turns = 0u;
	uint8_t lo = 255u, hi = 0u;
	unsigned c;

	for (c = 0u; c < OA_VISION_WIDTH; c++) {
		uint8_t x = r->average[c];

		dig = (dig ^ x) * 16777619u;
		lo = x < lo ? x : lo;
		hi = x > hi ? x : hi;
		turns += r->turning[c] != (uint8_t)OA_VISION_TURN_NONE ? 1u : 0u;
		if (c >= 2u) {
			int dv = (int)r->filtered[c] - (int)r->filtered[c - 2u];
			swing += (uint32_t)(dv < 0 ? -dv : dv);
			dv = (int)x - (int)r->average[c - 1u];
			raw += (uint32_t)(dv < 0 ? -dv : dv);
		}
	}
	/* wraps only past 255: a rule that is on trips at 100 at the latest */
	d->same_any = d->have_digest && dig == d->digest ? (uint8_t)(d->same_any + 1u) : 0u;
	d->digest = dig;
	d->turning_count = (uint8_t)(turns > 255u ? 255u : turns);
	d->swing_grey = (uint8_t)(swing / (OA_VISION_WIDTH - 2u));
	d->raw_swing_grey = (uint8_t)(raw / (OA_VISION_WIDTH - 2u));
	if (hi <= cfg->dark_grey) {
		return OA_DETECT_FRAME_DARK;
	}
	if (lo >= cfg->saturated_grey) {
		return OA_DETECT_FRAME_SATURATED;
	}
	if (cfg->noise_turning > 0u && d->turning_count >= cfg->noise_turning &&
	    d->swing_grey < cfg->noise_swing_grey && d->swing_grey >= cfg->noise_swing_min_grey &&
	    raw * 4u >= swing * cfg->noise_raw_ratio_q2) {
		return OA_DETECT_FRAME_NOISE;
	}
	return OA_DETECT_FRAME_OK;
}

static uint8_t bump(uint8_t n)
{
	return n < 255u ? (uint8_t)(n + 1u) : n;
}

enum oa_detect_frame oa_detect_scan(struct oa_detect *d, const struct oa_detect_cfg *cfg,
				    const struct oa_vision_result *r, bool host_moving)
{
	uint32_t prev = d->digest;
	bool had = d->have_digest;
	enum oa_detect_frame v = look(d, cfg, r);
	bool structure = d->turning_count >= 2u;

	d->have_digest = true;
	if (v != OA_DETECT_FRAME_OK) {
		d->bad_frames = bump(d->bad_frames);
		d->bad_kind = (uint8_t)v;
		d->same_frames = 0u;
		return cfg->implausible_frames > 0u && d->bad_frames >= cfg->implausible_frames
			   ? v
			   : OA_DETECT_FRAME_OK;
	}
	d->bad_frames = 0u;
	if (cfg->identical_frames > 0u && d->same_any >= cfg->identical_frames) {
		return OA_DETECT_FRAME_FROZEN; /* a noisy camera never repeats a frame */
	}
	if (d->moved) {
		d->moved = false;
		if (!structure) {
			return OA_DETECT_FRAME_OK; /* a flat picture: a turn need not change it */
		}
		d->same_moves = d->digest == d->move_digest ? bump(d->same_moves) : 0u;
		if (cfg->frozen_moves > 0u && d->same_moves >= cfg->frozen_moves) {
			return OA_DETECT_FRAME_FROZEN;
		}
	}
	if (!host_moving) {
		d->seen_change = false; /* stopped: the host starts again from standstill */
		d->same_frames = 1u;
		return OA_DETECT_FRAME_OK;
	}
	if (had && d->digest != prev) {
		d->seen_change = true; /* the picture moves: the host is driving */
	}
	if (!structure || !had || !d->seen_change || d->digest != prev) {
		d->same_frames = 1u;
		return OA_DETECT_FRAME_OK;
	}
	d->same_frames = bump(d->same_frames);
	return cfg->frozen_frames > 0u && d->same_frames >= cfg->frozen_frames
		   ? OA_DETECT_FRAME_FROZEN
		   : OA_DETECT_FRAME_OK;
}

bool oa_detect_frame_period(struct oa_detect *d, const struct oa_detect_cfg *cfg,
			    uint32_t period_us)
{
	d->slow_count =
	    cfg->slow_frame_us > 0u && period_us > cfg->slow_frame_us ? bump(d->slow_count) : 0u;
	return d->slow_count >= cfg->slow_frames;
}

void oa_detect_move_begin(struct oa_detect *d, uint32_t now_us, bool turn)
{
	unsigned m;

	d->move_digest = d->digest;
	d->moved = false;
	d->turning = turn;
	d->read_us = now_us;
	for (m = 0u; m < OA_HCTL_NUM_MOTORS; m++) {
		d->pos_counts[m] = 0;
		d->changed_us[m] = now_us;
	}
}

void oa_detect_move_end(struct oa_detect *d)
{
	d->moved = d->have_digest && d->turning;
}

enum oa_detect_enc oa_detect_positions(struct oa_detect *d, const struct oa_detect_cfg *cfg,
				       const int32_t pos_counts[OA_HCTL_NUM_MOTORS],
				       uint32_t now_us)
{
	uint32_t ms = (uint32_t)(now_us - d->read_us) / 1000u;
	int32_t bound = (int32_t)cfg->jump_counts_per_ms * (int32_t)(ms > 0u ? ms : 1u);
	enum oa_detect_enc v = OA_DETECT_ENC_OK;
	unsigned m;

	if (ms > 0x7FFFu) {
		bound = 0x7FFFFFFF; /* the step watchdog covers a loop that long stalled */
	}
	for (m = 0u; m < OA_HCTL_NUM_MOTORS; m++) {
		/* 24-bit positions: the difference cannot overflow */
		int32_t dp = pos_counts[m] - d->pos_counts[m];

		if (dp < 0) {
			dp = -dp;
		}
		if (dp != 0) {
			d->changed_us[m] = now_us;
		}
		if (v == OA_DETECT_ENC_OK && cfg->jump_counts_per_ms > 0u && dp > bound) {
			v = OA_DETECT_ENC_JUMP;
			d->wheel = (uint8_t)m;
		} else if (v == OA_DETECT_ENC_OK && cfg->stall_us > 0u &&
			   (uint32_t)(now_us - d->changed_us[m]) >= cfg->stall_us) {
			v = OA_DETECT_ENC_STALL;
			d->wheel = (uint8_t)m;
		}
		d->pos_counts[m] = pos_counts[m];
	}
	d->read_us = now_us;
	return v;
}

/* HCTL-1100 registers read back (data sheet addresses; the driver's map is private). */
#define R_SAMPLE_TIMER	0x0Fu
#define R_STATUS	0x07u
#define R_FILTER_A	0x20u
#define R_FILTER_B	0x21u
#define R_FILTER_K	0x22u
#define R_CMD_VEL_LSB	0x23u
#define R_CMD_VEL_MSB	0x24u
#define R_ACCEL_LSB	0x26u
#define R_ACCEL_MSB	0x27u
#define R_MAX_VEL	0x28u
#define R_FINAL_LSB	0x29u
#define R_FINAL_MID	0x2Au
#define R_FINAL_MSB	0x2Bu
#define STATUS_WRITABLE 0x07u /* bits 2-0; the rest read only */

/* Read @p n registers of chip @p m and compare them, masked, with what was written. */
static int expect(struct oa_hctl *h, enum oa_hctl_motor m, const uint8_t *regs, const uint8_t *want,
		  const uint8_t *mask, unsigned n)
{
	unsigned i;

	for (i = 0u; i < n; i++) {
		uint8_t got = 0u;
		int rc = oa_hctl_read_reg(h, m, regs[i], &got);

		if (rc != 0) {
			return rc;
		}
		if ((uint8_t)(got & mask[i]) != want[i]) {
			return -OA_EBADMSG;
		}
	}
	return 0;
}

static const uint8_t all_bits[6] = {0xFFu, 0xFFu, 0xFFu, 0xFFu, 0xFFu, 0xFFu};

int oa_detect_hctl_config(struct oa_hctl *h)
{
	static const uint8_t regs[5] = {R_FILTER_K, R_FILTER_B, R_FILTER_A, R_SAMPLE_TIMER,
					R_STATUS};
	static const uint8_t mask[5] = {0xFFu, 0xFFu, 0xFFu, 0xFFu, STATUS_WRITABLE};
	const struct oa_hctl_cfg *c = h->cfg;
	uint8_t want[5];
	int rc;

	want[0] = c->gain_k;
	want[1] = c->pole_b;
	want[2] = c->zero_a;
	want[3] = c->sample_timer;
	want[4] = (uint8_t)(c->status & STATUS_WRITABLE);
	rc = expect(h, OA_HCTL_MOTOR_A, regs, want, mask, 5u);
	return rc != 0 ? rc : expect(h, OA_HCTL_MOTOR_B, regs, want, mask, 5u);
}

int oa_detect_hctl_move(struct oa_hctl *h)
{
	static const uint8_t regs[6] = {R_ACCEL_LSB, R_ACCEL_MSB, R_MAX_VEL,
					R_FINAL_LSB, R_FINAL_MID, R_FINAL_MSB};
	uint8_t want[6];
	unsigned m;

	want[0] = (uint8_t)(h->cfg->accel_q8_8 & 0xFFu);
	want[1] = (uint8_t)(h->cfg->accel_q8_8 >> 8);
	want[2] = h->cfg->max_vel_counts;
	for (m = 0u; m < OA_HCTL_NUM_MOTORS; m++) {
		uint32_t t = (uint32_t)h->target_counts[m];
		int rc;

		want[3] = (uint8_t)(t & 0xFFu);
		want[4] = (uint8_t)((t >> 8) & 0xFFu);
		want[5] = (uint8_t)((t >> 16) & 0xFFu);
		rc = expect(h, (enum oa_hctl_motor)m, regs, want, all_bits, 6u);
		if (rc != 0) {
			return rc;
		}
	}
	return 0;
}

int oa_detect_hctl_stopped(struct oa_hctl *h, enum oa_hctl_motor m)
{
	static const uint8_t regs[3] = {R_CMD_VEL_LSB, R_CMD_VEL_MSB, R_STATUS};
	static const uint8_t mask[3] = {0xFFu, 0xFFu, 0x10u /* F0 */};
	static const uint8_t want[3] = {0u, 0u, 0u};

	return expect(h, m, regs, want, mask, 3u);
}
