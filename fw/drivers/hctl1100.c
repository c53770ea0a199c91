/*
 * HCTL-1100 register driver: the bus cycles of the thesis' appendix 5 (setregmc, writemc,
 * readmc) over the PIA ops, and one function per register and mode of the chip.
 */
#include "oa/hctl1100.h"

#include <stddef.h>

#include "hctl1100_regs.h"
#include "oa/err.h"

#define PC_BIT(n) ((uint8_t)(1u << (n)))

/* Port C with every strobe inactive: the listing's "contword = 0FFh" before an access. */
#define PC_IDLE 0xFFu

static bool motor_ok(enum oa_hctl_motor m)
{
	return m == OA_HCTL_MOTOR_A || m == OA_HCTL_MOTOR_B;
}

static uint8_t cs_bit(enum oa_hctl_motor m)
{
	return m == OA_HCTL_MOTOR_A ? PC_BIT(OA_HCTL_PC_CSA) : PC_BIT(OA_HCTL_PC_CSB);
}

static uint8_t oe_bit(enum oa_hctl_motor m)
{
	return m == OA_HCTL_MOTOR_A ? PC_BIT(OA_HCTL_PC_OEA) : PC_BIT(OA_HCTL_PC_OEB);
}

/* Port access goes through the PIA layer's checked calls; they cannot fail here, since
 * oa_hctl_init() checked the PIA and every port below is a data port. */
static void pc_write(struct oa_hctl *h)
{
	(void)oa_pia_write(&h->pia, OA_PIA_PORT_C, h->port_c);
}

static void pc_clr(struct oa_hctl *h, uint8_t mask)
{
	h->port_c = (uint8_t)(h->port_c & (uint8_t)~mask);
	pc_write(h);
}

static void pc_set(struct oa_hctl *h, uint8_t mask)
{
	h->port_c = (uint8_t)(h->port_c | mask);
	pc_write(h);
}

static int check(const struct oa_hctl *h, enum oa_hctl_motor m)
{
	if (h == NULL || !motor_ok(m)) {
		return -OA_EINVAL;
	}
	if (!h->has_drives) {
		return -OA_EBUSY;
	}
	return 0;
}

/* setregmc: all strobes high with HOST/8031 low, address on port B, ALE pulsed low. */
static void bus_address(struct oa_hctl *h, uint8_t reg)
{
	h->port_c = (uint8_t)(PC_IDLE & (uint8_t)~PC_BIT(OA_HCTL_PC_HOST8031));
	pc_write(h);
	(void)oa_pia_write(&h->pia, OA_PIA_PORT_B, reg);
	pc_clr(h, PC_BIT(OA_HCTL_PC_ALE));
	pc_set(h, PC_BIT(OA_HCTL_PC_ALE));
}

/* writemc: data on port B, CS low, R/W low, CS high (the chip takes the data), R/W high. */
static void bus_write(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t value)
{
	pc_set(h, PC_BIT(OA_HCTL_PC_RW));
	(void)oa_pia_write(&h->pia, OA_PIA_PORT_B, value);
	pc_clr(h, cs_bit(m));
	pc_clr(h, PC_BIT(OA_HCTL_PC_RW));
	pc_set(h, cs_bit(m));
	pc_set(h, PC_BIT(OA_HCTL_PC_RW));
}

/* readmc: buffers to read, CS pulse with R/W high, R/W low, OE low, port A, OE high. */
static uint8_t bus_read(struct oa_hctl *h, enum oa_hctl_motor m)
{
	uint8_t v = 0u;

	pc_clr(h, PC_BIT(OA_HCTL_PC_DDRWR));
	pc_clr(h, cs_bit(m));
	pc_set(h, PC_BIT(OA_HCTL_PC_RW));
	pc_set(h, cs_bit(m));
	pc_clr(h, PC_BIT(OA_HCTL_PC_RW));
	pc_clr(h, oe_bit(m));
	(void)oa_pia_read(&h->pia, OA_PIA_PORT_A, &v);
	pc_set(h, oe_bit(m));
	return v;
}

