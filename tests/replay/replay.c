/*
 * Golden replay: runs the firmware (oa_app) alone against a recorded vector (oa_vector.h),
 * on the host and, unchanged, on the Cortex-M4 under QEMU (stdio through semihosting). Every
 * input the firmware asks for comes from the recording, in order; every output it makes (PIA
 * writes, frame-store releases, serial bytes) must be the recorded one. What it prints is the
 * output stream, one line per step that did anything:
 *
 *   <now_us> [W<port><value>]... [T<byte>]... [R] [S<l><c><r>:<codes>:<leftmost>:<rightmost>]
 *            [E<event>] [A<phase>:<heading_steps>:<deviation_u>:<cmd>]
 *
 * (hex bytes; S after a new scan, E after a new event, A when the avoidance state changed),
 * then a closing line with the record and step counts and a CRC-32 of the stream. The ctests
 * compare this stream byte for byte between host, target and the committed expected file.
 *
 * Usage: oa_replay [VECTOR]  (default: replay.oav in the working directory; on QEMU no
 * argument can be passed, so the test runs it in the vector's folder).
 * Exit status: 0 replayed identically, 1 the firmware diverged from the recording, 2 the
 * vector cannot be read.
 */
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>

#include "oa/app.h"
#include "oa/err.h"
#include "oa_vector.h"
#include "stack_probe.h"

struct replay {
	FILE *f;
	long record;   /* records consumed */
	bool have;     /* `next` holds a record not yet consumed */
	bool eof;      /* no record left */
	bool diverged; /* the firmware left the recording */
	bool bad_file; /* the vector is truncated or malformed */
	struct oa_vector_record next;
	uint8_t line[256]; /* pixels of `next` when it is a line read */
	uint32_t crc;	   /* CRC-32 of everything printed */
	bool dirty;	   /* the current step printed something */
	uint32_t step_us;  /* now_us of the current step */
	long steps;
	size_t out_len;	 /* bytes waiting in out */
	char out[16384]; /* the output stream, printed after each step */
};

static void flush(struct replay *rp)
{
	fwrite(rp->out, 1, rp->out_len, stdout);
	rp->out_len = 0;
}

static const char *const kind_names[] = {"pia write", "pia read",   "fs freeze",
					 "fs line",   "fs release", "serial rx",
					 "serial tx", "tick",	    "guidance"};

static const char *kind_name(uint8_t kind)
{
	return kind < sizeof(kind_names) / sizeof(kind_names[0]) ? kind_names[kind] : "unknown";
}

/* Appends to the step's output buffer (printed after the step, so that no stdio runs inside
 * the firmware's calls and the stack probe measures the firmware, not printf). */
static void emit(struct replay *rp, const char *s)
{
	size_t n = strlen(s);

	for (size_t i = 0; i < n; i++) {
		uint32_t c = (uint8_t)s[i];

		rp->crc ^= c;
		for (int b = 0; b < 8; b++) {
			rp->crc = (rp->crc >> 1) ^ (0xEDB88320u & (0u - (rp->crc & 1u)));
		}
		if (rp->out_len == sizeof(rp->out)) {
			flush(rp);
		}
		rp->out[rp->out_len++] = s[i];
	}
}

/* Formats a letter and a byte as "<letter><hex><hex>" into tok (4 bytes). */
static void hex_token(char tok[4], char letter, uint8_t v)
{
	static const char hex[] = "0123456789ABCDEF";

	tok[0] = letter;
	tok[1] = hex[v >> 4];
	tok[2] = hex[v & 0xfu];
	tok[3] = '\0';
}

static void emit_token(struct replay *rp, const char *tok)
{
	if (!rp->dirty) {
		char head[12];
		uint32_t t = rp->step_us;
		int i = (int)sizeof(head) - 1;

		head[i] = '\0';
		do {
			head[--i] = (char)('0' + (int)(t % 10u));
			t /= 10u;
		} while (t != 0u);
		emit(rp, head + i);
		rp->dirty = true;
	}
	emit(rp, " ");
	emit(rp, tok);
}

