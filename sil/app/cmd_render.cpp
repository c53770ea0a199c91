// oa-sil render SCENARIO.json [--t S] --out FRAME.png: the rendered camera's frame at time S
// with the letterbox rows marked, and a plot of the firmware's letterbox signals (average,
// filtered line, turning points, codes). oa-sil render --report: the geometry report.
//
// The vehicle is where it was at S in the run: the simulation runs to S (flat out, nothing
// written) and the frame is rendered from the vehicle's true pose there, with the obstacles
// where their motion has taken them. --host-drive instead places it where the host alone
// would have driven it by S (start pose, along its heading at host.speed_m_s), --pose at a
// given pose; the auto-iris starts settled on that view.
#include "command.hpp"
#include "common/units.hpp"
#include "render/plot.hpp"
#include "render/render.hpp"
#include "render/report.hpp"
#include "render/scenario_scene.hpp"
#include "sim/overrides.hpp"
#include "run_common.hpp"

extern "C" {
#include "oa/vision.h"
}

#include <opencv2/core.hpp>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{

struct render_options {
	std::string scenario_path;
	double t_s = 0.0;
	std::string out;
	std::string plot;
	std::string pgm;
	std::string mask;
	std::vector<double> pose;
	bool report = false;
	std::string optics = "harness"; // --optics, with --report alone
	bool optics_given = false;
	bool host_drive = false;
	std::int64_t seed = -1;
};

std::string num(double v)
{
	std::ostringstream s;
	s << v;
	return s.str();
}

// Where the vehicle was at T in the run: the simulation runs (flat out, no outputs) to T and
// stops; the last SIM_TRUTH pose at or before T (sampled every 1 ms).
class pose_at_t final : public oa::sil::observer
{
      public:
	explicit pose_at_t(double t_s) : t_us_(std::llround(t_s * 1e6))
	{
	}
	void on_truth(const oa::sil::truth_sample &s) override
	{
		if (s.utime <= t_us_) {
			pose_ = s.pose;
			have_ = true;
		}
		if (s.utime >= t_us_) {
			stop_.store(true);
		}
	}
	std::atomic<bool> stop_{false};
	oa::sil::pose2d pose_{};
	bool have_ = false;

      private:
	std::int64_t t_us_;
};

std::string plot_path_for(const std::string &out)
{
	const auto dot = out.find_last_of('.');
	const auto slash = out.find_last_of('/');
	const std::string stem =
	    (dot == std::string::npos || (slash != std::string::npos && dot < slash))
		? out
		: out.substr(0, dot);
	return stem + "_letterbox.png";
}

