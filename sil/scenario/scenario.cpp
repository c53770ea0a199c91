// Scenario files: JSON text -> schema check (schema.json) -> struct scenario, with the checks a
// schema cannot express (motion times increasing, convex polygons, start inside the aisle).
#include "scenario/scenario.hpp"
#include "scenario/schema_validator.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace oa::sil {

extern const char *const scenario_schema_text; // schema_text.cpp, generated from schema.json

namespace {

using ojson = nlohmann::ordered_json;
constexpr double pi = 3.14159265358979323846;

[[noreturn]] void fail(const std::string &source, const std::string &msg)
{
	throw scenario_error(source + ": " + msg);
}

// The schema default of a property, so that the struct and the schema cannot drift apart
// unnoticed (a unit test compares them too).
template <typename T> T value_or(const ojson &obj, const char *key, T fallback)
{
	if (auto it = obj.find(key); it != obj.end()) {
		return it->get<T>();
	}
	return fallback;
}

point2 to_point(const ojson &v)
{
	return {v[0].get<double>(), v[1].get<double>()};
}

std::vector<point2> to_points(const ojson &v)
{
	std::vector<point2> pts;
	for (const auto &p : v) {
		pts.push_back(to_point(p));
	}
	return pts;
}

double signed_area(const std::vector<point2> &p)
{
	double a = 0.0;
	for (std::size_t i = 0; i < p.size(); ++i) {
		const auto &u = p[i];
		const auto &w = p[(i + 1) % p.size()];
		a += u[0] * w[1] - w[0] * u[1];
	}
	return 0.5 * a;
}

// Convex and simple: every turn the same way and one full turn in all.
bool is_convex(const std::vector<point2> &p)
{
	const std::size_t n = p.size();
	int sign = 0;
	double turning = 0.0;
	for (std::size_t i = 0; i < n; ++i) {
		const auto &a = p[i];
		const auto &b = p[(i + 1) % n];
		const auto &c = p[(i + 2) % n];
		const double e1x = b[0] - a[0], e1y = b[1] - a[1];
		const double e2x = c[0] - b[0], e2y = c[1] - b[1];
		const double cross = e1x * e2y - e1y * e2x;
		const double dot = e1x * e2x + e1y * e2y;
		if (std::abs(cross) < 1e-12) {
			return false; // repeated or collinear vertices
		}
		const int s = cross > 0 ? 1 : -1;
		if (sign != 0 && s != sign) {
			return false;
		}
		sign = s;
		turning += std::atan2(cross, dot);
	}
	return std::abs(std::abs(turning) - 2.0 * pi) < 1e-6;
}

std::vector<waypoint> to_motion(const ojson &o, const std::string &source, const std::string &path)
{
	std::vector<waypoint> m;
	if (auto it = o.find("motion"); it != o.end()) {
		for (std::size_t i = 0; i < it->size(); ++i) {
			const auto &w = (*it)[i];
			waypoint p{w["t_s"].get<double>(), w["x_m"].get<double>(),
				   w["y_m"].get<double>()};
			if (!m.empty() && !(p.t_s > m.back().t_s)) {
				std::ostringstream s;
				s << json_path_key(json_path_index(json_path_key(path, "motion"), i), "t_s")
				  << ": must be greater than the previous waypoint's " << m.back().t_s
				  << ", got " << p.t_s;
				fail(source, s.str());
			}
			m.push_back(p);
		}
	}
	return m;
}

shape_kind to_shape(const std::string &s)
{
	if (s == "cylinder") {
		return shape_kind::cylinder;
	}
	if (s == "polygon") {
		return shape_kind::polygon;
	}
	return shape_kind::box;
}

override_map to_overrides(const ojson &o)
{
	override_map m;
	for (const auto &kv : o.items()) {
		m.emplace_back(kv.key(), kv.value().get<double>());
	}
	return m;
}

std::vector<point2> rect(double cx, double cy, double length, double width, double yaw_deg)
{
	const double c = std::cos(yaw_deg * pi / 180.0);
	const double s = std::sin(yaw_deg * pi / 180.0);
	const double hl = 0.5 * length, hw = 0.5 * width;
	const double corners[4][2] = {{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}};
	std::vector<point2> p;
	for (const auto &k : corners) {
		p.push_back({cx + c * k[0] - s * k[1], cy + s * k[0] + c * k[1]});
	}
	return p;
}

std::vector<point2> ccw(std::vector<point2> p)
{
	if (signed_area(p) < 0.0) {
		std::reverse(p.begin(), p.end());
	}
	return p;
}

std::string format_number(double v)
{
	std::ostringstream s;
	s << v;
	return s.str();
}

} // namespace

