/**
 * @file
 * @brief Intel 8255 PIA abstraction: ports, mode-0 control words, port C bit set/reset.
 *
 * The 8031 of the 1992 unit reached the two HCTL-1100 motor controllers through an 8255
 * (thesis 7.4.1, appendix 5). The firmware sees the chip only through `struct oa_pia_ops`:
 * the board, the SIL harness's emulator and the unit-test fake each provide one ops table.
 * The functions here build the control words the 8255 data sheet defines (D7 = 1 mode
 * definition, D7 = 0 port C bit set/reset) and pass them to the ops; none of them waits.
 *
 * Mode word layout (D7 = 1): D6-D5 group A mode, D4 port A direction, D3 port C upper
 * direction, D2 group B mode, D1 port B direction, D0 port C lower direction; a direction bit
 * of 1 is input. Only mode 0 (basic input/output) is used by this product. Note that the
 * 8255 clears every output latch when a mode word is written.
 */
#ifndef OA_PIA_H
#define OA_PIA_H

#include <stdbool.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

/** @brief Ports of the 8255 PIA (addresses A1:A0 of the chip). */
enum oa_pia_port {
	OA_PIA_PORT_A = 0,  /**< port A: data read back from the motor controllers */
	OA_PIA_PORT_B = 1,  /**< port B: motor-controller address and data */
	OA_PIA_PORT_C = 2,  /**< port C: bus control lines (ALE, CS, R/W, OE, HOST/8031) */
	OA_PIA_CONTROL = 3, /**< control register: mode words and port C bit set/reset */
};

/** @brief Bus operations on an 8255 PIA. */
struct oa_pia_ops {
	/**
	 * @brief Write @p value to @p port (a mode word or bit set/reset to OA_PIA_CONTROL).
	 * @param[in,out] ctx the board's PIA state (struct oa_pia::ctx).
	 * @param[in] port the port or the control register.
	 * @param[in] value the byte, 0..255.
	 */
	void (*write)(void *ctx, enum oa_pia_port port, uint8_t value);
	/**
	 * @brief Read @p port; an output port reads back its latch, as the 8255 does.
	 * @param[in,out] ctx the board's PIA state (struct oa_pia::ctx).
	 * @param[in] port port A, B or C.
	 * @return the byte on (or latched for) the port, 0..255.
	 */
	uint8_t (*read)(void *ctx, enum oa_pia_port port);
};

/** @brief A PIA instance: its ops and the board's context for them. */
struct oa_pia {
	const struct oa_pia_ops *ops; /**< operations, owned by the board; never NULL when used */
	void *ctx;		      /**< board, emulator or fake state passed to each op */
};

/** @brief D7 of a control word: 1 = mode definition, 0 = port C bit set/reset. */
#define OA_PIA_CW_MODE_SET 0x80u
/** @brief Mode-word direction bit: port A is an input. */
#define OA_PIA_CW_A_IN 0x10u
/** @brief Mode-word direction bit: port C upper half (PC7-PC4) is an input. */
#define OA_PIA_CW_C_UPPER_IN 0x08u
/** @brief Mode-word direction bit: port B is an input. */
#define OA_PIA_CW_B_IN 0x02u
/** @brief Mode-word direction bit: port C lower half (PC3-PC0) is an input. */
#define OA_PIA_CW_C_LOWER_IN 0x01u
/**
 * @brief The listing's mode word 90h: both groups mode 0, port A input, B and C outputs.
 *
 * Written by the 8031's `setup` routine (appendix 3) before any motor-controller access.
 */
#define OA_PIA_MODE0_A_IN_BC_OUT 0x90u

/**
 * @brief Build a mode-0 mode-definition word from four port directions.
 * @param[in] a_in       true: port A is an input.
 * @param[in] c_upper_in true: PC7-PC4 are inputs.
 * @param[in] b_in       true: port B is an input.
 * @param[in] c_lower_in true: PC3-PC0 are inputs.
 * @return the control word, in 80h..9Bh (D7 = 1, D6 = D5 = D2 = 0).
 */
uint8_t oa_pia_mode0_word(bool a_in, bool c_upper_in, bool b_in, bool c_lower_in);

/**
 * @brief Build a port C bit set/reset control word.
 * @param[in] bit port C bit number, 0 (PC0) .. 7 (PC7).
 * @param[in] set true sets the bit, false resets it.
 * @return the control word (D7 = 0, D3-D1 = @p bit, D0 = @p set), or 0xFF when @p bit > 7
 *         (0xFF is a mode word, never a bit set/reset word, so it cannot be mistaken for one).
 */
uint8_t oa_pia_bsr_word(uint8_t bit, bool set);

/**
 * @brief Write a mode-definition word to the control register.
 *
 * The 8255 resets every output latch to 00h on a mode write; callers re-establish their
 * idle output levels afterwards.
 * @param[in] pia  the PIA.
 * @param[in] word a mode word (D7 = 1), e.g. #OA_PIA_MODE0_A_IN_BC_OUT.
 * @retval 0 written.
 * @retval -OA_EINVAL @p pia or its ops is NULL, or @p word has D7 = 0 (that would be a bit
 *         set/reset command; use oa_pia_set_pc_bit()).
 */
int oa_pia_set_mode(const struct oa_pia *pia, uint8_t word);

/**
 * @brief Set or reset one port C output bit with a bit set/reset control word.
 *
 * One control-register write; the other port C bits and the mode are unchanged.
 * @param[in] pia the PIA.
 * @param[in] bit port C bit number, 0..7.
 * @param[in] set true sets the bit, false resets it.
 * @retval 0 written.
 * @retval -OA_EINVAL @p pia or its ops is NULL, or @p bit > 7.
 */
int oa_pia_set_pc_bit(const struct oa_pia *pia, uint8_t bit, bool set);

/**
 * @brief Write a data port (A, B or C).
 * @param[in] pia   the PIA.
 * @param[in] port  #OA_PIA_PORT_A, #OA_PIA_PORT_B or #OA_PIA_PORT_C.
 * @param[in] value the byte to latch; only pins of output ports change.
 * @retval 0 written.
 * @retval -OA_EINVAL @p pia or its ops is NULL, or @p port is the control register (use
 *         oa_pia_set_mode() or oa_pia_set_pc_bit()) or not a port.
 */
int oa_pia_write(const struct oa_pia *pia, enum oa_pia_port port, uint8_t value);

/**
 * @brief Read a data port (A, B or C).
 * @param[in]  pia   the PIA.
 * @param[in]  port  #OA_PIA_PORT_A, #OA_PIA_PORT_B or #OA_PIA_PORT_C.
 * @param[out] value the pins of an input port or the latch of an output port.
 * @retval 0 read.
 * @retval -OA_EINVAL a NULL argument, or @p port is the control register or not a port.
 */
int oa_pia_read(const struct oa_pia *pia, enum oa_pia_port port, uint8_t *value);

#ifdef __cplusplus
}
#endif

#endif /* OA_PIA_H */
