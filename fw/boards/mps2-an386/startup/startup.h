/*
 * Start-up of the mps2-an386 board: the vector table (vectors.c) and the reset handler, of
 * which there are two: reset_bare.c for the firmware image (no C library at all) and
 * reset_rdimon.c for the unit tests (newlib's rdimon crt0, for semihosted stdio).
 */
#ifndef OA_BOARD_STARTUP_H
#define OA_BOARD_STARTUP_H

#include <stdint.h>

/* Symbols of ld/sections.ld. */
extern uint32_t __stack_top[];
extern uint32_t __data_load__[], __data_start__[], __data_end__[];
extern uint32_t __bss_start__[], __bss_end__[];

/* Entered from the reset vector with the stack pointer at __stack_top. */
void Reset_Handler(void) __attribute__((noreturn));

/* Status QEMU exits with when the CPU takes a fault (HardFault, MemManage, BusFault, ...). */
#define OA_BOARD_FAULT_EXIT_CODE 120

/* Copies the initialised data from flash to RAM. */
void oa_board_copy_data(void);

#endif /* OA_BOARD_STARTUP_H */
