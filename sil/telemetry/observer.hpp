// The telemetry observer: turns the simulation loop's samples (sil/sim/observer.hpp) into the
// oa LCM messages (sil/lcmtypes) and hands them to a sink (telemetry.hpp). It only reads the
// samples; it never feeds anything back into the run.
#pragma once

#include "sim/observer.hpp"
#include "telemetry/telemetry.hpp"

#include <oa/avoid_t.hpp>
#include <oa/event_t.hpp>
#include <oa/fw_io_t.hpp>
#include <oa/motor_t.hpp>
#include <oa/scan_t.hpp>
#include <oa/sim_frame_t.hpp>
#include <oa/sim_truth_t.hpp>

#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace oa::telemetry
{

// Sample -> message conversions (pure; also used by tests and replay).
oa::scan_t to_msg(const oa::sil::scan_sample &s, int32_t scan_count);
oa::avoid_t to_msg(const oa::sil::avoid_sample &s);
oa::motor_t to_msg(const oa::sil::motor_sample &s);
oa::event_t to_msg(const oa::sil::sim_event &e);
oa::sim_truth_t to_msg(const oa::sil::truth_sample &s);
oa::sim_frame_t to_msg(int64_t utime, const oa::sil::frame &f, int32_t frame_count);
oa::fw_io_record_t to_msg(const oa_board_sil_io &io);

// The OA_EVENT kind that carries the run's scenario JSON.
inline constexpr const char *event_kind_scenario = "scenario";
// The OA_EVENT kind that ends a complete run's telemetry: its detail is JSON,
// {"records": N, "channels": {"OA_EVENT": n, "OA_FW_IO": n, ...}}, the messages the run
// published before it (N in all, n on each channel). In a log it is the last record, and N is
// its record number; `oa-sil replay` checks both and every count (sil/README.md).
inline constexpr const char *event_kind_end_of_run = "end_of_run";

// The end-of-run event at utime for a run that published `records` messages, `channels` of
// them per channel (logs written by hand in tests and tools use it too).
oa::event_t end_of_run_event(int64_t utime, uint64_t records,
			     const std::map<std::string, uint64_t> &channels);

struct observer_options {
	bool frames = false; // publish SIM_FRAME (64 KiB a frame, 40 frames/s): off by default
};

// Scan and avoidance samples that come without a time (utime 0) are stamped with the time of
// the firmware step they came from, known from the I/O tap's TICK record.
class lcm_observer final : public oa::sil::observer
{
      public:
	// Publishes to out (not owned; must outlive the observer).
	explicit lcm_observer(sink &out, observer_options opt = {}) : out_(out), opt_(opt)
	{
	}
	void on_scan(const oa::sil::scan_sample &s) override;
	void on_avoid(const oa::sil::avoid_sample &s) override;
	void on_motor(const oa::sil::motor_sample &s) override;
	void on_event(const oa::sil::sim_event &e) override;
	void on_truth(const oa::sil::truth_sample &s) override;
	void on_frame(std::int64_t utime, const oa::sil::frame &f) override;
	// One record of the sil board's I/O tap. Records are gathered per firmware step and
	// published as one OA_FW_IO message when the next TICK arrives (or on finish()).
	void on_fw_io(const oa_board_sil_io &io) override;
	// Publishes a whole OA_FW_IO message (tests and tools that build one themselves).
	void publish_fw_io(const fw_io_step &io);
	// Publishes the run's scenario (the file's JSON, with "seed" set to seed when given) as
	// OA_EVENT kind "scenario" at utime 0: what `oa-sil replay` configures the firmware from.
	// Call before the run starts. Throws telemetry_error when the file cannot be read.
	void publish_scenario(const std::string &path, std::optional<uint64_t> seed);
	// Publishes the step still being gathered; call once at the end of the run.
	void finish();
	// finish(), then the end-of-run event (event_kind_end_of_run) with the counts of every
	// message published so far: call once when the run has ended normally. A run that is
	// killed or fails leaves a log without it, which `oa-sil replay` reports as incomplete.
	void publish_end_of_run();
	~lcm_observer() override;

      private:
	template <typename Msg> void send(const char *channel, const Msg &m)
	{
		out_.publish(channel, m);
		++counts_[channel];
		++sent_;
		last_utime_ = std::max<int64_t>(last_utime_, m.utime);
	}

	sink &out_;
	std::map<std::string, uint64_t> counts_; // messages published per channel
	uint64_t sent_ = 0;
	int64_t last_utime_ = 0;
	observer_options opt_;
	int32_t scans_ = 0;
	int32_t frames_ = 0;
	fw_io_step io_{};      // the step being gathered
	bool io_open_ = false; // io_ holds records or a tick not yet published
	int32_t next_step_ = 0;
};

} // namespace oa::telemetry
