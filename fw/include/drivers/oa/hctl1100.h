/**
 * @file
 * @brief HCTL-1100 motion-controller driver over the 8255 PIA (thesis 7.4, appendix 5).
 *
 * Two HCTL-1100s (motor A = right wheel, motor B = left wheel, as the listing names them)
 * sit on the motor board behind buffers. The board's HOST/8031 line (a port C bit) connects
 * their bus either to the host navigation computer or to the 8031's PIA (appendix A4.1).
 * Every register access is the listing's bus cycle done through the PIA ops only:
 *
 * - address (setregmc): the register address on port B, ALE pulsed low then high;
 * - write (writemc): the data on port B, CS low, R/W low, CS high (the chip takes the data),
 *   R/W high;
 * - read (readmc): buffer direction to "read", CS low and high with R/W high (the chip fetches
 *   the register), R/W low, OE low, port A read, OE high.
 *
 * Port C is written as a whole byte from a shadow (the listing's `contword`), so the
 * sequence on the bus is exactly the listing's; the two chip selects are never low together.
 *
 * Unlike the listing, whose setregmc takes the drives silently on every access, a register
 * access while the host owns the motor board is refused with -OA_EBUSY: the drives change
 * hands only through oa_hctl_take_drives() and oa_hctl_give_back_drives().
 *
 * No function waits. A trapezoidal move is started by oa_hctl_move_trapezoid() and polled with
 * oa_hctl_move_finished() on later steps.
 *
 * Units: positions are quadrature counts (`pos_counts`, 24-bit two's complement in the chip,
 * held sign-extended in int32_t); 2000 counts per motor-shaft revolution, 10000 per wheel
 * revolution. Velocities are counts per sample period; `vel_q12_4` has 4 fraction bits,
 * `accel_q8_8` is counts per sample period squared with 8 fraction bits.
 */
#ifndef OA_HCTL1100_H
#define OA_HCTL1100_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/pia.h"

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Port C bit 0: OE of motor B (active low). Wiring decoded from the listing. */
#define OA_HCTL_PC_OEB 0u
/** @brief Port C bit 1: HOST/8031 master select; high = host owns the drives. */
#define OA_HCTL_PC_HOST8031 1u
/** @brief Port C bit 2: data-buffer direction; high = 8031 writes (port B to the chips). */
#define OA_HCTL_PC_DDRWR 2u
/** @brief Port C bit 3: R/W line; low = write. */
#define OA_HCTL_PC_RW 3u
/** @brief Port C bit 4: ALE; the address is latched when it falls. */
#define OA_HCTL_PC_ALE 4u
/** @brief Port C bit 5: CS of motor B (active low). */
#define OA_HCTL_PC_CSB 5u
/** @brief Port C bit 6: CS of motor A (active low). */
#define OA_HCTL_PC_CSA 6u
/** @brief Port C bit 7: OE of motor A (active low). */
#define OA_HCTL_PC_OEA 7u

/** @brief Smallest 24-bit two's complement position, counts. */
#define OA_HCTL_POS_MIN (-8388608L)
/** @brief Largest 24-bit two's complement position, counts. */
#define OA_HCTL_POS_MAX 8388607L

/** @brief One of the two motor controllers on the board. */
enum oa_hctl_motor {
	OA_HCTL_MOTOR_A = 0, /**< chip A (CS A, OE A): the right wheel in the listing */
	OA_HCTL_MOTOR_B = 1, /**< chip B (CS B, OE B): the left wheel in the listing */
};

/** @brief Number of motor controllers the driver handles. */
#define OA_HCTL_NUM_MOTORS 2u

