/*
 * A fake 8255 behind the oa_pia_ops: records every access, and models the motor board's two
 * HCTL-1100 buses from the port C/B levels with its own decoder (independent of the driver),
 * so that tests can assert both the raw sequence and the register transactions it makes.
 */
#ifndef FAKE_PIA_H
#define FAKE_PIA_H

#include <stdbool.h>
#include <stdint.h>

#include "oa/pia.h"

#define FAKE_MAX_OPS 4096
#define FAKE_MAX_TX  512

/* Port C bits of the board (the listing's contword), written here from the listing itself. */
#define FK_OEB	0x01u
#define FK_HOST 0x02u
#define FK_DDR	0x04u
#define FK_RW	0x08u
#define FK_ALE	0x10u
#define FK_CSB	0x20u
#define FK_CSA	0x40u
#define FK_OEA	0x80u

struct fake_op {
	bool is_read;
	enum oa_pia_port port;
	uint8_t value;
};

struct fake_tx {
	bool is_read;
	int chip; /* 0 = A, 1 = B */
	uint8_t reg;
	uint8_t value;
};

struct fake_pia {
	struct fake_op ops[FAKE_MAX_OPS];
	int n_ops;
	struct fake_tx tx[FAKE_MAX_TX];
	int n_tx;
	uint8_t regs[2][64];	 /* what each fake chip returns on a read, and stores on a write */
	uint8_t read_xor[2][64]; /* bits a read returns flipped (a bus or chip fault); 0 */
	/* bus model */
	uint8_t pc, pb, addr;
	bool pc_valid;
	bool ale_since_cs; /* an ALE pulse since the last CS rise */
	bool pb_written_in_cs;
	bool read_fetched; /* a CS pulse with R/W high since the last ALE */
	/* violations of the bus rules, counted by the decoder */
	int both_cs_low;
	int cs_without_ale;
	int data_changed_in_cs;
	int oe_on_write;
	int oe_while_writing_buffer;
	int access_while_host;
};

void fake_pia_reset(struct fake_pia *f);
struct oa_pia fake_pia_bind(struct fake_pia *f);
/* Number of bus-rule violations seen so far. */
int fake_pia_violations(const struct fake_pia *f);

#endif /* FAKE_PIA_H */
