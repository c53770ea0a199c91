#include "view/live_view.hpp"

#include "camera/geometric.hpp"
#include "render/plot.hpp"
#include "render/render.hpp"
#include "render/scenario_scene.hpp"
#include "report/trajectory.hpp"
#include "scenario/scene.hpp"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdio>
#include <cstring>

namespace oa::sil
{

namespace
{

constexpr int top_h = 440;
constexpr int cam_px = 512;

std::string fmt(const char *f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, f, v);
	return buf;
}

} // namespace

struct live_view::state {
	const scenario &sc;
	optics optic;
	std::unique_ptr<camera> cam;
	run_result run; // the trail and markers so far
	pose2d pose{};
	std::int64_t utime = 0;
	frame captured; // the last frame the firmware was given (its letterbox rows)
	bool have_captured = false;
	scan_signals scan;
	bool have_scan = false;
	int scan_count = 0;
	std::string phase = "idle";
	std::string last_event;

	state(const scenario &s, std::uint64_t seed)
	    : sc(s), optic(scenario_optics(s)),
	      cam(s.camera == "rendered"
		      ? make_rendered_camera(optic, scenario_render_params(s), seed)
		      : std::unique_ptr<camera>(std::make_unique<geometric_camera>(optic)))
	{
		run.scenario = s.name;
		run.seed = seed;
	}
};

live_view::live_view(const scenario &sc, std::uint64_t seed, observer *next, frame_sink &out,
		     const live_view_options &opt)
    : s_(std::make_unique<state>(sc, seed)), next_(next), out_(out), opt_(opt)
{
}

live_view::~live_view() = default;

cv::Mat live_view::compose(const run_result *final_result) const
{
	const state &s = *s_;
	const double t_s = static_cast<double>(s.utime) * 1e-6;

	// the top view: trajectory.png's drawing, in a window that follows the vehicle
	top_view_options tv;
	tv.now_s = final_result != nullptr ? final_result->sim_time_s : t_s;
	const run_result &r = final_result != nullptr ? *final_result : s.run;
	tv.window = live_top_view_window(s.sc, r.trail, live_view_width, top_h);
	if (final_result == nullptr) {
		tv.title = s.sc.name + "  -  running";
		tv.subtitle = "t " + fmt("%.2f s", t_s) + "   firmware " + s.phase +
			      "   deviation " + fmt("%.0f mm", s.pose.y_m * 1000.0) + "   turns " +
			      std::to_string(s.run.turns) + "   advances " +
			      std::to_string(s.run.advances) + "   scans " +
			      std::to_string(s.scan_count) +
			      (s.last_event.empty() ? std::string() : "   last: " + s.last_event);
	}
	run_result live = r;
	if (final_result == nullptr && !live.trail.empty()) {
		// the vehicle where it is now (the trail's samples are 20 ms apart)
		trail_sample now = live.trail.back();
		now.t_s = t_s;
		now.x_m = s.pose.x_m;
		now.y_m = s.pose.y_m;
		now.heading_rad = s.pose.heading_rad;
		live.trail.push_back(now);
	}
	const cv::Mat top = draw_top_view(s.sc, live, tv);

	// the camera frame: the whole view at the true pose, with the letterbox rows the firmware
	// was given
	frame f;
	s.cam->render(scenario_scene(s.sc, t_s), s.pose, t_s, 0, frame_height_px - 1, f);
	if (s.have_captured) {
		for (int row = s.optic.letterbox_row0;
		     row < s.optic.letterbox_row0 + s.optic.letterbox_rows; ++row) {
			std::memcpy(f.row(row), s.captured.row(row), frame_width_px);
		}
	}
	const cv::Mat cam =
	    draw_marked_frame(f, s.optic.letterbox_row0, s.optic.letterbox_rows, s.scan.codes,
			      "camera  t=" + fmt("%.2f s", t_s) +
				  (s.have_scan ? (s.scan.detected ? "  CODE" : "  no code") : ""));
	cv::Mat plot;
	cv::resize(draw_letterbox_plot(s.scan, s.have_scan ? "scan " + std::to_string(s.scan_count)
							   : std::string("no scan yet")),
		   plot, cv::Size(live_view_width - cam_px, cam_px), 0, 0, cv::INTER_AREA);

	cv::Mat out(live_view_height, live_view_width, CV_8UC3, cv::Scalar(255, 255, 255));
	top.copyTo(out(cv::Rect(0, 0, live_view_width, top_h)));
	cam.copyTo(out(cv::Rect(0, top_h, cam_px, cam_px)));
	plot.copyTo(out(cv::Rect(cam_px, top_h, live_view_width - cam_px, cam_px)));
	return out;
}

void live_view::finish(const run_result &r)
{
	out_.push(compose(&r), opt_.live, opt_.gif_period_us > 0);
}

void live_view::on_scan(const scan_sample &s)
{
	auto &v = s_->scan;
	v.average = s.average;
	v.filtered = s.filtered;
	v.turning = s.turning;
	v.codes = s.codes;
	v.left = s.left;
	v.centre = s.centre;
	v.right = s.right;
	v.detected = s.detected;
	s_->have_scan = true;
	++s_->scan_count;
	if (next_ != nullptr) {
		next_->on_scan(s);
	}
}

void live_view::on_avoid(const avoid_sample &s)
{
	s_->phase = s.phase;
	s_->run.turns = s.turns;
	s_->run.advances = s.advances;
	if (next_ != nullptr) {
		next_->on_avoid(s);
	}
}

void live_view::on_motor(const motor_sample &s)
{
	if (next_ != nullptr) {
		next_->on_motor(s);
	}
}

void live_view::on_event(const sim_event &e)
{
	s_->last_event = e.kind;
	if (next_ != nullptr) {
		next_->on_event(e);
	}
}

void live_view::on_truth(const truth_sample &s)
{
	s_->pose = s.pose;
	s_->utime = s.utime;
	const bool live =
	    opt_.live && opt_.live_period_us > 0 && s.utime % opt_.live_period_us == 0;
	const bool gif = opt_.gif_period_us > 0 && s.utime % opt_.gif_period_us == 0;
	if (live || gif) {
		out_.push(compose(nullptr), live, gif);
	}
	if (next_ != nullptr) {
		next_->on_truth(s);
	}
}

void live_view::on_frame(std::int64_t utime, const frame &f)
{
	s_->captured = f;
	s_->have_captured = true;
	if (next_ != nullptr) {
		next_->on_frame(utime, f);
	}
}

void live_view::on_fw_io(const oa_board_sil_io &io)
{
	if (next_ != nullptr) {
		next_->on_fw_io(io);
	}
}

void live_view::on_trail(const trail_sample &t)
{
	s_->run.trail.push_back(t);
	if (next_ != nullptr) {
		next_->on_trail(t);
	}
}

void live_view::on_marker(const marker &m)
{
	s_->run.markers.push_back(m);
	if (next_ != nullptr) {
		next_->on_marker(m);
	}
}

} // namespace oa::sil
