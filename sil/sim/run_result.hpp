// What one simulated run gives: the fields of summary.json (DESIGN.md section 5) and what
// trajectory.png needs. Filled by run_scenario() (sil/sim/sim.hpp); written by sil/report.
//
// Metric definitions (ground truth, simulated time from the start of the run, seconds):
//   deviation          the vehicle centre's true lateral offset from the guide path (y = 0),
//                      metres, + to the left.
//   first_detection_s  when the firmware first took the drives because of an obstacle
//                      (null when it never did).
//   detection_response_s  from the moment an obstacle first stands in the projector's light
//                      where the letterbox rows look (the geometric camera's "code in view")
//                      to the firmware taking the drives (null if either never happened).
//   avoidance_response_s  from that same moment to the first avoidance motor command (a TURN
//                      or ADVANCE move started by the firmware) (null if never).
//   final_deviation_m  the deviation when the host re-acquires the wire, or at the end of the
//                      run when it never does.
//   max_deviation_m    the signed deviation of largest magnitude over the whole run (its sign
//                      says on which side the vehicle went round).
//   rejoin_time_s      from the firmware taking the drives to the host re-acquiring the wire
//                      (null when it never re-acquires).
//   turns, advances    TURN and ADVANCE moves the firmware completed.
//   scans              frames the vision pipeline processed.
//   false_detections   times the firmware took the drives while no obstacle stood in the
//                      light (ground truth), or a poll confirmed with none in view.
//   outcome            no_obstacle: the run ended without the firmware ever taking the drives;
//                      rejoined: it took them and the host re-acquired the wire;
//                      halted_cannot_pass: the firmware halted (cannot pass / aisle limit);
//                      halted_fault: a safe stop on a fault;
//                      collision: the vehicle touched an obstacle or a wall (run ends at once);
//                      timeout: duration_s elapsed with the firmware still holding the drives.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace oa::sil
{

// interrupted: run_options::stop was set (Ctrl-C on oa-sil run or sweep) before the end.
enum class run_outcome {
	no_obstacle,
	rejoined,
	halted_cannot_pass,
	halted_fault,
	collision,
	timeout,
	interrupted
};

// "no_obstacle", "rejoined", ... as in summary.json.
inline const char *to_string(run_outcome o)
{
	switch (o) {
	case run_outcome::no_obstacle:
		return "no_obstacle";
	case run_outcome::rejoined:
		return "rejoined";
	case run_outcome::halted_cannot_pass:
		return "halted_cannot_pass";
	case run_outcome::halted_fault:
		return "halted_fault";
	case run_outcome::collision:
		return "collision";
	case run_outcome::timeout:
		return "timeout";
	case run_outcome::interrupted:
		return "interrupted";
	}
	return "unknown";
}

// One entry of summary.json's "events": kind is a short snake_case word (obstacle_detected,
// drives_taken, turn_failed, cannot_pass, host_reacquired, collision, fault, ...), detail free
// text for a human.
struct run_event {
	double t_s = 0.0;
	std::string kind;
	std::string detail;
};

// Who drives the vehicle at a trail sample (colours the trail in trajectory.png).
enum class drive_phase {
	host,	    // host line follower on the wire
	polling,    // firmware holds the drives, vehicle stopped, confirming
	avoiding,   // TURNAGV / ADVANCEAGV
	recovering, // RECOVER
	stopped,    // halted (cannot pass, fault) or stranded host
};

struct trail_sample {
	double t_s = 0.0;
	double x_m = 0.0;
	double y_m = 0.0;
	double heading_rad = 0.0;
	drive_phase phase = drive_phase::host;
};

// A point of interest drawn on the picture.
enum class marker_kind {
	first_seen,   // vehicle pose when an obstacle first stood in view (code in the letterbox)
	drives_taken, // the firmware took the drives from the host
	drives_given, // the firmware gave them back
	host_reacquired,
	collision, // the contact point
	halted,
};

struct marker {
	marker_kind kind = marker_kind::first_seen;
	double t_s = 0.0;
	double x_m = 0.0;
	double y_m = 0.0;
};

// One injected fault (scenario "faults", in file order) as the run saw it: summary.json's
// "faults" array, written only when the scenario has faults. Times in simulated seconds.
//   start_s, end_s     when the injection began and ended (null: never began / still on at the
//                      end of the run); an instant kind (encoder_jump, hctl_reset, a 0 s
//                      power_reset) ends where it starts.
//   detected_at_s      the first instant at or after start_s the firmware was latched in FAULT
//                      (its accessors: oa_app_get_state(), oa_app_latch_cause()); null: never.
//   detection_s        detected_at_s - start_s.
//   cause              the latch cause as the firmware names it (oa_app_cause_name()).
//   stopped_s          after the detection, when both wheels first turned slower than 1 mm/s.
//   restarted          after stopped_s, a wheel turned faster than 5 mm/s or the drives went
//                      back to the host before the end of the run (no operator sequence is
//                      sent by a scenario, so either is a restart the unit must not make).
struct fault_record {
	std::string kind;
	std::optional<double> start_s;
	std::optional<double> end_s;
	std::optional<double> detected_at_s;
	std::optional<double> detection_s;
	std::optional<std::string> cause;
	std::optional<double> stopped_s;
	bool restarted = false;
};

// The chapter 9.3 response figures (thesis: about 0.8 s detection, 2.4-2.48 s to the first
// avoidance move, one TURN or ADVANCE every 2 s), in summary.json's "timing" only when the
// scenario names its timing model (sil/sim/timing.hpp); the two responses are the summary's
// detection_response_s and avoidance_response_s.
struct timing_figures {
	std::string model; // "modern" or "8031"
	// From the first frame showing the obstacle (8031: the first captured one; modern: the
	// first frame instant with the obstacle in the light) to the drives taken / first move.
	std::optional<double> detection_scan_s;
	std::optional<double> avoidance_scan_s;
	std::optional<double> turn_period_s;	   // mean start-to-start, TURN followed by TURN
	std::optional<double> advance_period_s;	   // mean start-to-start, ADVANCE by ADVANCE
	int turn_periods = 0, advance_periods = 0; // how many intervals each mean has
};

struct run_result {
	// summary.json, in its key order
	std::string scenario;
	std::uint64_t seed = 0;
	run_outcome outcome = run_outcome::no_obstacle;
	bool collision = false;
	bool host_reacquired = false;
	std::optional<double> first_detection_s;
	std::optional<double> detection_response_s;
	std::optional<double> avoidance_response_s;
	std::optional<double> final_deviation_m;
	std::optional<double> max_deviation_m;
	std::optional<double> rejoin_time_s;
	int turns = 0;
	int advances = 0;
	int scans = 0;
	int false_detections = 0;
	double sim_time_s = 0.0;
	double wall_time_s = 0.0;     // not deterministic
	double realtime_factor = 0.0; // sim_time_s / wall_time_s; not deterministic
	std::vector<run_event> events;
	bool has_faults = false; // the scenario injects faults: summary.json gets "faults"
	std::vector<fault_record> faults;
	std::optional<timing_figures> timing; // only when the scenario sets "timing"

	// for trajectory.png (not in summary.json)
	std::vector<trail_sample> trail; // every 20 ms of simulated time, and the last instant
	std::vector<marker> markers;
};

} // namespace oa::sil
