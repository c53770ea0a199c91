/*
 * One scan of the benchmark frame (scan_frame.h) through the firmware's oa_framestore_scan(), the
 * same C on every target: x86-64 (callgrind), Cortex-M4 (QEMU) and the 8031 (SDCC + uCsim).
 * The frame store is a test double that serves the frame's eight letterbox rows from a
 * const table, as the board's memory window would.
 */
#ifndef OA_SCAN_RUN_H
#define OA_SCAN_RUN_H

#include <stdint.h>

#include "oa/framestore.h"
#include "oa/vision.h"

/* Everything one scan needs, caller-owned (on the 8031 it lives in external RAM). */
struct scan_run {
	struct oa_vision_cfg cfg;
	struct oa_vision vision;
	struct oa_framestore fs;
	struct oa_vision_result result;
	uint16_t frames;   /* frames frozen so far */
	uint16_t bad_rows; /* letterbox requests for rows the test frame does not hold */
};

/* Default configuration, vision state and frame store; returns oa_vision_init()'s code. */
int scan_run_init(struct scan_run *s);

/* One oa_framestore_scan() of the test frame into s->result; returns its code. */
int scan_run_once(struct scan_run *s);

/* CRC-16/CCITT-FALSE of every output of the scan, in the layout scan_model.py hashes. */
uint16_t scan_run_digest(const struct oa_vision_result *r);

/* 0 when the result equals the Python reference (digest and flags), else a bit per mismatch. */
int scan_run_check(const struct scan_run *s);

#endif /* OA_SCAN_RUN_H */
