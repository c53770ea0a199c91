// oa_telemetry_demo: publishes a synthetic stream of every oa telemetry type through the real
// telemetry observer and sinks, so the lcm-spy and oa-plot tests do not need a whole run.
// The vehicle drives along x at 0.1 m/s, swerves left round a box and back (a sine bump), the
// scans show a code block moving across the view, the motors count up. Not a simulation.
#include "common/units.hpp"
#include "telemetry/observer.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cstdint>
#include <cmath>
#include <iostream>
#include <thread>

int main(int argc, char **argv)
{
	CLI::App app{"oa_telemetry_demo: a synthetic oa telemetry stream"};
	std::string url;
	std::string log;
	double duration_s = 10.0;
	double realtime = 0.0;
	bool frames = false;
	app.add_option("--lcm", url, "LCM URL to publish on");
	app.add_option("--log", log, "LCM log file to write");
	app.add_option("--duration-s", duration_s, "simulated seconds")
	    ->check(CLI::Range(0.0, 3600.0));
	app.add_option("--realtime", realtime, "pace to X times real time (0: flat out)")
	    ->check(CLI::Range(0.0, 1000.0));
	app.add_flag("--frames", frames, "also publish SIM_FRAME");
	CLI11_PARSE(app, argc, argv);

	try {
		auto out = oa::telemetry::open_sinks(url, log);
		if (!out) {
			std::cerr << "oa_telemetry_demo: give --lcm URL and/or --log FILE\n";
			return 2;
		}
		oa::telemetry::lcm_observer obs(*out, oa::telemetry::observer_options{frames});
		const auto start = std::chrono::steady_clock::now();
		const int64_t end_us = static_cast<int64_t>(duration_s * 1e6);
		int32_t step = 0;
		for (int64_t t = 0; t <= end_us; t += 5000, ++step) {
			const double ts = static_cast<double>(t) * 1e-6;
			const double bump =
			    (ts > 2.0 && ts < 8.0)
				? 0.4 * std::sin((ts - 2.0) * oa::sil::units::pi / 6.0)
				: 0.0;
			if (t % 20000 == 0) {
				oa::sil::truth_sample s;
				s.utime = t;
				s.pose = {
				    0.1 * ts, bump,
				    bump > 0 ? 0.3 * std::cos((ts - 2.0) * oa::sil::units::pi / 6.0)
					     : 0.0};
				s.speed_m_s = 0.1;
				s.wheel_speed_m_s = {0.1 - 0.02 * bump, 0.1 + 0.02 * bump};
				s.obstacle_in_light = ts > 1.5 && ts < 3.0;
				s.obstacle_poses = {{0.5, 0.05, 0.0}};
				obs.on_truth(s);
			}
			const bool in_light = ts > 1.5 && ts < 3.0;
			if (t % 25000 == 0) {
				oa::sil::scan_sample s;
				s.utime = t;
				const int lo = 40 + static_cast<int>((ts - 1.5) * 40.0);
				int y = 0;
				for (int i = 0; i < oa::sil::frame_width_px; ++i) {
					const bool bar =
					    in_light && i >= lo && i < lo + 96 && (i % 16) < 8;
					s.average[static_cast<std::size_t>(i)] =
					    static_cast<uint8_t>(bar ? 180 : 60);
					y = (s.average[static_cast<std::size_t>(i)] + 3 * y) >> 2;
					s.filtered[static_cast<std::size_t>(i)] =
					    static_cast<uint8_t>(y);
				}
				for (int i = 2; i < oa::sil::frame_width_px - 2; ++i) {
					const auto f = [&](int k) {
						return s.filtered[static_cast<std::size_t>(k)];
					};
					if (f(i) < f(i - 2) && f(i) < f(i + 2)) {
						s.turning[static_cast<std::size_t>(i)] = 1;
					} else if (f(i) > f(i - 2) && f(i) > f(i + 2)) {
						s.turning[static_cast<std::size_t>(i)] = 2;
					}
				}
				if (in_light) {
					for (int c = lo + 24; c < lo + 96; c += 16) {
						s.codes.push_back(c);
					}
				}
				s.detected = !s.codes.empty();
				s.left = s.detected && s.codes.front() < 85;
				s.right = s.detected && s.codes.back() >= 170;
				s.centre = s.detected && !s.left && !s.right;
				s.poll_total = s.detected ? 1 + (step / 5) % 3 : 0;
				s.poll_positive = s.poll_total;
				obs.on_scan(s);
			}
			if (t == 1600000 || t == 1700000 || t == 8500000) {
				oa::sil::sim_event e;
				e.utime = t;
				e.kind = t == 1600000	? "detected"
					 : t == 1700000 ? "drives_taken"
							: "drives_returned";
				e.detail = "synthetic";
				obs.on_event(e);
			}
			if (t % 500000 == 0) {
				oa::sil::avoid_sample a;
				a.utime = t;
				a.phase = ts < 1.7   ? "idle"
					  : ts < 3.5 ? "turn"
					  : ts < 6.0 ? "advance"
					  : ts < 8.5 ? "recover"
						     : "idle";
				a.turnslog_steps = static_cast<int>(bump * 10.0);
				a.deverror_u = static_cast<int>(bump / 0.05 * 256.0);
				a.side = (ts >= 1.7 && ts < 8.5) ? 1 : 0;
				obs.on_avoid(a);
			}
			{
				oa::telemetry::fw_io_step io;
				io.utime = t;
				io.step_count = step;
				oa::fw_io_record_t r{};
				r.op = oa::fw_io_record_t::OP_PIA_WRITE;
				r.port = 1;
				r.value = step & 0xFF;
				io.records.push_back(r);
				obs.publish_fw_io(io);
			}
			if (frames && t % 25000 == 0) {
				oa::sil::frame f;
				f.px[static_cast<std::size_t>(step) % f.px.size()] = 255;
				obs.on_frame(t, f);
			}
			if (t % 10000 == 0) {
				for (int axis = 0; axis < 2; ++axis) {
					oa::sil::motor_sample m;
					m.utime = t;
					m.axis = axis;
					m.mode = 3;
					m.command_pos_counts =
					    static_cast<int32_t>(t / 100) * (axis ? 1 : -1);
					m.actual_pos_counts = m.command_pos_counts - 10;
					m.velocity_counts_per_sample_q4 = 16;
					m.motor_command =
					    static_cast<int>(40.0 * std::sin(ts)) * (axis ? 1 : -1);
					m.host_master = ts < 2.0 || ts > 8.0;
					obs.on_motor(m);
				}
			}
			if (realtime > 0.0) {
				std::this_thread::sleep_until(
				    start + std::chrono::microseconds(static_cast<int64_t>(
						static_cast<double>(t) / realtime)));
			}
		}
	} catch (const std::exception &e) {
		std::cerr << "oa_telemetry_demo: " << e.what() << "\n";
		return 2;
	}
	return 0;
}
