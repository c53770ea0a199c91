#include "fakes.h"

#include <stdio.h>
#include <string.h>

#include "oa/err.h"
#include "oa/framestore.h"
#include "oa_test.h"

void fake_serial_reset(struct fake_serial *s)
{
	memset(s, 0, sizeof(*s));
	s->tx_room = -1;
}

static int ser_getc(void *ctx)
{
	struct fake_serial *s = ctx;

	if (s->rx_pos >= s->rx_len) {
		return -OA_EAGAIN;
	}
	return s->rx[s->rx_pos++];
}

static int ser_putc(void *ctx, uint8_t c)
{
	struct fake_serial *s = ctx;

	if (s->tx_room == 0 || s->tx_len >= FAKE_TX_MAX) {
		return -OA_EAGAIN;
	}
	if (s->tx_room > 0) {
		s->tx_room--;
	}
	s->tx[s->tx_len++] = c;
	return 0;
}

static const struct oa_serial_ops ser_ops = {ser_getc, ser_putc};

struct oa_serial fake_serial_bind(struct fake_serial *s)
{
	struct oa_serial p;

	p.ops = &ser_ops;
	p.ctx = s;
	return p;
}

void fake_serial_feed(struct fake_serial *s, const char *bytes, size_t n)
{
	if (s->rx_pos == s->rx_len) {
		s->rx_pos = s->rx_len = 0;
	}
	while (n-- > 0 && s->rx_len < FAKE_RX_MAX) {
		s->rx[s->rx_len++] = (uint8_t)*bytes++;
	}
}

static void show(const uint8_t *b, size_t n)
{
	size_t i;

	for (i = 0; i < n; i++) {
		if (b[i] >= 32 && b[i] < 127) {
			putchar(b[i]);
		} else {
			printf("<%02X>", b[i]);
		}
	}
	putchar('\n');
}

void fake_serial_expect(struct fake_serial *s, const char *want, size_t n, const char *what)
{
	if (s->tx_len != n || memcmp(s->tx, want, n) != 0) {
		printf("%s: serial bytes differ (%u sent, %u wanted)\n  got:  ", what,
		       (unsigned)s->tx_len, (unsigned)n);
		show(s->tx, s->tx_len);
		printf("  want: ");
		show((const uint8_t *)want, n);
		oa_test_failures++;
	}
}

void fake_serial_clear_tx(struct fake_serial *s)
{
	s->tx_len = 0;
}

void fake_fs_reset(struct fake_fs *f)
{
	memset(f, 0, sizeof(*f));
}

uint8_t fake_view_px(enum fake_view v, uint16_t col)
{
	uint16_t lo = 0, hi = 0;

	switch (v) {
	case VIEW_LEFT:
		lo = 0;
		hi = 80;
		break;
	case VIEW_CENTRE:
		lo = 90;
		hi = 160;
		break;
	case VIEW_RIGHT:
		lo = 180;
		hi = 256;
		break;
	case VIEW_BOARD:
		/* the coded pattern: two narrow bars then a long gap, period 16 */
		return (uint8_t)((col % 16u < 3u || (col % 16u >= 6u && col % 16u < 9u)) ? 220
											 : 30);
	case VIEW_CLEAR:
	default:
		return 30;
	}
	if (col >= lo && col < hi && (col - lo) % 10u < 5u) {
		return 220;
	}
	return 30;
}

static int fs_freeze(void *ctx)
{
	struct fake_fs *f = ctx;

	if (!f->ready) {
		return -OA_EAGAIN;
	}
	if (f->freeze_err != 0) {
		return f->freeze_err;
	}
	f->ready = false;
	f->frozen = true;
	f->freezes++;
	return 0;
}

static int fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	struct fake_fs *f = ctx;
	uint16_t c;

	if (!f->frozen) {
		return -OA_EIO;
	}
	if (row >= 256u || len > 256u) {
		return -OA_EINVAL;
	}
	for (c = 0; c < len; c++) {
		line[c] = fake_view_px(f->view, c);
	}
	f->reads++;
	return 0;
}

static void fs_release(void *ctx)
{
	struct fake_fs *f = ctx;

	f->frozen = false;
	f->releases++;
}

/* The letterbox op over the line reader above, as a line-by-line store implements it. */
static int fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
			     struct oa_vision_result *out)
{
	return oa_framestore_letterbox_lines(ctx, fs_read_line, row0, rows_log2, out);
}

static const struct oa_framestore_ops fs_ops = {fs_freeze, fs_read_letterbox, fs_release};

struct oa_framestore fake_fs_bind(struct fake_fs *f)
{
	struct oa_framestore p;

	p.ops = &fs_ops;
	p.ctx = f;
	return p;
}
