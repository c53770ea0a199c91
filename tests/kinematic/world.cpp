#include "world.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace oa::kinematic
{

namespace
{

point to_world(const pose &p, double fx, double fy)
{
	double c = std::cos(p.heading), s = std::sin(p.heading);
	return {p.x + fx * c - fy * s, p.y + fx * s + fy * c};
}

bool segments_cross(point a, point b, point c, point d)
{
	auto orient = [](point p, point q, point r) {
		return (q.x - p.x) * (r.y - p.y) - (q.y - p.y) * (r.x - p.x);
	};
	double d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c),
	       d4 = orient(a, b, d);
	return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0));
}

} // namespace

polygon body_at(const geometry &g, const pose &p)
{
	double hl = g.length_m / 2, hw = g.width_m / 2;
	return {to_world(p, hl, hw), to_world(p, -hl, hw), to_world(p, -hl, -hw),
		to_world(p, hl, -hw)};
}

// Order as the model's xp[4..7]: 4 near left, 5 near right, 6 far right, 7 far left.
polygon pattern_at(const geometry &g, const pose &p)
{
	double hw = g.width_m / 2;
	return {to_world(p, g.pattern_near_m, hw), to_world(p, g.pattern_near_m, -hw),
		to_world(p, g.pattern_far_m, -hw), to_world(p, g.pattern_far_m, hw)};
}

bool inside(const polygon &poly, point q)
{
	bool in = false;
	for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
		const point &a = poly[i], &b = poly[j];
		if (((a.y > q.y) != (b.y > q.y)) &&
		    (q.x < (b.x - a.x) * (q.y - a.y) / (b.y - a.y) + a.x)) {
			in = !in;
		}
	}
	return in;
}

bool polygons_overlap(const polygon &a, const polygon &b)
{
	for (size_t i = 0; i < a.size(); i++) {
		for (size_t j = 0; j < b.size(); j++) {
			if (segments_cross(a[i], a[(i + 1) % a.size()], b[j],
					   b[(j + 1) % b.size()])) {
				return true;
			}
		}
	}
	return inside(a, b[0]) || inside(b, a[0]);
}

polygon box(double x, double y, double length, double width)
{
	double hl = length / 2, hw = width / 2;
	return {{x - hl, y - hw}, {x + hl, y - hw}, {x + hl, y + hw}, {x - hl, y + hw}};
}

world::world(geometry g, std::vector<polygon> obs) : obstacles(std::move(obs)), geo(g)
{
	trail.push_back(vehicle);
}

bool world::sees(point q) const
{
	if (q.y >= geo.road_left_m || q.y <= geo.road_right_m) {
		return true;
	}
	for (const auto &o : obstacles) {
		if (inside(o, q)) {
			return true;
		}
	}
	return false;
}

struct oa_avoid_scan world::scan() const
{
	const int n = 30;
	polygon pat = pattern_at(geo, vehicle);
	struct oa_avoid_scan s = {false, false, false, false, 255, 0};
	auto sample = [&](point a, point b, int i) {
		return point{a.x + (b.x - a.x) * i / n, a.y + (b.y - a.y) * i / n};
	};
	for (int i = 0; i <= n; i++) { // front edge, from its right end (6) to its left end (7)
		if (sees(sample(pat[2], pat[3], i))) {
			s.detected = true;
			if (i < 10) {
				s.right = true;
			} else if (i <= 20) {
				s.centre = true;
			} else {
				s.left = true;
			}
		}
	}
	for (int i = 0; i <= n; i++) { // left edge 4 -> 7, right edge 5 -> 6
		if (sees(sample(pat[0], pat[3], i))) {
			s.detected = s.left = true;
		}
		if (sees(sample(pat[1], pat[2], i))) {
			s.detected = s.right = true;
		}
	}
	// The firmware's centre flag means "mid view only" (the vision unit's meaning); the
	// model's obstfromcentre is raised whenever the middle third is touched.
	s.centre = s.centre && !s.left && !s.right;
	return s;
}

void world::move(enum oa_avoid_cmd cmd)
{
	switch (cmd) {
	case OA_AVOID_CMD_TURN_LEFT:
		vehicle.heading += geo.turn_rad;
		break;
	case OA_AVOID_CMD_TURN_RIGHT:
		vehicle.heading -= geo.turn_rad;
		break;
	case OA_AVOID_CMD_ADVANCE:
		vehicle.x += geo.advance_m * std::cos(vehicle.heading);
		vehicle.y += geo.advance_m * std::sin(vehicle.heading);
		break;
	default:
		return;
	}
	trail.push_back(vehicle);
	if (after_move) {
		after_move(*this, cmd != OA_AVOID_CMD_ADVANCE);
	}
}

