/* The 8255 PIA abstraction: control words and port access through the board's ops. */
#include "oa/pia.h"

#include <stddef.h>

#include "oa/err.h"

static bool pia_ok(const struct oa_pia *pia)
{
	return pia != NULL && pia->ops != NULL && pia->ops->write != NULL && pia->ops->read != NULL;
}

static bool is_data_port(enum oa_pia_port port)
{
	return port == OA_PIA_PORT_A || port == OA_PIA_PORT_B || port == OA_PIA_PORT_C;
}

uint8_t oa_pia_mode0_word(bool a_in, bool c_upper_in, bool b_in, bool c_lower_in)
{
	unsigned w = OA_PIA_CW_MODE_SET;

	w |= a_in ? OA_PIA_CW_A_IN : 0u;
	w |= c_upper_in ? OA_PIA_CW_C_UPPER_IN : 0u;
	w |= b_in ? OA_PIA_CW_B_IN : 0u;
	w |= c_lower_in ? OA_PIA_CW_C_LOWER_IN : 0u;
	return (uint8_t)w;
}

uint8_t oa_pia_bsr_word(uint8_t bit, bool set)
{
	if (bit > 7u) {
		return 0xFFu;
	}
	return (uint8_t)(((unsigned)bit << 1) | (set ? 1u : 0u));
}

int oa_pia_set_mode(const struct oa_pia *pia, uint8_t word)
{
	if (!pia_ok(pia) || (word & OA_PIA_CW_MODE_SET) == 0u) {
		return -OA_EINVAL;
	}
	pia->ops->write(pia->ctx, OA_PIA_CONTROL, word);
	return 0;
}

int oa_pia_set_pc_bit(const struct oa_pia *pia, uint8_t bit, bool set)
{
	if (!pia_ok(pia) || bit > 7u) {
		return -OA_EINVAL;
	}
	pia->ops->write(pia->ctx, OA_PIA_CONTROL, oa_pia_bsr_word(bit, set));
	return 0;
}

int oa_pia_write(const struct oa_pia *pia, enum oa_pia_port port, uint8_t value)
{
	if (!pia_ok(pia) || !is_data_port(port)) {
		return -OA_EINVAL;
	}
	pia->ops->write(pia->ctx, port, value);
	return 0;
}

int oa_pia_read(const struct oa_pia *pia, enum oa_pia_port port, uint8_t *value)
{
	if (!pia_ok(pia) || !is_data_port(port) || value == NULL) {
		return -OA_EINVAL;
	}
	*value = pia->ops->read(pia->ctx, port);
	return 0;
}