static void reg_write(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg, uint8_t value)
{
	bus_address(h, reg);
	bus_write(h, m, value);
}

static uint8_t reg_read(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg)
{
	bus_address(h, reg);
	return bus_read(h, m);
}

static bool fits_24(int32_t v)
{
	return v >= OA_HCTL_POS_MIN && v <= OA_HCTL_POS_MAX;
}

static uint8_t byte_of(int32_t v, unsigned shift)
{
	return (uint8_t)(((uint32_t)v >> shift) & 0xFFu);
}

/* Sign-extends a 24-bit two's complement value held in the low bits of @p raw. */
static int32_t sext24(uint32_t raw)
{
	raw &= 0xFFFFFFu;
	if ((raw & 0x800000u) != 0u) {
		return (int32_t)raw - (int32_t)0x1000000;
	}
	return (int32_t)raw;
}

/* Writes a 24-bit position @p v, the MSB to @p r_msb first, then @p r_mid, then @p r_lsb;
 * -OA_ERANGE (nothing written) when it does not fit 24 bits. */
static int write_pos_24(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t r_msb, uint8_t r_mid,
			uint8_t r_lsb, int32_t v)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (!fits_24(v)) {
		return -OA_ERANGE;
	}
	reg_write(h, m, r_msb, byte_of(v, 16));
	reg_write(h, m, r_mid, byte_of(v, 8));
	reg_write(h, m, r_lsb, byte_of(v, 0));
	return 0;
}

int oa_hctl_cfg_check(const struct oa_hctl_cfg *cfg)
{
	if (cfg == NULL || cfg->accel_q8_8 > OA_HCTL_ACCEL_Q8_8_MAX ||
	    cfg->max_vel_counts > OA_HCTL_MAX_VEL_COUNTS_MAX ||
	    (cfg->status & OA_HCTL_STATUS_READ_ONLY_MASK) != 0u || cfg->tolerance_counts == 0u) {
		return -OA_EINVAL;
	}
	return 0;
}

int oa_hctl_init(struct oa_hctl *h, const struct oa_pia *pia, const struct oa_hctl_cfg *cfg)
{
	int rc;

	if (h == NULL || pia == NULL || pia->ops == NULL || pia->ops->write == NULL ||
	    pia->ops->read == NULL || oa_hctl_cfg_check(cfg) != 0) {
		return -OA_EINVAL;
	}
	h->pia = *pia;
	h->cfg = cfg;
	h->has_drives = false;
	h->target_counts[0] = 0;
	h->target_counts[1] = 0;
	h->actual_counts[0] = 0;
	h->actual_counts[1] = 0;
	rc = oa_pia_set_mode(&h->pia, OA_PIA_MODE0_A_IN_BC_OUT);
	if (rc != 0) {
		return rc;
	}
	/* The mode write cleared the latches: re-establish idle strobes, host owns the board. */
	h->port_c = PC_IDLE;
	pc_write(h);
	return 0;
}

int oa_hctl_take_drives(struct oa_hctl *h)
{
	if (h == NULL) {
		return -OA_EINVAL;
	}
	pc_clr(h, PC_BIT(OA_HCTL_PC_HOST8031));
	h->has_drives = true;
	return 0;
}

int oa_hctl_give_back_drives(struct oa_hctl *h)
{
	if (h == NULL) {
		return -OA_EINVAL;
	}
	pc_set(h, PC_BIT(OA_HCTL_PC_HOST8031));
	h->has_drives = false;
	return 0;
}

bool oa_hctl_has_drives(const struct oa_hctl *h)
{
	return h != NULL && h->has_drives;
}

int oa_hctl_write_reg(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg, uint8_t value)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (reg > HCTL_REG_MAX) {
		return -OA_EINVAL;
	}
	reg_write(h, m, reg, value);
	return 0;
}

