/*
 * The HCTL-1100 driver against a fake PIA: the listing's bus cycles step by step, the bus rules
 * over every public call, each register's byte order, and the HOST/8031 master select.
 * Expected port C bytes are worked out by hand from appendix 5 (contword bits: OEB 0,
 * HOST/8031 1, DDRWR 2, R/W 3, ALE 4, CSB 5, CSA 6, OEA 7).
 */
#include "fake_pia.h"
#include "oa/err.h"
#include "oa/hctl1100.h"
#include "oa_test.h"

static const struct oa_hctl_cfg cfg = OA_HCTL_CFG_LISTING;
static struct fake_pia fake;
static struct oa_hctl hctl;

static void setup(bool take)
{
	struct oa_pia pia;

	fake_pia_reset(&fake);
	pia = fake_pia_bind(&fake);
	OA_CHECK_EQ(oa_hctl_init(&hctl, &pia, &cfg), 0);
	if (take) {
		OA_CHECK_EQ(oa_hctl_take_drives(&hctl), 0);
	}
	fake.n_ops = 0;
	fake.n_tx = 0;
}

static void check_ops(const struct fake_op *want, int n)
{
	int i;

	OA_CHECK_EQ(fake.n_ops, n);
	for (i = 0; i < n && i < fake.n_ops; i++) {
		if (fake.ops[i].is_read != want[i].is_read || fake.ops[i].port != want[i].port ||
		    (!want[i].is_read && fake.ops[i].value != want[i].value)) {
			printf("  op %d: got %s port %d value %02X, want %s port %d value %02X\n",
			       i, fake.ops[i].is_read ? "read" : "write", (int)fake.ops[i].port,
			       fake.ops[i].value, want[i].is_read ? "read" : "write",
			       (int)want[i].port, want[i].value);
			oa_test_failures++;
		}
	}
}

#define W(p, v)                                                                                    \
	{                                                                                          \
		false, OA_PIA_PORT_##p, (v)                                                        \
	}
#define R(p)                                                                                       \
	{                                                                                          \
		true, OA_PIA_PORT_##p, 0                                                           \
	}

static void write_cycle_is_the_listings_setregmc_then_writemc(void)
{
	static const struct fake_op want[] = {
	    /* setregmc: strobes idle, HOST/8031 low; address on B; ALE low, ALE high */
	    W(C, 0xFD),
	    W(B, 0x22),
	    W(C, 0xED),
	    W(C, 0xFD),
	    /* writemc: R/W high; data on B; CS A low; R/W low; CS A high; R/W high */
	    W(C, 0xFD),
	    W(B, 0x05),
	    W(C, 0xBD),
	    W(C, 0xB5),
	    W(C, 0xF5),
	    W(C, 0xFD),
	};

	setup(true);
	OA_CHECK_EQ(oa_hctl_write_reg(&hctl, OA_HCTL_MOTOR_A, 0x22, 0x05), 0);
	check_ops(want, OA_TEST_COUNT(want));
	OA_CHECK_EQ(fake.n_tx, 1);
	OA_CHECK(!fake.tx[0].is_read && fake.tx[0].chip == 0 && fake.tx[0].reg == 0x22 &&
		 fake.tx[0].value == 0x05);
	OA_CHECK_EQ(fake_pia_violations(&fake), 0);
}

static void read_cycle_is_the_listings_setregmc_then_readmc(void)
{
	static const struct fake_op want[] = {
	    W(C, 0xFD),
	    W(B, 0x14),
	    W(C, 0xED),
	    W(C, 0xFD),
	    /* readmc: DDRWR low; CS B low; R/W high; CS B high; R/W low; OE B low; read A;
	       OE B high */
	    W(C, 0xF9),
	    W(C, 0xD9),
	    W(C, 0xD9),
	    W(C, 0xF9),
	    W(C, 0xF1),
	    W(C, 0xF0),
	    R(A),
	    W(C, 0xF1),
	};
	uint8_t v = 0;

	setup(true);
	fake.regs[1][0x14] = 0xA7;
	OA_CHECK_EQ(oa_hctl_read_reg(&hctl, OA_HCTL_MOTOR_B, 0x14, &v), 0);
	OA_CHECK_EQ(v, 0xA7);
	check_ops(want, OA_TEST_COUNT(want));
	OA_CHECK_EQ(fake_pia_violations(&fake), 0);
}