/** @brief Flags of the flag register R00H (bit 2-0 of a flag write). */
enum oa_hctl_flag {
	OA_HCTL_F0_PROFILE = 0,	     /**< trapezoidal profile in progress; cleared by the chip */
	OA_HCTL_F1_INIT_IDLE = 1,    /**< in Init/Idle; owned by the chip, never written */
	OA_HCTL_F2_UNIPOLAR = 2,     /**< unipolar motor-command output */
	OA_HCTL_F3_PROP_VEL = 3,     /**< proportional velocity control */
	OA_HCTL_F4_HOLD_COMMUT = 4,  /**< hold the commutator */
	OA_HCTL_F5_INTEGRAL_VEL = 5, /**< integral velocity control */
};

/** @brief Status register R07H: PWM sign-reversal inhibit on (writable). */
#define OA_HCTL_STATUS_SIGN_INHIBIT 0x01u
/** @brief Status register R07H: 4-phase commutator (writable). */
#define OA_HCTL_STATUS_4_PHASE 0x02u
/** @brief Status register R07H: full-count commutator counting (writable). */
#define OA_HCTL_STATUS_FULL_COUNTS 0x04u
/** @brief Status register R07H: F0, in trapezoidal profile (read only). */
#define OA_HCTL_STATUS_F0 0x10u
/** @brief Status register R07H: F1, in Init/Idle (read only). */
#define OA_HCTL_STATUS_F1 0x20u
/** @brief Status register R07H: STOP flag, 0 = STOP triggered (read only). */
#define OA_HCTL_STATUS_STOP_N 0x40u
/** @brief Status register R07H: LIMIT flag, 0 = LIMIT triggered (read only). */
#define OA_HCTL_STATUS_LIMIT_N 0x80u

/** @brief Largest trapezoid acceleration (R27H:R26H, 8.8): the chip takes 00h..7Fh whole. */
#define OA_HCTL_ACCEL_Q8_8_MAX 0x7FFFu
/** @brief Largest trapezoid maximum velocity (R28H), counts per sample period. */
#define OA_HCTL_MAX_VEL_COUNTS_MAX 0x7Fu
/** @brief Status register R07H bits 7-3: read only, must be 0 in a value written. */
#define OA_HCTL_STATUS_READ_ONLY_MASK 0xF8u
/** @brief Largest commutator ring value (R18H). */
#define OA_HCTL_COMMUT_RING_MAX 0x7Fu

/**
 * @brief Board configuration of both controllers (const, defined by the board).
 *
 * #OA_HCTL_CFG_LISTING gives the values of the 1992 listing.
 */
struct oa_hctl_cfg {
	uint8_t gain_k;		   /**< filter gain K (R22H), 00h..FFh; listing 05h */
	uint8_t zero_a;		   /**< filter zero A (R20H), 00h..FFh; listing E5h */
	uint8_t pole_b;		   /**< filter pole B (R21H), 00h..FFh; listing 40h */
	uint8_t sample_timer;	   /**< sample timer T (R0FH): t = 16(T+1)/f_clk; listing 20h */
	uint8_t pwm_init;	   /**< R09H value written after reset; listing 64h */
	uint8_t status;		   /**< R07H bits 2-0 written after reset; listing 01h */
	uint16_t accel_q8_8;	   /**< trapezoid acceleration, 8.8, 0000h..7FFFh; listing 0001h */
	uint8_t max_vel_counts;	   /**< trapezoid maximum velocity (R28H), 00h..7Fh; listing 01h */
	uint16_t tolerance_counts; /**< move finished when |command - actual| < this; listing 40h */
};

/**
 * @brief Initializer for a `const struct oa_hctl_cfg` with the listing's values.
 *
 * Positional (in member order) so that C++17 code, the harness, can use it too.
 */
#define OA_HCTL_CFG_LISTING                                                                        \
	{                                                                                          \
		0x05u, 0xE5u, 0x40u, 0x20u, 0x64u, OA_HCTL_STATUS_SIGN_INHIBIT, 0x0001u, 0x01u,    \
		    0x40u                                                                          \
	}

