/* Persistence of the learned template: the CRC against its published check value, round trip,
 * and every way a stored record can be bad. */
#include "oa/err.h"
#include "oa/settings.h"
#include "oa_test.h"

static const struct oa_settings good = {{2, 5, 3, 6, 7, 20}};

static void settings_crc_matches_the_ccitt_false_check_value(void)
{
	static const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};

	OA_CHECK_EQ(oa_settings_crc16(check, 9), 0x29B1);
	OA_CHECK_EQ(oa_settings_crc16(check, 0), 0xFFFF);
}

static void settings_round_trip_keeps_the_template(void)
{
	uint8_t buf[OA_SETTINGS_SIZE];
	struct oa_settings out = {{0, 0, 0, 0, 0, 0}};

	OA_CHECK_EQ(oa_settings_pack(&good, buf), 0);
	OA_CHECK_EQ(buf[0], 'O');
	OA_CHECK_EQ(buf[1], 'A');
	OA_CHECK_EQ(buf[2], OA_SETTINGS_VERSION);
	OA_CHECK_EQ(buf[4], 2);
	OA_CHECK_EQ(buf[9], 20);
	OA_CHECK_EQ(oa_settings_unpack(buf, sizeof(buf), &out), 0);
	OA_CHECK(memcmp(&out.tmpl, &good.tmpl, sizeof(out.tmpl)) == 0);
}

static void settings_any_flipped_bit_is_rejected(void)
{
	uint8_t buf[OA_SETTINGS_SIZE];
	struct oa_settings out = {{1, 1, 1, 1, 1, 1}};
	unsigned i, bit;

	for (i = 0; i < OA_SETTINGS_SIZE; i++) {
		for (bit = 0; bit < 8u; bit++) {
			OA_CHECK_EQ(oa_settings_pack(&good, buf), 0);
			buf[i] = (uint8_t)(buf[i] ^ (1u << bit));
			OA_CHECK_EQ(oa_settings_unpack(buf, sizeof(buf), &out), -OA_EBADMSG);
		}
	}
	OA_CHECK_EQ(out.tmpl.t1_min_px, 1); /* never written on failure */
}

static void settings_erased_or_short_storage_is_rejected(void)
{
	uint8_t buf[OA_SETTINGS_SIZE];
	struct oa_settings out;

	memset(buf, 0xFF, sizeof(buf));
	OA_CHECK_EQ(oa_settings_unpack(buf, sizeof(buf), &out), -OA_EBADMSG);
	memset(buf, 0x00, sizeof(buf));
	OA_CHECK_EQ(oa_settings_unpack(buf, sizeof(buf), &out), -OA_EBADMSG);
	OA_CHECK_EQ(oa_settings_pack(&good, buf), 0);
	OA_CHECK_EQ(oa_settings_unpack(buf, OA_SETTINGS_SIZE - 1u, &out), -OA_EBADMSG);
	OA_CHECK_EQ(oa_settings_unpack(NULL, 12, &out), -OA_EINVAL);
}

static void settings_invalid_template_is_not_packed(void)
{
	struct oa_settings bad = {{6, 2, 2, 6, 4, 24}};
	uint8_t buf[OA_SETTINGS_SIZE];

	OA_CHECK_EQ(oa_settings_pack(&bad, buf), -OA_EINVAL);
}

static void settings_record_with_a_good_crc_but_a_bad_template_is_rejected(void)
{
	uint8_t buf[OA_SETTINGS_SIZE];
	struct oa_settings out = {{1, 1, 1, 1, 1, 1}};
	uint16_t crc;

	OA_CHECK_EQ(oa_settings_pack(&good, buf), 0);
	buf[4] = 9; /* T1 min 9 above T1 max 5 */
	crc = oa_settings_crc16(buf, OA_SETTINGS_SIZE - 2u);
	buf[10] = (uint8_t)(crc >> 8);
	buf[11] = (uint8_t)(crc & 0xFFu);
	OA_CHECK_EQ(oa_settings_unpack(buf, sizeof(buf), &out), -OA_EBADMSG);
	OA_CHECK_EQ(out.tmpl.t1_min_px, 1); /* never written on failure */
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"settings_crc_matches_the_ccitt_false_check_value",
	     settings_crc_matches_the_ccitt_false_check_value},
	    {"settings_round_trip_keeps_the_template", settings_round_trip_keeps_the_template},
	    {"settings_any_flipped_bit_is_rejected", settings_any_flipped_bit_is_rejected},
	    {"settings_erased_or_short_storage_is_rejected",
	     settings_erased_or_short_storage_is_rejected},
	    {"settings_invalid_template_is_not_packed", settings_invalid_template_is_not_packed},
	    {"settings_record_with_a_good_crc_but_a_bad_template_is_rejected",
	     settings_record_with_a_good_crc_but_a_bad_template_is_rejected},
	};
	return oa_test_run("settings", cases, OA_TEST_COUNT(cases));
}