static void every_call_keeps_the_bus_rules(void)
{
	int32_t pos = 0;
	int16_t vel = 0;
	uint8_t b = 0;
	int8_t mc = 0;
	bool done = false;
	int m;

	setup(true);
	for (m = 0; m < 2; m++) {
		enum oa_hctl_motor mm = (enum oa_hctl_motor)m;

		OA_CHECK_EQ(oa_hctl_configure(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_soft_reset(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_init_idle(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_align(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_enter_control(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_set_flag(&hctl, mm, OA_HCTL_F2_UNIPOLAR, true), 0);
		OA_CHECK_EQ(oa_hctl_clear_flags(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_read_flags(&hctl, mm, &b), 0);
		OA_CHECK_EQ(oa_hctl_write_status(&hctl, mm, 0x01), 0);
		OA_CHECK_EQ(oa_hctl_read_status(&hctl, mm, &b), 0);
		OA_CHECK_EQ(oa_hctl_set_filter(&hctl, mm, 5, 0xE5, 0x40), 0);
		OA_CHECK_EQ(oa_hctl_set_sample_timer(&hctl, mm, 0x20), 0);
		OA_CHECK_EQ(oa_hctl_set_pwm(&hctl, mm, 0x64), 0);
		OA_CHECK_EQ(oa_hctl_set_motor_command(&hctl, mm, -3), 0);
		OA_CHECK_EQ(oa_hctl_read_motor_command(&hctl, mm, &mc), 0);
		OA_CHECK_EQ(oa_hctl_write_command_position(&hctl, mm, -5), 0);
		OA_CHECK_EQ(oa_hctl_read_command_position(&hctl, mm, &pos), 0);
		OA_CHECK_EQ(oa_hctl_read_actual_position(&hctl, mm, &pos), 0);
		OA_CHECK_EQ(oa_hctl_clear_actual_position(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_preset_actual_position(&hctl, mm, 77), 0);
		OA_CHECK_EQ(oa_hctl_set_velocity(&hctl, mm, 0x123), 0);
		OA_CHECK_EQ(oa_hctl_read_actual_velocity(&hctl, mm, &vel), 0);
		OA_CHECK_EQ(oa_hctl_set_integral_velocity(&hctl, mm, 9), 0);
		OA_CHECK_EQ(oa_hctl_set_acceleration(&hctl, mm, 0x0180), 0);
		OA_CHECK_EQ(oa_hctl_set_max_velocity(&hctl, mm, 0x7F), 0);
		OA_CHECK_EQ(oa_hctl_write_final_position(&hctl, mm, 0x800), 0);
		OA_CHECK_EQ(oa_hctl_start_position_control(&hctl, mm), 0);
		OA_CHECK_EQ(oa_hctl_start_prop_velocity(&hctl, mm, 16), 0);
		OA_CHECK_EQ(oa_hctl_start_integral_velocity(&hctl, mm, 0x100), 0);
	}
	OA_CHECK_EQ(oa_hctl_configure_both(&hctl), 0);
	OA_CHECK_EQ(oa_hctl_move_trapezoid(&hctl, 0x290, -0x290), 0);
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK_EQ(oa_hctl_stop(&hctl), 0);
	OA_CHECK(fake.n_ops > 1000);
	OA_CHECK_EQ(fake.both_cs_low, 0);
	OA_CHECK_EQ(fake.cs_without_ale, 0);
	OA_CHECK_EQ(fake.data_changed_in_cs, 0);
	OA_CHECK_EQ(fake.oe_on_write, 0);
	OA_CHECK_EQ(fake.oe_while_writing_buffer, 0);
	OA_CHECK_EQ(fake.access_while_host, 0);
}

/* Checks that transactions [from, from + n) are writes of (reg, value) pairs to @p chip. */
static void check_writes(int from, int chip, const uint8_t (*want)[2], int n)
{
	int i;

	OA_CHECK(fake.n_tx >= from + n);
	for (i = 0; i < n && from + i < fake.n_tx; i++) {
		const struct fake_tx *t = &fake.tx[from + i];

		if (t->is_read || t->chip != chip || t->reg != want[i][0] ||
		    t->value != want[i][1]) {
			printf(
			    "  tx %d: got %s chip %d R%02XH=%02X, want write chip %d R%02XH=%02X\n",
			    from + i, t->is_read ? "read" : "write", t->chip, t->reg, t->value,
			    chip, want[i][0], want[i][1]);
			oa_test_failures++;
		}
	}
}

static void command_position_is_written_msb_first_r0c_r0d_r0e(void)
{
	static const uint8_t want[][2] = {{0x0C, 0x12}, {0x0D, 0x34}, {0x0E, 0x56}};
	static const uint8_t neg[][2] = {{0x0C, 0xFF}, {0x0D, 0xFD}, {0x0E, 0x70}};

	setup(true);
	OA_CHECK_EQ(oa_hctl_write_command_position(&hctl, OA_HCTL_MOTOR_A, 0x123456), 0);
	check_writes(0, 0, want, 3);
	fake.n_tx = 0;
	OA_CHECK_EQ(oa_hctl_write_command_position(&hctl, OA_HCTL_MOTOR_B, -0x290), 0);
	check_writes(0, 1, neg, 3);
}

static void final_position_is_written_r2b_r2a_r29_as_the_listing(void)
{
	static const uint8_t want[][2] = {{0x2B, 0x00}, {0x2A, 0x08}, {0x29, 0x00}};

	setup(true);
	OA_CHECK_EQ(oa_hctl_write_final_position(&hctl, OA_HCTL_MOTOR_B, 0x000800), 0);
	check_writes(0, 1, want, 3);
}

static void preset_is_written_r15_r16_then_r17(void)
{
	static const uint8_t want[][2] = {{0x15, 0x80}, {0x16, 0x00}, {0x17, 0x01}};

	setup(true);
	OA_CHECK_EQ(oa_hctl_preset_actual_position(&hctl, OA_HCTL_MOTOR_A, -0x7FFFFF), 0);
	check_writes(0, 0, want, 3);
}

static void velocity_accel_and_small_registers_have_the_data_sheet_layout(void)
{
	static const uint8_t vel[][2] = {{0x24, 0xFE}, {0x23, 0xD0}};
	static const uint8_t acc[][2] = {{0x27, 0x01}, {0x26, 0x80}};
	static const uint8_t misc[][2] = {{0x28, 0x7F}, {0x3C, 0xF6}, {0x08, 0x7D}, {0x0F, 0x20},
					  {0x09, 0x64}, {0x07, 0x05}, {0x13, 0x00}};
	static const uint8_t filt[][2] = {{0x22, 0x05}, {0x21, 0x40}, {0x20, 0xE5}};

	setup(true);
	OA_CHECK_EQ(oa_hctl_set_velocity(&hctl, OA_HCTL_MOTOR_A, -0x130), 0); /* -19.0 */
	check_writes(0, 0, vel, 2);
	fake.n_tx = 0;
	OA_CHECK_EQ(oa_hctl_set_acceleration(&hctl, OA_HCTL_MOTOR_A, 0x0180), 0);
	check_writes(0, 0, acc, 2);
	fake.n_tx = 0;
	OA_CHECK_EQ(oa_hctl_set_max_velocity(&hctl, OA_HCTL_MOTOR_A, 0x7F), 0);
	OA_CHECK_EQ(oa_hctl_set_integral_velocity(&hctl, OA_HCTL_MOTOR_A, -10), 0);
	OA_CHECK_EQ(oa_hctl_set_motor_command(&hctl, OA_HCTL_MOTOR_A, -3), 0);
	OA_CHECK_EQ(oa_hctl_set_sample_timer(&hctl, OA_HCTL_MOTOR_A, 0x20), 0);
	OA_CHECK_EQ(oa_hctl_set_pwm(&hctl, OA_HCTL_MOTOR_A, 0x64), 0);
	OA_CHECK_EQ(oa_hctl_write_status(&hctl, OA_HCTL_MOTOR_A, 0x05), 0);
	OA_CHECK_EQ(oa_hctl_clear_actual_position(&hctl, OA_HCTL_MOTOR_A), 0);
	check_writes(0, 0, misc, OA_TEST_COUNT(misc));
	fake.n_tx = 0;
	OA_CHECK_EQ(oa_hctl_set_filter(&hctl, OA_HCTL_MOTOR_A, 0x05, 0xE5, 0x40), 0);
	check_writes(0, 0, filt, 3);
}

static void flags_and_program_counter_use_the_flag_write_format(void)
{
	static const uint8_t want[][2] = {{0x00, 0x0B}, {0x00, 0x03}, {0x05, 0x00},
					  {0x05, 0x01}, {0x05, 0x02}, {0x05, 0x03}};
	static const uint8_t clear[][2] = {
	    {0x00, 0x00}, {0x00, 0x02}, {0x00, 0x03}, {0x00, 0x04}, {0x00, 0x05}};

	setup(true);
	OA_CHECK_EQ(oa_hctl_set_flag(&hctl, OA_HCTL_MOTOR_B, OA_HCTL_F3_PROP_VEL, true), 0);
	OA_CHECK_EQ(oa_hctl_set_flag(&hctl, OA_HCTL_MOTOR_B, OA_HCTL_F3_PROP_VEL, false), 0);
	OA_CHECK_EQ(oa_hctl_soft_reset(&hctl, OA_HCTL_MOTOR_B), 0);
	OA_CHECK_EQ(oa_hctl_init_idle(&hctl, OA_HCTL_MOTOR_B), 0);
	OA_CHECK_EQ(oa_hctl_align(&hctl, OA_HCTL_MOTOR_B), 0);
	OA_CHECK_EQ(oa_hctl_enter_control(&hctl, OA_HCTL_MOTOR_B), 0);
	check_writes(0, 1, want, OA_TEST_COUNT(want));
	fake.n_tx = 0;
	OA_CHECK_EQ(oa_hctl_clear_flags(&hctl, OA_HCTL_MOTOR_B), 0);
	check_writes(0, 1, clear, OA_TEST_COUNT(clear));
	OA_CHECK_EQ(oa_hctl_set_flag(&hctl, OA_HCTL_MOTOR_B, OA_HCTL_F1_INIT_IDLE, true),
		    -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_set_flag(&hctl, OA_HCTL_MOTOR_B, (enum oa_hctl_flag)6, true),
		    -OA_EINVAL);
}

static void actual_position_is_read_r14_first_and_sign_extended(void)
{
	int32_t pos = 0;

	setup(true);
	fake.regs[0][0x12] = 0xFF;
	fake.regs[0][0x13] = 0xFD;
	fake.regs[0][0x14] = 0x70;
	OA_CHECK_EQ(oa_hctl_read_actual_position(&hctl, OA_HCTL_MOTOR_A, &pos), 0);
	OA_CHECK_EQ(pos, -0x290);
	OA_CHECK_EQ(fake.n_tx, 3);
	OA_CHECK(fake.tx[0].is_read && fake.tx[0].reg == 0x14);
	OA_CHECK(fake.tx[1].is_read && fake.tx[1].reg == 0x13);
	OA_CHECK(fake.tx[2].is_read && fake.tx[2].reg == 0x12);
	fake.regs[0][0x12] = 0x7F;
	fake.regs[0][0x13] = 0xFF;
	fake.regs[0][0x14] = 0xFF;
	OA_CHECK_EQ(oa_hctl_read_actual_position(&hctl, OA_HCTL_MOTOR_A, &pos), 0);
	OA_CHECK_EQ(pos, 0x7FFFFF);
}

static void velocity_and_motor_command_reads_decode_their_formats(void)
{
	int16_t vel = 0;
	int8_t mc = 0;

	setup(true);
	fake.regs[1][0x35] = 0xFF;
	fake.regs[1][0x34] = 0xFE;
	fake.regs[1][0x08] = 0x00;
	OA_CHECK_EQ(oa_hctl_read_actual_velocity(&hctl, OA_HCTL_MOTOR_B, &vel), 0);
	OA_CHECK_EQ(vel, -2);
	OA_CHECK(fake.tx[0].reg == 0x35 && fake.tx[1].reg == 0x34);
	OA_CHECK_EQ(oa_hctl_read_motor_command(&hctl, OA_HCTL_MOTOR_B, &mc), 0);
	OA_CHECK_EQ(mc, -128);
}

static void init_sets_mode_90h_and_leaves_the_host_the_drives(void)
{
	static const struct fake_op want[] = {{false, OA_PIA_CONTROL, 0x90}, W(C, 0xFF)};
	struct oa_pia pia;

	fake_pia_reset(&fake);
	pia = fake_pia_bind(&fake);
	OA_CHECK_EQ(oa_hctl_init(&hctl, &pia, &cfg), 0);
	check_ops(want, OA_TEST_COUNT(want));
	OA_CHECK(!oa_hctl_has_drives(&hctl));
}

static void take_and_give_back_toggle_only_host8031(void)
{
	static const struct fake_op want[] = {W(C, 0xFD), W(C, 0xFF)};

	setup(false);
	OA_CHECK_EQ(oa_hctl_take_drives(&hctl), 0);
	OA_CHECK(oa_hctl_has_drives(&hctl));
	OA_CHECK_EQ(oa_hctl_give_back_drives(&hctl), 0);
	OA_CHECK(!oa_hctl_has_drives(&hctl));
	check_ops(want, OA_TEST_COUNT(want));
}

static void give_back_after_a_read_leaves_host8031_high(void)
{
	uint8_t v;

	setup(true);
	OA_CHECK_EQ(oa_hctl_read_reg(&hctl, OA_HCTL_MOTOR_A, 0x07, &v), 0);
	OA_CHECK_EQ(oa_hctl_give_back_drives(&hctl), 0);
	OA_CHECK((fake.pc & FK_HOST) != 0u);
	OA_CHECK((fake.pc & (FK_CSA | FK_CSB | FK_OEA | FK_OEB)) ==
		 (FK_CSA | FK_CSB | FK_OEA | FK_OEB));
}

static void access_without_the_drives_is_refused_and_silent(void)
{
	bool done = true;
	int32_t pos;

	setup(false);
	OA_CHECK_EQ(oa_hctl_write_reg(&hctl, OA_HCTL_MOTOR_A, 0x05, 0x01), -OA_EBUSY);
	OA_CHECK_EQ(oa_hctl_read_actual_position(&hctl, OA_HCTL_MOTOR_A, &pos), -OA_EBUSY);
	OA_CHECK_EQ(oa_hctl_move_trapezoid(&hctl, 0x800, 0x800), -OA_EBUSY);
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), -OA_EBUSY);
	OA_CHECK_EQ(oa_hctl_stop(&hctl), -OA_EBUSY);
	OA_CHECK_EQ(fake.n_ops, 0);
}

static void bad_arguments_are_refused_before_the_bus(void)
{
	static const struct oa_hctl_cfg bad = {.gain_k = 5,
					       .zero_a = 0xE5,
					       .pole_b = 0x40,
					       .sample_timer = 0x20,
					       .accel_q8_8 = 0x8000,
					       .max_vel_counts = 1,
					       .tolerance_counts = 0x40};
	struct oa_pia pia;
	struct oa_hctl other;
	uint8_t v;

	setup(true);
	OA_CHECK_EQ(oa_hctl_write_command_position(&hctl, OA_HCTL_MOTOR_A, 0x800000), -OA_ERANGE);
	OA_CHECK_EQ(oa_hctl_write_final_position(&hctl, OA_HCTL_MOTOR_A, -0x800001), -OA_ERANGE);
	OA_CHECK_EQ(oa_hctl_preset_actual_position(&hctl, OA_HCTL_MOTOR_A, 0x7FFFFFFF), -OA_ERANGE);
	OA_CHECK_EQ(oa_hctl_move_trapezoid(&hctl, 0x800000, 0), -OA_ERANGE);
	OA_CHECK_EQ(oa_hctl_set_acceleration(&hctl, OA_HCTL_MOTOR_A, 0x8000), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_set_max_velocity(&hctl, OA_HCTL_MOTOR_A, 0x80), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_write_status(&hctl, OA_HCTL_MOTOR_A, 0x08), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_write_reg(&hctl, (enum oa_hctl_motor)2, 0x05, 0), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_write_reg(&hctl, OA_HCTL_MOTOR_A, 0x40, 0), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_read_reg(&hctl, OA_HCTL_MOTOR_A, 0x07, NULL), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_read_reg(NULL, OA_HCTL_MOTOR_A, 0x07, &v), -OA_EINVAL);
	OA_CHECK_EQ(fake.n_ops, 0);
	pia = fake_pia_bind(&fake);
	OA_CHECK_EQ(oa_hctl_init(&other, &pia, &bad), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_init(&other, NULL, &cfg), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_init(&other, &pia, NULL), -OA_EINVAL);
}

static void trapezoid_move_follows_init_clear_zero_profile_start(void)
{
	static const uint8_t want_a[][2] = {
	    {0x05, 0x01},							  /* Init/Idle */
	    {0x00, 0x00}, {0x00, 0x02}, {0x00, 0x03}, {0x00, 0x04}, {0x00, 0x05}, /* flags */
	    {0x13, 0x00},			      /* clear actual position */
	    {0x0C, 0x00}, {0x0D, 0x00}, {0x0E, 0x00}, /* command position 0 */
	    {0x27, 0x00}, {0x26, 0x01},		      /* acceleration 0001h */
	    {0x28, 0x01},			      /* maximum velocity */
	    {0x2B, 0x00}, {0x2A, 0x02}, {0x29, 0x90}, /* final position 000290h */
	    {0x05, 0x03},			      /* control: position */
	    {0x00, 0x08},			      /* F0: start the profile */
	};
	static const uint8_t want_b_final[][2] = {{0x2B, 0xFF}, {0x2A, 0xFD}, {0x29, 0x70}};
	int n = OA_TEST_COUNT(want_a);

	setup(true);
	OA_CHECK_EQ(oa_hctl_move_trapezoid(&hctl, 0x290, -0x290), 0);
	OA_CHECK_EQ(fake.n_tx, 2 * n);
	check_writes(0, 0, want_a, n);
	check_writes(n + 13, 1, want_b_final, 3);
}

static void move_is_finished_only_with_f0_clear_and_both_errors_below_40h(void)
{
	bool done = true;

	setup(true);
	OA_CHECK_EQ(oa_hctl_move_trapezoid(&hctl, 0x800, 0x800), 0);
	/* the fake chips keep F0 in the flag register only; status bit 4 is what counts */
	fake.regs[0][0x07] = 0x10; /* F0 still set on A */
	fake.regs[1][0x07] = 0x00;
	fake.regs[0][0x12] = 0x00;
	fake.regs[0][0x13] = 0x08;
	fake.regs[0][0x14] = 0x00;
	fake.regs[1][0x12] = 0x00;
	fake.regs[1][0x13] = 0x08;
	fake.regs[1][0x14] = 0x00;
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK(!done);
	fake.regs[0][0x07] = 0x00;
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK(done);
	/* B short by exactly 40h: not finished (strictly less than the tolerance) */
	fake.regs[1][0x13] = 0x07;
	fake.regs[1][0x14] = 0xC0;
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK(!done);
	/* B short by 3Fh, over by nothing on A: finished */
	fake.regs[1][0x14] = 0xC1;
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK(done);
	/* A beyond the target by 40h: not finished */
	fake.regs[0][0x14] = 0x40;
	OA_CHECK_EQ(oa_hctl_move_finished(&hctl, &done), 0);
	OA_CHECK(!done);
}

static void commutator_registers_are_written_r18_to_r1f(void)
{
	static const uint8_t want[][2] = {{0x18, 0x30}, {0x19, 0x05}, {0x1A, 0x08},
					  {0x1B, 0x08}, {0x1C, 0xFE}, {0x1F, 0x10}};
	const struct oa_hctl_commutator c = {0x30, 0x05, 0x08, 0x08, -2, 0x10};
	const struct oa_hctl_commutator bad = {0x80, 0, 0, 0, 0, 0};

	setup(true);
	OA_CHECK_EQ(oa_hctl_set_commutator(&hctl, OA_HCTL_MOTOR_A, &c), 0);
	check_writes(0, 0, want, OA_TEST_COUNT(want));
	OA_CHECK_EQ(oa_hctl_set_commutator(&hctl, OA_HCTL_MOTOR_A, &bad), -OA_EINVAL);
	OA_CHECK_EQ(oa_hctl_set_commutator(&hctl, OA_HCTL_MOTOR_A, NULL), -OA_EINVAL);
}

static void clear_positions_writes_r13h_on_both_chips(void)
{
	setup(true);
	OA_CHECK_EQ(oa_hctl_clear_positions(&hctl), 0);
	OA_CHECK_EQ(fake.n_tx, 2);
	OA_CHECK(!fake.tx[0].is_read && fake.tx[0].chip == 0 && fake.tx[0].reg == 0x13);
	OA_CHECK(!fake.tx[1].is_read && fake.tx[1].chip == 1 && fake.tx[1].reg == 0x13);
}

static void stop_puts_both_in_proportional_velocity_at_zero(void)
{
	static const uint8_t want[][2] = {
	    {0x05, 0x01}, {0x00, 0x00}, {0x00, 0x02}, {0x00, 0x03}, {0x00, 0x04},
	    {0x00, 0x05}, {0x24, 0x00}, {0x23, 0x00}, {0x00, 0x0B}, {0x05, 0x03},
	};
	int n = OA_TEST_COUNT(want);

	setup(true);
	OA_CHECK_EQ(oa_hctl_stop(&hctl), 0);
	OA_CHECK_EQ(fake.n_tx, 2 * n);
	check_writes(0, 0, want, n);
	check_writes(n, 1, want, n);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"write_cycle_is_the_listings_setregmc_then_writemc",
	     write_cycle_is_the_listings_setregmc_then_writemc},
	    {"read_cycle_is_the_listings_setregmc_then_readmc",
	     read_cycle_is_the_listings_setregmc_then_readmc},
	    {"every_call_keeps_the_bus_rules", every_call_keeps_the_bus_rules},
	    {"command_position_is_written_msb_first_r0c_r0d_r0e",
	     command_position_is_written_msb_first_r0c_r0d_r0e},
	    {"final_position_is_written_r2b_r2a_r29_as_the_listing",
	     final_position_is_written_r2b_r2a_r29_as_the_listing},
	    {"preset_is_written_r15_r16_then_r17", preset_is_written_r15_r16_then_r17},
	    {"velocity_accel_and_small_registers_have_the_data_sheet_layout",
	     velocity_accel_and_small_registers_have_the_data_sheet_layout},
	    {"flags_and_program_counter_use_the_flag_write_format",
	     flags_and_program_counter_use_the_flag_write_format},
	    {"actual_position_is_read_r14_first_and_sign_extended",
	     actual_position_is_read_r14_first_and_sign_extended},
	    {"velocity_and_motor_command_reads_decode_their_formats",
	     velocity_and_motor_command_reads_decode_their_formats},
	    {"init_sets_mode_90h_and_leaves_the_host_the_drives",
	     init_sets_mode_90h_and_leaves_the_host_the_drives},
	    {"take_and_give_back_toggle_only_host8031", take_and_give_back_toggle_only_host8031},
	    {"give_back_after_a_read_leaves_host8031_high",
	     give_back_after_a_read_leaves_host8031_high},
	    {"access_without_the_drives_is_refused_and_silent",
	     access_without_the_drives_is_refused_and_silent},
	    {"bad_arguments_are_refused_before_the_bus", bad_arguments_are_refused_before_the_bus},
	    {"trapezoid_move_follows_init_clear_zero_profile_start",
	     trapezoid_move_follows_init_clear_zero_profile_start},
	    {"move_is_finished_only_with_f0_clear_and_both_errors_below_40h",
	     move_is_finished_only_with_f0_clear_and_both_errors_below_40h},
	    {"commutator_registers_are_written_r18_to_r1f",
	     commutator_registers_are_written_r18_to_r1f},
	    {"clear_positions_writes_r13h_on_both_chips",
	     clear_positions_writes_r13h_on_both_chips},
	    {"stop_puts_both_in_proportional_velocity_at_zero",
	     stop_puts_both_in_proportional_velocity_at_zero},
	};
	return oa_test_run("fw_hctl_bus", cases, OA_TEST_COUNT(cases));
}
