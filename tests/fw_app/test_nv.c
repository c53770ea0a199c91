/*
 * The non-volatile page (issue 14): its layout checked byte by byte, every single-bit flip
 * rejected, another version and an erased page told apart; and the supervisor on it: a reset
 * during an avoidance keeps the vehicle stopped and latched (even with the boot dialogue
 * off) instead of handing it to the host, a corrupt or older page gives the defaults with a
 * warning event and a terminal message, a learned template survives a reset.
 */
#include <string.h>

#include "fake_unit.h"
#include "oa/app.h"
#include "oa/err.h"
#include "oa/nvstore.h"
#include "oa/settings.h"
#include "oa_test.h"

struct fake_nv {
	uint8_t page[OA_NVPAGE_SIZE];
	int writes;
	int fail;
};

static int nv_read(void *ctx, uint8_t *buf, uint16_t len)
{
	struct fake_nv *n = ctx;

	if (n->fail || len > OA_NVPAGE_SIZE) {
		return -OA_EIO;
	}
	memcpy(buf, n->page, len);
	return 0;
}

static int nv_write(void *ctx, const uint8_t *buf, uint16_t len)
{
	struct fake_nv *n = ctx;

	if (n->fail || len > OA_NVPAGE_SIZE) {
		return -OA_EIO;
	}
	memset(n->page, 0xFF, sizeof(n->page));
	memcpy(n->page, buf, len);
	n->writes++;
	return 0;
}

static const struct oa_nvpage_ops nv_ops = {nv_read, nv_write};

static struct fake_unit u;
static struct fake_nv nvm;

static void lone_key(char c)
{
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
	fake_unit_key_after(&u, c, 1000u);
	fake_unit_step_us(&u, OA_APP_CLEAR_QUIET_US + 1000u);
}

/* Power on (or reset): the fakes of the board start afresh, the page keeps its bytes. */
static enum oa_nv_status power_on(bool dialogue)
{
	struct oa_app_board b;
	struct oa_nvpage nv = {&nv_ops, &nvm};

	oa_app_cfg_default(&u.cfg);
	/* the fake chips stand still during a move and jump to its end: no encoder checks
	 * (tests/fw_app/test_detect.c tests them) */
	u.cfg.detect.stall_us = 0u;
	u.cfg.detect.jump_counts_per_ms = 0u;
	u.cfg.boot_dialogue = dialogue;
	b = fake_board_reset(&u.pia, &u.ser, &u.fs);
	u.now = 1000u;
	OA_CHECK_EQ(oa_app_init(&u.app, &u.cfg, &b), 0);
	return oa_app_use_nvpage(&u.app, &nv);
}

static void erase(void)
{
	memset(nvm.page, 0xFF, sizeof(nvm.page));
	nvm.writes = 0;
	nvm.fail = 0;
}

/* A version-1 page as an older firmware would have left it, typed from the layout with the
 * CRC computed here (CRC-16/CCITT-FALSE is checked against its published value in
 * test_settings). */
static void older_page(void)
{
	static const uint8_t body[12] = {'O', 'N', 1, 8, 0, 2, 6, 2, 6, 4, 24, 0};
	uint16_t crc = oa_settings_crc16(body, sizeof(body));

	erase();
	memcpy(nvm.page, body, sizeof(body));
	nvm.page[12] = (uint8_t)(crc >> 8);
	nvm.page[13] = (uint8_t)(crc & 0xFFu);
}

/* --- the layout --------------------------------------------------------------------------- */

