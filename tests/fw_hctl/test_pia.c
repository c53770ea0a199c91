/* The PIA abstraction: control words built to the 8255 data sheet's layout (by hand). */
#include "fake_pia.h"
#include "oa/err.h"
#include "oa/pia.h"
#include "oa_test.h"

static void mode0_words_match_the_data_sheet_table(void)
{
	OA_CHECK_EQ(oa_pia_mode0_word(false, false, false, false), 0x80);
	OA_CHECK_EQ(oa_pia_mode0_word(true, false, false, false), 0x90);
	OA_CHECK_EQ(oa_pia_mode0_word(false, true, false, false), 0x88);
	OA_CHECK_EQ(oa_pia_mode0_word(false, false, true, false), 0x82);
	OA_CHECK_EQ(oa_pia_mode0_word(false, false, false, true), 0x81);
	OA_CHECK_EQ(oa_pia_mode0_word(true, true, true, true), 0x9B);
	OA_CHECK_EQ(OA_PIA_MODE0_A_IN_BC_OUT, 0x90);
}

static void bit_set_reset_words_encode_bit_and_value(void)
{
	OA_CHECK_EQ(oa_pia_bsr_word(5, true), 0x0B);
	OA_CHECK_EQ(oa_pia_bsr_word(5, false), 0x0A);
	OA_CHECK_EQ(oa_pia_bsr_word(0, true), 0x01);
	OA_CHECK_EQ(oa_pia_bsr_word(0, false), 0x00);
	OA_CHECK_EQ(oa_pia_bsr_word(7, true), 0x0F);
	OA_CHECK_EQ(oa_pia_bsr_word(7, false), 0x0E);
	OA_CHECK_EQ(oa_pia_bsr_word(8, true), 0xFF);
}

static void port_calls_reach_the_ops_and_bad_ones_do_not(void)
{
	static struct fake_pia f;
	struct oa_pia pia;
	uint8_t v = 0;

	fake_pia_reset(&f);
	pia = fake_pia_bind(&f);
	OA_CHECK_EQ(oa_pia_set_mode(&pia, 0x90), 0);
	OA_CHECK_EQ(oa_pia_set_pc_bit(&pia, 1, false), 0);
	OA_CHECK_EQ(oa_pia_write(&pia, OA_PIA_PORT_B, 0x5A), 0);
	OA_CHECK_EQ(oa_pia_read(&pia, OA_PIA_PORT_B, &v), 0);
	OA_CHECK_EQ(v, 0x5A);
	OA_CHECK_EQ(f.n_ops, 4);
	OA_CHECK(f.ops[0].port == OA_PIA_CONTROL && f.ops[0].value == 0x90);
	OA_CHECK(f.ops[1].port == OA_PIA_CONTROL && f.ops[1].value == 0x02);
	OA_CHECK_EQ(oa_pia_set_mode(&pia, 0x0B), -OA_EINVAL);
	OA_CHECK_EQ(oa_pia_set_pc_bit(&pia, 8, true), -OA_EINVAL);
	OA_CHECK_EQ(oa_pia_write(&pia, OA_PIA_CONTROL, 0x90), -OA_EINVAL);
	OA_CHECK_EQ(oa_pia_read(&pia, OA_PIA_PORT_A, NULL), -OA_EINVAL);
	OA_CHECK_EQ(oa_pia_write(NULL, OA_PIA_PORT_A, 0), -OA_EINVAL);
	OA_CHECK_EQ(f.n_ops, 4);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"mode0_words_match_the_data_sheet_table", mode0_words_match_the_data_sheet_table},
	    {"bit_set_reset_words_encode_bit_and_value", bit_set_reset_words_encode_bit_and_value},
	    {"port_calls_reach_the_ops_and_bad_ones_do_not",
	     port_calls_reach_the_ops_and_bad_ones_do_not},
	};
	return oa_test_run("fw_pia", cases, OA_TEST_COUNT(cases));
}
