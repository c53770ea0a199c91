/**
 * @file
 * @brief The mps2-an386 board's HAL: the 8255 PIA and the frame store as memory-mapped
 *        devices on the board's external bus, the serial line on the semihosting console and
 *        UART0, the tick from the APB timer 0. See README.md for the memory map.
 *
 * All state is in `struct oa_board`, owned by main. Nothing blocks: the serial transmitter
 * always accepts (semihosting writes complete before returning), the receiver answers
 * -OA_EAGAIN when UART0 holds no byte.
 */
#ifndef OA_BOARD_MPS2_AN386_H
#define OA_BOARD_MPS2_AN386_H

#include <stdint.h>

#include "oa/app.h"

/** @brief External bus window of the 8255: ports A, B, C and control, one per 32-bit word. */
#define OA_BOARD_PIA_BASE 0x21010000u
/** @brief Address step between the 8255's registers (A1:A0 wired to bus A3:A2). */
#define OA_BOARD_PIA_STRIDE 4u
/** @brief Frame store memory window: 256 x 256 bytes, row-major, row 0 at the top. */
#define OA_BOARD_FS_BASE 0x21000000u
/** @brief Frame store capture counter (read): +1 for every complete frame captured. */
#define OA_BOARD_FS_SEQ (OA_BOARD_FS_BASE + 0x10000u - 8u)
/** @brief Frame store control (write): 1 freezes the store, 0 lets the digitiser capture. */
#define OA_BOARD_FS_CTRL (OA_BOARD_FS_BASE + 0x10000u - 4u)
/** @brief CMSDK APB UART0 (receive side of the terminal line). */
#define OA_BOARD_UART0_BASE 0x40004000u
/** @brief CMSDK APB timer 0: the tick source. */
#define OA_BOARD_TIMER0_BASE 0x40000000u
/** @brief Clock of the APB timer: the board's 25 MHz system clock. */
#define OA_BOARD_TIMER_HZ 25000000u
/**
 * @brief The emulated flash page: the last 1 KiB of the SSRAM used as flash, outside every
 *        image. Bytes are kept inverted, so the zero-filled memory of a fresh QEMU reads as
 *        erased flash (FFh).
 */
#define OA_BOARD_NV_BASE 0x003FFC00u
/**
 * @brief FPGA IO BUTTON register (read): bit 0 is the bumper's contact (active high) on this
 *        board; QEMU models the register (reads 0: no contact).
 */
#define OA_BOARD_FPGAIO_BUTTON 0x40028008u
/**
 * @brief FPGA IO LED register (read/write): bit 0 drives the drive-power relay's coil on this
 *        board (1: energised, the drives powered; 0 at reset: open). QEMU models the register.
 */
#define OA_BOARD_FPGAIO_LED 0x40028000u
/** @brief Size of the emulated flash page, bytes. */
#define OA_BOARD_NV_SIZE 1024u
/** @brief CMSDK APB watchdog (QEMU 7.2 emulates it on mps2-an386; its interrupt is the NMI). */
#define OA_BOARD_WDOG_BASE 0x40008000u
/** @brief WDOGCLK: the board's 25 MHz system clock. */
#define OA_BOARD_WDOG_HZ 25000000u
/**
 * @brief The firmware image's watchdog timeout: the NMI after this long without a kick, the
 *        reset output (QEMU: a system reset) after twice this long.
 *
 * A step takes about 1 ms; the supervisor's own step watchdog (::OA_APP_STEP_WATCHDOG_US,
 * 200 ms) faults a slow loop first. Without `-icount` QEMU runs the watchdog on host time, and
 * a loaded host can stall it for tens of milliseconds, hence the margin.
 */
#define OA_BOARD_WDOG_TIMEOUT_US 500000u