static void nv_pack_writes_the_documented_layout(void)
{
	struct oa_nv nv, back;
	uint8_t page[OA_NVPAGE_SIZE];
	uint16_t crc;

	nv.tmpl.t1_min_px = 1;
	nv.tmpl.t1_max_px = 3;
	nv.tmpl.t2_min_px = 2;
	nv.tmpl.t2_max_px = 5;
	nv.tmpl.t3_min_px = 7;
	nv.tmpl.t3_max_px = 9;
	nv.avoiding = true;
	OA_CHECK_EQ(oa_nv_pack(&nv, page), 0);
	OA_CHECK(page[0] == 'O' && page[1] == 'N' && page[2] == 2 && page[3] == 8);
	OA_CHECK_EQ(page[4], 1);
	OA_CHECK(page[5] == 1 && page[6] == 3 && page[7] == 2 && page[8] == 5 && page[9] == 7 &&
		 page[10] == 9 && page[11] == 0);
	crc = oa_settings_crc16(page, 12);
	OA_CHECK(page[12] == (uint8_t)(crc >> 8) && page[13] == (uint8_t)(crc & 0xFFu));
	OA_CHECK(page[14] == 0xFF && page[15] == 0xFF);
	OA_CHECK_EQ(oa_nv_unpack(page, &back), OA_NV_OK);
	OA_CHECK(back.avoiding);
	OA_CHECK_EQ(back.tmpl.t3_max_px, 9);
	nv.tmpl.t1_min_px = 9; /* min above max */
	OA_CHECK_EQ(oa_nv_pack(&nv, page), -OA_EINVAL);
}

static void nv_every_single_bit_flip_is_rejected(void)
{
	struct oa_nv nv, back;
	uint8_t page[OA_NVPAGE_SIZE];
	unsigned byte, bit, bad = 0;

	nv.tmpl.t1_min_px = 2;
	nv.tmpl.t1_max_px = 6;
	nv.tmpl.t2_min_px = 2;
	nv.tmpl.t2_max_px = 6;
	nv.tmpl.t3_min_px = 4;
	nv.tmpl.t3_max_px = 24;
	nv.avoiding = false;
	for (byte = 0; byte < 14u; byte++) {
		for (bit = 0; bit < 8u; bit++) {
			OA_CHECK_EQ(oa_nv_pack(&nv, page), 0);
			page[byte] ^= (uint8_t)(1u << bit);
			bad += oa_nv_unpack(page, &back) == OA_NV_CORRUPT ? 0u : 1u;
		}
	}
	OA_CHECK_EQ(bad, 0);
}

static void nv_erased_and_older_pages_are_told_apart(void)
{
	struct oa_nv back;

	erase();
	OA_CHECK_EQ(oa_nv_unpack(nvm.page, &back), OA_NV_ERASED);
	older_page();
	OA_CHECK_EQ(oa_nv_unpack(nvm.page, &back), OA_NV_OTHER_VERSION);
	memset(nvm.page, 0, sizeof(nvm.page));
	OA_CHECK_EQ(oa_nv_unpack(nvm.page, &back), OA_NV_CORRUPT);
}

/* --- the supervisor on the page -------------------------------------------------------- */

/* Host driving (no dialogue), an obstacle confirmed: the avoidance runs its first turn. */
static void avoiding(void)
{
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	fake_unit_frame(&u, VIEW_LEFT);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_MOVING);
}

static void nv_reset_mid_avoidance_keeps_the_vehicle_stopped_and_latched(void)
{
	int i;

	erase();
	OA_CHECK_EQ(power_on(false), OA_NV_ERASED);
	avoiding();
	OA_CHECK_EQ(nvm.page[4], 1); /* the flag, raw, at its documented place */
	/* reset mid-turn, boot dialogue off */
	OA_CHECK_EQ(power_on(false), OA_NV_OK);
	OA_CHECK(!fake_unit_host_has_drives(&u)); /* taken at once, before any step */
	u.pia.n_tx = 0;
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_RESET);
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_FAULT_RESET);
	OA_CHECK(!fake_unit_host_has_drives(&u));
	OA_CHECK(oa_app_stop_verified(&u.app));
	/* the host never gets it: frames, clear scenes, any single byte */
	for (i = 0; i < 20; i++) {
		fake_unit_frame(&u, i % 2 == 0 ? VIEW_CLEAR : VIEW_LEFT);
		fake_unit_key_after(&u, 'C', 1000u);
		OA_CHECK(!fake_unit_host_has_drives(&u));
	}
	/* a second reset before the operator cleared it: still latched */
	OA_CHECK_EQ(power_on(false), OA_NV_OK);
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_latch_cause(&u.app), OA_APP_EVENT_FAULT_RESET);
	OA_CHECK(!fake_unit_host_has_drives(&u));
	/* the operator clears it: the flag goes, the host drives, the next reset is normal */
	lone_key('R');
	OA_CHECK(fake_unit_tx_contains(&u, "Clear fault: reset during avoidance? Y/N"));
	lone_key('Y');
	OA_CHECK(fake_unit_host_has_drives(&u));
	OA_CHECK_EQ(nvm.page[4], 0);
	OA_CHECK_EQ(power_on(false), OA_NV_OK);
	fake_unit_step_us(&u, 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
	OA_CHECK(fake_unit_host_has_drives(&u));
}