outcome world::run(const struct oa_avoid_cfg &cfg, double end_x_m, int max_moves)
{
	outcome res;
	struct oa_avoid sm;
	int moves = 0;

	if (oa_avoid_init(&sm, &cfg) != 0) {
		res.end = OA_AVOID_CMD_FAILED;
		res.fail = OA_AVOID_FAIL_INTERNAL;
		return res;
	}
	auto check_collision = [&]() {
		polygon b = body_at(geo, vehicle);
		for (const auto &o : obstacles) {
			if (polygons_overlap(b, o)) {
				res.collided = true;
			}
		}
	};
	while (vehicle.x < end_x_m) {
		if (++moves > max_moves) {
			res.timed_out = true;
			return res;
		}
		struct oa_avoid_scan s = scan();
		if (!s.detected) { // the host drives on along its heading
			move(OA_AVOID_CMD_ADVANCE);
			check_collision();
			continue;
		}
		detections.push_back(vehicle);
		const double y_start = vehicle.y;
		res.avoidances++;
		oa_avoid_start(&sm);
		struct oa_avoid_in in = {s, false};
		struct oa_avoid_out out = {OA_AVOID_CMD_STOP, OA_AVOID_FAIL_NONE};
		for (;;) {
			if (oa_avoid_step(&sm, &in, &out) != 0 || ++moves > max_moves) {
				res.timed_out = true;
				return res;
			}
			if (out.cmd == OA_AVOID_CMD_DONE || out.cmd == OA_AVOID_CMD_FAILED) {
				break;
			}
			if (verbose) {
				std::printf(
				    "phase %-8s cmd %d scan %d%d%d%d head %3d dev %6d des %4d "
				    "err %4d n %u\n",
				    oa_avoid_phase_name(sm.phase), out.cmd, in.scan.detected,
				    in.scan.left, in.scan.centre, in.scan.right,
				    sm.nav.heading_steps, sm.nav.deviation_u, sm.destheta_deg,
				    sm.errtheta_deg, sm.howmanysofar);
			}
			move(out.cmd);
			check_collision();
			in.scan = scan();
			in.move_done = true;
		}
		res.turns += static_cast<int>(sm.turns);
		res.advances += static_cast<int>(sm.advances);
		res.end = out.cmd;
		res.fail = out.fail;
		res.final_nav = sm.nav;
		res.final_pose = vehicle;
		res.displacement_m.push_back(vehicle.y - y_start);
		res.advances_each.push_back(static_cast<int>(sm.advances));
		if (out.cmd == OA_AVOID_CMD_FAILED) {
			return res;
		}
	}
	res.final_pose = vehicle;
	return res;
}

void world::write_svg(const std::string &path, const std::string &title) const
{
	double x0 = -1.0, x1 = 1.0, y0 = geo.road_right_m - 0.3, y1 = geo.road_left_m + 0.3;
	for (const auto &p : trail) {
		x1 = std::max(x1, p.x + 1.5);
		x0 = std::min(x0, p.x - 1.5);
	}
	const double scale = 100.0; // px per metre
	auto X = [&](double x) { return (x - x0) * scale; };
	auto Y = [&](double y) { return (y1 - y) * scale; };
	std::ostringstream o;
	o << "<svg xmlns='http://www.w3.org/2000/svg' width='" << X(x1) << "' height='" << Y(y0)
	  << "'>\n<rect width='100%' height='100%' fill='white'/>\n";
	o << "<rect x='0' y='0' width='" << X(x1) << "' height='" << Y(geo.road_left_m)
	  << "' fill='#7c7'/>\n<rect x='0' y='" << Y(geo.road_right_m) << "' width='" << X(x1)
	  << "' height='" << (Y(y0) - Y(geo.road_right_m)) << "' fill='#7c7'/>\n";
	o << "<line x1='0' y1='" << Y(0) << "' x2='" << X(x1) << "' y2='" << Y(0)
	  << "' stroke='#888' stroke-dasharray='6,4'/>\n";
	auto poly = [&](const polygon &pg, const char *style) {
		o << "<polygon points='";
		for (const auto &p : pg) {
			o << X(p.x) << "," << Y(p.y) << " ";
		}
		o << "' style='" << style << "'/>\n";
	};
	for (const auto &ob : obstacles) {
		poly(ob, "fill:#2a2;stroke:#060");
	}
	for (size_t i = 0; i < trail.size(); i += 12) {
		poly(body_at(geo, trail[i]), "fill:none;stroke:#cc0;stroke-width:0.6");
	}
	for (const auto &d : detections) {
		poly(pattern_at(geo, d), "fill:none;stroke:#e33;stroke-width:1");
	}
	o << "<polyline fill='none' stroke='#00c' stroke-width='1.5' points='";
	for (const auto &p : trail) {
		o << X(p.x) << "," << Y(p.y) << " ";
	}
	o << "'/>\n";
	if (!trail.empty()) {
		poly(body_at(geo, trail.back()), "fill:none;stroke:#000;stroke-width:1.5");
		poly(pattern_at(geo, trail.back()), "fill:none;stroke:#e33;stroke-width:1.5");
	}
	o << "<text x='8' y='16' font-family='monospace' font-size='13'>" << title << "</text>\n";
	o << "</svg>\n";
	std::ofstream(path) << o.str();
}

} // namespace oa::kinematic
