/*
 * Check of scan_cost.sh's Cortex-M4 method: a loop of exactly 4 instructions (subs, nop, nop,
 * bne) run argv[1] times. The difference of the counts for two values of argv[1] must be
 * 4 times the difference of the values, or the counting misses or doubles instructions.
 */
#include <stdio.h>
#include <stdlib.h>

static void spin(unsigned n)
{
	__asm__ volatile("1: subs %0, %0, #1\n\tnop\n\tnop\n\tbne 1b" : "+r"(n) : : "cc");
}

int main(int argc, char **argv)
{
	unsigned n = argc > 1 ? (unsigned)strtoul(argv[1], NULL, 10) : 1u;

	spin(n);
	printf("n=%u\n", n);
	return 0;
}