int oa_hctl_read_reg(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t reg, uint8_t *value)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (reg > HCTL_REG_MAX || value == NULL) {
		return -OA_EINVAL;
	}
	*value = reg_read(h, m, reg);
	return 0;
}

static int write_pc(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t pc)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_PC, pc);
}

int oa_hctl_soft_reset(struct oa_hctl *h, enum oa_hctl_motor m)
{
	return write_pc(h, m, HCTL_PC_RESET);
}

int oa_hctl_init_idle(struct oa_hctl *h, enum oa_hctl_motor m)
{
	return write_pc(h, m, HCTL_PC_INIT_IDLE);
}

int oa_hctl_align(struct oa_hctl *h, enum oa_hctl_motor m)
{
	return write_pc(h, m, HCTL_PC_ALIGN);
}

int oa_hctl_enter_control(struct oa_hctl *h, enum oa_hctl_motor m)
{
	return write_pc(h, m, HCTL_PC_CONTROL);
}

int oa_hctl_set_flag(struct oa_hctl *h, enum oa_hctl_motor m, enum oa_hctl_flag flag, bool value)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if ((unsigned)flag > (unsigned)OA_HCTL_F5_INTEGRAL_VEL || flag == OA_HCTL_F1_INIT_IDLE) {
		return -OA_EINVAL;
	}
	reg_write(h, m, HCTL_REG_FLAG, (uint8_t)((unsigned)flag | (value ? HCTL_FLAG_SET : 0u)));
	return 0;
}

int oa_hctl_clear_flags(struct oa_hctl *h, enum oa_hctl_motor m)
{
	static const enum oa_hctl_flag order[] = {OA_HCTL_F0_PROFILE, OA_HCTL_F2_UNIPOLAR,
						  OA_HCTL_F3_PROP_VEL, OA_HCTL_F4_HOLD_COMMUT,
						  OA_HCTL_F5_INTEGRAL_VEL};
	unsigned i;
	int rc = check(h, m);

	for (i = 0; rc == 0 && i < sizeof(order) / sizeof(order[0]); i++) {
		rc = oa_hctl_set_flag(h, m, order[i], false);
	}
	return rc;
}

int oa_hctl_read_flags(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t *flags)
{
	return oa_hctl_read_reg(h, m, HCTL_REG_FLAG, flags);
}

int oa_hctl_write_status(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t status)
{
	if ((status & OA_HCTL_STATUS_READ_ONLY_MASK) != 0u) {
		return -OA_EINVAL;
	}
	return oa_hctl_write_reg(h, m, HCTL_REG_STATUS, status);
}

int oa_hctl_read_status(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t *status)
{
	return oa_hctl_read_reg(h, m, HCTL_REG_STATUS, status);
}

int oa_hctl_set_filter(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t gain_k, uint8_t zero_a,
		       uint8_t pole_b)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	reg_write(h, m, HCTL_REG_FILTER_K, gain_k);
	reg_write(h, m, HCTL_REG_FILTER_B, pole_b);
	reg_write(h, m, HCTL_REG_FILTER_A, zero_a);
	return 0;
}

int oa_hctl_set_sample_timer(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t sample_timer)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_SAMPLE_TIMER, sample_timer);
}

int oa_hctl_set_pwm(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t pwm)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_PWM, pwm);
}

int oa_hctl_set_motor_command(struct oa_hctl *h, enum oa_hctl_motor m, int8_t mc)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_MOTOR_CMD, (uint8_t)((int)mc + 0x80));
}

int oa_hctl_read_motor_command(struct oa_hctl *h, enum oa_hctl_motor m, int8_t *mc)
{
	uint8_t raw = 0;
	int rc;

	if (mc == NULL) {
		return -OA_EINVAL;
	}
	rc = oa_hctl_read_reg(h, m, HCTL_REG_MOTOR_CMD, &raw);
	if (rc == 0) {
		*mc = (int8_t)((int)raw - 0x80);
	}
	return rc;
}

