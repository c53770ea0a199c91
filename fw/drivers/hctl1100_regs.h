/*
 * HCTL-1100 register map and program-counter values, named after the data sheet
 * (shared reference hctl1100-8255.md section 1.2). Private to fw/drivers.
 */
#ifndef OA_HCTL1100_REGS_H
#define OA_HCTL1100_REGS_H

#define HCTL_REG_FLAG	      0x00u /* W: bits 2-0 flag number, bit 3 value */
#define HCTL_REG_PC	      0x05u /* W: program counter, 00h..03h */
#define HCTL_REG_STATUS	      0x07u /* R all bits, W bits 3-0 */
#define HCTL_REG_MOTOR_CMD    0x08u /* R/W: MC port, two's complement + 80h */
#define HCTL_REG_PWM	      0x09u /* R/W: PWM motor command */
#define HCTL_REG_CMD_POS_MSB  0x0Cu /* R/W: command position, MSB */
#define HCTL_REG_CMD_POS_MID  0x0Du
#define HCTL_REG_CMD_POS_LSB  0x0Eu /* writing it latches all 24 bits */
#define HCTL_REG_SAMPLE_TIMER 0x0Fu /* R/W: t = 16(T+1)/f_clk */
#define HCTL_REG_ACT_POS_MSB  0x12u /* R */
#define HCTL_REG_ACT_POS_MID  0x13u /* R; any write clears the actual position */
#define HCTL_REG_ACT_POS_LSB  0x14u /* R; reading it latches all three bytes */
#define HCTL_REG_PRESET_MSB   0x15u /* W */
#define HCTL_REG_PRESET_MID   0x16u /* W */
#define HCTL_REG_PRESET_LSB   0x17u /* W; loads all three, Init/Idle only */
#define HCTL_REG_COMMUT_RING  0x18u
#define HCTL_REG_COMMUT_VTIM  0x19u
#define HCTL_REG_COMMUT_X     0x1Au
#define HCTL_REG_COMMUT_Y     0x1Bu
#define HCTL_REG_COMMUT_OFS   0x1Cu
#define HCTL_REG_COMMUT_MAXAD 0x1Fu
#define HCTL_REG_FILTER_A     0x20u /* zero */
#define HCTL_REG_FILTER_B     0x21u /* pole */
#define HCTL_REG_FILTER_K     0x22u /* gain */
#define HCTL_REG_CMD_VEL_LSB  0x23u /* proportional velocity, 12.4, LSB */
#define HCTL_REG_CMD_VEL_MSB  0x24u
#define HCTL_REG_ACCEL_LSB    0x26u /* 8.8 fraction */
#define HCTL_REG_ACCEL_MSB    0x27u /* 8.8 integer, 00h..7Fh */
#define HCTL_REG_MAX_VEL      0x28u /* trapezoid, 00h..7Fh */
#define HCTL_REG_FINAL_LSB    0x29u /* trapezoid final position, LSB */
#define HCTL_REG_FINAL_MID    0x2Au
#define HCTL_REG_FINAL_MSB    0x2Bu
#define HCTL_REG_ACT_VEL_LSB  0x34u /* R */
#define HCTL_REG_ACT_VEL_MSB  0x35u /* R */
#define HCTL_REG_INT_VEL      0x3Cu /* integral velocity command, 8-bit */
#define HCTL_REG_MAX	      0x3Fu /* highest address on the 6-bit register bus */

#define HCTL_PC_RESET	  0x00u
#define HCTL_PC_INIT_IDLE 0x01u
#define HCTL_PC_ALIGN	  0x02u
#define HCTL_PC_CONTROL	  0x03u

#define HCTL_FLAG_SET 0x08u /* bit 3 of a flag write: 1 sets, 0 clears */

#endif /* OA_HCTL1100_REGS_H */
