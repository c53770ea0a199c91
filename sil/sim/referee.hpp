// The referee of a simulated run: turns what the lock-step loop (sim.cpp) samples each tick
// (ground truth, the HOST/8031 line, the firmware's status, the host's events) into the run's
// outcome, events, markers, trail and metrics (run_result, definitions in run_result.hpp). It
// only reads: nothing it does changes the run. Its events also go to the observer (OA_EVENT).
//
// The loop calls, in each tick's order: on_light (frame instants), on_firmware, on_drives,
// on_host (host cycles), on_pose, then decide; finish once at the end.
#pragma once

#include "camera/camera.hpp"
#include "host/host.hpp"
#include "scenario/scenario.hpp"
#include "sim/firmware.hpp"
#include "sim/observer.hpp"
#include "sim/run_result.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace oa::sil
{

class world;

class referee
{
      public:
	// `sc` is the run's scenario (where its obstacles are at a time), `w` its world (the
	// clock and the contacts), `front_m` half the vehicle's length, `half_width_m` half its
	// width (the band along the wire in which a wall holds the run after a rejoin),
	// `host_range_m` the host pick-up's range (for event details). `obs` (may be null) gets
	// every event.
	referee(const scenario &sc, const world &w, double front_m, double half_width_m,
		double host_range_m, observer *obs);

	// A frame instant: `lit_columns` letterbox columns are lit by an obstacle face (ground
	// truth, in the model of the camera in use) with the vehicle at `pose`.
	void on_light(std::int64_t t_us, int lit_columns, const pose2d &pose);
	// After the firmware step: what the firmware reports about itself.
	void on_firmware(const fw_status &st)
	{
		note_moves(st);
		st_ = st;
	}
	// 8031 timing: a frame was captured at t_us (for the detection's scan latency).
	void on_capture(std::int64_t t_us, int lit_columns);
	// After the firmware step: who holds the drives, and each chip's PROF pin (a profiled
	// move running).
	void on_drives(std::int64_t t_us, bool host_owns_bus, const std::array<bool, 2> &profile,
		       const pose2d &pose);
	// A host cycle's event (host_event::none: nothing changed); `pickup_y_m` the pick-up's
	// true lateral coordinate.
	void on_host(std::int64_t t_us, host_event ev, const pose2d &pose, double pickup_y_m);
	// An injected fault (scenario faults[index]) started or ended.
	void on_fault(std::int64_t t_us, std::size_t index, bool started);
	// After the physics step (t_us already advanced): the vehicle's pose; the trail sample.
	void on_pose(std::int64_t t_us, const pose2d &pose, bool trail_sample);
	// Whether the run ends now: a collision or a confirmed halt (decided), the settle time
	// after a rejoin or a stranding elapsed. `host_following`: the host follows the wire.
	bool decide(std::int64_t t_us, const pose2d &pose, bool host_following);
	// The run was stopped from outside (run_options::stop, Ctrl-C): outcome interrupted.
	void interrupt()
	{
		outcome_ = run_outcome::interrupted;
		decided_ = true;
	}
	// The result at the end of the run (t_us the last instant, `pose` the vehicle's there).
	run_result finish(std::int64_t t_us, const pose2d &pose);

	bool obstacle_in_light() const
	{
		return in_light_;
	}

      private:
	void emit(std::int64_t t_us, const std::string &kind, const std::string &detail);
	void note_moves(const fw_status &st);
	timing_figures timing_now() const;
	void add_marker(marker_kind k, std::int64_t t_us, double x, double y);
	drive_phase phase_now() const;
	bool obstacle_ahead(const pose2d &p) const;
	void track_faults(std::int64_t t_us);

	const scenario &sc_;
	const world &w_;
	double front_m_;
	double half_width_m_;
	double host_range_m_;
	observer *obs_;

	run_result res_;
	fw_status st_;
	std::int64_t t_in_light_ = -1, t_taken_first_ = -1, t_avoid_cmd_ = -1, t_reacquired_ = -1;
	std::int64_t t_end_request_ = -1;
	std::int64_t halted_since_ = -1;
	bool host_had_bus_ = true, fw_holds_ = false, in_light_ = false, stranded_ = false;
	bool rejoined_once_ = false;
	double max_dev_ = 0.0;
	std::optional<double> dev_at_reacquire_;
	run_outcome outcome_ = run_outcome::timeout;
	bool decided_ = false;
	std::array<bool, 2> prev_profile_{false, false};
	std::vector<std::int64_t> fault_start_us_; // per scenario fault; -1 not started
	// every avoidance move's start and kind ('T' turn, 'A' advance, '?' not finished yet)
	std::vector<std::pair<std::int64_t, char>> moves_;
	std::int64_t t_capture_lit_ = -1; // first captured frame with the obstacle in the light
};

} // namespace oa::sil
