// The lock-step simulation: one scenario, one simulated clock, the real firmware on the sil
// board against the emulated 8255 / HCTL-1100s, the Box2D world, the camera and the host line
// follower. Implemented by the "world" part of the harness (sil/sim/*.cpp).
#pragma once

#include "scenario/scenario.hpp"
#include "sim/observer.hpp"
#include "sim/run_result.hpp"

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace oa::sil
{

struct serial_input {
	double t_s = 0.0;  // simulated time at which the bytes arrive at the firmware's port
	std::string bytes; // sent one byte per character time
};

// A live serial line for the firmware's terminal port (oa-sil run --serial-pty): the loop
// polls it once per firmware step. A run driven by a person is not reproducible; its
// OA_FW_IO log still records every byte, so `oa-sil replay` reproduces it.
class serial_link
{
      public:
	virtual ~serial_link() = default;
	virtual int receive() = 0;		  // next byte for the firmware (0..255), or -1
	virtual void send(std::uint8_t byte) = 0; // a byte the firmware sent
};

struct run_options {
	std::optional<std::uint64_t> seed;    // overrides the scenario's seed
	double realtime = 0.0;		      // 0: flat out; X > 0: pace to X times real time
	observer *obs = nullptr;	      // telemetry hooks (sil/sim/observer.hpp); not owned
	std::int64_t motor_period_us = 10000; // OA_MOTOR sample period for the observer
	std::int64_t truth_period_us = 20000; // SIM_TRUTH sample period for the observer
	std::string lcm_url;		      // --lcm (empty: none); for the telemetry part
	std::string log_path;		      // --log (empty: none); for the telemetry part
	std::vector<serial_input> serial;     // scripted terminal input; empty: idle line
	serial_link *serial_live = nullptr;   // --serial-pty: polled every step; not owned
	const std::atomic<bool> *stop = nullptr; // set (Ctrl-C): the run ends at the next 10 ms
						 // of simulated time, outcome interrupted
};

// Runs the scenario to its end (outcome decided or duration_s elapsed) and returns the result.
// Deterministic: the same scenario and seed give the same result apart from wall_time_s and
// realtime_factor, whatever the pacing. Reentrant: oa-sil sweep calls it from several threads
// at once, each with its own scenario. Throws scenario_error for an override name or a camera
// kind it does not know (naming "overrides.fw.<name>", "camera"), never crashes on bad input.
run_result run_scenario(const scenario &sc, const run_options &opt);

} // namespace oa::sil
