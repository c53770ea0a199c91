// Fault injection (scenario "faults", sil/README.md "Fault injection"): starts and ends each
// entry on the one simulated clock and applies it where the fault is in the hardware: the
// camera's frames (what the digitiser captures), the motor board (encoders, the HCTL-1100s'
// bus interface, a chip's reset, a blocked wheel), the terminal line, the bumper input and the
// unit's power. Every random draw comes from the run seed (a splitmix64 stream per entry),
// so a run with faults repeats exactly.
//
// The lock-step loop (sim.cpp) calls, per tick: begin_tick (starts and ends), camera (frame
// instants), serial (before the firmware step), on_phase (after it).
#pragma once

#include "camera/camera.hpp"
#include "scenario/scenario.hpp"
#include "world/noise.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace oa::sil
{

class rig;

class fault_injector
{
      public:
	// A fault started or ended at this tick.
	struct transition {
		std::size_t index = 0; // in scenario::faults
		bool started = false;  // false: ended
	};

	fault_injector(const std::vector<fault> &faults, std::uint64_t seed, rig &r);

	// Starts and ends the entries due at t_us (those with after_phase count from the tick
	// on_phase() first saw that phase) and applies them to the rig; returns what changed,
	// starts before ends, in scenario order.
	std::vector<transition> begin_tick(std::int64_t t_us);
	// The frame the digitiser is offered at a frame instant in place of `rendered` (the
	// camera's frame), or nullptr when it gets none (camera_off, camera_slow's skipped
	// frames).
	const frame *camera(const frame &rendered);
	// Bytes the faulty line delivers to the firmware's UART at this tick.
	void serial(std::vector<std::uint8_t> &out);
	// After the firmware step: its avoidance phase name (the after_phase anchors).
	void on_phase(std::int64_t t_us, const std::string &phase);

	bool empty() const
	{
		return faults_.empty();
	}

      private:
	struct entry {
		std::int64_t start_us = -1; // -1: not scheduled yet (after_phase not reached)
		std::int64_t end_us = -1;
		bool active = false;
		bool done = false;
		unsigned chip = 0;	  // the wheel's HCTL-1100 / motor
		std::uint64_t frames = 0; // frame instants since the start (camera_slow)
		int burst_left = 0;	  // serial_burst
	};

	void start(std::size_t i, std::int64_t t_us);
	void end(std::size_t i);
	bool active(const char *kind) const;
	void apply_chip_bus(unsigned chip);

	const std::vector<fault> &faults_;
	rig &rig_;
	std::vector<entry> st_;
	std::vector<noise_rng> rng_;
	std::vector<std::int64_t> noisy_last_; // encoder_noisy: the offset added last tick
	std::unique_ptr<frame> last_, stuck_, work_;
	bool have_last_ = false;
	std::int64_t t_us_ = 0;
};

} // namespace oa::sil
