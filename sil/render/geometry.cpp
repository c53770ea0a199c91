#include "render/geometry.hpp"
#include "common/units.hpp"

#include <algorithm>
#include <limits>

namespace oa::sil::render_geom
{

namespace
{

constexpr double deg = units::pi / 180.0;

// Signed area (positive for counter-clockwise).
double signed_area(const std::vector<std::array<double, 2>> &poly)
{
	double a = 0.0;
	const std::size_t n = poly.size();
	for (std::size_t i = 0; i < n; ++i) {
		const auto &p = poly[i];
		const auto &q = poly[(i + 1) % n];
		a += p[0] * q[1] - q[0] * p[1];
	}
	return 0.5 * a;
}

// True if the ray's plan view can meet the box within (t_min, t_max) (slab test).
bool hits_box(const prepared_solid &ps, const ray &r, double t_min, double t_max)
{
	double lo = t_min, hi = t_max;
	const double o[2] = {r.origin.x, r.origin.y};
	const double d[2] = {r.dir.x, r.dir.y};
	const double mn[2] = {ps.xmin, ps.ymin};
	const double mx[2] = {ps.xmax, ps.ymax};
	for (int k = 0; k < 2; ++k) {
		if (std::fabs(d[k]) < 1e-15) {
			if (o[k] < mn[k] || o[k] > mx[k]) {
				return false;
			}
			continue;
		}
		double a = (mn[k] - o[k]) / d[k];
		double b = (mx[k] - o[k]) / d[k];
		if (a > b) {
			std::swap(a, b);
		}
		lo = std::max(lo, a);
		hi = std::min(hi, b);
		if (lo > hi) {
			return false;
		}
	}
	return true;
}

// Intersects the ray with the vertical faces and the top of one prism; updates best.
void cast_solid(const solid &so, const prepared_solid &pr, int index, const ray &r, double t_min,
		hit &best)
{
	const auto &fp = so.footprint_m;
	const std::size_t n = fp.size();
	if (n < 3 || so.height_m <= 0.0 || !hits_box(pr, r, t_min, best.t_m)) {
		return;
	}
	const double orient = pr.orient;
	double perimeter = 0.0;
	for (std::size_t i = 0; i < n; ++i) {
		const auto &a = fp[i];
		const auto &b = fp[(i + 1) % n];
		const double ex = b[0] - a[0];
		const double ey = b[1] - a[1];
		const double len = pr.edge_len_m[i];
		// Solve o + t d = a + s e in the plane: [d.x -e.x; d.y -e.y] [t s]' = a - o.
		const double det = -r.dir.x * ey + r.dir.y * ex;
		if (std::fabs(det) > 1e-12 && len > 0.0) {
			const double wx = a[0] - r.origin.x;
			const double wy = a[1] - r.origin.y;
			const double t = (-wx * ey + wy * ex) / det;
			const double s = (r.dir.x * wy - r.dir.y * wx) / det;
			if (t > t_min && t < best.t_m && s >= 0.0 && s <= 1.0) {
				const double z = r.origin.z + t * r.dir.z;
				if (z >= 0.0 && z <= so.height_m) {
					vec3 nrm{orient * ey / len, -orient * ex / len, 0.0};
					if (dot(nrm, r.dir) > 0.0) {
						nrm = -1.0 * nrm;
					}
					best.kind = hit_kind::side;
					best.t_m = t;
					best.p = r.origin + t * r.dir;
					best.n = nrm;
					best.index = index;
					best.face_s_m = perimeter + s * len;
				}
			}
		}
		perimeter += len;
	}
	if (std::fabs(r.dir.z) > 1e-12) {
		const double t = (so.height_m - r.origin.z) / r.dir.z;
		if (t > t_min && t < best.t_m) {
			const vec3 p = r.origin + t * r.dir;
			if (inside_polygon(fp, p.x, p.y)) {
				best.kind = hit_kind::top;
				best.t_m = t;
				best.p = p;
				best.n = {0.0, 0.0, r.dir.z < 0.0 ? 1.0 : -1.0};
				best.index = index;
				best.face_s_m = 0.0;
			}
		}
	}
}

} // namespace

unit_geometry::unit_geometry(const optics &o) : o_(o)
{
	fx_ = 0.5 * frame_width_px / std::tan(0.5 * o.camera_hfov_deg * deg);
	fy_ = 0.5 * frame_height_px / std::tan(0.5 * o.camera_vfov_deg * deg);
	// The projector's focal lengths are per unit of mask width/height; projector_pixel scales.
	fxp_ = 0.5 / std::tan(0.5 * o.projector_hfov_deg * deg);
	fyp_ = 0.5 / std::tan(0.5 * o.projector_vfov_deg * deg);
	const double cp = o.camera_pitch_deg * deg;
	c_fwd_ = {std::cos(cp), 0.0, std::sin(cp)};
	c_right_ = {0.0, -1.0, 0.0};
	c_down_ = {std::sin(cp), 0.0, -std::cos(cp)};
	const double pp = o.projector_pitch_deg * deg;
	p_fwd_ = {std::cos(pp), 0.0, std::sin(pp)};
	p_right_ = {0.0, -1.0, 0.0};
	p_down_ = {std::sin(pp), 0.0, -std::cos(pp)};
	set_pose(pose2d{});
}

void unit_geometry::set_pose(const pose2d &pose)
{
	cos_h_ = std::cos(pose.heading_rad);
	sin_h_ = std::sin(pose.heading_rad);
	const double x = pose.x_m + cos_h_ * o_.mount_x_m;
	const double y = pose.y_m + sin_h_ * o_.mount_x_m;
	cam_ = {x, y, o_.camera_z_m};
	proj_ = {x, y, o_.projector_z_m};
}

vec3 unit_geometry::to_world(vec3 v) const
{
	return {cos_h_ * v.x - sin_h_ * v.y, sin_h_ * v.x + cos_h_ * v.y, v.z};
}

vec3 unit_geometry::to_vehicle(vec3 w) const
{
	return {cos_h_ * w.x + sin_h_ * w.y, -sin_h_ * w.x + cos_h_ * w.y, w.z};
}

ray unit_geometry::camera_ray(double u, double v) const
{
	const double rx = (u - 0.5 * frame_width_px) / fx_;
	const double ry = (v - 0.5 * frame_height_px) / fy_;
	const vec3 d = c_fwd_ + rx * c_right_ + ry * c_down_;
	return {cam_, unit(to_world(d))};
}

std::optional<std::array<double, 2>> unit_geometry::projector_pixel(vec3 p, int width, int height,
								    bool clip) const
{
	const vec3 d = to_vehicle(p - proj_);
	const double a = dot(d, p_fwd_);
	if (a <= 1e-9) {
		return std::nullopt;
	}
	const double u = (dot(d, p_right_) / a * fxp_ + 0.5) * width;
	const double v = (dot(d, p_down_) / a * fyp_ + 0.5) * height;
	if (clip && (u < 0.0 || u >= width || v < 0.0 || v >= height)) {
		return std::nullopt;
	}
	return std::array<double, 2>{u, v};
}

bool inside_polygon(const std::vector<std::array<double, 2>> &poly, double x, double y)
{
	bool in = false;
	const std::size_t n = poly.size();
	for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
		const auto &a = poly[i];
		const auto &b = poly[j];
		if ((a[1] > y) != (b[1] > y)) {
			const double xc = a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
			if (x < xc) {
				in = !in;
			}
		}
	}
	return in;
}