int oa_hctl_configure(struct oa_hctl *h, enum oa_hctl_motor m)
{
	const struct oa_hctl_cfg *c;
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	c = h->cfg;
	reg_write(h, m, HCTL_REG_PC, HCTL_PC_RESET);
	reg_write(h, m, HCTL_REG_PWM, c->pwm_init);
	reg_write(h, m, HCTL_REG_FILTER_K, c->gain_k);
	reg_write(h, m, HCTL_REG_FILTER_B, c->pole_b);
	reg_write(h, m, HCTL_REG_FILTER_A, c->zero_a);
	reg_write(h, m, HCTL_REG_SAMPLE_TIMER, c->sample_timer);
	reg_write(h, m, HCTL_REG_STATUS, c->status);
	return 0;
}

int oa_hctl_configure_both(struct oa_hctl *h)
{
	int rc = oa_hctl_configure(h, OA_HCTL_MOTOR_A);

	return rc != 0 ? rc : oa_hctl_configure(h, OA_HCTL_MOTOR_B);
}

int oa_hctl_write_command_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts)
{
	return write_pos_24(h, m, HCTL_REG_CMD_POS_MSB, HCTL_REG_CMD_POS_MID, HCTL_REG_CMD_POS_LSB,
			    pos_counts);
}

/* Reads a 24-bit position from r_msb, r_mid, r_lsb in that order, or from r_lsb first when
 * lsb_first (a register whose LSB read latches the other two), and sign-extends it. */
static int read_pos_24(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t r_msb, uint8_t r_mid,
		       uint8_t r_lsb, bool lsb_first, int32_t *pos_counts)
{
	uint32_t raw;
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (pos_counts == NULL) {
		return -OA_EINVAL;
	}
	if (lsb_first) {
		raw = (uint32_t)reg_read(h, m, r_lsb);
		raw |= (uint32_t)reg_read(h, m, r_mid) << 8;
		raw |= (uint32_t)reg_read(h, m, r_msb) << 16;
	} else {
		raw = (uint32_t)reg_read(h, m, r_msb) << 16;
		raw |= (uint32_t)reg_read(h, m, r_mid) << 8;
		raw |= (uint32_t)reg_read(h, m, r_lsb);
	}
	*pos_counts = sext24(raw);
	return 0;
}

int oa_hctl_read_command_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t *pos_counts)
{
	return read_pos_24(h, m, HCTL_REG_CMD_POS_MSB, HCTL_REG_CMD_POS_MID, HCTL_REG_CMD_POS_LSB,
			   false, pos_counts);
}

int oa_hctl_read_actual_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t *pos_counts)
{
	/* R14H first: reading it latches the three bytes, so they belong to one sample. */
	int rc = read_pos_24(h, m, HCTL_REG_ACT_POS_MSB, HCTL_REG_ACT_POS_MID, HCTL_REG_ACT_POS_LSB,
			     true, pos_counts);

	if (rc == 0) {
		h->actual_counts[m] = *pos_counts; /* kept for the supervisor's encoder checks */
	}
	return rc;
}

int oa_hctl_clear_actual_position(struct oa_hctl *h, enum oa_hctl_motor m)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_ACT_POS_MID, 0x00u);
}

int oa_hctl_preset_actual_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts)
{
	return write_pos_24(h, m, HCTL_REG_PRESET_MSB, HCTL_REG_PRESET_MID, HCTL_REG_PRESET_LSB,
			    pos_counts);
}

int oa_hctl_set_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t vel_q12_4)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	reg_write(h, m, HCTL_REG_CMD_VEL_MSB, byte_of(vel_q12_4, 8));
	reg_write(h, m, HCTL_REG_CMD_VEL_LSB, byte_of(vel_q12_4, 0));
	return 0;
}

int oa_hctl_read_actual_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t *vel_counts)
{
	unsigned raw;
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (vel_counts == NULL) {
		return -OA_EINVAL;
	}
	raw = (unsigned)reg_read(h, m, HCTL_REG_ACT_VEL_MSB) << 8;
	raw |= reg_read(h, m, HCTL_REG_ACT_VEL_LSB);
	*vel_counts = (int16_t)((raw & 0x8000u) != 0u ? (int)raw - 0x10000 : (int)raw);
	return 0;
}

