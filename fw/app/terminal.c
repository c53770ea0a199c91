/*
 * The listing's messages (appendix 3, the `string` directives of the detection and the
 * avoidance files), byte for byte as far as the scanned listing can be read: 12 = form feed,
 * 13 = CR, 10 = LF. A string the listing runs on into the next one (m1, reporttitle) is one
 * message here, as `sendmessage` sends it.
 */
#include "oa/terminal.h"

#include <stddef.h>

#include "oa/err.h"

static const char *const texts[OA_TERM_MSG_COUNT] = {
    [OA_TERM_MSG_OFFER] = "\r\n\r\nOBSTACLE AVOIDANCE LEARNING SEQUENCE\r\n\r\n"
			  "If Not Required Press 'Q' Now, Any Other Key Will Continue The "
			  "Sequence\r\n",
    [OA_TERM_MSG_ABORTED] = "\r\n\r\nLearning Sequence Aborted, System Now Using Defaults\r\n",
    [OA_TERM_MSG_POSITION] = "\r\n\r\n Position Calibration Object and Press 'C' To Continue\r\n",
    [OA_TERM_MSG_LEARNED] = "\r\n\r\n Learned Feature Parameters Are:\r\n\r\n",
    [OA_TERM_MSG_T1MIN] = "\r\n T1min = ",
    [OA_TERM_MSG_T1MAX] = "\r\n T1max = ",
    [OA_TERM_MSG_T2MIN] = "\r\n\r\n T2min = ",
    [OA_TERM_MSG_T2MAX] = "\r\n T2max = ",
    [OA_TERM_MSG_T3MIN] = "\r\n\r\n T3min = ",
    [OA_TERM_MSG_T3MAX] = "\r\n T3max = ",
    [OA_TERM_MSG_RUNNING] = "\r\n\r\n\r\n System is Now Running\r\n",
    [OA_TERM_MSG_PRESS_C] = ("\r\n\r\n Press 'C' to continue, any other key will re-initialise "
			     "the system\r\n\r\n"),
    [OA_TERM_MSG_HELLO] = "\r\nNow Doing Obstacle Avoidance\r\n",
    [OA_TERM_MSG_TURNING] = "\r\nAGV is now turning to avoid obstacle",
    [OA_TERM_MSG_PROCEEDING] = "\r\nAGV is now proceeding past obstacle",
    [OA_TERM_MSG_OBST_CODE] = "\r\nObstacle Detected Code : ",
    [OA_TERM_MSG_TURN_FAIL] = "\r\nFAILED DURING TURN",
    [OA_TERM_MSG_ADVANCE_FAIL] = "\r\nFAILED DURING ADVANCE",
    [OA_TERM_MSG_REPORT_TITLE] = "\f\r\nAGV STATUS REPORT\r\n\r\nTurns made so far: ",
    [OA_TERM_MSG_ADVANCES_MADE] = "\r\nAdvances made so far: ",
    [OA_TERM_MSG_DEVIATION] = "\r\nDeviation from path: ",
    [OA_TERM_MSG_DESIRED_THETA] = "\r\nDesired Theta: ",
    [OA_TERM_MSG_ERROR_ANGLE] = "\r\nError Angle: ",
    [OA_TERM_MSG_CANPASS] = "\r\n\r\nCANPASS: ",
    [OA_TERM_MSG_PASSEDYET] = "\r\nPASSEDYET: ",
    [OA_TERM_MSG_LOR] = "\r\nLOR: ",
    [OA_TERM_MSG_FROM_LEFT] = "\r\nOBSTFROMLEFT: ",
    [OA_TERM_MSG_FROM_CENTRE] = "\r\nOBSTFROMCENTRE: ",
    [OA_TERM_MSG_FROM_RIGHT] = "\r\nOBSTFROMRIGHT: ",
    [OA_TERM_MSG_TRUE] = "TRUE",
    [OA_TERM_MSG_FALSE] = "FALSE",
    [OA_TERM_MSG_LEARN_FAILED] = "\r\n\r\nLearning Failed, System Now Using Defaults\r\n",
    [OA_TERM_MSG_FAULT] = "\r\nFAULT: AGV STOPPED, DRIVES KEPT\r\n",
    [OA_TERM_MSG_HANDED_BACK] = "\r\nDrives Given Back To Host\r\n",
    [OA_TERM_MSG_LATCHED] = "\r\nLATCHED: press 'R', then 'Y' to the prompt, to clear\r\n",
    [OA_TERM_MSG_CLEAR_ASK] = "\r\nClear ",
    [OA_TERM_MSG_CLEAR_YN] = "? Y/N\r\n",
    [OA_TERM_MSG_NOT_CLEARED] = "\r\nNot cleared, still latched\r\n",
    [OA_TERM_MSG_STOP_FAILED] = "\r\nFAULT: DRIVES NOT VERIFIED STOPPED\r\n",
    [OA_TERM_MSG_NV_DEFAULTS] = "\r\nSettings page invalid, using defaults\r\n",
    [OA_TERM_MSG_BUMPER] = "\r\nBUMPER CONTACT\r\n",
};

