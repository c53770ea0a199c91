#include "board.h"

#include "oa/err.h"
#include "semihost.h"

/* CMSDK APB UART: DATA, STATE (bit 1 RX full), CTRL (bit 1 RX enable), BAUDDIV. */
#define UART_DATA	  0u
#define UART_STATE	  1u
#define UART_CTRL	  2u
#define UART_BAUDDIV	  4u
#define UART_STATE_RXFULL 0x2u
#define UART_CTRL_TX_RX	  0x3u
/* 25 MHz / 9600 baud; QEMU accepts any divider of 16 or more. */
#define UART_BAUDDIV_9600 2604u

/* CMSDK APB timer: CTRL (bit 0 enable), VALUE (counts down), RELOAD. */
#define TIMER_CTRL	   0u
#define TIMER_VALUE	   1u
#define TIMER_RELOAD	   2u
#define TIMER_TICKS_PER_US (OA_BOARD_TIMER_HZ / 1000000u)

/* CMSDK APB watchdog (CMSDK TRM): LOAD, VALUE, CONTROL (bit 0 INTEN, bit 1 RESEN), INTCLR
 * (any write reloads and clears the interrupt); LOCK at 0xC00 (the key unlocks, anything else
 * locks). Word indices. */
#define WDOG_LOAD	  0u
#define WDOG_CONTROL	  2u
#define WDOG_INTCLR	  3u
#define WDOG_LOCK	  (0xC00u / 4u)
#define WDOG_CONTROL_ON	  0x3u
#define WDOG_UNLOCK_KEY	  0x1ACCE551u
#define WDOG_TICKS_PER_US (OA_BOARD_WDOG_HZ / 1000000u)

/* --- PIA: an 8255 on the external bus --------------------------------------------------- */

static void board_pia_write(void *ctx, enum oa_pia_port port, uint8_t value)
{
	struct oa_board *b = ctx;

	b->pia[(uint32_t)port * (OA_BOARD_PIA_STRIDE / 4u)] = value;
}

static uint8_t board_pia_read(void *ctx, enum oa_pia_port port)
{
	struct oa_board *b = ctx;

	return (uint8_t)(b->pia[(uint32_t)port * (OA_BOARD_PIA_STRIDE / 4u)] & 0xffu);
}

static const struct oa_pia_ops board_pia_ops = {
    board_pia_write,
    board_pia_read,
};

/* --- frame store: a memory window with a capture counter and a freeze line ------------- */

static int board_fs_freeze(void *ctx)
{
	struct oa_board *b = ctx;
	uint32_t seq = *b->fs_seq;

	if (seq == b->fs_released_seq) {
		return -OA_EAGAIN;
	}
	*b->fs_ctrl = 1u;
	b->fs_frozen_seq = seq;
	b->fs_frozen = 1u;
	return 0;
}

static int board_fs_read_letterbox(void *ctx, uint16_t row0, uint8_t rows_log2,
				   struct oa_vision_result *out)
{
	struct oa_board *b = ctx;

	if (rows_log2 > OA_VISION_ROWS_LOG2_MAX || row0 + (1u << rows_log2) > 256u) {
		return -OA_EINVAL;
	}
	if (b->fs_frozen == 0u) {
		return -OA_EIO;
	}
	/* Frozen, the store does not change until release, so it is read as plain memory:
	 * column by column in the store's window itself, no line copied. */
	return oa_vision_average((const uint8_t *)(uintptr_t)(b->fs + (uint32_t)row0 * 256u),
				 rows_log2, out->average);
}

static void board_fs_release(void *ctx)
{
	struct oa_board *b = ctx;

	b->fs_released_seq = b->fs_frozen_seq;
	b->fs_frozen = 0u;
	*b->fs_ctrl = 0u;
}

static const struct oa_framestore_ops board_fs_ops = {
    board_fs_freeze,
    board_fs_read_letterbox,
    board_fs_release,
};

/* --- serial: transmit on the semihosting console, receive from UART0 -------------------- */

static int board_serial_getc(void *ctx)
{
	struct oa_board *b = ctx;

	if ((b->uart[UART_STATE] & UART_STATE_RXFULL) == 0u) {
		return -OA_EAGAIN;
	}
	return (int)(b->uart[UART_DATA] & 0xffu);
}

static int board_serial_putc(void *ctx, uint8_t c)
{
	struct oa_board *b = ctx;

	/* The listing ends each message with a NUL for its terminal; a console shows none. */
	if (c != 0u && b->stdout_handle >= 0) {
		(void)oa_semihost_write(b->stdout_handle, &c, 1u);
	}
	return 0;
}

static const struct oa_serial_ops board_serial_ops = {
    board_serial_getc,
    board_serial_putc,
};

/* --- board ------------------------------------------------------------------------------ */

