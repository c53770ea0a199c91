// The lock-step simulation: one scenario, one simulated clock, the real firmware on the sil
// board against the emulated 8255 / HCTL-1100s, the Box2D world, the camera and the host line
// follower. Implemented by the "world" part of the harness (sil/sim/*.cpp).
#pragma once

#include "scenario/scenario.hpp"
#include "sim/observer.hpp"
#include "sim/run_result.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace oa::sil {

struct serial_input {
	double t_s = 0.0;  // simulated time at which the bytes arrive at the firmware's port
	std::string bytes; // sent one byte per character time
};

struct run_options {
	std::optional<std::uint64_t> seed;      // overrides the scenario's seed
	double realtime = 0.0;                  // 0: flat out; X > 0: pace to X times real time
	observer *obs = nullptr;                // telemetry hooks (sil/sim/observer.hpp); not owned
	std::int64_t motor_period_us = 10000;   // OA_MOTOR sample period for the observer
	std::int64_t truth_period_us = 20000;   // SIM_TRUTH sample period for the observer
	std::string lcm_url;                    // --lcm (empty: none); for the telemetry part
	std::string log_path;                   // --log (empty: none); for the telemetry part
	std::vector<serial_input> serial;       // scripted terminal input; empty: idle line
};

// Runs the scenario to its end (outcome decided or duration_s elapsed) and returns the result.
// Deterministic: the same scenario and seed give the same result apart from wall_time_s and
// realtime_factor, whatever the pacing. Reentrant: oa-sil sweep calls it from several threads
// at once, each with its own scenario. Throws scenario_error for an override name or a camera
// kind it does not know (naming "overrides.fw.<name>", "camera"), never crashes on bad input.
run_result run_scenario(const scenario &sc, const run_options &opt);

} // namespace oa::sil
