/* The sil board: HAL ops over the harness's callbacks (see oa_board_sil.h). */
#include "oa_board_sil.h"

#include <string.h>

#include "oa/err.h"
#include "oa/framestore.h"

static void tap_emit(const struct oa_board_sil *b, const struct oa_board_sil_io *io)
{
	if (b->tap != NULL) {
		b->tap(b->tap_ctx, io);
	}
}

static void tap_simple(const struct oa_board_sil *b, enum oa_board_sil_io_kind kind, uint8_t port,
		       uint8_t value, int32_t result)
{
	struct oa_board_sil_io io;

	if (b->tap == NULL) {
		return; /* nothing listens: the record is not built (7 million PIA accesses a run)
			 */
	}
	memset(&io, 0, sizeof(io));
	io.kind = kind;
	io.port = port;
	io.value = value;
	io.result = result;
	tap_emit(b, &io);
}

static void pia_write(void *ctx, enum oa_pia_port port, uint8_t value)
{
	struct oa_board_sil *b = ctx;

	b->downstream.ops->write(b->downstream.ctx, port, value);
	tap_simple(b, OA_BOARD_SIL_IO_PIA_WRITE, (uint8_t)port, value, 0);
}

static uint8_t pia_read(void *ctx, enum oa_pia_port port)
{
	struct oa_board_sil *b = ctx;
	uint8_t v = b->downstream.ops->read(b->downstream.ctx, port);

	tap_simple(b, OA_BOARD_SIL_IO_PIA_READ, (uint8_t)port, v, 0);
	return v;
}

static int fs_freeze(void *ctx)
{
	struct oa_board_sil *b = ctx;
	int rc;

	if (b->frozen) {
		rc = 0; /* already held: the same frame stays frozen */
	} else if (!b->fresh) {
		rc = -OA_EAGAIN;
	} else {
		b->frozen = true;
		b->fresh = false;
		rc = 0;
	}
	tap_simple(b, OA_BOARD_SIL_IO_FS_FREEZE, 0, 0, rc);
	return rc;
}

static int fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct oa_board_sil *b = ctx;
	struct oa_board_sil_io io;
	int rc = 0;

	if (line == NULL || row >= OA_BOARD_SIL_FRAME_PX || len > OA_BOARD_SIL_FRAME_PX) {
		rc = -OA_EINVAL;
	} else if (!b->frozen) {
		rc = -OA_EIO;
	} else {
		memcpy(line, &b->store[(uint32_t)row * OA_BOARD_SIL_FRAME_PX], len);
	}
	memset(&io, 0, sizeof(io));
	io.kind = OA_BOARD_SIL_IO_FS_LINE;
	io.row = row;
	io.len = len;
	io.line = rc == 0 ? line : NULL;
	io.result = rc;
	tap_emit(b, &io);
	return rc;
}

int oa_board_sil_read_line(struct oa_board_sil *b, uint16_t row, uint8_t *line, uint16_t len)
{
	return fs_read_line(b, row, line, len);
}

/* The letterbox line by line through fs_read_line(), so the tap sees one FS_LINE record per
 * row exactly as when the driver read the lines itself (the replay vectors are unchanged). */
static int fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
			     struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, fs_read_line, row0, rows_log2, out);
}

static void fs_release(void *ctx)
{
	struct oa_board_sil *b = ctx;

	b->frozen = false;
	tap_simple(b, OA_BOARD_SIL_IO_FS_RELEASE, 0, 0, 0);
}

static int serial_getc(void *ctx)
{
	struct oa_board_sil *b = ctx;
	int rc = -OA_EAGAIN;
	uint8_t c = 0;

	if (b->rx_count > 0u) {
		c = b->rx[b->rx_head];
		b->rx_head = (uint16_t)((b->rx_head + 1u) % OA_BOARD_SIL_RX_SIZE);
		b->rx_count--;
		rc = c;
	}
	tap_simple(b, OA_BOARD_SIL_IO_SERIAL_RX, 0, c, rc);
	return rc;
}

static int serial_putc(void *ctx, uint8_t c)
{
	struct oa_board_sil *b = ctx;
	int rc = -OA_EAGAIN;

	if (b->tx_count < OA_BOARD_SIL_TX_SIZE) {
		uint32_t tail = ((uint32_t)b->tx_head + b->tx_count) % OA_BOARD_SIL_TX_SIZE;

		b->tx[tail] = c;
		b->tx_count++;
		rc = 0;
	}
	tap_simple(b, OA_BOARD_SIL_IO_SERIAL_TX, 0, c, rc);
	return rc;
}

static const struct oa_pia_ops sil_pia_ops = {
    .write = pia_write,
    .read = pia_read,
};

static const struct oa_framestore_ops sil_fs_ops = {
    .freeze = fs_freeze,
    .read_letterbox = fs_read_letterbox,
    .release = fs_release,
};

static const struct oa_serial_ops sil_serial_ops = {
    .getc = serial_getc,
    .putc = serial_putc,
};

int oa_board_sil_init(struct oa_board_sil *b, const struct oa_pia *downstream,
		      oa_board_sil_tap_fn tap, void *tap_ctx)
{
	if (b == NULL || downstream == NULL || downstream->ops == NULL ||
	    downstream->ops->write == NULL || downstream->ops->read == NULL) {
		return -OA_EINVAL;
	}
	memset(b, 0, sizeof(*b));
	memset(b->nv, 0xFF, sizeof(b->nv));
	b->downstream = *downstream;
	b->tap = tap;
	b->tap_ctx = tap_ctx;
	return 0;
}

