/*
 * Self-tests of the target test set-up, run under QEMU. Each binary is expected to FAIL in a
 * precise way; ctest matches what it prints (tests/target/CMakeLists.txt):
 *   target_check_eq_prints_64bit_values   a failing OA_CHECK_EQ shows both values in full
 *   target_fault_exits_with_code_120      a bus fault reaches the board's fault handler
 * Built from this one file with TARGET_SELFTEST_CASE selecting the case.
 */
#include <stdint.h>

#include "oa_test.h"

static void check_eq_prints_64bit_values(void)
{
	OA_CHECK_EQ(-9223372036854775807LL - 1, 9223372036854775807LL);
	OA_CHECK_EQ(1, 2);
}

static void fault_exits_with_code_120(void)
{
	/* Nothing is mapped at 0xF0000000 on mps2-an386: the store is a bus fault. */
	volatile uint32_t *nowhere = (volatile uint32_t *)(uintptr_t)0xF0000000u;
	*nowhere = 1u;
	printf("still running after the fault\n");
}

int main(void)
{
	static const struct oa_test_case cases[] = {
#if TARGET_SELFTEST_CASE == 1
		{"check_eq_prints_64bit_values", check_eq_prints_64bit_values},
#else
		{"fault_exits_with_code_120", fault_exits_with_code_120},
#endif
	};
	return oa_test_run("target_selftest", cases, OA_TEST_COUNT(cases));
}