/* Loads the next record into rp->next; false at the end of the file or on a bad record. */
static bool peek(struct replay *rp)
{
	uint8_t raw[OA_VECTOR_RECORD_LEN];

	if (rp->have) {
		return true;
	}
	if (rp->eof || rp->bad_file) {
		return false;
	}
	if (fread(raw, 1, sizeof(raw), rp->f) != sizeof(raw)) {
		rp->eof = true;
		return false;
	}
	oa_vector_decode(raw, &rp->next);
	if (rp->next.kind == OA_VECTOR_FS_LINE && rp->next.result == 0) {
		if (rp->next.len > sizeof(rp->line) ||
		    fread(rp->line, 1, rp->next.len, rp->f) != rp->next.len) {
			rp->bad_file = true;
			printf("replay: record %ld: line of %u pixels truncated or too long\n",
			       rp->record, (unsigned)rp->next.len);
			return false;
		}
	}
	rp->have = true;
	return true;
}

static void diverge(struct replay *rp, const char *what, unsigned a, unsigned b)
{
	if (!rp->diverged) {
		rp->diverged = true;
		flush(rp);
		printf("\nreplay: DIVERGED at record %ld (step at %lu us): the firmware did %s "
		       "(%u, %u), the recording has %s (%u, %u)\n",
		       rp->record, (unsigned long)rp->step_us, what, a, b,
		       rp->have ? kind_name(rp->next.kind) : "nothing more",
		       rp->have ? (unsigned)rp->next.port : 0u,
		       rp->have ? (unsigned)rp->next.value : 0u);
	}
}

/* Consumes the next record if it is of `kind`; else records the divergence. */
static bool take(struct replay *rp, uint8_t kind, const char *what, unsigned a, unsigned b)
{
	if (rp->diverged || !peek(rp) || rp->next.kind != kind) {
		diverge(rp, what, a, b);
		return false;
	}
	rp->have = false;
	rp->record++;
	return true;
}

static void rp_pia_write(void *ctx, enum oa_pia_port port, uint8_t value)
{
	struct replay *rp = ctx;
	char tok[5];

	hex_token(tok + 1, '0', value);
	tok[0] = 'W';
	tok[1] = (char)('0' + (int)port);
	emit_token(rp, tok);
	if (take(rp, OA_VECTOR_PIA_WRITE, "pia write", (unsigned)port, value) &&
	    (rp->next.port != (uint8_t)port || rp->next.value != value)) {
		diverge(rp, "pia write", (unsigned)port, value);
	}
}

static uint8_t rp_pia_read(void *ctx, enum oa_pia_port port)
{
	struct replay *rp = ctx;

	if (!take(rp, OA_VECTOR_PIA_READ, "pia read", (unsigned)port, 0u)) {
		return 0u;
	}
	if (rp->next.port != (uint8_t)port) {
		diverge(rp, "pia read", (unsigned)port, 0u);
		return 0u;
	}
	return rp->next.value;
}

static int rp_fs_freeze(void *ctx)
{
	struct replay *rp = ctx;

	if (!take(rp, OA_VECTOR_FS_FREEZE, "fs freeze", 0u, 0u)) {
		return -OA_EIO;
	}
	return (int)rp->next.result;
}

static int rp_fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct replay *rp = ctx;

	if (!take(rp, OA_VECTOR_FS_LINE, "fs line", row, len)) {
		return -OA_EIO;
	}
	if (rp->next.row != row || rp->next.len != len) {
		diverge(rp, "fs line", row, len);
		return -OA_EIO;
	}
	if (rp->next.result == 0) {
		memcpy(line, rp->line, len);
	}
	return (int)rp->next.result;
}

static void rp_fs_release(void *ctx)
{
	struct replay *rp = ctx;

	emit_token(rp, "R");
	(void)take(rp, OA_VECTOR_FS_RELEASE, "fs release", 0u, 0u);
}

