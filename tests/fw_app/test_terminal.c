/* The serial terminal byte for byte. Expected bytes are typed from the listing's `string`
 * directives (appendix 3): 12 FF, 13 CR, 10 LF, and the 0 that `sendmessage` sends after each
 * message; numbers as `convert` sends them ("$", two hex digits, a space). */
#include "fakes.h"
#include "oa/terminal.h"
#include "oa_test.h"

static struct fake_serial ser;
static struct oa_terminal term;

#define EXPECT(lit) fake_serial_expect(&ser, lit, sizeof(lit) - 1u, __func__)

static void setup(bool nul)
{
	struct oa_serial s;

	fake_serial_reset(&ser);
	s = fake_serial_bind(&ser);
	oa_term_init(&term, &s, nul);
}

static void term_hex_is_dollar_two_digits_space(void)
{
	setup(true);
	oa_term_hex(&term, 0xFB);
	oa_term_hex(&term, 0x05);
	oa_term_hex(&term, 0x00);
	OA_CHECK_EQ(oa_term_flush(&term), 0);
	EXPECT("$FB $05 $00 ");
}

static void term_message_ends_with_the_listings_zero_byte(void)
{
	setup(true);
	oa_term_message(&term, OA_TERM_MSG_TURN_FAIL);
	oa_term_message(&term, OA_TERM_MSG_ADVANCE_FAIL);
	(void)oa_term_flush(&term);
	EXPECT("\r\nFAILED DURING TURN\0\r\nFAILED DURING ADVANCE\0");
}

static void term_message_without_delimiter_when_configured(void)
{
	setup(false);
	oa_term_message(&term, OA_TERM_MSG_HELLO);
	(void)oa_term_flush(&term);
	EXPECT("\r\nNow Doing Obstacle Avoidance\r\n");
}

static void term_listing_messages_are_byte_exact(void)
{
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_OFFER),
			"\r\n\r\nOBSTACLE AVOIDANCE LEARNING SEQUENCE\r\n\r\nIf Not Required Press "
			"'Q' Now, Any Other Key Will Continue The Sequence\r\n") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_ABORTED),
			"\r\n\r\nLearning Sequence Aborted, System Now Using Defaults\r\n") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_POSITION),
			"\r\n\r\n Position Calibration Object and Press 'C' To Continue\r\n") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_PRESS_C),
			"\r\n\r\n Press 'C' to continue, any other key will re-initialise the "
			"system\r\n\r\n") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_RUNNING),
			"\r\n\r\n\r\n System is Now Running\r\n") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_REPORT_TITLE),
			"\f\r\nAGV STATUS REPORT\r\n\r\nTurns made so far: ") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_OBST_CODE), "\r\nObstacle Detected Code : ") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_TURNING),
			"\r\nAGV is now turning to avoid obstacle") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_PROCEEDING),
			"\r\nAGV is now proceeding past obstacle") == 0);
	OA_CHECK(strcmp(oa_term_text(OA_TERM_MSG_COUNT), "") == 0);
}

static void term_status_report_is_the_listings_sequence(void)
{
	struct oa_term_report r = {-5, 36, -432, 15, -10, true, false, true, true, false, false};

	setup(true);
	oa_term_send_report(&term, &r);
	(void)oa_term_flush(&term);
	/* turnslog -5 = FBh; 36 = 24h; -432 = FE50h; 15 = 0Fh; -10 = F6h */
	EXPECT("\f\r\nAGV STATUS REPORT\r\n\r\nTurns made so far: \0$FB "
	       "\r\nAdvances made so far: \0$24 "
	       "\r\nDeviation from path: \0$FE $50 "
	       "\r\nDesired Theta: \0$0F "
	       "\r\nError Angle: \0$F6 "
	       "\r\n\r\nCANPASS: \0TRUE\0"
	       "\r\nPASSEDYET: \0FALSE\0"
	       "\r\nLOR: \0TRUE\0"
	       "\r\nOBSTFROMLEFT: \0TRUE\0"
	       "\r\nOBSTFROMCENTRE: \0FALSE\0"
	       "\r\nOBSTFROMRIGHT: \0FALSE\0");
}

static void term_learned_parameters_are_the_listings_sequence(void)
{
	static const uint8_t px[6] = {2, 6, 3, 7, 4, 0x18};

	setup(true);
	oa_term_learned(&term, px);
	(void)oa_term_flush(&term);
	EXPECT("\r\n\r\n Learned Feature Parameters Are:\r\n\r\n\0"
	       "\r\n T1min = \0$02 \r\n T1max = \0$06 "
	       "\r\n\r\n T2min = \0$03 \r\n T2max = \0$07 "
	       "\r\n\r\n T3min = \0$04 \r\n T3max = \0$18 "
	       "\r\n\r\n\r\n System is Now Running\r\n\0");
}

static void term_flush_sends_only_what_the_port_takes(void)
{
	setup(true);
	ser.tx_room = 3;
	oa_term_hex(&term, 0xAB);
	OA_CHECK_EQ(oa_term_flush(&term), 1);
	EXPECT("$AB");
	OA_CHECK_EQ(oa_term_flush(&term), 1); /* port still full */
	ser.tx_room = 3;
	OA_CHECK_EQ(oa_term_flush(&term), 0);
	EXPECT("$AB ");
}

static void term_full_queue_drops_and_counts(void)
{
	unsigned i;

	setup(true);
	ser.tx_room = 0;
	for (i = 0; i < OA_TERM_TX_SIZE + 10u; i++) {
		oa_term_putc(&term, (uint8_t)'x');
	}
	OA_CHECK_EQ(term.count, OA_TERM_TX_SIZE);
	OA_CHECK_EQ(term.dropped, 10);
	ser.tx_room = -1;
	OA_CHECK_EQ(oa_term_flush(&term), 0);
	OA_CHECK_EQ(ser.tx_len, OA_TERM_TX_SIZE);
}

static void term_getc_passes_bytes_and_eagain(void)
{
	setup(true);
	fake_serial_feed(&ser, "\xFFQ", 2);
	OA_CHECK_EQ(oa_term_getc(&term), 0xFF);
	OA_CHECK_EQ(oa_term_getc(&term), 'Q');
	OA_CHECK(oa_term_getc(&term) < 0);
}

int main(void)
{
	static const struct oa_test_case cases[] = {
	    {"term_hex_is_dollar_two_digits_space", term_hex_is_dollar_two_digits_space},
	    {"term_message_ends_with_the_listings_zero_byte",
	     term_message_ends_with_the_listings_zero_byte},
	    {"term_message_without_delimiter_when_configured",
	     term_message_without_delimiter_when_configured},
	    {"term_listing_messages_are_byte_exact", term_listing_messages_are_byte_exact},
	    {"term_status_report_is_the_listings_sequence",
	     term_status_report_is_the_listings_sequence},
	    {"term_learned_parameters_are_the_listings_sequence",
	     term_learned_parameters_are_the_listings_sequence},
	    {"term_flush_sends_only_what_the_port_takes",
	     term_flush_sends_only_what_the_port_takes},
	    {"term_full_queue_drops_and_counts", term_full_queue_drops_and_counts},
	    {"term_getc_passes_bytes_and_eagain", term_getc_passes_bytes_and_eagain},
	};
	return oa_test_run("terminal", cases, OA_TEST_COUNT(cases));
}