prepared_scene prepare(const scene &s)
{
	prepared_scene ps;
	ps.s = &s;
	for (const auto &so : s.solids) {
		prepared_solid pr;
		const auto &fp = so.footprint_m;
		pr.orient = signed_area(fp) >= 0.0 ? 1.0 : -1.0;
		pr.xmin = pr.ymin = 1e300;
		pr.xmax = pr.ymax = -1e300;
		for (std::size_t i = 0; i < fp.size(); ++i) {
			const auto &a = fp[i];
			const auto &b = fp[(i + 1) % fp.size()];
			pr.edge_len_m.push_back(std::hypot(b[0] - a[0], b[1] - a[1]));
			pr.xmin = std::min(pr.xmin, a[0]);
			pr.xmax = std::max(pr.xmax, a[0]);
			pr.ymin = std::min(pr.ymin, a[1]);
			pr.ymax = std::max(pr.ymax, a[1]);
		}
		ps.solids.push_back(std::move(pr));
	}
	return ps;
}

hit cast(const scene &s, const ray &r, double t_min, double t_max, bool include_floor)
{
	return cast(prepare(s), r, t_min, t_max, include_floor);
}

bool occluded(const scene &s, vec3 a, vec3 b)
{
	return occluded(prepare(s), a, b);
}

hit cast(const prepared_scene &ps, const ray &r, double t_min, double t_max, bool include_floor)
{
	const scene &s = *ps.s;
	hit best;
	best.t_m = t_max;
	for (std::size_t i = 0; i < s.solids.size(); ++i) {
		cast_solid(s.solids[i], ps.solids[i], static_cast<int>(i), r, t_min, best);
	}
	if (include_floor && r.dir.z < -1e-12) {
		const double t = -r.origin.z / r.dir.z;
		if (t > t_min && t < best.t_m) {
			best.kind = hit_kind::floor;
			best.t_m = t;
			best.p = r.origin + t * r.dir;
			best.p.z = 0.0;
			best.n = {0.0, 0.0, 1.0};
			best.index = -1;
			// The last marking listed wins where they overlap.
			for (std::size_t m = s.markings.size(); m-- > 0;) {
				if (inside_polygon(s.markings[m].footprint_m, best.p.x, best.p.y)) {
					best.index = static_cast<int>(m);
					break;
				}
			}
		}
	}
	if (best.kind == hit_kind::none) {
		best.t_m = std::numeric_limits<double>::infinity();
	}
	return best;
}

bool occluded(const prepared_scene &s, vec3 a, vec3 b)
{
	const vec3 d = b - a;
	const double len = norm(d);
	if (len <= 0.0) {
		return false;
	}
	const ray r{a, (1.0 / len) * d};
	// Stop short of b so that the surface b lies on does not shadow itself.
	const hit h = cast(s, r, 1e-6, len - 1e-6, false);
	return h.kind != hit_kind::none;
}

} // namespace oa::sil::render_geom