const nlohmann::ordered_json &scenario_schema()
{
	static const ojson schema = ojson::parse(scenario_schema_text);
	return schema;
}

const char *to_string(shape_kind s)
{
	switch (s) {
	case shape_kind::box:
		return "box";
	case shape_kind::cylinder:
		return "cylinder";
	case shape_kind::polygon:
		return "polygon";
	}
	return "unknown";
}

scenario parse_scenario(const nlohmann::ordered_json &doc, const std::string &source_name)
{
	const auto &schema = scenario_schema();
	if (auto err = schema_validate(schema, schema, doc)) {
		fail(source_name, *err);
	}
	scenario sc;
	sc.source = source_name;
	sc.name = doc["name"].get<std::string>();
	sc.seed = value_or<std::uint64_t>(doc, "seed", sc.seed);
	sc.duration_s = value_or(doc, "duration_s", sc.duration_s);
	if (auto it = doc.find("vehicle"); it != doc.end()) {
		sc.vehicle_x_m = value_or(*it, "x_m", sc.vehicle_x_m);
		sc.vehicle_y_m = value_or(*it, "y_m", sc.vehicle_y_m);
		sc.vehicle_heading_deg = value_or(*it, "heading_deg", sc.vehicle_heading_deg);
	}
	if (auto it = doc.find("host"); it != doc.end()) {
		sc.host_speed_m_s = value_or(*it, "speed_m_s", sc.host_speed_m_s);
	}
	sc.camera = value_or<std::string>(doc, "camera", sc.camera);
	if (auto it = doc.find("aisle"); it != doc.end()) {
		sc.aisle_left_m = value_or(*it, "left_m", sc.aisle_left_m);
		sc.aisle_right_m = value_or(*it, "right_m", sc.aisle_right_m);
	}
	if (sc.vehicle_y_m > sc.aisle_left_m || sc.vehicle_y_m < sc.aisle_right_m) {
		fail(source_name, "vehicle.y_m: must lie inside the aisle [" +
					  format_number(sc.aisle_right_m) + ", " +
					  format_number(sc.aisle_left_m) + "], got " +
					  format_number(sc.vehicle_y_m));
	}
	if (auto it = doc.find("obstacles"); it != doc.end()) {
		for (std::size_t i = 0; i < it->size(); ++i) {
			const auto &o = (*it)[i];
			const auto path = json_path_index("obstacles", i);
			obstacle ob;
			ob.shape = to_shape(o["shape"].get<std::string>());
			ob.x_m = value_or(o, "x_m", 0.0);
			ob.y_m = value_or(o, "y_m", 0.0);
			ob.length_m = value_or(o, "length_m", 0.0);
			ob.width_m = value_or(o, "width_m", 0.0);
			ob.radius_m = value_or(o, "radius_m", 0.0);
			ob.height_m = o["height_m"].get<double>();
			ob.yaw_deg = value_or(o, "yaw_deg", ob.yaw_deg);
			ob.material = value_or<std::string>(o, "material", ob.material);
			ob.texture = value_or<std::string>(o, "texture", ob.texture);
			if (ob.shape == shape_kind::polygon) {
				ob.points_m = to_points(o["points_m"]);
				if (!is_convex(ob.points_m)) {
					fail(source_name, path + ".points_m: must be a convex polygon "
								 "without repeated or collinear vertices");
				}
			}
			ob.motion = to_motion(o, source_name, path);
			sc.obstacles.push_back(std::move(ob));
		}
	}
	if (auto it = doc.find("walls"); it != doc.end()) {
		for (std::size_t i = 0; i < it->size(); ++i) {
			const auto &w = (*it)[i];
			wall wl;
			wl.from_m = to_point(w["from_m"]);
			wl.to_m = to_point(w["to_m"]);
			wl.height_m = value_or(w, "height_m", wl.height_m);
			wl.thickness_m = value_or(w, "thickness_m", wl.thickness_m);
			wl.material = value_or<std::string>(w, "material", wl.material);
			wl.texture = value_or<std::string>(w, "texture", wl.texture);
			if (std::hypot(wl.to_m[0] - wl.from_m[0], wl.to_m[1] - wl.from_m[1]) < 1e-3) {
				fail(source_name, json_path_index("walls", i) +
							  ": from_m and to_m must be at least 1 mm apart");
			}
			sc.walls.push_back(wl);
		}
	}
	if (auto it = doc.find("floor_markings"); it != doc.end()) {
		for (std::size_t i = 0; i < it->size(); ++i) {
			const auto &f = (*it)[i];
			marking m;
			m.shape = to_shape(f["shape"].get<std::string>());
			m.x_m = value_or(f, "x_m", 0.0);
			m.y_m = value_or(f, "y_m", 0.0);
			m.length_m = value_or(f, "length_m", 0.0);
			m.width_m = value_or(f, "width_m", 0.0);
			m.yaw_deg = value_or(f, "yaw_deg", m.yaw_deg);
			m.albedo = value_or(f, "albedo", m.albedo);
			m.specular = value_or(f, "specular", m.specular);
			if (m.shape == shape_kind::polygon) {
				m.points_m = to_points(f["points_m"]);
				if (std::abs(signed_area(m.points_m)) < 1e-9) {
					fail(source_name, json_path_index("floor_markings", i) +
								  ".points_m: polygon has zero area");
				}
			}
			sc.floor_markings.push_back(std::move(m));
		}
	}
	if (auto it = doc.find("faults"); it != doc.end() && !it->empty()) {
		const auto kind = (*it)[0]["kind"].get<std::string>();
		fail(source_name, "faults[0].kind: fault kind '" + kind +
					  "' is not supported yet (fault injection arrives with a later "
					  "issue; remove the faults entry)");
	}
	if (auto it = doc.find("overrides"); it != doc.end()) {
		if (auto f = it->find("fw"); f != it->end()) {
			sc.overrides_fw = to_overrides(*f);
		}
		if (auto v = it->find("vehicle"); v != it->end()) {
			sc.overrides_vehicle = to_overrides(*v);
		}
		if (auto v = it->find("optics"); v != it->end()) {
			sc.overrides_optics = to_overrides(*v);
		}
		if (auto v = it->find("render"); v != it->end()) {
			sc.overrides_render = to_overrides(*v);
		}
	}
	if (auto it = doc.find("world"); it != doc.end()) {
		sc.world_noise = value_or<std::string>(*it, "noise", sc.world_noise);
		if (auto v = it->find("noise_overrides"); v != it->end()) {
			sc.world_noise_overrides = to_overrides(*v);
		}
	}
	if (auto it = doc.find("expect"); it != doc.end()) {
		const auto &e = *it;
		auto &x = sc.expect;
		if (e.contains("outcome")) {
			x.outcome = e["outcome"].get<std::string>();
		}
		if (e.contains("collision")) {
			x.collision = e["collision"].get<bool>();
		}
		if (e.contains("host_reacquired")) {
			x.host_reacquired = e["host_reacquired"].get<bool>();
		}
		if (e.contains("detected")) {
			x.detected = e["detected"].get<bool>();
		}
		if (e.contains("max_final_deviation_m")) {
			x.max_final_deviation_m = e["max_final_deviation_m"].get<double>();
		}
		if (e.contains("max_abs_deviation_m")) {
			x.max_abs_deviation_m = e["max_abs_deviation_m"].get<double>();
		}
		if (e.contains("avoid_side")) {
			x.avoid_side = e["avoid_side"].get<std::string>();
		}
		if (e.contains("max_false_detections")) {
			x.max_false_detections = e["max_false_detections"].get<int>();
		}
		if (e.contains("max_rejoin_time_s")) {
			x.max_rejoin_time_s = e["max_rejoin_time_s"].get<double>();
		}
	}
	return sc;
}

