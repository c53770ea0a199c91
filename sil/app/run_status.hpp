// What a paced oa-sil run shows on stderr while it runs: on a terminal, one status line
// updated in place (simulated time, firmware phase, deviation from the guide path, turns and
// advances so far) with each event printed above it; otherwise a plain line per event. An
// observer in front of the telemetry's (when there is one), to which it forwards every hook.
#pragma once

#include "sim/observer.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>

namespace oa::sil
{

class run_status final : public observer
{
      public:
	explicit run_status(observer *next) : next_(next), tty_(isatty(STDERR_FILENO) != 0)
	{
	}
	~run_status() override
	{
		finish();
	}

	// Ends the status line (on a terminal) so that what follows starts on its own line.
	void finish()
	{
		if (tty_ && drawn_) {
			draw();
			std::cerr << "\n" << std::flush;
			drawn_ = false;
		}
	}

	void on_scan(const scan_sample &s) override
	{
		if (next_ != nullptr) {
			next_->on_scan(s);
		}
	}
	void on_avoid(const avoid_sample &s) override
	{
		phase_ = s.phase;
		turns_ = s.turns;
		advances_ = s.advances;
		if (next_ != nullptr) {
			next_->on_avoid(s);
		}
	}
	void on_motor(const motor_sample &s) override
	{
		if (next_ != nullptr) {
			next_->on_motor(s);
		}
	}
	void on_event(const sim_event &e) override
	{
		char t[32];
		std::snprintf(t, sizeof t, "%9.3f s", static_cast<double>(e.utime) * 1e-6);
		std::cerr << (tty_ ? "\r\x1b[K" : "") << "oa-sil: " << t << "  " << e.kind
			  << (e.detail.empty() ? "" : ": " + e.detail) << "\n";
		if (tty_) {
			draw();
		}
		if (next_ != nullptr) {
			next_->on_event(e);
		}
	}
	void on_truth(const truth_sample &s) override
	{
		utime_ = s.utime;
		dev_m_ = s.pose.y_m;
		const auto now = std::chrono::steady_clock::now();
		if (tty_ && now - last_draw_ > std::chrono::milliseconds(100)) {
			draw();
			last_draw_ = now;
		}
		if (next_ != nullptr) {
			next_->on_truth(s);
		}
	}
	void on_frame(std::int64_t utime, const frame &f) override
	{
		if (next_ != nullptr) {
			next_->on_frame(utime, f);
		}
	}
	void on_fw_io(const oa_board_sil_io &r) override
	{
		if (next_ != nullptr) {
			next_->on_fw_io(r);
		}
	}

      private:
	void draw()
	{
		char line[160];
		std::snprintf(
		    line, sizeof line,
		    "\r t %8.2f s  phase %-8s  deviation %+6.0f mm  turns %3d  advances %3d"
		    "\x1b[K",
		    static_cast<double>(utime_) * 1e-6, phase_.c_str(), dev_m_ * 1000.0, turns_,
		    advances_);
		std::cerr << line << std::flush;
		drawn_ = true;
	}

	observer *next_;
	bool tty_;
	bool drawn_ = false;
	std::int64_t utime_ = 0;
	double dev_m_ = 0.0;
	std::string phase_ = "idle";
	int turns_ = 0;
	int advances_ = 0;
	std::chrono::steady_clock::time_point last_draw_{};
};

} // namespace oa::sil
