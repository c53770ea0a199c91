// Observer seam of the lock-step simulation loop (sil/sim/sim.hpp): plain data handed to an
// optional observer while a scenario runs, for telemetry (LCM publishing, logs) and tools.
//
// Every sample carries the simulated time in integer microseconds (utime, the first field of
// every LCM type, DESIGN.md section 5). The loop calls the hooks from its own thread, in
// simulated-time order, and never waits on them; an observer must not change the run (it gets
// const data only), so a run with and without an observer gives the same summary.json.
#pragma once

#include "camera/camera.hpp"
#include "sim/run_result.hpp"
extern "C" {
#include "oa_board_sil.h"
}

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace oa::sil
{

// One scan of the firmware's vision pipeline (OA_SCAN).
struct scan_sample {
	std::int64_t utime = 0;
	std::array<std::uint8_t, frame_width_px> average{};  // letterbox mean of 8 rows
	std::array<std::uint8_t, frame_width_px> filtered{}; // recursive low-pass
	std::array<std::uint8_t, frame_width_px> turning{};  // 0 none, 1 minimum, 2 maximum
	std::vector<int> codes;				     // columns marked as codes
	bool left = false;
	bool centre = false;
	bool right = false;
	bool detected = false;
	int poll_positive = 0; // positive scans so far in the current majority poll
	int poll_total = 0;    // scans so far in the current majority poll
};

// Avoidance state after it changed (OA_AVOID).
struct avoid_sample {
	std::int64_t utime = 0;
	std::string
	    phase; // firmware phase name ("idle", "poll", "turn", "advance", "recover", ...)
	int turnslog_steps = 0; // heading in 5 degree steps, + anticlockwise
	int deverror_u = 0;	// deviation, 1 u = 50 mm / 256
	int destheta_steps = 0;
	int errtheta_steps = 0;
	bool canpass = true;
	bool passedyet = false;
	int side = 0;	  // +1 avoiding to the left, -1 to the right, 0 none
	int turns = 0;	  // TURN moves completed so far (the firmware's count)
	int advances = 0; // ADVANCE moves completed so far
};

// One HCTL-1100 as the harness sees it (OA_MOTOR), every run_options::motor_period_us.
struct motor_sample {
	std::int64_t utime = 0;
	int axis = 0;		// 0 left wheel (chip A), 1 right wheel (chip B)
	std::uint8_t mode = 0;	// program counter / mode register of the chip
	std::uint8_t flags = 0; // status register
	std::int32_t command_pos_counts = 0;
	std::int32_t actual_pos_counts = 0;
	std::int32_t velocity_counts_per_sample_q4 = 0; // measured, 12.4
	int motor_command = 0;				// signed PWM command, -128..127
	bool host_master = true; // true while the host navigation computer owns the bus
};

// A text event (OA_EVENT and summary.json "events").
struct sim_event {
	std::int64_t utime = 0;
	std::string kind;   // "obstacle_in_light", "detected", "drives_taken", "avoid_command",
			    // "drives_returned", "host_reacquired", "host_lost", "collision", ...
	std::string detail; // free text
};

// Ground truth (SIM_TRUTH), every run_options::truth_period_us.
struct truth_sample {
	std::int64_t utime = 0;
	pose2d pose;				 // vehicle centre, world frame
	double speed_m_s = 0.0;			 // forward speed of the body
	double yaw_rate_rad_s = 0.0;		 // anticlockwise positive
	std::array<double, 2> wheel_speed_m_s{}; // rim speed of left, right wheel
	bool contact = false;			 // the body touches something
	bool obstacle_in_light = false;	    // an obstacle face is lit at the letterbox, in view
	std::vector<pose2d> obstacle_poses; // each obstacle's reference point, scenario order
};

// Hooks; each default does nothing. Keep them cheap: they run inside the simulation loop.
class observer
{
      public:
	virtual ~observer() = default;
	virtual void on_scan(const scan_sample &)
	{
	}
	virtual void on_avoid(const avoid_sample &)
	{
	}
	virtual void on_motor(const motor_sample &)
	{
	}
	virtual void on_event(const sim_event &)
	{
	}
	virtual void on_truth(const truth_sample &)
	{
	}
	// A new camera frame was captured into the frame store (every 25 ms while not frozen).
	virtual void on_frame(std::int64_t /*utime*/, const frame &)
	{
	}
	// Every record of the sil board's I/O tap (fw/boards/sil/oa_board_sil.h), in the order
	// the firmware causes them, TICK records included: what `oa-sil replay` feeds back into
	// the firmware alone (OA_FW_IO). The record (and its line) is valid only during the call.
	virtual void on_fw_io(const oa_board_sil_io &)
	{
	}
	// The referee's trail sample (every 20 ms: trajectory.png's trail, coloured by who drives)
	// and each marker, as they are made (the live view, sil/view).
	virtual void on_trail(const trail_sample &)
	{
	}
	virtual void on_marker(const marker &)
	{
	}
};

} // namespace oa::sil
