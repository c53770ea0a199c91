/*
 * ARM semihosting calls (BKPT 0xAB on Cortex-M), as QEMU and debuggers implement them.
 * Private to the mps2-an386 board. On a real board without a debugger attached a BKPT
 * faults, so only the QEMU and debug builds may route anything through these.
 */
#ifndef OA_BOARD_SEMIHOST_H
#define OA_BOARD_SEMIHOST_H

#include <stdint.h>

/* Operation numbers of the ARM semihosting specification, version 2. */
#define OA_SEMIHOST_SYS_OPEN	      0x01u
#define OA_SEMIHOST_SYS_WRITEC	      0x03u
#define OA_SEMIHOST_SYS_WRITE0	      0x04u
#define OA_SEMIHOST_SYS_WRITE	      0x05u
#define OA_SEMIHOST_SYS_READC	      0x07u
#define OA_SEMIHOST_SYS_EXIT	      0x18u
#define OA_SEMIHOST_SYS_EXIT_EXTENDED 0x20u
/* Reason code of SYS_EXIT(_EXTENDED): the application ended normally. */
#define OA_SEMIHOST_ADP_APPLICATION_EXIT 0x20026u

/* Issues semihosting operation op with argument block (or value) arg; returns r0. */
int32_t oa_semihost_call(uint32_t op, uintptr_t arg);

/* Writes one byte to the debug console (QEMU: its stderr). */
void oa_semihost_putc(uint8_t c);

/* Opens the host's standard output (":tt" for writing); returns its handle or -1. */
int32_t oa_semihost_open_stdout(void);

/* Writes len bytes to an open handle; returns the number of bytes NOT written (0 = all). */
int32_t oa_semihost_write(int32_t handle, const uint8_t *buf, uint32_t len);

/* Ends the simulation; QEMU exits with status code & 0xff. Does not return. */
void oa_semihost_exit(int code) __attribute__((noreturn));

#endif /* OA_BOARD_SEMIHOST_H */