static void nv_reset_mid_avoidance_latches_with_the_boot_dialogue_too(void)
{
	erase();
	(void)power_on(false);
	avoiding();
	(void)power_on(true);
	fake_unit_step_us(&u, 1000u);
	fake_unit_key_after(&u, 'Q', 1000u);
	fake_unit_key_after(&u, 'C', 1000u);
	OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_FAULT);
	OA_CHECK(!fake_unit_host_has_drives(&u));
}

static void nv_corrupt_or_older_page_gives_defaults_with_a_warning(void)
{
	int kind;

	for (kind = 0; kind < 2; kind++) {
		erase();
		(void)power_on(false);
		avoiding(); /* a page with the flag set and a template */
		if (kind == 0) {
			nvm.page[7] ^= 0x10u; /* corrupt */
			OA_CHECK_EQ(power_on(false), OA_NV_CORRUPT);
		} else {
			older_page();
			OA_CHECK_EQ(power_on(false), OA_NV_OTHER_VERSION);
		}
		OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_NV_DEFAULTS);
		fake_unit_step_us(&u, 1000u);
		OA_CHECK(
		    fake_unit_tx_contains(&u, "\r\nSettings page invalid, using defaults\r\n"));
		OA_CHECK_EQ(oa_app_template(&u.app)->t3_max_px, 24);
		/* never garbage: the defaults, and the flag of a page that fails its checks is not
		 * believed either way, so the unit runs as after a first start */
		OA_CHECK_EQ(oa_app_get_state(&u.app), OA_APP_STATE_SCAN);
	}
	/* an unreadable page: the same */
	erase();
	nvm.fail = 1;
	OA_CHECK_EQ(power_on(false), OA_NV_CORRUPT);
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_NV_DEFAULTS);
	/* an erased page is a first start: no warning */
	erase();
	OA_CHECK_EQ(power_on(false), OA_NV_ERASED);
	fake_unit_step_us(&u, 1000u);
	OA_CHECK(!fake_unit_tx_contains(&u, "Settings page"));
	OA_CHECK(oa_app_last_event(&u.app, NULL) != OA_APP_EVENT_NV_DEFAULTS);
}

static void nv_learned_template_survives_a_reset(void)
{
	int i;

	erase();
	(void)power_on(true);
	fake_unit_step_us(&u, 1000u);
	fake_unit_key_after(&u, 'L', 1000u);
	fake_unit_key_after(&u, 'C', 1000u);
	for (i = 0; i < 8; i++) {
		fake_unit_frame(&u, VIEW_BOARD);
	}
	OA_CHECK_EQ(oa_app_last_event(&u.app, NULL), OA_APP_EVENT_LEARNED);
	OA_CHECK(nvm.writes > 0);
	OA_CHECK_EQ(nvm.page[10], oa_app_template(&u.app)->t3_max_px);
	OA_CHECK_EQ(power_on(false), OA_NV_OK);
	OA_CHECK_EQ(oa_app_template(&u.app)->t3_max_px, 7);
	OA_CHECK_EQ(oa_app_template(&u.app)->t1_min_px, 1);
}

#define CASE(fn)                                                                                   \
	{                                                                                          \
#fn, fn                                                                            \
	}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    CASE(nv_pack_writes_the_documented_layout),
	    CASE(nv_every_single_bit_flip_is_rejected),
	    CASE(nv_erased_and_older_pages_are_told_apart),
	    CASE(nv_reset_mid_avoidance_keeps_the_vehicle_stopped_and_latched),
	    CASE(nv_reset_mid_avoidance_latches_with_the_boot_dialogue_too),
	    CASE(nv_corrupt_or_older_page_gives_defaults_with_a_warning),
	    CASE(nv_learned_template_survives_a_reset),
	};
	return oa_test_run("nv", cases, OA_TEST_COUNT(cases));
}
