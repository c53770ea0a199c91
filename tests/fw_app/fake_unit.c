#include "fake_unit.h"

#include <string.h>

#include "oa_test.h"

void fake_unit_step_us(struct fake_unit *u, uint32_t dt_us)
{
	u->now += dt_us;
	OA_CHECK_EQ(oa_app_step(&u->app, u->now), 0);
}

void fake_unit_key_after(struct fake_unit *u, char c, uint32_t dt_us)
{
	fake_serial_feed(&u->ser, &c, 1);
	fake_unit_step_us(u, dt_us);
}

void fake_unit_frame(struct fake_unit *u, enum fake_view v)
{
	u->fs.view = v;
	u->fs.ready = true;
	fake_unit_step_us(u, 25000u);
}

bool fake_unit_host_has_drives(const struct fake_unit *u)
{
	return (u->pia.pc & FK_HOST) != 0u;
}

bool fake_unit_tx_contains(const struct fake_unit *u, const char *text)
{
	size_t n = strlen(text), i;

	for (i = 0; i + n <= u->ser.tx_len; i++) {
		if (memcmp(&u->ser.tx[i], text, n) == 0) {
			return true;
		}
	}
	return false;
}
