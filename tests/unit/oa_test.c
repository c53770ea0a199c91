#include "oa_test.h"

int oa_test_failures;

/* Decimal text of v into buf (at least 21 bytes); returns buf. */
static const char *oa_test_lltoa(char *buf, long long v)
{
	char tmp[21];
	int n = 0, i = 0;
	unsigned long long u = v < 0 ? 0ull - (unsigned long long)v : (unsigned long long)v;
	do {
		tmp[n++] = (char)('0' + (int)(u % 10u));
		u /= 10u;
	} while (u != 0u);
	if (v < 0) {
		buf[i++] = '-';
	}
	while (n > 0) {
		buf[i++] = tmp[--n];
	}
	buf[i] = '\0';
	return buf;
}

void oa_test_report_ne(const char *file, int line, const char *a, const char *b, long long va,
		       long long vb)
{
	char sa[21], sb[21];
	printf("%s:%d: %s == %s failed: %s != %s\n", file, line, a, b, oa_test_lltoa(sa, va),
	       oa_test_lltoa(sb, vb));
	oa_test_failures++;
}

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
