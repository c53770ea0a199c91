// The processor-time model of a run (scenario "timing", sil/README.md "Timing model").
//
// "modern": the firmware costs no simulated time (a scan, a decision and the serial line are
// instantaneous; the unit keeps up with the 40 frames/s camera). "8031": the thesis' processor.
// The firmware's C is the same; what the model changes is when it gets its frames:
//   - a frame is captured only when the processor is free and the firmware waits for one (it
//     is in a state that scans); the processor is then busy with the scan for
//     timing_scan_cycles machine cycles (12 oscillator clocks each at timing_clock_hz: the
//     uCsim measurement of the SDCC build), and the firmware sees the frame, as it was at
//     its capture, only when that time is up: its decision (drives taken, a move started)
//     comes a scan's time after the capture;
//   - after each scan the listing waits 25 ms for the frame grabber (`wait25ms`, 50 x 255
//     DJNZ loops of 2 machine cycles);
//   - every byte the firmware writes to the serial line holds the processor for 10 bit times
//     at timing_baud (8N1; the listing's `sendmessage` waits for each byte);
//   - the scan that completes a majority poll after a move (its third) costs the listing's
//     status report as well (the moves' `triplescan` ends with `lcall report`,
//     timing_report_bytes bytes), before the firmware decides, as the listing reports before
//     it moves. The detection's poll is not charged one: the thesis' 2.48 s from the
//     obstacle to the first move is three scans and leaves no room for the report's 0.53 s.
// Moves run on the HCTL-1100s whatever the processor does. One simulated clock; integer
// nanoseconds, so the same scenario gives the same run at any speed.
#pragma once

#include "scenario/scenario.hpp"

#include <cstdint>

namespace oa::sil
{

struct timing_params {
	bool processor = false;	       // false: "modern", no processor time
	std::int64_t scan_ns = 0;      // one scan
	std::int64_t wait_ns = 0;      // the listing's frame wait after a scan
	std::int64_t byte_ns = 0;      // one serial byte, 8N1
	std::int64_t report_bytes = 0; // the listing's status report
	bool triplescan = false;       // scans past the listing's triplescan cost nothing
};

// The scenario's model; scenario_error for an unknown "timing".
timing_params scenario_timing(const scenario &sc);

// The 8031 as the loop drives it: asks may_capture() at each frame instant, release_due()
// every tick, and after_step() after each firmware step.
class processor_time
{
      public:
	explicit processor_time(const timing_params &p) : p_(p)
	{
	}
	bool enabled() const
	{
		return p_.processor;
	}
	// At a frame instant: whether to capture now (free, no frame held, the firmware scans).
	bool may_capture(std::int64_t t_us, bool fw_scanning) const;
	// A frame was captured at t_us; `completes_poll`: its scan completes a poll after a move;
	// `past_listing`: the listing's triplescan would not make this scan (with triplescan,
	// it then costs no scan time and no frame wait).
	void captured(std::int64_t t_us, bool completes_poll, bool past_listing = false);
	// Whether the held frame's scan time is up (offer it to the firmware now).
	bool release_due(std::int64_t t_us) const;
	// The held frame was offered; `scans` the firmware's scan count before its step.
	void offered(int scans);
	// After a firmware step at t_us: its scan count and the serial bytes it wrote.
	void after_step(std::int64_t t_us, int scans, int serial_bytes);

      private:
	timing_params p_;
	bool held_ = false, offered_ = false, free_ = false;
	std::int64_t release_ns_ = 0, busy_until_ns_ = 0;
	int scans_at_offer_ = 0;
};

} // namespace oa::sil
