// Generated scenario families (sil/scenario/generate.hpp). The ranges drawn from are listed in
// sil/README.md, "Generated scenario families"; keep the two in step.
#include "scenario/generate.hpp"

#include "world/noise.hpp"
#include "world/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace oa::sil
{

namespace
{

using ojson = nlohmann::ordered_json;

const std::vector<std::string> materials = {"matt_black", "cardboard", "wood",	  "steel",
					    "copper",	  "plastic",   "painted", "gloss_white"};

// Values in the files are rounded to 0.1 mm (or 0.01 degree / 1 mm/s): readable, and exactly
// what is run.
double r4(double v)
{
	return std::round(v * 1e4) / 1e4;
}

class drawer
{
      public:
	explicit drawer(std::uint64_t seed) : rng_(seed)
	{
	}
	double u(double lo, double hi)
	{
		return lo + (hi - lo) * rng_.uniform();
	}
	int pick(int n)
	{
		return static_cast<int>(rng_.uniform() * n);
	}
	double sign()
	{
		return rng_.uniform() < 0.5 ? -1.0 : 1.0;
	}
	std::uint64_t seed32()
	{
		return rng_.next() >> 32;
	}
	const std::string &material()
	{
		return materials[static_cast<size_t>(pick(8))];
	}

      private:
	noise_rng rng_;
};

ojson box(double x, double y, double length, double width, double height, double yaw,
	  const std::string &material)
{
	ojson o;
	o["shape"] = "box";
	o["x_m"] = r4(x);
	o["y_m"] = r4(y);
	o["length_m"] = r4(length);
	o["width_m"] = r4(width);
	o["height_m"] = r4(height);
	o["yaw_deg"] = std::round(yaw * 100.0) / 100.0;
	o["material"] = material;
	return o;
}

ojson cylinder(double x, double y, double radius, double height, const std::string &material)
{
	ojson o;
	o["shape"] = "cylinder";
	o["x_m"] = r4(x);
	o["y_m"] = r4(y);
	o["radius_m"] = r4(radius);
	o["height_m"] = r4(height);
	o["material"] = material;
	return o;
}

// A box or (three times in ten) a cylinder of the "ordinary obstacle" ranges at (x, y).
ojson ordinary(drawer &d, double x, double y)
{
	if (d.u(0.0, 1.0) < 0.3) {
		return cylinder(x, y, d.u(0.05, 0.3), d.u(0.3, 1.0), d.material());
	}
	return box(x, y, d.u(0.1, 0.5), d.u(0.1, 0.6), d.u(0.3, 1.0), d.u(-20.0, 20.0),
		   d.material());
}

ojson wall_json(double x0, double y0, double x1, double y1)
{
	ojson w;
	w["from_m"] = {r4(x0), r4(y0)};
	w["to_m"] = {r4(x1), r4(y1)};
	w["height_m"] = 2.0;
	w["thickness_m"] = 0.1;
	return w;
}

// One candidate document of the family (expect filled in by the caller).
ojson draw_family(const std::string &family, drawer &d, const vehicle_params &vp)
{
	ojson doc;
	doc["duration_s"] = 240;
	doc["host"] = {{"speed_m_s", r4(d.u(0.08, 0.15))}};
	double left = d.u(1.2, 1.8), right = -d.u(1.2, 1.8);
	ojson obstacles = ojson::array();
	ojson walls = ojson::array();
	const double half_w = 0.5 * vp.width_m;
	const double v = doc["host"]["speed_m_s"].get<double>();
	if (family == "single_clear") {
		obstacles.push_back(ordinary(d, d.u(2.0, 3.5), d.u(-0.2, 0.2)));
	} else if (family == "wall_one_side") {
		// thesis 9.4: the vehicle 0.4 m from a wall along the aisle
		const double s = d.sign();
		const double face = half_w + 0.4;
		walls.push_back(wall_json(0.5, s * (face + 0.05), 8.0, s * (face + 0.05)));
		if (s > 0) {
			left = face;
		} else {
			right = -face;
		}
		obstacles.push_back(ordinary(d, d.u(2.0, 3.5), d.u(-0.1, 0.1)));
	} else if (family == "staggered") {
		// thesis 9.3.9: two obstacles offset to opposite sides, one behind the other
		const double s = d.sign();
		const double x1 = d.u(2.0, 3.0);
		obstacles.push_back(ordinary(d, x1, s * d.u(0.05, 0.25)));
		obstacles.push_back(ordinary(d, x1 + d.u(1.2, 2.5), -s * d.u(0.05, 0.25)));
	} else if (family == "narrow_gap") {
		// a gap narrower than the vehicle, no way round: boxes from the gap to the aisle
		// edges
		left = d.u(0.8, 1.5);
		right = -d.u(0.8, 1.5);
		const double gap = d.u(0.15, vp.width_m - 0.05);
		const double c = d.u(-0.1, 0.1);
		const double x = d.u(2.0, 3.5), len = d.u(0.2, 0.5), h = d.u(0.3, 1.0);
		const double l_in = c + 0.5 * gap, l_out = left + 0.05;
		const double r_in = c - 0.5 * gap, r_out = right - 0.05;
		obstacles.push_back(
		    box(x, 0.5 * (l_in + l_out), len, l_out - l_in, h, 0.0, d.material()));
		obstacles.push_back(
		    box(x, 0.5 * (r_in + r_out), len, r_in - r_out, h, 0.0, d.material()));
	} else if (family == "blocked") {
		// the aisle blocked edge to edge: a wall, or a row of boxes that touch
		const double x = d.u(2.0, 3.5);
		if (d.u(0.0, 1.0) < 0.5) {
			walls.push_back(wall_json(x, right - 0.1, x, left + 0.1));
		} else {
			const int k = 2 + d.pick(3);
			const double span = (left + 0.05) - (right - 0.05);
			const double w = span / k;
			const double len = d.u(0.2, 0.5), h = d.u(0.3, 1.0);
			for (int i = 0; i < k; ++i) {
				obstacles.push_back(box(x, right - 0.05 + w * (i + 0.5), len,
							w + 0.01, h, 0.0, d.material()));
			}
		}
	} else if (family == "moving_into") {
		// thesis 9.3.6: partly in the path, so the unit sees it and starts to turn; about a
		// second after it is seen (it lights the code at ~1.4 m ahead of the front) it
		// slides further into the path, slowly, while the vehicle turns in front of it
		const double s = d.sign();
		const double x = d.u(2.5, 3.5);
		ojson o =
		    box(x, 0.0, d.u(0.1, 0.4), d.u(0.2, 0.4), d.u(0.3, 1.0), 0.0, d.material());
		const double half_len = 0.5 * o["length_m"].get<double>();
		const double half_wid = 0.5 * o["width_m"].get<double>();
		// inner edge 0.05..0.15 m inside the vehicle's swept band
		const double y0 = s * (half_w + half_wid - d.u(0.05, 0.15));
		const double y1 = s * d.u(0.0, 0.15);
		o["y_m"] = r4(y0);
		const double seen_s = std::max(0.0, (x - half_len - 1.4 - 0.5 * vp.length_m) / v);
		const double t0 = seen_s + d.u(0.5, 2.0);
		const double speed = d.u(0.02, 0.05);
		o["motion"] = ojson::array({{{"t_s", r4(t0)}, {"x_m", r4(x)}, {"y_m", r4(y0)}},
					    {{"t_s", r4(t0 + std::fabs(y1 - y0) / speed)},
					     {"x_m", r4(x)},
					     {"y_m", r4(y1)}}});
		obstacles.push_back(o);
	} else if (family == "moving_away") {
		// thesis 9.3.8: in the path, it moves out of it to the aisle's side
		const double s = d.sign();
		const double x = d.u(2.5, 3.5);
		const double y0 = d.u(-0.15, 0.15);
		const double edge = s > 0 ? left : -right;
		const double y1 = s * (edge - 0.35);
		const double t0 = d.u(0.0, std::max(0.5, (x - 1.5) / v));
		const double speed = d.u(0.05, 0.15);
		ojson o =
		    box(x, y0, d.u(0.1, 0.4), d.u(0.1, 0.4), d.u(0.3, 1.0), 0.0, d.material());
		o["motion"] = ojson::array({{{"t_s", r4(t0)}, {"x_m", r4(x)}, {"y_m", r4(y0)}},
					    {{"t_s", r4(t0 + std::fabs(y1 - y0) / speed)},
					     {"x_m", r4(x)},
					     {"y_m", r4(y1)}}});
		obstacles.push_back(o);
	} else if (family == "thin") {
		// down to the thesis minimum of 50 x 20 mm (across x along the path)
		const double x = d.u(2.0, 3.5), y = d.u(-0.2, 0.2), h = d.u(0.3, 1.2);
		if (d.u(0.0, 1.0) < 0.3) {
			obstacles.push_back(cylinder(x, y, d.u(0.025, 0.04), h, d.material()));
		} else {
			obstacles.push_back(box(x, y, d.u(0.02, 0.04), d.u(0.05, 0.1), h,
						d.u(-10.0, 10.0), d.material()));
		}
	}
	doc["aisle"] = {{"left_m", r4(left)}, {"right_m", r4(right)}};
	doc["obstacles"] = obstacles;
	if (!walls.empty()) {
		doc["walls"] = walls;
	}
	return doc;
}

struct interval {
	double lo, hi;
};

} // namespace

const std::vector<std::string> &generator_families()
{
	static const std::vector<std::string> f = {"single_clear", "wall_one_side", "staggered",
						   "narrow_gap",   "blocked",	    "moving_into",
						   "moving_away",  "thin"};
	return f;
}

geometry_verdict judge_geometry(const scenario &sc, double vehicle_width_m, double margin_m)
{
	// footprints: obstacles after their motion (the last waypoint's time), walls
	std::vector<std::vector<point2>> solids;
	for (const auto &o : sc.obstacles) {
		const double t = o.motion.empty() ? 0.0 : o.motion.back().t_s;
		solids.push_back(obstacle_footprint(o, t));
	}
	for (const auto &w : sc.walls) {
		solids.push_back(wall_footprint(w));
	}
	const double x_front = sc.vehicle_x_m; // what lies behind the start does not count
	struct box_xy {
		interval x, y;
	};
	std::vector<box_xy> ahead;
	for (const auto &fp : solids) {
		box_xy b{{1e9, -1e9}, {1e9, -1e9}};
		for (const auto &p : fp) {
			b.x.lo = std::min(b.x.lo, p[0]);
			b.x.hi = std::max(b.x.hi, p[0]);
			b.y.lo = std::min(b.y.lo, p[1]);
			b.y.hi = std::max(b.y.hi, p[1]);
		}
		if (b.x.hi > x_front && b.y.hi > sc.aisle_right_m && b.y.lo < sc.aisle_left_m) {
			ahead.push_back(b);
		}
	}
	geometry_verdict v;
	if (ahead.empty()) {
		return v;
	}
	std::sort(ahead.begin(), ahead.end(),
		  [](const box_xy &a, const box_xy &b) { return a.x.lo < b.x.lo; });
	// clusters: closer than one vehicle length (1 m) along x
	constexpr double vehicle_length_m = 1.0;
	std::vector<std::vector<interval>> clusters;
	double reach = -1e18;
	for (const auto &b : ahead) {
		if (clusters.empty() || b.x.lo > reach + vehicle_length_m) {
			clusters.emplace_back();
		}
		clusters.back().push_back(b.y);
		reach = std::max(reach, b.x.hi);
	}
	v.clusters = static_cast<int>(clusters.size());
	double narrowest = std::numeric_limits<double>::infinity();
	for (auto &c : clusters) {
		std::sort(c.begin(), c.end(),
			  [](const interval &a, const interval &b) { return a.lo < b.lo; });
		double widest = 0.0, edge = sc.aisle_right_m;
		for (const auto &iv : c) {
			widest = std::max(widest, iv.lo - edge);
			edge = std::max(edge, iv.hi);
		}
		widest = std::max(widest, sc.aisle_left_m - edge);
		narrowest = std::min(narrowest, widest);
	}
	v.narrowest_widest_gap_m = narrowest;
	if (narrowest >= vehicle_width_m + 2.0 * margin_m) {
		v.verdict = geometry_verdict::kind::pass;
	} else if (narrowest < vehicle_width_m) {
		v.verdict = geometry_verdict::kind::blocked;
	} else {
		v.verdict = geometry_verdict::kind::ambiguous;
	}
	return v;
}

std::vector<std::pair<std::string, nlohmann::ordered_json>>
generate_family(const generate_options &opt)
{
	const auto &fams = generator_families();
	if (std::find(fams.begin(), fams.end(), opt.family) == fams.end()) {
		std::string list;
		for (const auto &f : fams) {
			list += (list.empty() ? "" : ", ") + f;
		}
		throw usage_error("FAMILY: unknown family '" + opt.family + "' (one of " + list +
				  ")");
	}
	if (opt.n < 1 || opt.n > 100000) {
		throw usage_error("--n: must be in 1..100000, got " + std::to_string(opt.n));
	}
	if (opt.camera != "geometric" && opt.camera != "rendered") {
		throw usage_error("--camera: must be geometric or rendered, got '" + opt.camera +
				  "'");
	}
	if (opt.noise != "none" && opt.noise != "realistic") {
		throw usage_error("--noise: must be none or realistic, got '" + opt.noise + "'");
	}
	const vehicle_params vp;
	std::vector<std::pair<std::string, ojson>> out;
	for (int i = 0; i < opt.n; ++i) {
		char id[96];
		std::snprintf(id, sizeof id, "%s_%04d", opt.family.c_str(), i);
		drawer d(noise_stream_seed(opt.seed, opt.family + "/" + std::to_string(i)));
		for (int attempt = 0;; ++attempt) {
			if (attempt == 1000) {
				throw std::logic_error(std::string(id) + ": no unambiguous draw");
			}
			ojson body = draw_family(opt.family, d, vp);
			ojson doc;
			doc["name"] = id;
			doc["description"] = "generated: oa-sil generate " + opt.family +
					     " (file " + std::to_string(i) + " of seed " +
					     std::to_string(opt.seed) + ")";
			doc["seed"] = d.seed32();
			doc["camera"] = opt.camera;
			doc["world"] = {{"noise", opt.noise}};
			for (auto it = body.begin(); it != body.end(); ++it) {
				doc[it.key()] = it.value();
			}
			const scenario sc = parse_scenario(doc, id);
			// judged with the noise's obstacle jitter as extra margin (3 sigma each
			// side)
			const double jitter = opt.noise == "realistic" ? 0.03 : 0.0;
			const geometry_verdict g =
			    judge_geometry(sc, vp.width_m, generator_margin_m + jitter);
			// the family's intent: no way round for narrow_gap and blocked, a way round
			// for the others; a draw the rule cannot decide is drawn again
			const bool want_blocked =
			    opt.family == "narrow_gap" || opt.family == "blocked";
			const bool ok =
			    want_blocked ? g.verdict == geometry_verdict::kind::blocked &&
					       g.narrowest_widest_gap_m < vp.width_m - 2.0 * jitter
					 : g.verdict == geometry_verdict::kind::pass;
			if (!ok) {
				continue;
			}
			ojson expect;
			if (opt.family == "moving_away") {
				expect["collision"] = false;
			} else if (g.verdict == geometry_verdict::kind::pass) {
				expect["outcome"] = "rejoined";
				expect["collision"] = false;
				expect["host_reacquired"] = true;
			} else {
				expect["outcome"] = "halted_cannot_pass";
				expect["collision"] = false;
			}
			doc["expect"] = expect;
			out.emplace_back(id, doc);
			break;
		}
	}
	return out;
}

} // namespace oa::sil
