// trajectory.png with OpenCV: world metres to pixels with x to the right and y (left of the
// guide path) up, as a plan of the aisle is read.
#include "report/trajectory.hpp"
#include "common/units.hpp"
#include "imageio/image_file.hpp"
#include "report/summary.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace oa::sil
{
namespace
{

constexpr int shift_bits = 4; // sub-pixel precision of the drawing calls
constexpr double sub = 1 << shift_bits;
using units::pi;
const int font = cv::FONT_HERSHEY_SIMPLEX;

const cv::Scalar ink(40, 40, 40);
const cv::Scalar grid_ink(222, 222, 222);
const cv::Scalar outside_aisle(236, 236, 236);
const cv::Scalar aisle_fill(252, 252, 252);
const cv::Scalar aisle_edge(150, 150, 150);
const cv::Scalar guide_ink(150, 140, 0); // teal

cv::Scalar phase_colour(drive_phase p)
{
	switch (p) {
	case drive_phase::host:
		return {200, 120, 30};
	case drive_phase::polling:
		return {0, 150, 255};
	case drive_phase::avoiding:
		return {50, 50, 220};
	case drive_phase::recovering:
		return {60, 160, 60};
	case drive_phase::stopped:
		return {130, 130, 130};
	}
	return ink;
}

const char *phase_label(drive_phase p)
{
	switch (p) {
	case drive_phase::host:
		return "host on the wire";
	case drive_phase::polling:
		return "firmware: confirming";
	case drive_phase::avoiding:
		return "firmware: avoiding";
	case drive_phase::recovering:
		return "firmware: returning";
	case drive_phase::stopped:
		return "stopped";
	}
	return "?";
}

cv::Scalar material_colour(const std::string &m)
{
	if (m == "matt_black") {
		return {45, 45, 45};
	}
	if (m == "cardboard") {
		return {100, 160, 205};
	}
	if (m == "wood") {
		return {60, 115, 165};
	}
	if (m == "steel") {
		return {165, 155, 145};
	}
	if (m == "copper") {
		return {70, 120, 205};
	}
	if (m == "plastic") {
		return {190, 130, 70};
	}
	if (m == "gloss_white") {
		return {245, 245, 245};
	}
	return {110, 150, 95}; // painted
}

const char *marker_label(marker_kind k)
{
	switch (k) {
	case marker_kind::first_seen:
		return "obstacle first in view";
	case marker_kind::drives_taken:
		return "drives taken";
	case marker_kind::drives_given:
		return "drives given back";
	case marker_kind::host_reacquired:
		return "host re-acquired";
	case marker_kind::collision:
		return "collision";
	case marker_kind::halted:
		return "halted";
	}
	return "?";
}

struct bounds {
	double x0 = std::numeric_limits<double>::max();
	double x1 = -std::numeric_limits<double>::max();
	double y0 = std::numeric_limits<double>::max();
	double y1 = -std::numeric_limits<double>::max();
	void add(double x, double y)
	{
		x0 = std::min(x0, x);
		x1 = std::max(x1, x);
		y0 = std::min(y0, y);
		y1 = std::max(y1, y);
	}
	void add(const std::vector<point2> &p)
	{
		for (const auto &q : p) {
			add(q[0], q[1]);
		}
	}
};

// The vehicle's outline at a pose (length along its heading), counter-clockwise.
std::vector<point2> body(double x, double y, double heading_rad, double length, double width)
{
	const double c = std::cos(heading_rad), s = std::sin(heading_rad);
	const double k[4][2] = {{-length / 2, -width / 2},
				{length / 2, -width / 2},
				{length / 2, width / 2},
				{-length / 2, width / 2}};
	std::vector<point2> p;
	for (const auto &q : k) {
		p.push_back({x + c * q[0] - s * q[1], y + s * q[0] + c * q[1]});
	}
	return p;
}

double override_or(const override_map &m, const char *name, double fallback)
{
	for (const auto &kv : m) {
		if (kv.first == name) {
			return kv.second;
		}
	}
	return fallback;
}

std::string fmt(const char *f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, f, v);
	return buf;
}

class canvas
{
      public:
	canvas(const bounds &b, double scale, int left, int top, int width, int height)
	    : b_(b), s_(scale), left_(left), top_(top),
	      img_(height, width, CV_8UC3, cv::Scalar(255, 255, 255))
	{
	}

	cv::Point at(double x, double y) const
	{
		return {static_cast<int>(std::lround((left_ + (x - b_.x0) * s_) * sub)),
			static_cast<int>(std::lround((top_ + (b_.y1 - y) * s_) * sub))};
	}
	cv::Point px(double x, double y) const // whole pixels, for text
	{
		const auto p = at(x, y);
		return {p.x >> shift_bits, p.y >> shift_bits};
	}
	std::vector<cv::Point> poly(const std::vector<point2> &p) const
	{
		std::vector<cv::Point> q;
		for (const auto &v : p) {
			q.push_back(at(v[0], v[1]));
		}
		return q;
	}
	void fill(const std::vector<point2> &p, const cv::Scalar &c)
	{
		const auto q = poly(p);
		cv::fillPoly(img_, std::vector<std::vector<cv::Point>>{q}, c, cv::LINE_AA,
			     shift_bits);
	}
	void outline(const std::vector<point2> &p, const cv::Scalar &c, int thickness = 1)
	{
		const auto q = poly(p);
		cv::polylines(img_, std::vector<std::vector<cv::Point>>{q}, true, c, thickness,
			      cv::LINE_AA, shift_bits);
	}
	void line(double xa, double ya, double xb, double yb, const cv::Scalar &c,
		  int thickness = 1)
	{
		cv::line(img_, at(xa, ya), at(xb, yb), c, thickness, cv::LINE_AA, shift_bits);
	}
	void dashed(double xa, double ya, double xb, double yb, const cv::Scalar &c, double dash_m,
		    int thickness = 1)
	{
		const double len = std::hypot(xb - xa, yb - ya);
		const int n = static_cast<int>(len / dash_m);
		for (int i = 0; i < n; i += 2) {
			const double f0 = i * dash_m / len;
			const double f1 = std::min(1.0, (i + 1) * dash_m / len);
			line(xa + f0 * (xb - xa), ya + f0 * (yb - ya), xa + f1 * (xb - xa),
			     ya + f1 * (yb - ya), c, thickness);
		}
	}
	void text(const std::string &t, cv::Point p, double size, const cv::Scalar &c,
		  int thick = 1)
	{
		cv::putText(img_, t, p, font, size, c, thick, cv::LINE_AA);
	}
	cv::Mat &img()
	{
		return img_;
	}
	double scale() const
	{
		return s_;
	}
	int left() const
	{
		return left_;
	}
	int top() const
	{
		return top_;
	}

      private:
	bounds b_;
	double s_;
	int left_, top_;
	cv::Mat img_;
};

// A marker symbol centred at p (whole pixels).
void draw_marker(cv::Mat &img, marker_kind k, cv::Point p)
{
	const int r = 8;
	switch (k) {
	case marker_kind::first_seen:
		cv::circle(img, p, r, cv::Scalar(255, 255, 255), 4, cv::LINE_AA);
		cv::circle(img, p, r, cv::Scalar(190, 40, 190), 2, cv::LINE_AA);
		break;
	case marker_kind::drives_taken: {
		std::vector<cv::Point> t = {{p.x - r, p.y - r}, {p.x + r, p.y - r}, {p.x, p.y + r}};
		cv::fillConvexPoly(img, t, cv::Scalar(40, 40, 200), cv::LINE_AA);
		cv::polylines(img, t, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
		break;
	}
	case marker_kind::drives_given: {
		std::vector<cv::Point> t = {{p.x - r, p.y + r}, {p.x + r, p.y + r}, {p.x, p.y - r}};
		cv::fillConvexPoly(img, t, cv::Scalar(40, 150, 40), cv::LINE_AA);
		cv::polylines(img, t, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
		break;
	}
	case marker_kind::host_reacquired: {
		std::vector<cv::Point> d = {
		    {p.x, p.y - r}, {p.x + r, p.y}, {p.x, p.y + r}, {p.x - r, p.y}};
		cv::fillConvexPoly(img, d, cv::Scalar(200, 110, 20), cv::LINE_AA);
		cv::polylines(img, d, true, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
		break;
	}
	case marker_kind::collision:
		cv::line(img, {p.x - r, p.y - r}, {p.x + r, p.y + r}, cv::Scalar(0, 0, 230), 3,
			 cv::LINE_AA);
		cv::line(img, {p.x - r, p.y + r}, {p.x + r, p.y - r}, cv::Scalar(0, 0, 230), 3,
			 cv::LINE_AA);
		break;
	case marker_kind::halted:
		cv::rectangle(img, {p.x - r + 1, p.y - r + 1}, {p.x + r - 1, p.y + r - 1},
			      cv::Scalar(20, 20, 120), cv::FILLED, cv::LINE_AA);
		break;
	}
}

double nice_step(double min_m)
{
	for (double s : {0.1, 0.2, 0.25, 0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0}) {
		if (s >= min_m) {
			return s;
		}
	}
	return 200.0;
}

std::string tick_label(double v)
{
	if (std::abs(v) < 1e-9) {
		v = 0.0;
	}
	std::string s = fmt("%.2f", v);
	while (s.back() == '0') {
		s.pop_back();
	}
	if (s.back() == '.') {
		s.pop_back();
	}
	return s;
}

// Margins of the picture around the plot area, pixels.
constexpr int left = 64, right = 24, top = 86, legend_h = 74, bottom = 44 + legend_h;

// What the picture must show: the trail, the start, obstacles (at 0 and t_end) and markings;
// walls only near that (a 20 m wall along the aisle does not stretch the picture).
bounds fit_bounds(const scenario &sc, const std::vector<trail_sample> &trail, double t_end)
{
	const double veh_len = override_or(sc.overrides_vehicle, "length_m", 1.0);
	const double veh_wid = override_or(sc.overrides_vehicle, "width_m", 0.5);
	bounds b;
	b.add(body(sc.vehicle_x_m, sc.vehicle_y_m, sc.vehicle_heading_deg * pi / 180.0, veh_len,
		   veh_wid));
	for (const auto &t : trail) {
		b.add(t.x_m, t.y_m);
	}
	for (const auto &o : sc.obstacles) {
		b.add(obstacle_footprint(o, 0.0));
		b.add(obstacle_footprint(o, t_end));
	}
	for (const auto &m : sc.floor_markings) {
		b.add(marking_footprint(m));
	}
	b.x0 -= 0.6;
	b.x1 += 0.6;
	if (b.x1 - b.x0 < 4.0) {
		b.x1 = b.x0 + 4.0;
	}
	b.add(b.x0, sc.aisle_right_m);
	b.add(b.x0, sc.aisle_left_m);
	for (const auto &w : sc.walls) {
		for (const auto &q : wall_footprint(w)) {
			if (q[0] >= b.x0 && q[0] <= b.x1) {
				b.y0 = std::min(b.y0, q[1]);
				b.y1 = std::max(b.y1, q[1]);
			}
		}
	}
	b.y0 -= 0.35;
	b.y1 += 0.35;
	return b;
}

// Hatched outline of a remembered footprint.
void draw_remembered(canvas &cv_, const std::vector<point2> &f)
{
	const cv::Scalar c(150, 60, 150);
	cv_.outline(f, c, 2);
	bounds fb;
	fb.add(f);
	for (double k = fb.x0 - (fb.y1 - fb.y0); k < fb.x1; k += 0.05) {
		// a diagonal through the polygon's box, clipped to the box (the hatch of a convex
		// footprint stays inside it to within its box's corners)
		const double xa = std::max(k, fb.x0), xb = std::min(k + (fb.y1 - fb.y0), fb.x1);
		if (xb > xa) {
			cv_.line(xa, fb.y0 + (xa - k), xb, fb.y0 + (xb - k), c);
		}
	}
}

} // namespace

top_view_window live_top_view_window(const scenario &sc, const std::vector<trail_sample> &trail,
				     int width, int height)
{
	const bounds all = fit_bounds(sc, {}, sc.duration_s);
	top_view_window w;
	w.width = width;
	w.height = height;
	w.y0 = all.y0;
	w.y1 = all.y1;
	const double plot_w = width - left - right, plot_h = height - top - bottom;
	const double len = std::max(4.0, (w.y1 - w.y0) * plot_w / std::max(1.0, plot_h));
	w.x0 = sc.vehicle_x_m - 1.2;
	if (!trail.empty()) {
		while (trail.back().x_m > w.x0 + len - 1.0) {
			w.x0 += 0.5 * len;
		}
	}
	w.x1 = w.x0 + len;
	return w;
}

cv::Mat draw_top_view(const scenario &sc, const run_result &r, const top_view_options &opt)
{
	const double veh_len = override_or(sc.overrides_vehicle, "length_m", 1.0);
	const double veh_wid = override_or(sc.overrides_vehicle, "width_m", 0.5);
	const double t_end = r.sim_time_s;
	const bool live = opt.now_s.has_value();
	// obstacles filled where they are at t_fill, moving ones outlined where they are at
	// t_outline
	const double t_fill = live ? *opt.now_s : 0.0;
	const double t_outline = live ? 0.0 : t_end;

	bounds b;
	double scale = 0.0;
	int plot_w = 0, plot_h = 0, width = 0, height = 0;
	if (opt.window) {
		const auto &w = *opt.window;
		b.add(w.x0, w.y0);
		b.add(w.x1, w.y1);
		width = w.width;
		height = w.height;
		scale = std::min((width - left - right) / (b.x1 - b.x0),
				 (height - top - bottom) / (b.y1 - b.y0));
		plot_w = static_cast<int>(std::floor((b.x1 - b.x0) * scale));
		plot_h = static_cast<int>(std::floor((b.y1 - b.y0) * scale));
	} else {
		b = fit_bounds(sc, r.trail, t_end);
		const double xr = b.x1 - b.x0, yr = b.y1 - b.y0;
		scale = std::clamp(1500.0 / xr, 30.0, 260.0);
		scale = std::max(scale, std::min(320.0 / yr, 2400.0 / xr));
		plot_w = static_cast<int>(std::ceil(xr * scale));
		plot_h = static_cast<int>(std::ceil(yr * scale));
		width = std::max(left + plot_w + right, 760);
		height = top + plot_h + bottom;
	}
	canvas cv_(b, scale, left, top, width, height);
	cv::Mat &img = cv_.img();

	// plot area: outside the aisle, then the aisle band
	cv::rectangle(img, {left, top}, {left + plot_w, top + plot_h}, outside_aisle, cv::FILLED);
	cv_.fill({{b.x0, sc.aisle_right_m},
		  {b.x1, sc.aisle_right_m},
		  {b.x1, sc.aisle_left_m},
		  {b.x0, sc.aisle_left_m}},
		 aisle_fill);

	// grid and tick labels
	const double step = nice_step(70.0 / scale);
	for (double x = std::ceil(b.x0 / step) * step; x <= b.x1 + 1e-9; x += step) {
		cv_.line(x, b.y0, x, b.y1, grid_ink);
		const auto p = cv_.px(x, b.y0);
		const auto lbl = tick_label(x);
		int base = 0;
		const auto sz = cv::getTextSize(lbl, font, 0.45, 1, &base);
		cv_.text(lbl, {p.x - sz.width / 2, p.y + 18}, 0.45, ink);
	}
	for (double y = std::ceil(b.y0 / step) * step; y <= b.y1 + 1e-9; y += step) {
		cv_.line(b.x0, y, b.x1, y, grid_ink);
		const auto p = cv_.px(b.x0, y);
		const auto lbl = tick_label(y);
		int base = 0;
		const auto sz = cv::getTextSize(lbl, font, 0.45, 1, &base);
		cv_.text(lbl, {p.x - sz.width - 8, p.y + sz.height / 2}, 0.45, ink);
	}
	cv_.text("x along the guide path (m)", {left + plot_w / 2 - 100, top + plot_h + 38}, 0.5,
		 ink);
	cv_.text("y (m), + left", {4, top - 8}, 0.45, ink);

	// aisle edges and guide path
	cv_.dashed(b.x0, sc.aisle_left_m, b.x1, sc.aisle_left_m, aisle_edge, 0.15);
	cv_.dashed(b.x0, sc.aisle_right_m, b.x1, sc.aisle_right_m, aisle_edge, 0.15);
	cv_.text("aisle limit", cv_.px(b.x0 + 0.05, sc.aisle_left_m) + cv::Point(0, -5), 0.4,
		 aisle_edge);
	cv_.dashed(b.x0, 0.0, b.x1, 0.0, guide_ink, 0.25, 2);
	cv_.text("guide wire", cv_.px(b.x0 + 0.05, 0.0) + cv::Point(0, -6), 0.42, guide_ink);

	// floor markings, walls, obstacles (a fixed window clips them to the plot area)
	const cv::Rect plot_rect(left, top, plot_w + 1, plot_h + 1);
	const cv::Mat margins = opt.window ? img.clone() : cv::Mat();
	for (const auto &m : sc.floor_markings) {
		const auto f = marking_footprint(m);
		const double a = std::clamp(m.albedo, 0.0, 1.0);
		cv_.fill(f, cv::Scalar(205 + 40 * a, 215 + 40 * a, 215 + 40 * a));
		cv_.outline(f, cv::Scalar(160, 175, 185));
	}
	for (const auto &w : sc.walls) {
		const auto f = wall_footprint(w);
		cv_.fill(f, cv::Scalar(70, 70, 70));
		cv_.outline(f, cv::Scalar(30, 30, 30));
	}
	for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
		const auto &o = sc.obstacles[i];
		const auto f0 = obstacle_footprint(o, t_fill);
		const auto col = material_colour(o.material);
		if (!o.motion.empty()) {
			const auto f1 = obstacle_footprint(o, t_outline);
			cv_.outline(f1, col, 2);
			point2 prev =
			    o.shape == shape_kind::polygon ? o.points_m[0] : point2{o.x_m, o.y_m};
			for (const auto &w : o.motion) {
				cv_.dashed(prev[0], prev[1], w.x_m, w.y_m, col, 0.05);
				prev = {w.x_m, w.y_m};
			}
		}
		cv_.fill(f0, col);
		cv_.outline(f0, ink);
		double cx = 0, cy1 = -1e9;
		for (const auto &q : f0) {
			cx += q[0] / static_cast<double>(f0.size());
			cy1 = std::max(cy1, q[1]);
		}
		const auto lbl = fmt("h %.2f m", o.height_m);
		int base = 0;
		const auto sz = cv::getTextSize(lbl, font, 0.4, 1, &base);
		const auto p = cv_.px(cx, cy1);
		cv_.text(lbl, {p.x - sz.width / 2, p.y - 6}, 0.4, ink);
	}
	for (const auto &f : opt.remembered) {
		draw_remembered(cv_, f);
	}

	// vehicle at start and end
	const double h0 = sc.vehicle_heading_deg * pi / 180.0;
	cv_.outline(body(sc.vehicle_x_m, sc.vehicle_y_m, h0, veh_len, veh_wid),
		    cv::Scalar(150, 150, 150), 1);
	cv_.line(sc.vehicle_x_m, sc.vehicle_y_m, sc.vehicle_x_m + 0.5 * veh_len * std::cos(h0),
		 sc.vehicle_y_m + 0.5 * veh_len * std::sin(h0), cv::Scalar(150, 150, 150));
	if (!r.trail.empty()) {
		const auto &e = r.trail.back();
		// translucent, so that the trail and markers under the body stay visible
		cv::Mat under = img.clone();
		cv_.fill(body(e.x_m, e.y_m, e.heading_rad, veh_len, veh_wid),
			 cv::Scalar(200, 170, 140));
		cv::addWeighted(img, 0.3, under, 0.7, 0.0, img);
		cv_.outline(body(e.x_m, e.y_m, e.heading_rad, veh_len, veh_wid),
			    cv::Scalar(120, 80, 40), 2);
		cv_.line(e.x_m, e.y_m, e.x_m + 0.5 * veh_len * std::cos(e.heading_rad),
			 e.y_m + 0.5 * veh_len * std::sin(e.heading_rad), cv::Scalar(120, 80, 40),
			 2);
	}

	// the trail, one polyline per run of the same phase
	bool phase_seen[5] = {false, false, false, false, false};
	for (std::size_t i = 0; i < r.trail.size();) {
		std::size_t j = i;
		std::vector<cv::Point> pts;
		while (j < r.trail.size() && r.trail[j].phase == r.trail[i].phase) {
			pts.push_back(cv_.at(r.trail[j].x_m, r.trail[j].y_m));
			++j;
		}
		if (j < r.trail.size()) {
			pts.push_back(cv_.at(r.trail[j].x_m, r.trail[j].y_m)); // joins the next run
		}
		phase_seen[static_cast<int>(r.trail[i].phase)] = true;
		if (pts.size() == 1) {
			pts.push_back(pts[0]);
		}
		cv::polylines(img, std::vector<std::vector<cv::Point>>{pts}, false,
			      phase_colour(r.trail[i].phase), 3, cv::LINE_AA, shift_bits);
		i = j;
	}

	// markers
	bool marker_seen[6] = {false, false, false, false, false, false};
	// markers; one that would cover another is lifted above it with a leader line to its place
	std::vector<cv::Point> drawn;
	for (const auto &m : r.markers) {
		const cv::Point at = cv_.px(m.x_m, m.y_m);
		cv::Point p = at;
		for (bool moved = true; moved;) {
			moved = false;
			for (const auto &q : drawn) {
				if (std::abs(q.x - p.x) < 16 && std::abs(q.y - p.y) < 16) {
					p.y -= 18;
					moved = true;
				}
			}
		}
		if (p != at) {
			cv::line(img, at, p, cv::Scalar(90, 90, 90), 1, cv::LINE_AA);
		}
		draw_marker(img, m.kind, p);
		drawn.push_back(p);
		marker_seen[static_cast<int>(m.kind)] = true;
	}

	if (opt.window) {
		const cv::Mat plot = img(plot_rect).clone();
		margins.copyTo(img);
		plot.copyTo(img(plot_rect));
	}

	// plot frame
	cv::rectangle(img, {left, top}, {left + plot_w, top + plot_h}, cv::Scalar(120, 120, 120),
		      1);

	// title
	const std::string title = opt.title.value_or(sc.name + "  -  " + to_string(r.outcome));
	cv_.text(title, {left, 30}, 0.8, ink, 2);
	std::string sub_title =
	    "final deviation " +
	    (r.final_deviation_m ? fmt("%.1f mm", *r.final_deviation_m * 1000.0)
				 : std::string("-")) +
	    "   max " +
	    (r.max_deviation_m ? fmt("%.0f mm", *r.max_deviation_m * 1000.0) : std::string("-")) +
	    "   turns " + std::to_string(r.turns) + "   advances " + std::to_string(r.advances) +
	    "   sim " + fmt("%.1f s", r.sim_time_s) + "   seed " + std::to_string(r.seed) +
	    "   camera " + sc.camera;
	if (r.collision) {
		sub_title += "   COLLISION";
	}
	if (opt.subtitle) {
		sub_title = *opt.subtitle;
	}
	cv_.text(sub_title, {left, 54}, 0.5, cv::Scalar(80, 80, 80));

	// legend below the plot: trail phases, then markers
	int lx = left, ly = top + plot_h + 66;
	auto legend_item = [&](const std::string &label, auto &&swatch) {
		int base = 0;
		const auto sz = cv::getTextSize(label, font, 0.45, 1, &base);
		if (lx + 34 + sz.width > width - right) {
			lx = left;
			ly += 24;
		}
		swatch(cv::Point(lx + 12, ly - 5));
		cv_.text(label, {lx + 28, ly}, 0.45, ink);
		lx += 28 + sz.width + 22;
	};
	for (int p = 0; p < 5; ++p) {
		if (phase_seen[p]) {
			const auto ph = static_cast<drive_phase>(p);
			legend_item(phase_label(ph), [&](cv::Point c) {
				cv::line(img, {c.x - 11, c.y}, {c.x + 11, c.y}, phase_colour(ph), 3,
					 cv::LINE_AA);
			});
		}
	}
	for (int k = 0; k < 6; ++k) {
		if (marker_seen[k]) {
			const auto mk = static_cast<marker_kind>(k);
			legend_item(marker_label(mk),
				    [&](cv::Point c) { draw_marker(img, mk, c); });
		}
	}
	if (!sc.obstacles.empty()) {
		legend_item("obstacle (colour: material)", [&](cv::Point c) {
			cv::rectangle(img, {c.x - 9, c.y - 6}, {c.x + 9, c.y + 6},
				      material_colour(sc.obstacles[0].material), cv::FILLED);
			cv::rectangle(img, {c.x - 9, c.y - 6}, {c.x + 9, c.y + 6}, ink, 1);
		});
	}
	if (!opt.remembered.empty()) {
		legend_item("remembered by the firmware", [&](cv::Point c) {
			cv::rectangle(img, {c.x - 9, c.y - 6}, {c.x + 9, c.y + 6},
				      cv::Scalar(150, 60, 150), 2);
		});
	}
	return img;
}

void write_trajectory_png(const scenario &sc, const run_result &r, const std::string &path)
{
	const cv::Mat img = draw_top_view(sc, r);

	bool ok = false;
	try {
		ok = write_image_file(path, img);
	} catch (const cv::Exception &) {
		ok = false;
	}
	if (!ok) {
		throw usage_error(path + ": cannot write the picture");
	}
}

} // namespace oa::sil