static int rp_serial_getc(void *ctx)
{
	struct replay *rp = ctx;

	if (!take(rp, OA_VECTOR_SERIAL_RX, "serial rx", 0u, 0u)) {
		return -OA_EAGAIN;
	}
	return (int)rp->next.result;
}

static int rp_serial_putc(void *ctx, uint8_t c)
{
	struct replay *rp = ctx;
	char tok[4];

	hex_token(tok, 'T', c);
	emit_token(rp, tok);
	if (!take(rp, OA_VECTOR_SERIAL_TX, "serial tx", c, 0u)) {
		return 0;
	}
	if (rp->next.value != c) {
		diverge(rp, "serial tx", c, 0u);
	}
	return (int)rp->next.result;
}

/* The guidance sensor: the recorded reading (a vector without guidance records has a
 * firmware that never read the sensor in it). */
static int rp_guidance_read(void *ctx, bool *detected, int16_t *offset_mm)
{
	struct replay *rp = ctx;

	*detected = false;
	*offset_mm = 0;
	if (!take(rp, OA_VECTOR_GUIDANCE, "guidance", 0u, 0u)) {
		return 0;
	}
	*detected = rp->next.value != 0u;
	*offset_mm = (int16_t)rp->next.result;
	return 0;
}

static const struct oa_pia_ops rp_pia_ops = {rp_pia_write, rp_pia_read};
/* The letterbox op over the line reader above, as a line-by-line store implements it. */
static int rp_fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
				struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, rp_fs_read_line, row0, rows_log2, out);
}

static const struct oa_framestore_ops rp_fs_ops = {rp_fs_freeze, rp_fs_read_letterbox,
						   rp_fs_release};
static const struct oa_serial_ops rp_serial_ops = {rp_serial_getc, rp_serial_putc};
static const struct oa_guidance_ops rp_guidance_ops = {rp_guidance_read};

/* Reads the header and applies its configuration overrides; 0 or a message printed. */
static int read_header(struct replay *rp, struct oa_app_cfg *cfg)
{
	uint8_t head[OA_VECTOR_MAGIC_LEN + 4u];
	uint32_t n;

	if (fread(head, 1, sizeof(head), rp->f) != sizeof(head) ||
	    memcmp(head, OA_VECTOR_MAGIC, OA_VECTOR_MAGIC_LEN) != 0) {
		printf("replay: not a vector file (magic OAVEC1 missing)\n");
		return -1;
	}
	n = oa_vector_get_u32(head + OA_VECTOR_MAGIC_LEN);
	if (n > OA_VECTOR_MAX_OVERRIDES) {
		printf("replay: %lu overrides, at most %u\n", (unsigned long)n,
		       OA_VECTOR_MAX_OVERRIDES);
		return -1;
	}
	for (uint32_t i = 0; i < n; i++) {
		uint8_t ov[OA_VECTOR_NAME_LEN + 4u];
		char name[OA_VECTOR_NAME_LEN + 1u];
		int32_t value;
		int err;

		if (fread(ov, 1, sizeof(ov), rp->f) != sizeof(ov)) {
			printf("replay: override %lu truncated\n", (unsigned long)i);
			return -1;
		}
		memcpy(name, ov, OA_VECTOR_NAME_LEN);
		name[OA_VECTOR_NAME_LEN] = '\0';
		value = (int32_t)oa_vector_get_u32(ov + OA_VECTOR_NAME_LEN);
		err = oa_app_cfg_set(cfg, name, value);
		if (err != 0) {
			printf("replay: override %s = %ld rejected: %s\n", name, (long)value,
			       oa_strerror(err));
			return -1;
		}
		printf("config %s = %ld\n", name, (long)value);
	}
	return 0;
}

