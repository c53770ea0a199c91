/*
 * Minimal C99 unit-test support for the firmware's tests. They must also run on the
 * Cortex-M4 target under QEMU (semihosting stdio), where no C++ test framework is available,
 * so this stays plain C and tiny. Output: one line per failed check, then
 * "N passed, N failed" for the cases of the binary; the exit status is the failure count.
 */
#ifndef OA_TEST_H
#define OA_TEST_H

#include <stdio.h>
#include <string.h>

struct oa_test_case {
	const char *name;
	void (*fn)(void);
};

extern int oa_test_failures;

#define OA_CHECK(cond)                                                                             \
	do {                                                                                       \
		if (!(cond)) {                                                                     \
			printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);            \
			oa_test_failures++;                                                        \
		}                                                                                  \
	} while (0)

#define OA_CHECK_EQ(a, b)                                                                          \
	do {                                                                                       \
		long long oa_a_ = (long long)(a), oa_b_ = (long long)(b);                          \
		if (oa_a_ != oa_b_) {                                                              \
			oa_test_report_ne(__FILE__, __LINE__, #a, #b, oa_a_, oa_b_);               \
		}                                                                                  \
	} while (0)

/* Reports a failed OA_CHECK_EQ and counts it. Formats the values itself, because newlib-nano's
 * printf on the target has no %lld. */
void oa_test_report_ne(const char *file, int line, const char *a, const char *b, long long va,
		       long long vb);

/* Runs every case, prints a line per case and the closing count; returns the number failed. */
int oa_test_run(const char *suite, const struct oa_test_case *cases, int n);

#define OA_TEST_COUNT(cases) ((int)(sizeof(cases) / sizeof((cases)[0])))

#endif /* OA_TEST_H */