/** @brief Driver state (caller-owned; one instance drives both chips of one board). */
struct oa_hctl {
	struct oa_pia pia;			   /**< the PIA the board is wired to */
	const struct oa_hctl_cfg *cfg;		   /**< configuration; outlives the driver */
	uint8_t port_c;				   /**< shadow of the port C latch */
	bool has_drives;			   /**< true: the 8031 side owns the board */
	int32_t target_counts[OA_HCTL_NUM_MOTORS]; /**< final position of the last move */
	int32_t actual_counts[OA_HCTL_NUM_MOTORS]; /**< actual position at its last read
						      (oa_hctl_read_actual_position(), also
						      inside oa_hctl_move_finished()) */
};

/**
 * @brief Initialise the driver and the PIA; the host keeps the drives.
 *
 * Writes mode word 90h to the PIA, then port C with every strobe inactive (high) and
 * HOST/8031 high. No motor-controller register is touched.
 * @param[out] h   driver state to initialise.
 * @param[in]  pia the PIA (copied).
 * @param[in]  cfg configuration (kept by pointer; must outlive @p h).
 * @retval 0 initialised.
 * @retval -OA_EINVAL a NULL argument, or @p cfg out of range (acceleration above 7FFFh,
 *         maximum velocity above 7Fh, status with bits 7-3 set, tolerance 0).
 */
int oa_hctl_init(struct oa_hctl *h, const struct oa_pia *pia, const struct oa_hctl_cfg *cfg);

/**
 * @brief Check a configuration: the one place its ranges are tested (oa_hctl_init() and the
 *        supervisor's configuration check call it).
 * @param[in] cfg configuration.
 * @retval 0 valid.
 * @retval -OA_EINVAL NULL, acceleration above #OA_HCTL_ACCEL_Q8_8_MAX, maximum velocity above
 *         #OA_HCTL_MAX_VEL_COUNTS_MAX, status with a bit of #OA_HCTL_STATUS_READ_ONLY_MASK set,
 *         or tolerance 0.
 */
int oa_hctl_cfg_check(const struct oa_hctl_cfg *cfg);

/**
 * @brief Take the drives from the host: HOST/8031 low (the listing's `obstavop`).
 *
 * One port C write; the controllers keep running whatever mode the host left them in.
 * @param[in,out] h driver state.
 * @retval 0 the 8031 side owns the board.
 * @retval -OA_EINVAL @p h is NULL.
 */
int oa_hctl_take_drives(struct oa_hctl *h);

/**
 * @brief Give the drives back to the host: HOST/8031 high (the listing's `hostop`).
 * @param[in,out] h driver state.
 * @retval 0 the host owns the board.
 * @retval -OA_EINVAL @p h is NULL.
 */
int oa_hctl_give_back_drives(struct oa_hctl *h);

/**
 * @brief Tell whether the 8031 side owns the motor board.
 * @param[in] h driver state.
 * @return true after oa_hctl_take_drives(), false after init or oa_hctl_give_back_drives().
 */
bool oa_hctl_has_drives(const struct oa_hctl *h);

