// Scenario files: JSON text -> schema check (schema.json) -> struct scenario, with the checks a
// schema cannot express (motion times increasing, convex polygons, start inside the aisle).
#include "scenario/scenario.hpp"
#include "common/units.hpp"
#include "scenario/schema_validator.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <fstream>
#include <sstream>
#include <unordered_set>

namespace oa::sil
{

extern const char *const scenario_schema_text; // schema_text.cpp, generated from schema.json

namespace
{

using ojson = nlohmann::ordered_json;
using units::pi;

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
				s << json_path_key(
					 json_path_index(json_path_key(path, "motion"), i), "t_s")
				  << ": must be greater than the previous waypoint's "
				  << m.back().t_s << ", got " << p.t_s;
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

// Separating-axis test of two convex polygons: true when their interiors overlap by more than
// a micrometre (touching is not overlapping).
bool convex_overlap(const std::vector<point2> &a, const std::vector<point2> &b)
{
	for (const auto *poly : {&a, &b}) {
		const auto &p = *poly;
		for (std::size_t i = 0; i < p.size(); ++i) {
			const auto &u = p[i];
			const auto &w = p[(i + 1) % p.size()];
			const double nx = w[1] - u[1], ny = u[0] - w[0];
			const double len = std::hypot(nx, ny);
			if (len < 1e-12) {
				continue;
			}
			double amin = INFINITY, amax = -INFINITY, bmin = INFINITY, bmax = -INFINITY;
			for (const auto &q : a) {
				const double d = (q[0] * nx + q[1] * ny) / len;
				amin = std::min(amin, d);
				amax = std::max(amax, d);
			}
			for (const auto &q : b) {
				const double d = (q[0] * nx + q[1] * ny) / len;
				bmin = std::min(bmin, d);
				bmax = std::max(bmax, d);
			}
			if (amax <= bmin + 1e-6 || bmax <= amin + 1e-6) {
				return false;
			}
		}
	}
	return true;
}

// A circle against a convex counter-clockwise polygon: true when they overlap by more than a
// micrometre.
bool circle_overlap(double cx, double cy, double r, const std::vector<point2> &p)
{
	bool inside = true;
	double dmin = INFINITY;
	for (std::size_t i = 0; i < p.size(); ++i) {
		const auto &u = p[i];
		const auto &w = p[(i + 1) % p.size()];
		const double ex = w[0] - u[0], ey = w[1] - u[1];
		const double l2 = ex * ex + ey * ey;
		const double t =
		    l2 > 0.0 ? std::clamp(((cx - u[0]) * ex + (cy - u[1]) * ey) / l2, 0.0, 1.0)
			     : 0.0;
		dmin = std::min(dmin, std::hypot(cx - u[0] - t * ex, cy - u[1] - t * ey));
		inside = inside && ex * (cy - u[1]) - ey * (cx - u[0]) >= 0.0;
	}
	return inside || dmin < r - 1e-6;
}

double override_or(const override_map &m, const char *name, double fallback)
{
	double v = fallback;
	for (const auto &kv : m) {
		if (kv.first == name) {
			v = kv.second;
		}
	}
	return v;
}

// The vehicle's start: its body (length x width at the start heading) inside the aisle and
// clear of every obstacle (at t = 0) and wall. Throws scenario_error naming what it overlaps.
void check_start_clear(const scenario &sc)
{
	const double length =
	    override_or(sc.overrides_vehicle, "length_m", default_vehicle_length_m);
	const double width = override_or(sc.overrides_vehicle, "width_m", default_vehicle_width_m);
	const auto body =
	    rect(sc.vehicle_x_m, sc.vehicle_y_m, length, width, sc.vehicle_heading_deg);
	const std::string pose = "the vehicle's start (" + format_number(length) + " x " +
				 format_number(width) + " m at x " + format_number(sc.vehicle_x_m) +
				 ", y " + format_number(sc.vehicle_y_m) + ", heading " +
				 format_number(sc.vehicle_heading_deg) + " deg)";
	for (const auto &c : body) {
		if (c[1] > sc.aisle_left_m + 1e-9 || c[1] < sc.aisle_right_m - 1e-9) {
			fail(sc.source, "vehicle: " + pose + " reaches y " + format_number(c[1]) +
					    " m, outside the aisle [" +
					    format_number(sc.aisle_right_m) + ", " +
					    format_number(sc.aisle_left_m) + "]");
		}
	}
	for (std::size_t i = 0; i < sc.obstacles.size(); ++i) {
		const auto &o = sc.obstacles[i];
		const point2 d = obstacle_offset_at(o, 0.0);
		const bool hit = o.shape == shape_kind::cylinder
				     ? circle_overlap(o.x_m + d[0], o.y_m + d[1], o.radius_m, body)
				     : convex_overlap(body, obstacle_footprint(o, 0.0));
		if (hit) {
			fail(sc.source, json_path_index("obstacles", i) + ": " + pose +
					    " overlaps this obstacle");
		}
	}
	for (std::size_t i = 0; i < sc.walls.size(); ++i) {
		if (convex_overlap(body, wall_footprint(sc.walls[i]))) {
			fail(sc.source,
			     json_path_index("walls", i) + ": " + pose + " overlaps this wall");
		}
	}
}

// A faults[] entry (already checked against its kind's schema branch, which holds the
// parameters' defaults).
fault to_fault(const ojson &f)
{
	fault x;
	x.kind = f["kind"].get<std::string>();
	const auto &props = scenario_schema()["$defs"]["fault_" + x.kind]["properties"];
	const auto param = [&](const char *key) -> const ojson * {
		if (auto it = f.find(key); it != f.end()) {
			return &*it;
		}
		if (auto it = props.find(key); it != props.end() && it->contains("default")) {
			return &(*it)["default"];
		}
		return nullptr;
	};
	x.t_s = f["t_s"].get<double>();
	x.duration_s = value_or(f, "duration_s", x.duration_s);
	x.after_phase = value_or<std::string>(f, "after_phase", x.after_phase);
	x.wheel = value_or<std::string>(f, "wheel", x.wheel);
	if (const ojson *v = param("factor")) {
		x.factor = v->get<int>();
	}
	if (const ojson *v = param("gain")) {
		x.gain = v->get<double>();
	}
	if (const ojson *v = param("level")) {
		x.level = v->get<int>();
	}
	if (const ojson *v = param("counts")) {
		x.counts = v->get<std::int32_t>();
	}
	if (const ojson *v = param("amplitude_counts")) {
		x.amplitude_counts = v->get<int>();
	}
	if (const ojson *v = param("xor_mask")) {
		x.xor_mask = v->get<int>();
	}
	if (const ojson *v = param("rate_bytes_s")) {
		x.rate_bytes_s = v->get<double>();
	}
	if (const ojson *v = param("bytes")) {
		x.bytes = v->get<int>();
	}
	if (const ojson *v = param("corrupt_nv")) {
		x.corrupt_nv = v->get<bool>();
	}
	return x;
}

} // namespace

const nlohmann::ordered_json &scenario_schema()
{
	static const ojson schema = ojson::parse(scenario_schema_text);
	return schema;
}

const std::vector<std::string> &fault_kinds()
{
	static const std::vector<std::string> kinds = [] {
		std::vector<std::string> k;
		for (const auto &b : scenario_schema()["properties"]["faults"]["items"]["oneOf"]) {
			const std::string ref = b["$ref"].get<std::string>();
			k.push_back(ref.substr(ref.find("fault_") + 6));
		}
		return k;
	}();
	return kinds;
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
	sc.optics = value_or<std::string>(doc, "optics", sc.optics);
	sc.timing = value_or<std::string>(doc, "timing", sc.timing);
	sc.timing_explicit = doc.contains("timing");
	sc.timing_scan_cycles = value_or(doc, "timing_scan_cycles", sc.timing_scan_cycles);
	sc.timing_clock_hz = value_or(doc, "timing_clock_hz", sc.timing_clock_hz);
	sc.timing_baud = value_or(doc, "timing_baud", sc.timing_baud);
	sc.timing_report_bytes = value_or(doc, "timing_report_bytes", sc.timing_report_bytes);
	sc.timing_triplescan = value_or(doc, "timing_triplescan", sc.timing_triplescan);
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
					fail(source_name,
					     path + ".points_m: must be a convex polygon "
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
			if (std::hypot(wl.to_m[0] - wl.from_m[0], wl.to_m[1] - wl.from_m[1]) <
			    1e-3) {
				fail(source_name,
				     json_path_index("walls", i) +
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
	if (auto it = doc.find("faults"); it != doc.end()) {
		for (std::size_t i = 0; i < it->size(); ++i) {
			fault f = to_fault((*it)[i]);
			// Kinds that act at one instant take duration_s 0; the others last.
			static const char *const instant[] = {"encoder_jump", "hctl_reset",
							      "serial_burst", "power_reset",
							      "brown_out"};
			const bool is_instant = std::find(std::begin(instant), std::end(instant),
							  f.kind) != std::end(instant);
			if (!is_instant && !(f.duration_s > 0.0)) {
				fail(source_name,
				     json_path_key(json_path_index("faults", i), "duration_s") +
					 ": must be > 0 for a " + f.kind + " fault, got " +
					 format_number(f.duration_s));
			}
			sc.faults.push_back(std::move(f));
		}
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
	check_start_clear(sc);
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
		if (e.contains("known_failure")) {
			x.known_failure = e["known_failure"].get<std::string>();
		}
	}
	return sc;
}

scenario parse_scenario(const nlohmann::json &doc, const std::string &source_name)
{
	return parse_scenario(ojson::parse(doc.dump()), source_name);
}

namespace
{

// Builds the document from nlohmann's SAX events, in one pass and linear time (the callback
// parser of nlohmann json 3.11 rescans the parent container at the end of every object: a
// file with n obstacles took O(n^2)). It keeps the JSON path of the value being parsed, so that
// a duplicate key, a number too large for a double ("1e999") or a syntax error is named by its
// path, and it refuses nesting deeper than max_scenario_depth.
class scenario_sax final : public nlohmann::json_sax<ojson>
{
      public:
	explicit scenario_sax(ojson &root) : root_(root)
	{
	}

	bool null() override
	{
		return put(nullptr);
	}
	bool boolean(bool v) override
	{
		return put(v);
	}
	bool number_integer(number_integer_t v) override
	{
		return put(v);
	}
	bool number_unsigned(number_unsigned_t v) override
	{
		return put(v);
	}
	bool number_float(number_float_t v, const string_t &) override
	{
		return put(v);
	}
	bool string(string_t &v) override
	{
		return put(std::move(v));
	}
	bool binary(binary_t &) override
	{
		return put(nullptr); /* not produced by JSON text */
	}
	bool start_object(std::size_t) override
	{
		return open(ojson::object());
	}
	bool start_array(std::size_t) override
	{
		return open(ojson::array());
	}
	bool end_object() override
	{
		return close();
	}
	bool end_array() override
	{
		return close();
	}
	bool key(string_t &k) override
	{
		auto &top = stack_.back();
		if (!top.keys.insert(k).second) {
			if (duplicate.empty()) {
				const auto p = container_path();
				duplicate = "duplicate key '" + printable(k) + "' at " +
					    (p.empty() ? std::string("top level") : p);
			}
		} else {
			/* the key is new (checked above): append without ordered_map's linear
			 * search */
			auto &members = static_cast<ojson::object_t::Container &>(
			    top.value->get_ref<ojson::object_t &>());
			members.emplace_back(k, nullptr);
			top.slot = &members.back().second;
		}
		top.key = k;
		return true;
	}
	bool parse_error(std::size_t, const std::string &token,
			 const nlohmann::detail::exception &ex) override
	{
		if (ex.id == 406) { /* out_of_range.406: number overflow */
			const auto p = value_path();
			error = (p.empty() ? std::string("top level") : p) +
				": number too large for a double, got '" + token + "'";
		} else {
			std::string what = ex.what();
			if (auto pos = what.find("] "); pos != std::string::npos) {
				what = what.substr(pos + 2);
			}
			error = "malformed JSON: " + what;
		}
		return false;
	}

	std::string duplicate; // the first duplicate key, with its path
	std::string error;     // a syntax error or a number overflow

      private:
	struct level {
		ojson *value = nullptr;
		std::size_t count = 0; // arrays: elements so far
		std::string key;       // objects: the current key
		std::unordered_set<std::string> keys;
		ojson *slot = nullptr; // objects: where the current key's value goes
	};

	// Where the next value goes: the root, the array's end or the current key's slot.
	ojson *slot()
	{
		if (stack_.empty()) {
			return &root_;
		}
		auto &top = stack_.back();
		if (top.value->is_array()) {
			++top.count;
			top.value->push_back(nullptr);
			return &top.value->back();
		}
		if (top.slot == nullptr) {
			/* a duplicate key: the document is rejected; keep a throw-away value */
			spare_.emplace_back();
			return &spare_.back();
		}
		ojson *s = top.slot;
		top.slot = nullptr;
		return s;
	}
	template <typename T> bool put(T &&v)
	{
		*slot() = std::forward<T>(v);
		return true;
	}
	bool open(ojson empty)
	{
		if (stack_.size() >= max_scenario_depth) {
			const auto p = value_path();
			error = (p.empty() ? std::string("top level") : p) +
				": nested deeper than " + std::to_string(max_scenario_depth) +
				" levels";
			return false;
		}
		ojson *s = slot();
		*s = std::move(empty);
		stack_.push_back(level{});
		stack_.back().value = s;
		return true;
	}
	bool close()
	{
		stack_.pop_back();
		return true;
	}
	// The path of the innermost open container.
	std::string container_path() const
	{
		std::string p;
		for (std::size_t i = 0; i + 1 < stack_.size(); ++i) {
			p = stack_[i].value->is_array() ? json_path_index(p, stack_[i].count - 1)
							: json_path_key(p, stack_[i].key);
		}
		return p;
	}
	// The path of the value being parsed (the next element of an array, the current key's).
	std::string value_path() const
	{
		if (stack_.empty()) {
			return "";
		}
		const auto &top = stack_.back();
		return top.value->is_array() ? json_path_index(container_path(), top.count)
					     : json_path_key(container_path(), top.key);
	}

	ojson &root_;
	std::vector<level> stack_;
	std::deque<ojson> spare_;
};

} // namespace

scenario parse_scenario_text(const std::string &text, const std::string &source_name)
{
	if (text.size() > max_scenario_bytes) {
		fail(source_name, "larger than " + std::to_string(max_scenario_bytes) +
				      " bytes, the limit of a scenario");
	}
	ojson doc;
	scenario_sax sax(doc);
	if (!ojson::sax_parse(text, &sax)) {
		fail(source_name, sax.error.empty() ? std::string("malformed JSON") : sax.error);
	}
	if (!sax.duplicate.empty()) {
		fail(source_name, sax.duplicate);
	}
	return parse_scenario(doc, source_name);
}

scenario load_scenario(const std::string &path)
{
	std::ifstream in(path, std::ios::binary);
	if (!in) {
		throw scenario_error(path + ": cannot open the scenario file");
	}
	// At most one byte more than the limit: /dev/zero or a huge file fails at once.
	std::string text(max_scenario_bytes + 1, '\0');
	in.read(&text[0], static_cast<std::streamsize>(text.size()));
	if (in.bad()) {
		throw scenario_error(path + ": cannot read the scenario file");
	}
	text.resize(static_cast<std::size_t>(in.gcount()));
	if (text.size() > max_scenario_bytes) {
		throw scenario_error(path + ": larger than " + std::to_string(max_scenario_bytes) +
				     " bytes, the limit of a scenario file");
	}
	return parse_scenario_text(text, path);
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
			return {p0[0] + f * (p1[0] - p0[0]) - ref[0],
				p0[1] + f * (p1[1] - p0[1]) - ref[1]};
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

point2 obstacle_position_at(const obstacle &o, double t_s)
{
	const point2 d = obstacle_offset_at(o, t_s);
	const point2 ref = o.shape == shape_kind::polygon && !o.points_m.empty()
			       ? o.points_m[0]
			       : point2{o.x_m, o.y_m};
	return {ref[0] + d[0], ref[1] + d[1]};
}

} // namespace oa::sil
