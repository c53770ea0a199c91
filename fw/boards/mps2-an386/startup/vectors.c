/*
 * The Cortex-M4 vector table: initial stack pointer, reset and the system exceptions. No
 * peripheral interrupt is used (the firmware polls its tick), so the table stops at SysTick.
 * Every fault ends the run with OA_BOARD_FAULT_EXIT_CODE, so a test that crashes fails loudly
 * instead of hanging QEMU.
 */
#include "semihost.h"
#include "startup.h"

static void oa_board_fault_handler(void)
{
	static const char digits[] = "0123456789";
	uint8_t msg[] = "\nFAULT: exception 00\n";
	uint32_t ipsr;

	/* IPSR holds the number of the exception being handled (3 = HardFault, 5 = BusFault). */
	__asm__ volatile("mrs %0, ipsr" : "=r"(ipsr));
	ipsr &= 0x1ffu;
	msg[sizeof(msg) - 4u] = (uint8_t)digits[(ipsr / 10u) % 10u];
	msg[sizeof(msg) - 3u] = (uint8_t)digits[ipsr % 10u];
	(void)oa_semihost_call(OA_SEMIHOST_SYS_WRITE0, (uintptr_t)msg);
	oa_semihost_exit(OA_BOARD_FAULT_EXIT_CODE);
}

void oa_board_copy_data(void)
{
	const uint32_t *src = __data_load__;

	for (uint32_t *dst = __data_start__; dst < __data_end__;) {
		*dst++ = *src++;
	}
}

typedef void (*oa_board_vector)(void);

__attribute__((section(".vectors"), used)) const oa_board_vector oa_board_vector_table[16] = {
    (oa_board_vector)(uintptr_t)__stack_top, /* initial SP */
    Reset_Handler,
    oa_board_fault_handler, /* NMI */
    oa_board_fault_handler, /* HardFault */
    oa_board_fault_handler, /* MemManage */
    oa_board_fault_handler, /* BusFault */
    oa_board_fault_handler, /* UsageFault */
    0,
    0,
    0,
    0,
    oa_board_fault_handler, /* SVCall */
    oa_board_fault_handler, /* DebugMonitor */
    0,
    oa_board_fault_handler, /* PendSV */
    oa_board_fault_handler, /* SysTick (never enabled) */
};
