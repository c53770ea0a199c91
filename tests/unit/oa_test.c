#include "oa_test.h"

int oa_test_failures;

int oa_test_run(const char *suite, const struct oa_test_case *cases, int n)
{
	int passed = 0, failed = 0;
	for (int i = 0; i < n; i++) {
		int before = oa_test_failures;
		cases[i].fn();
		if (oa_test_failures == before) {
			passed++;
			printf("[ ok ] %s.%s\n", suite, cases[i].name);
		} else {
			failed++;
			printf("[FAIL] %s.%s\n", suite, cases[i].name);
		}
	}
	printf("%s: %d passed, %d failed\n", suite, passed, failed);
	return failed;
}
