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
#include "oa/hal.h"
#include "oa/pia.h"
}

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace oa::telemetry {

// The firmware under replay, behind the same HAL as on the sil board.
class replay_target {
public:
	virtual ~replay_target() = default;
	// Initialise the firmware on these ports (its HAL calls are checked like a step's).
	virtual void init(const oa_pia &pia, const oa_framestore &fs, const oa_serial &serial) = 0;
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
	int32_t step_count = 0; // -1: initialisation
	int64_t utime = 0;
	std::string what; // "PIA write #3 of the step: logged port B 0x12, firmware port B 0x13"
};

struct replay_result {
	std::optional<replay_difference> first_difference; // empty: identical
	uint64_t steps = 0;
	uint64_t records = 0;
	uint64_t scans = 0;
	uint64_t avoids = 0;
};

// Serves one step's logged records to the firmware's HAL ops and checks what it does.
class replay_hal {
public:
	replay_hal();
	oa_pia pia();
	oa_framestore framestore();
	oa_serial serial();
	// The records the next firmware call sequence must match.
	void begin(const oa::fw_io_t &step);
	// Ends the step: records the firmware did not ask for are a difference too.
	void end();
	const std::optional<replay_difference> &difference() const
	{
		return diff_;
	}

private:
	static void pia_write(void *ctx, enum oa_pia_port port, uint8_t value);
	static uint8_t pia_read(void *ctx, enum oa_pia_port port);
	static int fs_freeze(void *ctx);
	static int fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len);
	static void fs_release(void *ctx);
	static int serial_getc(void *ctx);
	static int serial_putc(void *ctx, uint8_t c);
	// The next logged record if it is of kind op, else records the difference and returns
	// nullptr (the firmware then gets a neutral answer until the step ends).
	const oa::fw_io_record_t *expect(int8_t op, const std::string &firmware_did);
	void differ(const std::string &what);

	oa_pia_ops pia_ops_{};
	oa_framestore_ops fs_ops_{};
	oa_serial_ops serial_ops_{};
	const oa::fw_io_t *step_ = nullptr;
	std::size_t next_ = 0;
	std::optional<replay_difference> diff_;
};

// Names what differs between two scans or avoidance states ("" when identical).
std::string compare(const oa::scan_t &logged, const oa::scan_t &replayed);
std::string compare(const oa::avoid_t &logged, const oa::avoid_t &replayed);

// Replays the log at path into fw. Throws telemetry_error when the file cannot be read or
// holds no OA_FW_IO channel (a log written without the firmware tap).
replay_result replay_log(const std::string &path, replay_target &fw);

} // namespace oa::telemetry