scenario parse_scenario(const nlohmann::json &doc, const std::string &source_name)
{
	return parse_scenario(ojson::parse(doc.dump()), source_name);
}

scenario parse_scenario_text(const std::string &text, const std::string &source_name)
{
	// A stack of open containers, to name a duplicate key by its path.
	struct level {
		bool array = false;
		std::size_t count = 0; // elements seen (arrays)
		std::string key;       // current key (objects)
		std::vector<std::string> keys;
	};
	std::vector<level> stack;
	auto path = [&stack]() {
		std::string p;
		for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
			p = stack[i].array ? json_path_index(p, stack[i].count - 1)
					   : json_path_key(p, stack[i].key);
		}
		return p;
	};
	auto element = [&stack]() {
		if (!stack.empty() && stack.back().array) {
			++stack.back().count;
		}
	};
	std::string duplicate;
	ojson doc;
	try {
		doc = ojson::parse(
			text, [&](int, ojson::parse_event_t ev, ojson &parsed) {
				switch (ev) {
				case ojson::parse_event_t::object_start:
				case ojson::parse_event_t::array_start:
					element();
					stack.emplace_back();
					stack.back().array = ev == ojson::parse_event_t::array_start;
					break;
				case ojson::parse_event_t::object_end:
				case ojson::parse_event_t::array_end:
					stack.pop_back();
					break;
				case ojson::parse_event_t::key: {
					auto &top = stack.back();
					const auto k = parsed.get<std::string>();
					if (duplicate.empty() &&
					    std::find(top.keys.begin(), top.keys.end(), k) != top.keys.end()) {
						const auto p = path();
						duplicate = "duplicate key '" + k + "' at " +
							    (p.empty() ? std::string("top level") : p);
					}
					top.keys.push_back(k);
					top.key = k;
					break;
				}
				case ojson::parse_event_t::value:
					element();
					break;
				}
				return true;
			});
	} catch (const nlohmann::json::parse_error &e) {
		std::string what = e.what();
		if (auto pos = what.find("] "); pos != std::string::npos) {
			what = what.substr(pos + 2);
		}
		fail(source_name, "malformed JSON: " + what);
	}
	if (!duplicate.empty()) {
		fail(source_name, duplicate);
	}
	return parse_scenario(doc, source_name);
}

