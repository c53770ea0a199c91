#include "camera/geometric.hpp"
#include "common/units.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace oa::sil
{

// The parts of a column's ray that depend only on the column (not on the pose): the azimuth,
// its sine and cosine, and the code's level where the column sees a lit obstacle.
struct geometric_columns {
	std::array<double, frame_width_px> az_rad{}, cos_az{}, sin_az{};
	std::array<std::uint8_t, frame_width_px> code_level{};
};

namespace
{

using column_table = geometric_columns;

using units::pi;
constexpr double deg = pi / 180.0;
constexpr double far_m = 50.0; // nothing beyond is seen

// Per-frame tables: row slopes, the projector's field as slopes, the solids worth testing.
struct view {
	const optics *o = nullptr;
	double ox = 0.0, oy = 0.0; // camera position, world
	double heading = 0.0;
	double cos_pitch = 0.0, sin_pitch = 0.0;   // projector pitch (negative: down)
	double tan_half_v = 0.0, tan_half_h = 0.0; // projector half fields
	double max_range_m = far_m;		   // nothing beyond is seen by the rows in use
	std::vector<size_t> near;		   // solids within max_range_m of the camera
};

double row_slope(const optics &o, int row)
{
	return std::tan((o.camera_pitch_deg + (127.5 - row) * o.camera_vfov_deg / frame_height_px) *
			deg);
}

view make_view(const scene &s, const pose2d &pose, const optics &o, int rows_from, int rows_to)
{
	view v;
	v.o = &o;
	v.heading = pose.heading_rad;
	v.ox = pose.x_m + std::cos(pose.heading_rad) * o.mount_x_m;
	v.oy = pose.y_m + std::sin(pose.heading_rad) * o.mount_x_m;
	v.cos_pitch = std::cos(o.projector_pitch_deg * deg);
	v.sin_pitch = std::sin(o.projector_pitch_deg * deg);
	v.tan_half_v = std::tan(0.5 * o.projector_vfov_deg * deg);
	v.tan_half_h = std::tan(0.5 * o.projector_hfov_deg * deg);
	// the highest row in use decides how far the view reaches (if it looks down at all)
	const double top_slope = row_slope(o, rows_from);
	(void)rows_to;
	if (top_slope < 0.0) {
		v.max_range_m = std::min(far_m, -o.camera_z_m / top_slope);
	}
	for (size_t k = 0; k < s.solids.size(); ++k) {
		const auto &p = s.solids[k].footprint_m;
		double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
		for (const auto &q : p) {
			minx = std::min(minx, q[0]);
			maxx = std::max(maxx, q[0]);
			miny = std::min(miny, q[1]);
			maxy = std::max(maxy, q[1]);
		}
		const double dx = std::max({minx - v.ox, 0.0, v.ox - maxx});
		const double dy = std::max({miny - v.oy, 0.0, v.oy - maxy});
		if (!p.empty() && std::hypot(dx, dy) <= v.max_range_m) {
			v.near.push_back(k);
		}
	}
	return v;
}

// A horizontal ray from the camera for one column, and where it is inside each near solid.
struct column_ray {
	double dx = 0.0, dy = 0.0; // unit direction, world
	double az_rad = 0.0;	   // azimuth in the vehicle frame
	double cos_az = 1.0, sin_az = 0.0;
	// per near solid (same order as view::near): sorted (entry, exit) ranges along the ray
	std::vector<std::vector<std::pair<double, double>>> inside;
};

double column_azimuth_rad(const optics &o, int col)
{
	return (127.5 - col) * o.camera_hfov_deg / frame_width_px * deg;
}

double code_phase_of(const optics &o, double az_rad)
{
	const double az_deg = az_rad / deg;
	const double u_px = az_deg * frame_width_px / o.camera_hfov_deg; // + to the left
	const double p = o.code_period_px;
	// phase grows with the column (to the right); 0 at the frame's left edge
	return std::fmod(std::fmod(-u_px + 128.0, p) + p, p);
}

std::uint8_t level_of(const optics &o, const geometric_levels &lv, double phase_px)
{
	const double q = phase_px * 16.0 / o.code_period_px; // in a 16 px period
	const bool bar = (q >= 0.0 && q < 3.0) || (q >= 6.0 && q < 9.0);
	return bar ? lv.bright : lv.dark;
}

column_table make_column_table(const optics &o, const geometric_levels &lv)
{
	column_table t;
	for (int c = 0; c < frame_width_px; ++c) {
		const auto k = static_cast<size_t>(c);
		t.az_rad[k] = column_azimuth_rad(o, c);
		t.cos_az[k] = std::cos(t.az_rad[k]);
		t.sin_az[k] = std::sin(t.az_rad[k]);
		t.code_level[k] = level_of(o, lv, code_phase_of(o, t.az_rad[k]));
	}
	return t;
}

// Returns whether the column's ray enters any near solid (else every row of it sees the floor
// or nothing).
bool make_column(const scene &s, const view &v, const column_table &tab, int col, column_ray &r,
		 std::vector<double> &ts)
{
	const auto k = static_cast<size_t>(col);
	r.az_rad = tab.az_rad[k];
	r.cos_az = tab.cos_az[k];
	r.sin_az = tab.sin_az[k];
	r.dx = std::cos(v.heading + r.az_rad);
	r.dy = std::sin(v.heading + r.az_rad);
	r.inside.resize(v.near.size());
	bool any = false;
	for (size_t j = 0; j < v.near.size(); ++j) {
		const auto &p = s.solids[v.near[j]].footprint_m;
		auto &in = r.inside[j];
		in.clear();
		ts.clear();
		const size_t n = p.size();
		for (size_t i = 0; i < n; ++i) {
			const auto &a = p[i];
			const auto &b = p[(i + 1) % n];
			const double ex = b[0] - a[0];
			const double ey = b[1] - a[1];
			const double den = r.dx * ey - r.dy * ex;
			if (std::fabs(den) < 1e-15) {
				continue; // parallel
			}
			const double wx = a[0] - v.ox;
			const double wy = a[1] - v.oy;
			const double t = (wx * ey - wy * ex) / den;	// along the ray
			const double u = (wx * r.dy - wy * r.dx) / den; // along the edge
			if (t > 0.0 && t < far_m && u >= 0.0 && u < 1.0) {
				ts.push_back(t);
			}
		}
		std::sort(ts.begin(), ts.end());
		// an odd count means the camera stands inside (or grazes a vertex): start at 0
		size_t i = 0;
		if (ts.size() % 2 == 1) {
			in.push_back({0.0, ts[0]});
			i = 1;
		}
		for (; i + 1 < ts.size(); i += 2) {
			in.push_back({ts[i], ts[i + 1]});
		}
		any |= !in.empty();
	}
	return any;
}

// The first thing the ray of `slope` in column `r` meets: kind, solid and range (h.range_m).
pixel_hit first_hit(const scene &s, const view &v, const column_ray &r, double slope)
{
	const optics &o = *v.o;
	pixel_hit h;
	const double z0 = o.camera_z_m;
	double best = std::numeric_limits<double>::infinity();
	if (slope < 0.0) {
		best = -z0 / slope;
		h.kind = pixel_hit::floor;
	}
	for (size_t j = 0; j < v.near.size(); ++j) {
		const double hgt = s.solids[v.near[j]].height_m;
		for (const auto &iv : r.inside[j]) {
			if (iv.first >= best) {
				break;
			}
			const double z_in = z0 + slope * iv.first;
			if (z_in >= 0.0 && z_in <= hgt) {
				best = iv.first;
				h.kind = pixel_hit::face;
				h.solid = static_cast<int>(v.near[j]);
				break;
			}
			if (z_in > hgt && slope < 0.0) {
				const double d_top = (hgt - z0) / slope;
				if (d_top > iv.first && d_top < iv.second && d_top < best) {
					best = d_top;
					h.kind = pixel_hit::top;
					h.solid = static_cast<int>(v.near[j]);
					break;
				}
			}
		}
	}
	if (h.kind != pixel_hit::none) {
		h.range_m = best;
	}
	return h;
}

// Whether the point at range `best` along the ray of `slope` in column `r` is inside the
// projector's field (h.z_m is set here).
bool lit_at(const view &v, const column_ray &r, double slope, double best, pixel_hit &h)
{
	const optics &o = *v.o;
	h.z_m = o.camera_z_m + slope * best;
	// lit: the point is inside the projector's frustum (a pinhole above the camera, pitched
	// down: its field's edges are planes, so the lit band's far edge on the floor is a
	// straight line across the view)
	const double fx = best * r.cos_az; // forward of the projector, vehicle frame
	const double fy = best * r.sin_az; // to the left
	const double dz = h.z_m - o.projector_z_m;
	const double depth = fx * v.cos_pitch + dz * v.sin_pitch;
	const double vert = -fx * v.sin_pitch + dz * v.cos_pitch;
	return depth > 0.0 && std::fabs(vert) <= depth * v.tan_half_v &&
	       std::fabs(fy) <= depth * v.tan_half_h;
}

pixel_hit cast_row(const scene &s, const view &v, const column_ray &r, double slope)
{
	pixel_hit h = first_hit(s, v, r, slope);
	if (h.kind == pixel_hit::none) {
		return h;
	}
	h.lit = lit_at(v, r, slope, h.range_m, h);
	if (h.lit) {
		h.code_phase_px = code_phase_of(*v.o, r.az_rad);
	}
	return h;
}

// Whether cast_row() would meet a lit obstacle face or top, without the work that answer does
// not need (the floor is never a lit obstacle).
bool lit_solid_at(const scene &s, const view &v, const column_ray &r, double slope)
{
	pixel_hit h = first_hit(s, v, r, slope);
	if (h.kind != pixel_hit::face && h.kind != pixel_hit::top) {
		return false;
	}
	return lit_at(v, r, slope, h.range_m, h);
}

} // namespace

geometric_camera::geometric_camera(const optics &o, const geometric_levels &lv)
    : o_(o), lv_(lv), cols_(std::make_shared<const geometric_columns>(make_column_table(o, lv)))
{
}

std::uint8_t geometric_camera::code_level(double phase_px) const
{
	return level_of(o_, lv_, phase_px);
}

// Per column: the ray's intervals inside the near solids once, then each row; a column whose
// ray enters no solid sees the floor (or nothing) in every row, never a lit solid.
void geometric_camera::render(const scene &s, const pose2d &pose, double /*t_s*/, int rows_from,
			      int rows_to, frame &out)
{
	rows_from = std::max(0, rows_from);
	rows_to = std::min(frame_height_px - 1, rows_to);
	if (rows_from > rows_to) {
		return;
	}
	const int lb0 = o_.letterbox_row0;
	const int lb1 = o_.letterbox_row0 + o_.letterbox_rows - 1;
	const bool covers_letterbox = rows_from <= lb0 && rows_to >= lb1;
	last_lit_columns_ = covers_letterbox ? 0 : -1;
	const view v = make_view(s, pose, o_, rows_from, rows_to);
	for (int row = rows_from; row <= rows_to; ++row) {
		std::fill(out.row(row), out.row(row) + frame_width_px, lv_.dark);
	}
	if (v.near.empty()) {
		return;
	}
	slope_.clear();
	for (int row = rows_from; row <= rows_to; ++row) {
		slope_.push_back(row_slope(o_, row));
	}
	column_ray r;
	std::vector<double> ts;
	const geometric_columns &tab = *cols_;
	for (int c = 0; c < frame_width_px; ++c) {
		if (!make_column(s, v, tab, c, r, ts)) {
			continue;
		}
		const std::uint8_t level = tab.code_level[static_cast<size_t>(c)];
		bool lit_in_letterbox = false;
		for (int row = rows_from; row <= rows_to; ++row) {
			const bool lit =
			    lit_solid_at(s, v, r, slope_[static_cast<size_t>(row - rows_from)]);
			if (lit) {
				out.row(row)[c] = level;
			}
			lit_in_letterbox |= lit && row >= lb0 && row <= lb1;
		}
		if (covers_letterbox && lit_in_letterbox) {
			++last_lit_columns_;
		}
	}
}

pixel_hit cast_pixel(const scene &s, const pose2d &pose, const optics &o, int row, int col)
{
	const view v = make_view(s, pose, o, row, row);
	column_ray r;
	std::vector<double> ts;
	column_table tab;
	const auto k = static_cast<size_t>(col);
	tab.az_rad[k] = column_azimuth_rad(o, col);
	tab.cos_az[k] = std::cos(tab.az_rad[k]);
	tab.sin_az[k] = std::sin(tab.az_rad[k]);
	make_column(s, v, tab, col, r, ts);
	return cast_row(s, v, r, row_slope(o, row));
}

int lit_letterbox_columns(const scene &s, const pose2d &pose, const optics &o)
{
	const int r0 = o.letterbox_row0;
	const int r1 = o.letterbox_row0 + o.letterbox_rows - 1;
	const view v = make_view(s, pose, o, r0, r1);
	if (v.near.empty()) {
		return 0;
	}
	std::vector<double> slope;
	for (int row = r0; row <= r1; ++row) {
		slope.push_back(row_slope(o, row));
	}
	const column_table tab = make_column_table(o, geometric_levels{});
	int columns = 0;
	column_ray r;
	std::vector<double> ts;
	for (int c = 0; c < frame_width_px; ++c) {
		if (!make_column(s, v, tab, c, r, ts)) {
			continue;
		}
		for (const double sl : slope) {
			if (lit_solid_at(s, v, r, sl)) {
				++columns;
				break;
			}
		}
	}
	return columns;
}

} // namespace oa::sil
