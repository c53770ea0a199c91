// Replay of a logged run into the firmware alone (oa-sil replay, sil/README.md): the logged
// OA_FW_IO inputs (PIA reads, frame-store freeze results and lines, serial bytes received,
// step times) are served to the firmware through its HAL ops, with no simulator; every output
// it makes (PIA writes, serial bytes, the scans and avoidance states it reports) is checked
// against the log, bit for bit. The first difference stops the replay.
#pragma once

#include "telemetry/telemetry.hpp"

#include <oa/avoid_t.hpp>
#include <oa/fw_io_t.hpp>
#include <oa/scan_t.hpp>

extern "C" {
#include "oa_board_sil.h"
}

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace oa::telemetry
{

// The firmware under replay, on a sil board (fw/boards/sil) whose inputs the replay serves
// from the log: the same firmware binding as in a run, without the simulator.
class replay_target
{
      public:
	virtual ~replay_target() = default;
	// Start the firmware on this board (its HAL calls are checked against the log's
	// initialisation, OA_FW_IO step -1). The board outlives the target's use of it.
	virtual void init(oa_board_sil *board) = 0;
	// One firmware step at now_us.
	virtual void step(uint32_t now_us) = 0;
	// After a step: the scan the firmware finished in it, if any (as OA_SCAN carries it).
	virtual std::optional<oa::scan_t> take_scan()
	{
		return std::nullopt;
	}
	// After a step: the avoidance state if it changed in it (as OA_AVOID carries it).
	virtual std::optional<oa::avoid_t> take_avoid()
	{
		return std::nullopt;
	}
};

struct replay_difference {
	int32_t step_count = 0; // firmware step (-1: initialisation; -2: a telemetry channel)
	int64_t utime = 0;	// simulated time of the step or message, microseconds
	std::string what;	// e.g. "HAL call #2 of the step: logged PIA write port B 0x01,
				// firmware made PIA write port B 0x00"
};

// What verify_log found in a log that it accepts.
struct log_check {
	int64_t records = 0;	 // records in the log
	bool end_of_run = false; // it ends with its end-of-run record
	std::string warning;	 // why it is incomplete (only with allow_incomplete), else ""
};

struct replay_options {
	// Accept a log without its end-of-run record (a killed run, or one written before
	// end-of-run records existed) and a log cut short at its end; verify_log's warning says so.
	// Damage inside the log is still an error.
	bool allow_incomplete = false;
};

struct replay_result {
	std::optional<replay_difference> first_difference; // empty: identical
	uint64_t steps = 0;
	uint64_t records = 0;
	uint64_t scans = 0;
	uint64_t avoids = 0;
	log_check log; // what verify_log found
};

// Describes a tap record the way differences are reported ("PIA write port B 0x12").
std::string describe(const oa::fw_io_record_t &r);

// Names what differs between two scans or avoidance states ("" when identical).
std::string compare(const oa::scan_t &logged, const oa::scan_t &replayed);
std::string compare(const oa::avoid_t &logged, const oa::avoid_t &replayed);

// Checks that the log is whole before anything is replayed: its framing (log_reader), every
// OA_FW_IO message decodes, its step_count runs -1 (optional), 0, 1, ... without a gap or a
// repeat, OA_SCAN's scan_count runs 0, 1, ..., every OA_SCAN, OA_AVOID and OA_EVENT decodes,
// and the last record is the end-of-run event whose count of each channel equals the log's
// (other channels, such as foreign traffic in a live capture, are not counted).
// Throws log_damaged naming the first record that breaks this (telemetry_error when the file
// cannot be read).
log_check verify_log(const std::string &path, const replay_options &opt = {});

// Replays the log at path into fw, after verify_log. Throws log_damaged for a log that is not
// whole, telemetry_error when the file cannot be read or holds no OA_FW_IO channel (a log
// written without the firmware tap).
replay_result replay_log(const std::string &path, replay_target &fw,
			 const replay_options &opt = {});

} // namespace oa::telemetry