void oa_term_init(struct oa_terminal *t, const struct oa_serial *serial, bool nul_delimiter)
{
	t->serial = *serial;
	t->nul_delimiter = nul_delimiter;
	t->head = 0;
	t->count = 0;
	t->dropped = 0;
}

const char *oa_term_text(enum oa_term_msg msg)
{
	if ((unsigned)msg >= (unsigned)OA_TERM_MSG_COUNT) {
		return "";
	}
	return texts[msg];
}

void oa_term_putc(struct oa_terminal *t, uint8_t c)
{
	if (t->count >= OA_TERM_TX_SIZE) {
		t->dropped++;
		return;
	}
	t->tx[(uint16_t)((t->head + t->count) % OA_TERM_TX_SIZE)] = c;
	t->count++;
}

static void puts_raw(struct oa_terminal *t, const char *s)
{
	while (*s != '\0') {
		oa_term_putc(t, (uint8_t)*s);
		s++;
	}
}

void oa_term_puts(struct oa_terminal *t, const char *s)
{
	puts_raw(t, s);
}

void oa_term_message(struct oa_terminal *t, enum oa_term_msg msg)
{
	puts_raw(t, oa_term_text(msg));
	if (t->nul_delimiter) {
		oa_term_putc(t, 0u);
	}
}

static uint8_t hex_digit(uint8_t v)
{
	static const char digits[] = "0123456789ABCDEF";

	return (uint8_t)digits[v & 0x0Fu];
}

void oa_term_hex(struct oa_terminal *t, uint8_t value)
{
	oa_term_putc(t, (uint8_t)'$');
	oa_term_putc(t, hex_digit((uint8_t)(value >> 4)));
	oa_term_putc(t, hex_digit((uint8_t)(value & 0x0Fu)));
	oa_term_putc(t, (uint8_t)' ');
}

void oa_term_bool(struct oa_terminal *t, bool value)
{
	oa_term_message(t, value ? OA_TERM_MSG_TRUE : OA_TERM_MSG_FALSE);
}

/* Low byte of a two's complement value, as the 8031 holds it. */
static uint8_t low_byte(int32_t v)
{
	return (uint8_t)((uint32_t)v & 0xFFu);
}

void oa_term_send_report(struct oa_terminal *t, const struct oa_term_report *r)
{
	oa_term_message(t, OA_TERM_MSG_REPORT_TITLE);
	oa_term_hex(t, low_byte(r->turnslog));
	oa_term_message(t, OA_TERM_MSG_ADVANCES_MADE);
	oa_term_hex(t, low_byte(r->howmanysofar));
	oa_term_message(t, OA_TERM_MSG_DEVIATION);
	oa_term_hex(t, low_byte(r->deviation_u >> 8));
	oa_term_hex(t, low_byte(r->deviation_u));
	oa_term_message(t, OA_TERM_MSG_DESIRED_THETA);
	oa_term_hex(t, low_byte(r->destheta_deg));
	oa_term_message(t, OA_TERM_MSG_ERROR_ANGLE);
	oa_term_hex(t, low_byte(r->errtheta_deg));
	oa_term_message(t, OA_TERM_MSG_CANPASS);
	oa_term_bool(t, r->canpass);
	oa_term_message(t, OA_TERM_MSG_PASSEDYET);
	oa_term_bool(t, r->passedyet);
	oa_term_message(t, OA_TERM_MSG_LOR);
	oa_term_bool(t, r->lor_right);
	oa_term_message(t, OA_TERM_MSG_FROM_LEFT);
	oa_term_bool(t, r->from_left);
	oa_term_message(t, OA_TERM_MSG_FROM_CENTRE);
	oa_term_bool(t, r->from_centre);
	oa_term_message(t, OA_TERM_MSG_FROM_RIGHT);
	oa_term_bool(t, r->from_right);
}

void oa_term_learned(struct oa_terminal *t, const uint8_t t_px[6])
{
	static const enum oa_term_msg labels[6] = {
	    OA_TERM_MSG_T1MIN, OA_TERM_MSG_T1MAX, OA_TERM_MSG_T2MIN,
	    OA_TERM_MSG_T2MAX, OA_TERM_MSG_T3MIN, OA_TERM_MSG_T3MAX,
	};
	unsigned i;

	oa_term_message(t, OA_TERM_MSG_LEARNED);
	for (i = 0; i < 6u; i++) {
		oa_term_message(t, labels[i]);
		oa_term_hex(t, t_px[i]);
	}
	oa_term_message(t, OA_TERM_MSG_RUNNING);
}

uint16_t oa_term_flush(struct oa_terminal *t)
{
	while (t->count > 0u) {
		if (t->serial.ops->putc(t->serial.ctx, t->tx[t->head]) != 0) {
			break;
		}
		t->head = (uint16_t)((t->head + 1u) % OA_TERM_TX_SIZE);
		t->count--;
	}
	return t->count;
}

int oa_term_getc(struct oa_terminal *t)
{
	int c = t->serial.ops->getc(t->serial.ctx);

	if (c < 0 || c > 255) {
		return -OA_EAGAIN;
	}
	return c;
}
