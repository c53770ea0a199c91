#include "fake_pia.h"

#include <string.h>

void fake_pia_reset(struct fake_pia *f)
{
	memset(f, 0, sizeof(*f));
	f->pc = 0xFF;
}

int fake_pia_violations(const struct fake_pia *f)
{
	return f->both_cs_low + f->cs_without_ale + f->data_changed_in_cs + f->oe_on_write +
	       f->oe_while_writing_buffer + f->access_while_host;
}

static void add_tx(struct fake_pia *f, bool is_read, int chip, uint8_t value)
{
	if (f->n_tx < FAKE_MAX_TX) {
		struct fake_tx *t = &f->tx[f->n_tx++];
		t->is_read = is_read;
		t->chip = chip;
		t->reg = f->addr;
		t->value = value;
	}
}

/* The motor board's view of a new port C level. */
static void port_c_changed(struct fake_pia *f, uint8_t nv)
{
	uint8_t old = f->pc;
	int chip;

	if ((nv & (FK_CSA | FK_CSB)) == 0u) {
		f->both_cs_low++;
	}
	if ((nv & FK_HOST) != 0u &&
	    ((nv & (FK_CSA | FK_CSB | FK_OEA | FK_OEB)) != (FK_CSA | FK_CSB | FK_OEA | FK_OEB))) {
		f->access_while_host++;
	}
	if ((old & FK_ALE) != 0u && (nv & FK_ALE) == 0u) {
		f->addr = f->pb; /* address latched on the falling edge of ALE */
		f->ale_since_cs = true;
		f->read_fetched = false;
	}
	for (chip = 0; chip < 2; chip++) {
		uint8_t cs = chip == 0 ? FK_CSA : FK_CSB;
		uint8_t oe = chip == 0 ? FK_OEA : FK_OEB;

		if ((old & cs) != 0u && (nv & cs) == 0u) {
			if (!f->ale_since_cs) {
				f->cs_without_ale++;
			}
			f->pb_written_in_cs = false;
		}
		if ((old & cs) == 0u && (nv & cs) != 0u) {
			if ((nv & FK_RW) == 0u) {
				add_tx(f, false, chip, f->pb);
				if (f->addr < 64u) {
					f->regs[chip][f->addr] = f->pb;
				}
			} else {
				f->read_fetched = true;
			}
			if (f->pb_written_in_cs && (nv & FK_RW) == 0u) {
				f->data_changed_in_cs++;
			}
			f->ale_since_cs = false;
		}
		if ((old & oe) != 0u && (nv & oe) == 0u) {
			if ((nv & FK_DDR) != 0u) {
				f->oe_while_writing_buffer++;
			}
			if (!f->read_fetched) {
				f->oe_on_write++;
			}
		}
	}
	f->pc = nv;
}

static void fake_write(void *ctx, enum oa_pia_port port, uint8_t value)
{
	struct fake_pia *f = ctx;

	if (f->n_ops < FAKE_MAX_OPS) {
		f->ops[f->n_ops].is_read = false;
		f->ops[f->n_ops].port = port;
		f->ops[f->n_ops].value = value;
		f->n_ops++;
	}
	if (port == OA_PIA_PORT_B) {
		f->pb = value;
		if ((f->pc & (FK_CSA | FK_CSB)) != (FK_CSA | FK_CSB)) {
			f->pb_written_in_cs = true;
		}
	} else if (port == OA_PIA_PORT_C) {
		port_c_changed(f, value);
	} else if (port == OA_PIA_CONTROL && (value & 0x80u) != 0u) {
		f->pc = 0x00; /* a mode word clears the latches */
	}
}

static uint8_t fake_read(void *ctx, enum oa_pia_port port)
{
	struct fake_pia *f = ctx;
	uint8_t v = 0xFF;

	if (port == OA_PIA_PORT_A) {
		bool oea = (f->pc & FK_OEA) == 0u;
		bool oeb = (f->pc & FK_OEB) == 0u;

		if (oea != oeb && (f->pc & FK_DDR) == 0u && f->addr < 64u) {
			int chip = oea ? 0 : 1;

			v = (uint8_t)(f->regs[chip][f->addr] ^ f->read_xor[chip][f->addr]);
			add_tx(f, true, chip, v);
		}
	} else if (port == OA_PIA_PORT_C) {
		v = f->pc;
	} else if (port == OA_PIA_PORT_B) {
		v = f->pb;
	}
	if (f->n_ops < FAKE_MAX_OPS) {
		f->ops[f->n_ops].is_read = true;
		f->ops[f->n_ops].port = port;
		f->ops[f->n_ops].value = v;
		f->n_ops++;
	}
	return v;
}

static const struct oa_pia_ops fake_ops = {fake_write, fake_read};

struct oa_pia fake_pia_bind(struct fake_pia *f)
{
	struct oa_pia p;

	p.ops = &fake_ops;
	p.ctx = f;
	return p;
}
