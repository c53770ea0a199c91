/* The table look-up (hand-written; the tables beside it are generated). */
#include "oa/lut.h"

uint8_t oa_lut_recovery_steps(const struct oa_lut_recovery *table, uint16_t dev_abs_u)
{
	uint8_t i;

	for (i = 0; i < table->n; i++) {
		if (dev_abs_u <= table->segs[i].max_dev_u) {
			return table->segs[i].heading_steps;
		}
	}
	return table->segs[table->n - 1u].heading_steps;
}
