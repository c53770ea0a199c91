// oa-sil run SCENARIO.json: one scenario headless (sil/README.md, "Scenarios and oa-sil
// run/sweep"). Prints one summary line; writes DIR/summary.json and DIR/trajectory.png.
// Exit 0 when the run completed (whatever its outcome), 1 when the scenario's expect block is
// not met, 2 on bad input.
#include "command.hpp"
#include "run_common.hpp"
#include "run_status.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/serial_pty.hpp"
#include "telemetry/telemetry.hpp"
#include "view/live_view.hpp"
#include "view/viewer_process.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <fstream>
#include <memory>

namespace
{

struct run_args {
	std::string scenario;
	std::string out;
	std::string log;
	std::string lcm;
	std::string markers;
	double realtime = 0.0;
	std::string seed;
	bool serial_pty = false;
	bool frames = false;
	std::vector<std::string> serial; // "T_S:TEXT"
	bool view = false;		 // --view: a live window
	double view_hold_s = -1.0;	 // after the run: < 0 until closed
	std::string video;		 // --video FILE
	std::string gif;		 // --gif FILE
	double gif_step_s = 0.5;	 // simulated seconds between GIF frames
	bool realtime_given = false;
};

// --gif-step: a multiple of the 20 ms at which the view sees the vehicle.
std::int64_t gif_period_us(double step_s)
{
	const auto us = std::llround(step_s * 50.0) * 20000;
	if (!std::isfinite(step_s) || us < 20000 || us > 60000000) {
		throw oa::sil::usage_error("--gif-step " + std::to_string(step_s) +
					   ": must be 0.02 .. 60 simulated seconds");
	}
	return us;
}

// "12.5:L\r" -> bytes "L\r" arriving at 12.5 s. Escapes: \r \n \t \\ \xHH.
oa::sil::serial_input parse_serial(const std::string &spec)
{
	using oa::sil::usage_error;
	const auto colon = spec.find(':');
	if (colon == std::string::npos || colon == 0) {
		throw usage_error("--serial: expected T_S:TEXT, got '" + spec + "'");
	}
	oa::sil::serial_input in;
	char *end = nullptr;
	const std::string t = spec.substr(0, colon);
	in.t_s = std::strtod(t.c_str(), &end);
	if (*end != '\0' || !std::isfinite(in.t_s) || in.t_s < 0.0) {
		throw usage_error("--serial: time must be a number of seconds >= 0, got '" + t +
				  "'");
	}
	const std::string text = spec.substr(colon + 1);
	for (std::size_t i = 0; i < text.size(); ++i) {
		if (text[i] != '\\') {
			in.bytes += text[i];
			continue;
		}
		const char e = i + 1 < text.size() ? text[i + 1] : '\0';
		i += 1;
		if (e == 'r') {
			in.bytes += '\r';
		} else if (e == 'n') {
			in.bytes += '\n';
		} else if (e == 't') {
			in.bytes += '\t';
		} else if (e == '\\') {
			in.bytes += '\\';
		} else if (e == 'x' && i + 2 < text.size() &&
			   std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
			   std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
			in.bytes +=
			    static_cast<char>(std::stoi(text.substr(i + 1, 2), nullptr, 16));
			i += 2;
		} else {
			throw usage_error("--serial: unknown escape in '" + spec +
					  "' (use \\r \\n \\t \\\\ \\xHH)");
		}
	}
	return in;
}

// --markers FILE: the markers of the trajectory picture with their world positions.
void write_markers(const oa::sil::run_result &r, const std::string &path)
{
	using oa::sil::marker_kind;
	static const char *const names[] = {"first_seen",      "drives_taken", "drives_given",
					    "host_reacquired", "collision",    "halted"};
	nlohmann::ordered_json a = nlohmann::ordered_json::array();
	for (const auto &m : r.markers) {
		a.push_back({{"kind", names[static_cast<int>(m.kind)]},
			     {"t_s", m.t_s},
			     {"x_m", m.x_m},
			     {"y_m", m.y_m}});
	}
	std::ofstream o(path);
	o << a.dump(1) << "\n";
	if (!o) {
		throw oa::sil::usage_error("--markers: cannot write " + path);
	}
}

int run_command(const run_args &a)
{
	using namespace oa::sil;
	const scenario sc = load_scenario(a.scenario);
	run_options opt;
	if (!a.seed.empty()) {
		opt.seed = parse_seed(a.seed);
	}
	opt.realtime = a.realtime;
	if (a.view && !a.realtime_given) {
		opt.realtime = 1.0; // a window is watched: real time unless --realtime says
	}
	for (const auto &spec : a.serial) {
		opt.serial.push_back(parse_serial(spec));
	}
	std::stable_sort(
	    opt.serial.begin(), opt.serial.end(),
	    [](const serial_input &x, const serial_input &y) { return x.t_s < y.t_s; });
	opt.lcm_url = a.lcm;
	opt.log_path = a.log;
	const std::string out = a.out.empty() ? "out/" + sc.name : a.out;
	make_output_dir(out, "--out");

	std::unique_ptr<oa::telemetry::sink> sink;
	std::unique_ptr<oa::telemetry::lcm_observer> obs;
	std::unique_ptr<oa::telemetry::pty_serial_link> pty;
	try {
		sink = oa::telemetry::open_sinks(a.lcm, a.log);
	} catch (const oa::telemetry::telemetry_error &e) {
		throw usage_error(std::string(a.log.empty()   ? "--lcm"
					      : a.lcm.empty() ? "--log"
							      : "--lcm/--log") +
				  ": " + e.what());
	}
	if (a.serial_pty) {
		try {
			pty = std::make_unique<oa::telemetry::pty_serial_link>();
		} catch (const oa::telemetry::telemetry_error &e) {
			throw usage_error(std::string("--serial-pty: ") + e.what());
		}
	}
	if (sink) {
		oa::telemetry::observer_options oo;
		oo.frames = a.frames;
		obs = std::make_unique<oa::telemetry::lcm_observer>(*sink, oo);
		opt.obs = obs.get();
		try {
			// The log starts with what made it (OA_EVENT "harness": version and commit)
			// and the scenario, and ends with the outcome (OA_EVENT "outcome": the
			// summary line).
			obs->on_event({0, "harness", version_line()});
			obs->publish_scenario(a.scenario,
					      opt.seed); /* what oa-sil replay configures from */
		} catch (const oa::telemetry::telemetry_error &e) {
			throw usage_error(e.what());
		}
	}
	if (pty) {
		std::cerr << "oa-sil: serial port on " << pty->path() << "\n";
		opt.serial_live = pty.get();
	}

	// A paced run shows its progress on stderr (sil/app/run_status.hpp).
	std::unique_ptr<run_status> status;
	if (opt.realtime > 0.0) {
		status = std::make_unique<run_status>(opt.obs);
		opt.obs = status.get();
	}
	// The live view, the video and the GIF: an observer in front of the others, drawing
	// into the viewer process (sil/view). It only observes.
	std::unique_ptr<viewer_process> viewer;
	std::unique_ptr<live_view> view;
	if (a.view || !a.video.empty() || !a.gif.empty()) {
		viewer_args va;
		va.window = a.view;
		va.title = "oa-sil: " + sc.name;
		va.hold_s = a.view_hold_s;
		va.video = a.video;
		va.gif = a.gif;
		live_view_options lo;
		lo.live = a.view || !a.video.empty();
		lo.gif_period_us = a.gif.empty() ? 0 : gif_period_us(a.gif_step_s);
		va.video_fps = 1e6 / static_cast<double>(lo.live_period_us);
		viewer = std::make_unique<viewer_process>(va, live_view_width, live_view_height);
		view = std::make_unique<live_view>(sc, opt.seed.value_or(sc.seed), opt.obs, *viewer,
						   lo);
		opt.obs = view.get();
	}

	// Ctrl-C: the run stops at the next 10 ms of simulated time with outcome interrupted;
	// summary.json, the picture and the log are written and closed as for any other end.
	run_result r;
	{
		const stop_on_signals signals;
		opt.stop = &stop_flag();
		r = run_checked(sc, opt);
	}
	if (status) {
		status->finish();
	}
	if (view) {
		view->finish(r);
	}
	if (obs) {
		// The summary line without its wall-clock part: the log stays the same at any
		// pacing.
		std::string line = summary_line(r);
		if (const auto cut = line.rfind(", ");
		    cut != std::string::npos && line.find("real time", cut) != std::string::npos) {
			line.erase(cut);
		}
		obs->on_event({std::llround(r.sim_time_s * 1e6), "outcome", line});
		obs->publish_end_of_run(); /* a complete log: oa-sil replay checks it */
	}
	write_outputs(sc, r, out);
	if (!a.markers.empty()) {
		write_markers(r, a.markers);
	}
	std::cout << summary_line(r) << std::endl;
	if (viewer) {
		const std::string why = viewer->close(); // a window: until it is closed
		if (!why.empty()) {
			std::cerr << "oa-sil: " << why << "\n";
			return 2;
		}
	}
	if (r.outcome == run_outcome::interrupted) {
		std::cerr << "oa-sil: " << sc.name << ": interrupted at " << r.sim_time_s
			  << " s of simulated time\n";
		return 130;
	}
	const auto failed = check_expect(sc.expect, r);
	report_expect(sc, failed, std::cerr);
	return failed.empty() || sc.expect.known_failure ? 0 : 1;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto a = std::make_shared<run_args>();
	auto *sub = app.add_subcommand("run", "Run one scenario headless; write summary.json and "
					      "trajectory.png");
	sub->add_option("scenario", a->scenario, "Scenario file (JSON, sil/scenario/schema.json)")
	    ->required();
	sub->add_option("--out", a->out, "Output directory (default: out/<scenario name>)");
	sub->add_option("--log", a->log, "Write the telemetry to this LCM log file");
	sub->add_option("--lcm", a->lcm, "Publish the telemetry live on this LCM URL");
	sub->add_option("--realtime", a->realtime,
			"Pace the run to X times real time (default: flat out)")
	    ->check(CLI::Validator(
		[](std::string &v) -> std::string {
			char *end = nullptr;
			const double x = std::strtod(v.c_str(), &end);
			if (v.empty() || *end != '\0' || !std::isfinite(x) || !(x > 0.0)) {
				return "must be a positive factor of real time, got '" + v + "'";
			}
			return "";
		},
		"X>0"));
	sub->add_option("--seed", a->seed, "Override the scenario's seed")->type_name("UINT");
	sub->add_flag("--serial-pty", a->serial_pty,
		      "Connect the firmware's serial port to a new pseudo-terminal");
	sub->add_option(
	    "--serial", a->serial,
	    "Type TEXT on the firmware's serial port at T_S seconds (T_S:TEXT, repeatable; "
	    "escapes \\r \\n \\t \\\\ \\xHH)");
	sub->add_option(
	    "--markers", a->markers,
	    "Also write the picture's markers (first seen, drives taken/given, collision, "
	    "halt: kind, t_s, x_m, y_m) to this JSON file (oa-campaign's map)");
	sub->add_flag("--frames", a->frames, "Also publish every camera frame (SIM_FRAME)");
	sub->add_flag("--view", a->view,
		      "Watch the run in a window: top view, camera frame, letterbox signals (paced "
		      "to real time unless --realtime says otherwise)");
	sub->add_option("--view-hold", a->view_hold_s,
			"Seconds the window stays open after the run (default: until a key or "
			"the window is closed)");
	sub->add_option("--video", a->video,
			"Write the view as a video, 10 frames per simulated second (.mp4 H.264, "
			".avi Motion JPEG)");
	sub->add_option("--gif", a->gif, "Write the view as an animated GIF (half size)");
	sub->add_option(
	    "--gif-step", a->gif_step_s,
	    "Simulated seconds between GIF frames (default 0.5; played at 10 frames/s)");
	sub->footer(
	    "Exit codes: 0 the run completed (whatever its outcome; also when only a "
	    "known failure's expectations failed), 1 the scenario's expect block not met, 2 "
	    "bad input, 130 interrupted (Ctrl-C: summary.json says interrupted, the log is "
	    "closed).\n"
	    "Example: oa-sil run sil/scenarios/default.json --out out/default");
	return oa::sil::command{sub, [a, sub] {
					a->realtime_given = sub->count("--realtime") > 0;
					return run_command(*a);
				}};
});