int main(int argc, char **argv)
{
	static struct replay rp;
	static struct oa_app_cfg cfg;
	static struct oa_app app;
	struct oa_app_board board;
	const char *path = argc > 1 ? argv[1] : "replay.oav";
	uint32_t scans = 0, seq = 0, stack_max = 0;
	struct oa_avoid last_avoid;
	char tok[48];

	rp.crc = 0xFFFFFFFFu;
	rp.f = fopen(path, "rb");
	if (rp.f == NULL) {
		printf("replay: cannot open %s\n", path);
		return 2;
	}
	oa_app_cfg_default(&cfg);
	if (read_header(&rp, &cfg) != 0) {
		return 2;
	}
	board.pia.ops = &rp_pia_ops;
	board.pia.ctx = &rp;
	board.fs.ops = &rp_fs_ops;
	board.fs.ctx = &rp;
	board.serial.ops = &rp_serial_ops;
	board.serial.ctx = &rp;
	if (oa_app_init(&app, &cfg, &board) != 0) {
		printf("replay: oa_app_init failed\n");
		return 2;
	}
	{
		/* the sil board's guidance sensor, as the recording rig attaches it */
		const struct oa_guidance g = {&rp_guidance_ops, &rp};

		(void)oa_app_use_guidance(&app, &g);
	}
	/* oa_app_init's own bus cycles come before the first tick: a line of their own. */
	if (rp.dirty) {
		emit(&rp, "\n");
		rp.dirty = false;
	}
	flush(&rp);
	memcpy(&last_avoid, oa_app_avoid(&app), sizeof(last_avoid));
	while (!rp.diverged && peek(&rp)) {
		const struct oa_avoid *av;
		uint32_t s;

		if (rp.next.kind != OA_VECTOR_TICK) {
			diverge(&rp, "nothing (waits for the next tick)", 0u, 0u);
			break;
		}
		rp.step_us = rp.next.now_us;
		rp.have = false;
		rp.record++;
		rp.steps++;
		replay_stack_paint();
		(void)oa_app_step(&app, rp.step_us);
		stack_max = replay_stack_used() > stack_max ? replay_stack_used() : stack_max;
		if (oa_app_get_counts(&app)->scans != scans) {
			const struct oa_vision_result *r = oa_app_last_scan(&app);

			scans = oa_app_get_counts(&app)->scans;
			snprintf(tok, sizeof(tok), "S%d%d%d:%u:%u:%u", r->left, r->centre, r->right,
				 (unsigned)r->code_count, (unsigned)r->leftmost_col,
				 (unsigned)r->rightmost_col);
			emit_token(&rp, tok);
		}
		if (oa_app_last_event(&app, &s) != OA_APP_EVENT_NONE && s != seq) {
			seq = s;
			snprintf(tok, sizeof(tok), "E%d", (int)oa_app_last_event(&app, NULL));
			emit_token(&rp, tok);
		}
		av = oa_app_avoid(&app);
		if (av->phase != last_avoid.phase ||
		    av->nav.heading_steps != last_avoid.nav.heading_steps ||
		    av->nav.deviation_u != last_avoid.nav.deviation_u ||
		    av->pending != last_avoid.pending) {
			snprintf(tok, sizeof(tok), "A%d:%d:%d:%d", (int)av->phase,
				 (int)av->nav.heading_steps, (int)av->nav.deviation_u,
				 (int)av->pending);
			emit_token(&rp, tok);
			memcpy(&last_avoid, av, sizeof(last_avoid));
		}
		if (rp.dirty) {
			emit(&rp, "\n");
			rp.dirty = false;
		}
		flush(&rp);
	}
	flush(&rp);
	fclose(rp.f);
	if (rp.bad_file) {
		return 2;
	}
	/* Not part of the compared stream: the host has no probe (0), the target measures. */
	if (stack_max > 0u) {
		fprintf(stderr, "replay: deepest stack of one oa_app_step(): %lu bytes\n",
			(unsigned long)stack_max);
	}
	printf("replay: %ld records, %ld steps, final state %s, stream crc32 0x%08lX: %s\n",
	       rp.record, rp.steps, oa_app_state_name(oa_app_get_state(&app)),
	       (unsigned long)(rp.crc ^ 0xFFFFFFFFu),
	       rp.diverged ? "DIVERGED from the recording" : "identical to the recording");
	return rp.diverged ? 1 : 0;
}