/**
 * @brief Write one register of one controller (setregmc + writemc).
 * @param[in,out] h     driver state.
 * @param[in]     m     the controller.
 * @param[in]     reg   register address, 00h..3Fh.
 * @param[in]     value the byte to write.
 * @retval 0 written.
 * @retval -OA_EINVAL NULL @p h, bad @p m or @p reg above 3Fh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_write_reg(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg, uint8_t value);

/**
 * @brief Read one register of one controller (setregmc + readmc).
 * @param[in,out] h     driver state.
 * @param[in]     m     the controller.
 * @param[in]     reg   register address, 00h..3Fh.
 * @param[out]    value the byte read on port A.
 * @retval 0 read.
 * @retval -OA_EINVAL a NULL pointer, bad @p m or @p reg above 3Fh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_read_reg(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg, uint8_t *value);

/**
 * @brief Software reset: write 00h to the program counter R05H.
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_soft_reset(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Enter Init/Idle: write 01h to R05H (stops the motor, clears the filter history).
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_init_idle(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Enter Align mode: write 02H to R05H (legal only from Init/Idle).
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_align(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Enter the control mode chosen by F0/F3/F5: write 03H to R05H (only from Init/Idle).
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_enter_control(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Set or clear one flag with a flag-register write (`08h | n` sets, `n` clears).
 * @param[in,out] h     driver state.
 * @param[in]     m     the controller.
 * @param[in]     flag  the flag; F1 belongs to the chip and is refused.
 * @param[in]     value true sets the flag.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument, or @p flag is F1 or not a flag.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_set_flag(struct oa_hctl *h, enum oa_hctl_motor m, enum oa_hctl_flag flag, bool value);

/**
 * @brief Clear F0, F2, F3, F4 and F5 in that order (the listing's `resetflags`).
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_clear_flags(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Read the flag register R00H (bits 3-0; read-back meaning unconfirmed).
 * @param[in,out] h     driver state.
 * @param[in]     m     the controller.
 * @param[out]    flags the register value.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_flags(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t *flags);

/**
 * @brief Write the status register R07H (bits 2-0: sign-reversal inhibit, phases, counting).
 * @param[in,out] h      driver state.
 * @param[in]     m      the controller.
 * @param[in]     status #OA_HCTL_STATUS_SIGN_INHIBIT etc.; bits 7-3 must be 0.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument or bits 7-3 set in @p status.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_write_status(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t status);

/**
 * @brief Read the status register R07H (F0, F1, STOP, LIMIT and the writable bits).
 * @param[in,out] h      driver state.
 * @param[in]     m      the controller.
 * @param[out]    status the register; see the OA_HCTL_STATUS_ bits.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_status(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t *status);

/**
 * @brief Write the digital filter: K (R22H), then B (R21H), then A (R20H), as the listing.
 *
 * D(z) = (K/4)(z - A/256)/(z + B/256).
 * @param[in,out] h      driver state.
 * @param[in]     m      the controller.
 * @param[in]     gain_k K, 00h..FFh.
 * @param[in]     zero_a A, 00h..FFh.
 * @param[in]     pole_b B, 00h..FFh.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_filter(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t gain_k, uint8_t zero_a,
		       uint8_t pole_b);

/**
 * @brief Write the sample timer R0FH: sample period t = 16(T+1)/f_clk.
 * @param[in,out] h            driver state.
 * @param[in]     m            the controller.
 * @param[in]     sample_timer T, 00h..FFh (the chip's per-mode minimum is not checked).
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_sample_timer(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t sample_timer);

/**
 * @brief Write the PWM motor-command register R09H (two's complement duty).
 * @param[in,out] h    driver state.
 * @param[in]     m    the controller.
 * @param[in]     pwm  the register byte as the listing writes it (64h = +100).
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_pwm(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t pwm);

/**
 * @brief Write the 8-bit motor command R08H (meant for Init/Idle only).
 * @param[in,out] h  driver state.
 * @param[in]     m  the controller.
 * @param[in]     mc signed command -128..127; the register holds @p mc + 80h.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_motor_command(struct oa_hctl *h, enum oa_hctl_motor m, int8_t mc);

/**
 * @brief Read the 8-bit motor command R08H and remove its 80h offset.
 * @param[in,out] h  driver state.
 * @param[in]     m  the controller.
 * @param[out]    mc signed command -128..127.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_motor_command(struct oa_hctl *h, enum oa_hctl_motor m, int8_t *mc);

/**
 * @brief Reset the chip and load the configuration (the listing's `resetmc`).
 *
 * R05H = 00h (soft reset; the chip enters Init/Idle), R09H = pwm_init, K, B, A, T, R07H =
 * status. The controller is left in Init/Idle.
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_configure(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Write the 24-bit command position: R0CH (MSB), R0DH, R0EH (LSB; latches all three).
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     pos_counts #OA_HCTL_POS_MIN..#OA_HCTL_POS_MAX.
 * @retval 0 written.
 * @retval -OA_ERANGE @p pos_counts does not fit 24 bits; nothing written.
 * @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_write_command_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts);

/**
 * @brief Read the 24-bit command position R0CH..R0EH (MSB first), sign-extended.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[out]    pos_counts the command position, counts.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_command_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t *pos_counts);

/**
 * @brief Read the 24-bit actual position: R14H first (latches all three bytes), R13H, R12H.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[out]    pos_counts the actual position, counts, sign-extended from 24 bits.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_actual_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t *pos_counts);

/**
 * @brief Clear the actual position to 0 by writing R13H (allowed in any mode).
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_clear_actual_position(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Preset the actual position: R15H (MSB), R16H, R17H (LSB; loads all three).
 *
 * The chip accepts a preset only in Init/Idle; elsewhere it ignores it.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     pos_counts #OA_HCTL_POS_MIN..#OA_HCTL_POS_MAX.
 * @retval 0 written.
 * @retval -OA_ERANGE @p pos_counts does not fit 24 bits; nothing written.
 * @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_preset_actual_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts);

/**
 * @brief Write the proportional-velocity command R24H (MSB) then R23H (LSB), as the listing.
 * @param[in,out] h         driver state.
 * @param[in]     m         the controller.
 * @param[in]     vel_q12_4 counts per sample period in 12.4 fixed point (full int16_t range).
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t vel_q12_4);

/**
 * @brief Read the actual velocity R35H (MSB) then R34H (LSB): counts per sample, integer.
 *
 * The chip computes it only in proportional-velocity mode.
 * @param[in,out] h            driver state.
 * @param[in]     m            the controller.
 * @param[out]    vel_counts   counts per sample period.
 * @retval 0 read. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_read_actual_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t *vel_counts);

/**
 * @brief Write the integral-velocity command R3CH.
 *
 * The chip requires |new - previous| <= 127; the driver does not know the previous value.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     vel_counts counts per sample period, -128..127.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_set_integral_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int8_t vel_counts);

/**
 * @brief Write the acceleration R27H (integer part) then R26H (fraction), as the listing.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     accel_q8_8 counts per sample period squared, 8.8, 0000h..7FFFh.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument or @p accel_q8_8 above 7FFFh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_set_acceleration(struct oa_hctl *h, enum oa_hctl_motor m, uint16_t accel_q8_8);

/**
 * @brief Write the trapezoid maximum velocity R28H.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     vel_counts counts per sample period, 00h..7Fh.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument or @p vel_counts above 7Fh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_set_max_velocity(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t vel_counts);

/**
 * @brief Write the trapezoid final position R2BH (MSB), R2AH, R29H (LSB), as the listing.
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     pos_counts #OA_HCTL_POS_MIN..#OA_HCTL_POS_MAX.
 * @retval 0 written.
 * @retval -OA_ERANGE @p pos_counts does not fit 24 bits; nothing written.
 * @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_write_final_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts);

/**
 * @brief Put a controller in position control: Init/Idle, flags cleared, R05H = 03h.
 *
 * The command position is first set to the present actual position so that the motor holds
 * where it stands.
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_start_position_control(struct oa_hctl *h, enum oa_hctl_motor m);

/**
 * @brief Put a controller in proportional velocity control at @p vel_q12_4.
 *
 * Init/Idle, flags cleared, command velocity written, F3 set, R05H = 03h.
 * @param[in,out] h         driver state.
 * @param[in]     m         the controller.
 * @param[in]     vel_q12_4 counts per sample period, 12.4.
 * @retval 0 written. @retval -OA_EINVAL bad argument. @retval -OA_EBUSY host owns the board.
 */
