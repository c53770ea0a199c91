/*
 * Host tool for the differential test of the avoidance machine: reads runs from stdin and
 * prints the machine's command for each scan, so that avoid_model.py (an independent Python
 * transcription of the listing) can compare command streams.
 *
 *   C enough aisle allowable max_turn margin pass_check apriori policy table
 *       start a run with this configuration
 *   S dlcr
 *       one step with the scan flags d l c r (0/1 each), the last move finished
 *
 * Output, one line per S: L, R, A (turn left, turn right, advance), D (done), F <reason>,
 * W (wait), S (stop), or E for an error. "C" lines print "C 0" or "C -22".
 */
#include <stdio.h>
#include <string.h>

#include "oa/avoid.h"

static const char *cmd_text(const struct oa_avoid_out *out, char *buf, size_t n)
{
	switch (out->cmd) {
	case OA_AVOID_CMD_TURN_LEFT:
		return "L";
	case OA_AVOID_CMD_TURN_RIGHT:
		return "R";
	case OA_AVOID_CMD_ADVANCE:
		return "A";
	case OA_AVOID_CMD_DONE:
		return "D";
	case OA_AVOID_CMD_WAIT:
		return "W";
	case OA_AVOID_CMD_STOP:
		return "S";
	case OA_AVOID_CMD_FAILED:
		snprintf(buf, n, "F %s", oa_avoid_fail_name(out->fail));
		return buf;
	default:
		return "E";
	}
}

int main(void)
{
	static struct oa_avoid_cfg cfg;
	static struct oa_avoid sm;
	char line[256], buf[64];
	int started = 0;

	while (fgets(line, sizeof(line), stdin) != NULL) {
		if (line[0] == 'C') {
			int v[9];
			if (sscanf(line + 1, "%d %d %d %d %d %d %d %d %d", &v[0], &v[1], &v[2],
				   &v[3], &v[4], &v[5], &v[6], &v[7], &v[8]) != 9) {
				printf("C -22\n");
				continue;
			}
			oa_avoid_cfg_default(&cfg);
			cfg.enough_advances = (uint16_t)v[0];
			cfg.aisle_limit_u = (uint16_t)v[1];
			cfg.allowable_u = (uint16_t)v[2];
			cfg.max_turn_steps = (uint8_t)v[3];
			cfg.margin_turns = (uint8_t)v[4];
			cfg.pass_check_advances = (uint8_t)v[5];
			cfg.apriori_side = v[6] < 0 ? OA_SIDE_LEFT : OA_SIDE_RIGHT;
			cfg.policy = v[7] ? OA_AVOID_POLICY_HOLD : OA_AVOID_POLICY_THESIS;
			cfg.table = v[8] ? OA_AVOID_TABLE_HYPERBOLA : OA_AVOID_TABLE_THESIS;
			cfg.mode = OA_AVOID_MODE_THESIS; /* the model transcribes the listing */
			started = oa_avoid_init(&sm, &cfg) == 0;
			if (started) {
				oa_avoid_start(&sm);
			}
			printf("C %d\n", started ? 0 : -22);
		} else if (line[0] == 'S' && started && strlen(line) >= 6) {
			struct oa_avoid_in in;
			struct oa_avoid_out out;

			in.scan.detected = line[2] == '1';
			in.scan.left = line[3] == '1';
			in.scan.centre = line[4] == '1';
			in.scan.right = line[5] == '1';
			in.move_done = true;
			if (oa_avoid_step(&sm, &in, &out) != 0) {
				printf("E\n");
			} else {
				printf("%s\n", cmd_text(&out, buf, sizeof(buf)));
			}
		} else {
			printf("E\n");
		}
	}
	return 0;
}
