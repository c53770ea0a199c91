/*
 * One-scan check and benchmark for x86-64 and Cortex-M4: scans the test frame N times
 * (argv[1], default 1), checks the result against the Python reference and prints it.
 * Exit status: 0 when the result matches, else the mismatch bits of scan_run_check().
 * tools/bench/scan_cost.sh counts the instructions of N = 1 and N = 11 and divides the
 * difference by 10, so set-up and printing cancel out.
 */
#include <stdio.h>
#include <stdlib.h>

#include "scan_run.h"

int main(int argc, char **argv)
{
	static struct scan_run s;
	long n = argc > 1 ? strtol(argv[1], NULL, 10) : 1;
	int err = scan_run_init(&s);
	int bad;

	for (long i = 0; i < n && err == 0; i++) {
		err = scan_run_once(&s);
	}
	if (err != 0) {
		printf("scan failed: %d\n", err);
		return 100;
	}
	bad = scan_run_check(&s);
	printf("scans %ld codes %u leftmost %u rightmost %u left %d centre %d right %d "
	       "digest 0x%04X %s\n",
	       n, (unsigned)s.result.code_count, (unsigned)s.result.leftmost_col,
	       (unsigned)s.result.rightmost_col, s.result.left, s.result.centre, s.result.right,
	       (unsigned)scan_run_digest(&s.result),
	       bad == 0 ? "matches the reference" : "MISMATCH");
	return bad;
}