scenario load_scenario(const std::string &path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) {
		throw scenario_error(path + ": cannot open the scenario file");
	}
	std::ostringstream text;
	text << in.rdbuf();
	if (in.bad()) {
		throw scenario_error(path + ": cannot read the scenario file");
	}
	return parse_scenario_text(text.str(), path);
}

point2 obstacle_offset_at(const obstacle &o, double t_s)
{
	if (o.motion.empty()) {
		return {0.0, 0.0};
	}
	const point2 ref = o.shape == shape_kind::polygon && !o.points_m.empty()
				   ? o.points_m[0]
				   : point2{o.x_m, o.y_m};
	// The declared position is where the obstacle stands at t = 0 (and until the first
	// waypoint when that is at t = 0 itself); from there it moves linearly in time through
	// the waypoints and stays at the last.
	double t0 = 0.0;
	point2 p0 = ref;
	for (const auto &w : o.motion) {
		const point2 p1{w.x_m, w.y_m};
		if (t_s < w.t_s) {
			const double span = w.t_s - t0;
			const double f = span > 0.0 ? std::clamp((t_s - t0) / span, 0.0, 1.0) : 1.0;
			return {p0[0] + f * (p1[0] - p0[0]) - ref[0], p0[1] + f * (p1[1] - p0[1]) - ref[1]};
		}
		t0 = w.t_s;
		p0 = p1;
	}
	return {p0[0] - ref[0], p0[1] - ref[1]};
}

std::vector<point2> obstacle_footprint(const obstacle &o, double t_s, int cylinder_sides)
{
	const point2 d = obstacle_offset_at(o, t_s);
	std::vector<point2> p;
	switch (o.shape) {
	case shape_kind::box:
		p = rect(o.x_m + d[0], o.y_m + d[1], o.length_m, o.width_m, o.yaw_deg);
		break;
	case shape_kind::cylinder: {
		const int n = std::max(cylinder_sides, 3);
		for (int i = 0; i < n; ++i) {
			const double a = 2.0 * pi * i / n;
			p.push_back({o.x_m + d[0] + o.radius_m * std::cos(a),
				     o.y_m + d[1] + o.radius_m * std::sin(a)});
		}
		break;
	}
	case shape_kind::polygon:
		for (const auto &q : o.points_m) {
			p.push_back({q[0] + d[0], q[1] + d[1]});
		}
		p = ccw(std::move(p));
		break;
	}
	return p;
}

std::vector<point2> wall_footprint(const wall &w)
{
	const double dx = w.to_m[0] - w.from_m[0];
	const double dy = w.to_m[1] - w.from_m[1];
	const double len = std::hypot(dx, dy);
	const double yaw = std::atan2(dy, dx) * 180.0 / pi;
	return rect(0.5 * (w.from_m[0] + w.to_m[0]), 0.5 * (w.from_m[1] + w.to_m[1]), len,
		    w.thickness_m, yaw);
}

std::vector<point2> marking_footprint(const marking &m)
{
	if (m.shape == shape_kind::polygon) {
		return ccw(m.points_m);
	}
	return rect(m.x_m, m.y_m, m.length_m, m.width_m, m.yaw_deg);
}

} // namespace oa::sil