int oa_hctl_start_prop_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t vel_q12_4);

/**
 * @brief Put a controller in integral velocity control.
 *
 * Init/Idle, flags cleared, acceleration and R3CH = 0 written, R05H = 03h, F5 set; then
 * change the velocity with oa_hctl_set_integral_velocity().
 * @param[in,out] h          driver state.
 * @param[in]     m          the controller.
 * @param[in]     accel_q8_8 counts per sample squared, 8.8, 0000h..7FFFh.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument or acceleration above 7FFFh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_start_integral_velocity(struct oa_hctl *h, enum oa_hctl_motor m, uint16_t accel_q8_8);

/**
 * @brief Start a relative trapezoidal move on both motors (the listing's `straightmove`).
 *
 * For each controller: Init/Idle, flags cleared, actual position cleared, command position
 * 0, acceleration and maximum velocity from the configuration, final position, R05H = 03h
 * (position control), F0 set. Returns at once; poll oa_hctl_move_finished().
 * TURN: opposite signs, 290h; ADVANCE: +800h on both.
 * @param[in,out] h            driver state.
 * @param[in]     right_counts distance for motor A, counts.
 * @param[in]     left_counts  distance for motor B, counts.
 * @retval 0 both moves started.
 * @retval -OA_ERANGE a distance does not fit 24 bits; nothing written.
 * @retval -OA_EINVAL @p h is NULL. @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_move_trapezoid(struct oa_hctl *h, int32_t right_counts, int32_t left_counts);

/**
 * @brief Tell whether the last trapezoidal move has finished on both motors.
 *
 * Finished: on both controllers F0 is clear and |final position - actual position| <
 * tolerance_counts. Reads the status and the actual positions; never waits.
 * @param[in,out] h        driver state.
 * @param[out]    finished true when both moves are finished.
 * @retval 0 @p finished is valid.
 * @retval -OA_EINVAL a NULL argument. @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_move_finished(struct oa_hctl *h, bool *finished);

/**
 * @brief Stop both motors: proportional velocity control at 0 (the listing's `allstop`).
 * @param[in,out] h driver state.
 * @retval 0 both commanded to zero velocity.
 * @retval -OA_EINVAL @p h is NULL. @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_stop(struct oa_hctl *h);

/** @brief Commutator registers R18H-R1FH (for brushless motors; unused by the DC drives). */
struct oa_hctl_commutator {
	uint8_t ring;		/**< R18H ring, 00h..7Fh, counts per electrical cycle */
	uint8_t velocity_timer; /**< R19H velocity timer */
	uint8_t x;		/**< R1AH X: interval with one phase on */
	uint8_t y;		/**< R1BH Y: phase overlap; X + Y = ring / phases */
	int8_t offset;		/**< R1CH offset, two's complement */
	uint8_t max_advance;	/**< R1FH maximum phase advance */
};

/**
 * @brief Write the commutator registers R18H, R19H, R1AH, R1BH, R1CH, R1FH in that order.
 * @param[in,out] h driver state.
 * @param[in]     m the controller.
 * @param[in]     c the values; ring above 7Fh is refused.
 * @retval 0 written.
 * @retval -OA_EINVAL bad argument, NULL @p c or ring above 7Fh.
 * @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_set_commutator(struct oa_hctl *h, enum oa_hctl_motor m,
			   const struct oa_hctl_commutator *c);

/**
 * @brief Clear the actual position of both controllers (R13H on A, then on B).
 * @param[in,out] h driver state.
 * @retval 0 both cleared.
 * @retval -OA_EINVAL @p h is NULL. @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_clear_positions(struct oa_hctl *h);

/**
 * @brief Configure both controllers (oa_hctl_configure() on A then B).
 * @param[in,out] h driver state.
 * @retval 0 both configured, in Init/Idle.
 * @retval -OA_EINVAL @p h is NULL. @retval -OA_EBUSY the host owns the board.
 */
int oa_hctl_configure_both(struct oa_hctl *h);

#ifdef __cplusplus
}
#endif

#endif /* OA_HCTL1100_H */