int oa_hctl_set_integral_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int8_t vel_counts)
{
	return oa_hctl_write_reg(h, m, HCTL_REG_INT_VEL, (uint8_t)vel_counts);
}

int oa_hctl_set_acceleration(struct oa_hctl *h, enum oa_hctl_motor m, uint16_t accel_q8_8)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (accel_q8_8 > OA_HCTL_ACCEL_Q8_8_MAX) {
		return -OA_EINVAL;
	}
	reg_write(h, m, HCTL_REG_ACCEL_MSB, (uint8_t)(accel_q8_8 >> 8));
	reg_write(h, m, HCTL_REG_ACCEL_LSB, (uint8_t)(accel_q8_8 & 0xFFu));
	return 0;
}

int oa_hctl_set_max_velocity(struct oa_hctl *h, enum oa_hctl_motor m, uint8_t vel_counts)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (vel_counts > OA_HCTL_MAX_VEL_COUNTS_MAX) {
		return -OA_EINVAL;
	}
	reg_write(h, m, HCTL_REG_MAX_VEL, vel_counts);
	return 0;
}

int oa_hctl_write_final_position(struct oa_hctl *h, enum oa_hctl_motor m, int32_t pos_counts)
{
	return write_pos_24(h, m, HCTL_REG_FINAL_MSB, HCTL_REG_FINAL_MID, HCTL_REG_FINAL_LSB,
			    pos_counts);
}