/** @brief The board's state: the bus windows and the devices' bookkeeping. */
struct oa_board {
	volatile uint32_t *pia;	    /**< 8255 registers, OA_BOARD_PIA_STRIDE apart */
	const volatile uint8_t *fs; /**< frame store pixels */
	volatile uint32_t *fs_seq;  /**< capture counter */
	volatile uint32_t *fs_ctrl; /**< freeze control */
	volatile uint32_t *uart;    /**< UART0 registers */
	volatile uint32_t *timer;   /**< timer 0 registers */
	uint32_t fs_released_seq;   /**< capture counter when the store was last released */
	uint32_t fs_frozen_seq;	    /**< capture counter of the frozen frame */
	uint8_t fs_frozen;	    /**< 1 while the store is frozen */
	int32_t stdout_handle;	    /**< semihosting handle of the console, or -1 */
	uint32_t timer_last;	    /**< timer value at the last oa_board_now_us() */
	uint32_t timer_rem_ticks;   /**< ticks not yet counted as a whole microsecond */
	uint32_t now_us;	    /**< the free-running microsecond clock */
	volatile uint8_t *nv;	    /**< the emulated flash page, bytes inverted */
	volatile uint32_t *button;  /**< FPGA IO BUTTON register: the bumper */
	volatile uint32_t *wdog;    /**< watchdog registers */
};

/**
 * @brief Set up the board (timer running, UART0 receiver on, console opened) and fill the
 *        firmware's view of it.
 * @param[out] b     board state.
 * @param[out] board the PIA, frame store and serial ops for oa_app_init().
 */
void oa_board_init(struct oa_board *b, struct oa_app_board *board);

/**
 * @brief The emulated flash page, for oa_app_use_nvpage().
 * @param[in] b board state (after oa_board_init()).
 * @return a page on OA_BOARD_NV_BASE; ctx is @p b.
 */
struct oa_nvpage oa_board_nvpage(struct oa_board *b);

/**
 * @brief The bumper input, for oa_app_use_bumper().
 * @param[in] b board state (after oa_board_init()).
 * @return an input on bit 0 of OA_BOARD_FPGAIO_BUTTON; ctx is @p b.
 */
struct oa_input oa_board_bumper(struct oa_board *b);

/**
 * @brief The drive-power relay output, for oa_app_use_drive_relay().
 * @param[in] b board state (after oa_board_init()).
 * @return an output on bit 0 of OA_BOARD_FPGAIO_LED; ctx is @p b.
 */
struct oa_output oa_board_drive_relay(struct oa_board *b);

/**
 * @brief Start the hardware watchdog: unlock, load, interrupt and reset enabled, lock.
 *
 * Without a kick the counter reaches 0 after @p timeout_us and raises its interrupt, wired
 * to the NMI (the vector table's fault handler: `FAULT: exception 02`, exit status 120 under
 * QEMU); still not kicked after another @p timeout_us, its reset output resets the system.
 * @param[in,out] b board state (after oa_board_init()).
 * @param[in] timeout_us microseconds, 1 .. 171 000 000.
 */
void oa_board_watchdog_start(struct oa_board *b, uint32_t timeout_us);

/**
 * @brief Kick the watchdog: reload its counter (and clear its interrupt).
 * @param[in,out] b board state.
 */
void oa_board_watchdog_kick(struct oa_board *b);

/**
 * @brief The guidance sensor (the host's wire pick-up), for oa_app_use_guidance().
 *
 * A stub: this board has no pick-up input, so the sensor always reads "wire not detected".
 * With it, SAFE's final approach never hands the drives back after an avoidance: it runs its
 * bounded search and halts with ::OA_APP_EVENT_FAILED_WIRE (the safe side). A real unit wires
 * the host's pick-up signal here.
 * @param[in] b board state (after oa_board_init()).
 * @return a sensor that always reads not detected; ctx is @p b.
 */
struct oa_guidance oa_board_guidance(struct oa_board *b);

/**
 * @brief Read the tick: the free-running microsecond clock (wraps at 2^32).
 * @param[in,out] b board state.
 * @return microseconds since oa_board_init().
 */
uint32_t oa_board_now_us(struct oa_board *b);

#endif /* OA_BOARD_MPS2_AN386_H */