void oa_board_init(struct oa_board *b, struct oa_app_board *board)
{
	b->pia = (volatile uint32_t *)OA_BOARD_PIA_BASE;
	b->fs = (const volatile uint8_t *)OA_BOARD_FS_BASE;
	b->fs_seq = (volatile uint32_t *)OA_BOARD_FS_SEQ;
	b->fs_ctrl = (volatile uint32_t *)OA_BOARD_FS_CTRL;
	b->uart = (volatile uint32_t *)OA_BOARD_UART0_BASE;
	b->timer = (volatile uint32_t *)OA_BOARD_TIMER0_BASE;
	b->fs_released_seq = *b->fs_seq;
	b->fs_frozen_seq = b->fs_released_seq;
	b->fs_frozen = 0u;
	b->stdout_handle = oa_semihost_open_stdout();

	b->uart[UART_BAUDDIV] = UART_BAUDDIV_9600;
	b->uart[UART_CTRL] = UART_CTRL_TX_RX;

	b->timer[TIMER_CTRL] = 0u;
	b->timer[TIMER_RELOAD] = 0xffffffffu;
	b->timer[TIMER_VALUE] = 0xffffffffu;
	b->timer[TIMER_CTRL] = 1u;
	b->timer_last = b->timer[TIMER_VALUE];
	b->timer_rem_ticks = 0u;
	b->now_us = 0u;
	b->nv = (volatile uint8_t *)OA_BOARD_NV_BASE;
	b->button = (volatile uint32_t *)OA_BOARD_FPGAIO_BUTTON;

	board->pia.ops = &board_pia_ops;
	board->pia.ctx = b;
	board->fs.ops = &board_fs_ops;
	board->fs.ctx = b;
	board->serial.ops = &board_serial_ops;
	board->serial.ctx = b;
}

/* --- emulated flash page --------------------------------------------------------------- */

static int board_nv_read(void *ctx, uint8_t *buf, uint16_t len)
{
	struct oa_board *b = ctx;
	uint16_t i;

	if (buf == NULL || len > OA_BOARD_NV_SIZE) {
		return -OA_EIO;
	}
	for (i = 0; i < len; i++) {
		buf[i] = (uint8_t)~b->nv[i];
	}
	return 0;
}

static int board_nv_write(void *ctx, const uint8_t *buf, uint16_t len)
{
	struct oa_board *b = ctx;
	uint16_t i;

	if (buf == NULL || len > OA_BOARD_NV_SIZE) {
		return -OA_EIO;
	}
	for (i = 0; i < OA_BOARD_NV_SIZE; i++) {
		b->nv[i] = 0u; /* erase: FFh inverted */
	}
	for (i = 0; i < len; i++) {
		b->nv[i] = (uint8_t)~buf[i];
	}
	return 0;
}

static const struct oa_nvpage_ops board_nv_ops = {
    board_nv_read,
    board_nv_write,
};

struct oa_nvpage oa_board_nvpage(struct oa_board *b)
{
	struct oa_nvpage p;

	p.ops = &board_nv_ops;
	p.ctx = b;
	return p;
}

/* --- bumper ------------------------------------------------------------------------------ */

static int board_bumper_read(void *ctx, bool *active)
{
	struct oa_board *b = ctx;

	*active = (*b->button & 1u) != 0u;
	return 0;
}

static const struct oa_input_ops board_bumper_ops = {
    board_bumper_read,
};

struct oa_input oa_board_bumper(struct oa_board *b)
{
	struct oa_input in;

	in.ops = &board_bumper_ops;
	in.ctx = b;
	return in;
}

/* --- drive-power relay ------------------------------------------------------------------- */

static int board_relay_write(void *ctx, bool active)
{
	(void)ctx;
	/* bit 0 alone: the other LEDs are not used by this board */
	*(volatile uint32_t *)OA_BOARD_FPGAIO_LED = active ? 1u : 0u;
	return 0;
}

static const struct oa_output_ops board_relay_ops = {
    board_relay_write,
};

struct oa_output oa_board_drive_relay(struct oa_board *b)
{
	struct oa_output out;

	out.ops = &board_relay_ops;
	out.ctx = b;
	return out;
}

/* --- guidance sensor (stub) ----------------------------------------------------------- */

static int board_guidance_read(void *ctx, bool *detected, int16_t *offset_mm)
{
	(void)ctx;
	*detected = false;
	*offset_mm = 0;
	return 0;
}

static const struct oa_guidance_ops board_guidance_ops = {
    board_guidance_read,
};

struct oa_guidance oa_board_guidance(struct oa_board *b)
{
	struct oa_guidance g;

	g.ops = &board_guidance_ops;
	g.ctx = b;
	return g;
}

uint32_t oa_board_now_us(struct oa_board *b)
{
	uint32_t value = b->timer[TIMER_VALUE];
	/* The timer counts down and reloads 0xffffffff: the elapsed ticks are the wrap-safe
	 * difference, valid while oa_board_now_us() runs at least every 171 s. */
	uint32_t ticks = (b->timer_last - value) + b->timer_rem_ticks;

	b->timer_last = value;
	b->now_us += ticks / TIMER_TICKS_PER_US;
	b->timer_rem_ticks = ticks % TIMER_TICKS_PER_US;
	return b->now_us;
}

void oa_board_watchdog_start(struct oa_board *b, uint32_t timeout_us)
{
	b->wdog = (volatile uint32_t *)OA_BOARD_WDOG_BASE;
	b->wdog[WDOG_LOCK] = WDOG_UNLOCK_KEY;
	b->wdog[WDOG_LOAD] = timeout_us * WDOG_TICKS_PER_US;
	b->wdog[WDOG_CONTROL] = WDOG_CONTROL_ON;
	b->wdog[WDOG_LOCK] = 0u;
}

void oa_board_watchdog_kick(struct oa_board *b)
{
	b->wdog[WDOG_LOCK] = WDOG_UNLOCK_KEY;
	b->wdog[WDOG_INTCLR] = 1u;
	b->wdog[WDOG_LOCK] = 0u;
}