int oa_hctl_start_position_control(struct oa_hctl *h, enum oa_hctl_motor m)
{
	int32_t here = 0;
	int rc = oa_hctl_read_actual_position(h, m, &here);

	if (rc == 0) {
		rc = oa_hctl_init_idle(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_clear_flags(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_write_command_position(h, m, here);
	}
	if (rc == 0) {
		rc = oa_hctl_enter_control(h, m);
	}
	return rc;
}

int oa_hctl_start_prop_velocity(struct oa_hctl *h, enum oa_hctl_motor m, int16_t vel_q12_4)
{
	int rc = oa_hctl_init_idle(h, m);

	if (rc == 0) {
		rc = oa_hctl_clear_flags(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_set_velocity(h, m, vel_q12_4);
	}
	if (rc == 0) {
		rc = oa_hctl_set_flag(h, m, OA_HCTL_F3_PROP_VEL, true);
	}
	if (rc == 0) {
		rc = oa_hctl_enter_control(h, m);
	}
	return rc;
}

int oa_hctl_start_integral_velocity(struct oa_hctl *h, enum oa_hctl_motor m, uint16_t accel_q8_8)
{
	int32_t here = 0;
	int rc = check(h, m);

	if (rc == 0 && accel_q8_8 > OA_HCTL_ACCEL_Q8_8_MAX) {
		rc = -OA_EINVAL;
	}
	if (rc == 0) {
		rc = oa_hctl_read_actual_position(h, m, &here);
	}
	if (rc == 0) {
		rc = oa_hctl_init_idle(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_clear_flags(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_write_command_position(h, m, here);
	}
	if (rc == 0) {
		rc = oa_hctl_set_acceleration(h, m, accel_q8_8);
	}
	if (rc == 0) {
		rc = oa_hctl_set_integral_velocity(h, m, 0);
	}
	if (rc == 0) {
		rc = oa_hctl_enter_control(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_set_flag(h, m, OA_HCTL_F5_INTEGRAL_VEL, true);
	}
	return rc;
}

static int start_move(struct oa_hctl *h, enum oa_hctl_motor m, int32_t counts)
{
	int rc = oa_hctl_init_idle(h, m);

	if (rc == 0) {
		rc = oa_hctl_clear_flags(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_clear_actual_position(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_write_command_position(h, m, 0);
	}
	if (rc == 0) {
		rc = oa_hctl_set_acceleration(h, m, h->cfg->accel_q8_8);
	}
	if (rc == 0) {
		rc = oa_hctl_set_max_velocity(h, m, h->cfg->max_vel_counts);
	}
	if (rc == 0) {
		rc = oa_hctl_write_final_position(h, m, counts);
	}
	if (rc == 0) {
		rc = oa_hctl_enter_control(h, m);
	}
	if (rc == 0) {
		rc = oa_hctl_set_flag(h, m, OA_HCTL_F0_PROFILE, true);
	}
	if (rc == 0) {
		h->target_counts[m] = counts;
	}
	return rc;
}

int oa_hctl_move_trapezoid(struct oa_hctl *h, int32_t right_counts, int32_t left_counts)
{
	int rc;

	if (h == NULL) {
		return -OA_EINVAL;
	}
	if (!h->has_drives) {
		return -OA_EBUSY;
	}
	if (!fits_24(right_counts) || !fits_24(left_counts)) {
		return -OA_ERANGE;
	}
	rc = start_move(h, OA_HCTL_MOTOR_A, right_counts);
	return rc != 0 ? rc : start_move(h, OA_HCTL_MOTOR_B, left_counts);
}

static int motor_finished(struct oa_hctl *h, enum oa_hctl_motor m, bool *finished)
{
	uint8_t status = 0;
	int32_t actual = 0;
	int32_t err;
	int rc = oa_hctl_read_status(h, m, &status);

	if (rc == 0) {
		rc = oa_hctl_read_actual_position(h, m, &actual);
	}
	if (rc != 0) {
		return rc;
	}
	/* Both are 24-bit values, so the difference cannot overflow int32_t. */
	err = h->target_counts[m] - actual;
	if (err < 0) {
		err = -err;
	}
	*finished = (status & OA_HCTL_STATUS_F0) == 0u && err < (int32_t)h->cfg->tolerance_counts;
	return 0;
}

int oa_hctl_move_finished(struct oa_hctl *h, bool *finished)
{
	bool a = false;
	bool b = false;
	int rc;

	if (h == NULL || finished == NULL) {
		return -OA_EINVAL;
	}
	rc = motor_finished(h, OA_HCTL_MOTOR_A, &a);
	if (rc == 0) {
		rc = motor_finished(h, OA_HCTL_MOTOR_B, &b);
	}
	if (rc == 0) {
		*finished = a && b;
	}
	return rc;
}

int oa_hctl_stop(struct oa_hctl *h)
{
	int rc = oa_hctl_start_prop_velocity(h, OA_HCTL_MOTOR_A, 0);

	return rc != 0 ? rc : oa_hctl_start_prop_velocity(h, OA_HCTL_MOTOR_B, 0);
}

int oa_hctl_set_commutator(struct oa_hctl *h, enum oa_hctl_motor m,
			   const struct oa_hctl_commutator *c)
{
	int rc = check(h, m);

	if (rc != 0) {
		return rc;
	}
	if (c == NULL || c->ring > OA_HCTL_COMMUT_RING_MAX) {
		return -OA_EINVAL;
	}
	reg_write(h, m, HCTL_REG_COMMUT_RING, c->ring);
	reg_write(h, m, HCTL_REG_COMMUT_VTIM, c->velocity_timer);
	reg_write(h, m, HCTL_REG_COMMUT_X, c->x);
	reg_write(h, m, HCTL_REG_COMMUT_Y, c->y);
	reg_write(h, m, HCTL_REG_COMMUT_OFS, (uint8_t)c->offset);
	reg_write(h, m, HCTL_REG_COMMUT_MAXAD, c->max_advance);
	return 0;
}

int oa_hctl_clear_positions(struct oa_hctl *h)
{
	int rc = oa_hctl_clear_actual_position(h, OA_HCTL_MOTOR_A);

	return rc != 0 ? rc : oa_hctl_clear_actual_position(h, OA_HCTL_MOTOR_B);
}