static int sil_nv_read(void *ctx, uint8_t *buf, uint16_t len)
{
	const struct oa_board_sil *b = ctx;

	if (buf == NULL || len > sizeof(b->nv)) {
		return -OA_EIO;
	}
	memcpy(buf, b->nv, len);
	return 0;
}

static int sil_nv_write(void *ctx, const uint8_t *buf, uint16_t len)
{
	struct oa_board_sil *b = ctx;

	if (buf == NULL || len > sizeof(b->nv)) {
		return -OA_EIO;
	}
	memset(b->nv, 0xFF, sizeof(b->nv));
	memcpy(b->nv, buf, len);
	b->nv_writes++;
	return 0;
}

static const struct oa_nvpage_ops sil_nv_ops = {sil_nv_read, sil_nv_write};

struct oa_nvpage oa_board_sil_nvpage(struct oa_board_sil *b)
{
	struct oa_nvpage p = {&sil_nv_ops, b};

	return p;
}

static int sil_bumper_read(void *ctx, bool *active)
{
	const struct oa_board_sil *b = ctx;

	*active = b->bumper;
	return 0;
}

static const struct oa_input_ops sil_bumper_ops = {sil_bumper_read};

struct oa_input oa_board_sil_bumper(struct oa_board_sil *b)
{
	struct oa_input in = {&sil_bumper_ops, b};

	return in;
}

void oa_board_sil_set_bumper(struct oa_board_sil *b, bool active)
{
	b->bumper = active;
}

static int sil_relay_write(void *ctx, bool active)
{
	struct oa_board_sil *b = ctx;

	b->drive_power = active;
	b->relay_writes++;
	return 0;
}

static const struct oa_output_ops sil_relay_ops = {sil_relay_write};

struct oa_output oa_board_sil_drive_relay(struct oa_board_sil *b)
{
	struct oa_output out = {&sil_relay_ops, b};

	return out;
}

static int sil_guidance_read(void *ctx, bool *detected, int16_t *offset_mm)
{
	const struct oa_board_sil *b = ctx;

	*detected = b->wire_detected;
	*offset_mm = b->wire_offset_mm;
	tap_simple(b, OA_BOARD_SIL_IO_GUIDANCE, 0, b->wire_detected ? 1u : 0u, b->wire_offset_mm);
	return 0;
}

static const struct oa_guidance_ops sil_guidance_ops = {sil_guidance_read};

struct oa_guidance oa_board_sil_guidance(struct oa_board_sil *b)
{
	struct oa_guidance g = {&sil_guidance_ops, b};

	return g;
}

void oa_board_sil_set_guidance(struct oa_board_sil *b, bool detected, int16_t offset_mm)
{
	b->wire_detected = detected;
	b->wire_offset_mm = offset_mm;
}

struct oa_pia oa_board_sil_pia(struct oa_board_sil *b)
{
	struct oa_pia p = {&sil_pia_ops, b};

	return p;
}

struct oa_framestore oa_board_sil_framestore(struct oa_board_sil *b)
{
	struct oa_framestore f = {&sil_fs_ops, b};

	return f;
}

struct oa_serial oa_board_sil_serial(struct oa_board_sil *b)
{
	struct oa_serial s = {&sil_serial_ops, b};

	return s;
}

int oa_board_sil_capture_rows(struct oa_board_sil *b, const uint8_t *px, uint16_t row0,
			      uint16_t rows)
{
	const uint32_t from = (uint32_t)row0 * OA_BOARD_SIL_FRAME_PX;
	const uint32_t n = (uint32_t)rows * OA_BOARD_SIL_FRAME_PX;

	if (b == NULL || px == NULL || (uint32_t)row0 + rows > OA_BOARD_SIL_FRAME_PX) {
		return -OA_EINVAL;
	}
	if (b->frozen) {
		b->frames_dropped++;
		return -OA_EBUSY;
	}
	memcpy(&b->store[from], &px[from], n);
	b->fresh = true;
	b->has_frame = true;
	b->frames_captured++;
	return 0;
}

int oa_board_sil_capture(struct oa_board_sil *b, const uint8_t *px)
{
	return oa_board_sil_capture_rows(b, px, 0u, OA_BOARD_SIL_FRAME_PX);
}

bool oa_board_sil_is_frozen(const struct oa_board_sil *b)
{
	return b->frozen;
}

int oa_board_sil_serial_feed(struct oa_board_sil *b, uint8_t c)
{
	uint32_t tail;

	if (b->rx_count >= OA_BOARD_SIL_RX_SIZE) {
		return -OA_EAGAIN;
	}
	tail = ((uint32_t)b->rx_head + b->rx_count) % OA_BOARD_SIL_RX_SIZE;
	b->rx[tail] = c;
	b->rx_count++;
	return 0;
}

int oa_board_sil_serial_take(struct oa_board_sil *b)
{
	uint8_t c;

	if (b->tx_count == 0u) {
		return -OA_EAGAIN;
	}
	c = b->tx[b->tx_head];
	b->tx_head = (uint16_t)((b->tx_head + 1u) % OA_BOARD_SIL_TX_SIZE);
	b->tx_count--;
	return c;
}

void oa_board_sil_tick(struct oa_board_sil *b, uint32_t now_us)
{
	struct oa_board_sil_io io;

	memset(&io, 0, sizeof(io));
	io.kind = OA_BOARD_SIL_IO_TICK;
	io.now_us = now_us;
	tap_emit(b, &io);
}