int run_render(const render_options &ro)
{
	using oa::sil::usage_error;
	if (ro.report && ro.scenario_path.empty()) {
		const auto o = oa::sil::optics_profile(ro.optics);
		if (!o) {
			throw usage_error("render: --optics " + ro.optics +
					  ": unknown optics set (one of " +
					  oa::sil::optics_profile_list() + ")");
		}
		std::cout << oa::sil::format_geometry_report(
		    oa::sil::compute_geometry_report(*o, oa::sil::render_params{}));
		return 0;
	}
	if (ro.optics_given) {
		throw usage_error("render: --optics goes with --report alone (a scenario names its "
				  "optics set in \"optics\")");
	}
	if (ro.scenario_path.empty()) {
		throw usage_error("render: a SCENARIO.json is needed (or --report alone)");
	}
	const oa::sil::scenario sc = oa::sil::load_scenario(ro.scenario_path);
	oa::sil::check_overrides(sc); // every group, as a run checks them
	const oa::sil::optics o = oa::sil::scenario_optics(sc);
	const oa::sil::render_params rp = oa::sil::scenario_render_params(sc);
	if (ro.report) { // the scenario's optics (overrides.optics, overrides.render)
		std::cout << oa::sil::format_geometry_report(
		    oa::sil::compute_geometry_report(o, rp));
		if (ro.out.empty()) {
			return 0;
		}
	}
	if (ro.out.empty()) {
		throw usage_error("render: --out FRAME.png is needed");
	}
	if (!(ro.t_s >= 0.0) || !std::isfinite(ro.t_s)) {
		throw usage_error("--t " + num(ro.t_s) + ": must be >= 0 seconds");
	}
	if (ro.t_s > sc.duration_s) {
		throw usage_error("--t " + num(ro.t_s) + ": beyond the scenario's duration_s " +
				  num(sc.duration_s));
	}
	oa::sil::pose2d pose = oa::sil::host_drive_pose(sc, ro.t_s);
	const char *where = "host drive";
	if (ro.pose.empty() && !ro.host_drive && ro.t_s > 0.0) {
		pose_at_t probe(ro.t_s);
		oa::sil::run_options opt;
		if (ro.seed >= 0) {
			opt.seed = static_cast<std::uint64_t>(ro.seed);
		}
		opt.obs = &probe;
		opt.truth_period_us = 1000;
		opt.stop = &probe.stop_;
		const oa::sil::run_result res = oa::sil::run_checked(sc, opt);
		if (!probe.have_ || res.sim_time_s + 1e-9 < ro.t_s) {
			throw usage_error("--t " + num(ro.t_s) + ": the run ended at " +
					  num(res.sim_time_s) + " s (" + to_string(res.outcome) +
					  "), before it");
		}
		pose = probe.pose_;
		where = "run";
	}
	if (!ro.pose.empty()) {
		where = "--pose";
		if (ro.pose.size() != 3) {
			throw usage_error("--pose needs X_M,Y_M,HEADING_DEG, got " +
					  std::to_string(ro.pose.size()) + " values");
		}
		pose = {ro.pose[0], ro.pose[1], oa::sil::units::deg_to_rad(ro.pose[2])};
	}
	const std::uint64_t seed = ro.seed >= 0 ? static_cast<std::uint64_t>(ro.seed) : sc.seed;
	oa::sil::rendered_camera cam(o, rp, seed);
	oa::sil::frame f;
	const oa::sil::scene s = oa::sil::scenario_scene(sc, ro.t_s);
	cam.render(s, pose, ro.t_s, 0, oa::sil::frame_height_px - 1, f);

	// The firmware's own pipeline on the letterbox.
	oa_vision_cfg cfg;
	oa_vision_cfg_default(&cfg);
	oa_vision_result r{};
	if (oa_vision_process_lines(&cfg, &cfg.tmpl, f.row(cfg.row0), &r) != 0) {
		throw usage_error("render: the firmware's vision pipeline rejected its default "
				  "configuration");
	}
	oa::sil::scan_signals sig;
	for (int c = 0; c < oa::sil::frame_width_px; ++c) {
		const auto i = static_cast<std::size_t>(c);
		sig.average[i] = r.average[i];
		sig.filtered[i] = r.filtered[i];
		sig.turning[i] = r.turning[i];
	}
	for (int i = 0; i < r.code_count; ++i) {
		sig.codes.push_back(r.code_cols[i]);
	}
	sig.left = r.left;
	sig.centre = r.centre;
	sig.right = r.right;
	sig.detected = r.detected;

	char caption[160];
	std::snprintf(caption, sizeof caption, "%s t=%.2fs x=%.2f y=%.2f h=%.0f (%s)  %s",
		      sc.name.c_str(), ro.t_s, pose.x_m, pose.y_m,
		      pose.heading_rad * 180.0 / 3.14159265358979323846, where,
		      r.detected ? "CODE" : "no code");
	const int rows = 1 << cfg.rows_log2;
	try {
		oa::sil::write_image(
		    ro.out, oa::sil::draw_marked_frame(f, cfg.row0, rows, sig.codes, caption));
		const std::string plot = ro.plot.empty() ? plot_path_for(ro.out) : ro.plot;
		oa::sil::write_image(plot, oa::sil::draw_letterbox_plot(sig, sc.name));
		if (!ro.pgm.empty()) {
			const cv::Mat raw(oa::sil::frame_height_px, oa::sil::frame_width_px, CV_8U,
					  f.px.data());
			oa::sil::write_image(ro.pgm, raw);
		}
		if (!ro.mask.empty()) {
			cam.write_mask(ro.mask);
		}
		std::cout << "render: " << ro.out << " and " << plot << ": "
			  << static_cast<int>(r.code_count) << " code columns, detected "
			  << (r.detected ? "yes" : "no") << ", exposure " << cam.gain()
			  << " grey/unit\n";
	} catch (const std::runtime_error &e) {
		throw usage_error(std::string("render: ") + e.what());
	}
	return 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto ro = std::make_shared<render_options>();
	auto *sub = app.add_subcommand("render", "Render the camera frame of a scenario at a time, "
						 "with the letterbox marked; or print the geometry "
						 "report");
	sub->add_option("scenario", ro->scenario_path, "Scenario file (JSON)");
	sub->add_option("--t", ro->t_s, "Simulated time, seconds (default 0)");
	sub->add_option("--out", ro->out, "Frame with the letterbox marked (PNG)");
	sub->add_option("--plot", ro->plot,
			"Letterbox plot (PNG; default: FRAME_letterbox.png beside --out)");
	sub->add_option("--pgm", ro->pgm, "Also write the raw 256 x 256 frame (PGM, for detect)");
	sub->add_option("--mask", ro->mask, "Also write the projector mask (PNG)");
	sub->add_option("--pose", ro->pose,
			"Vehicle pose X_M,Y_M,HEADING_DEG instead of the "
			"host's drive")
	    ->delimiter(',')
	    ->expected(3);
	sub->add_option("--seed", ro->seed, "Noise seed (default: the scenario's)")
	    ->type_name("UINT")
	    ->check(CLI::Range(std::int64_t{0}, std::int64_t{4294967295}));
	sub->add_flag("--report", ro->report, "Print the geometry report of the optics");
	sub->add_option("--optics", ro->optics,
			"With --report alone: the optics set to report (harness, thesis; default "
			"harness)")
	    ->type_name("NAME")
	    ->each([ro](const std::string &) { ro->optics_given = true; });
	sub->add_flag(
	    "--host-drive", ro->host_drive,
	    "Place the vehicle where the host alone would have driven it by --t, instead "
	    "of running the simulation to --t (faster; wrong once the unit has moved it)");
	sub->footer("Exit codes: 0 done, 2 bad input.\n"
		    "Example: oa-sil render sil/scenarios/default.json --t 10 --out out/frame.png");
	return oa::sil::command{sub, [ro] { return run_render(*ro); }};
});
