#include "camera/geometric.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace oa::sil {

namespace {

constexpr double pi = 3.14159265358979323846;
constexpr double deg = pi / 180.0;
constexpr double far_m = 50.0; // nothing beyond is seen

// A horizontal ray from the camera for one column, and where it is inside each solid.
struct column_ray {
	double ox = 0.0, oy = 0.0; // camera position, world
	double dx = 0.0, dy = 0.0; // unit direction, world
	double az_rad = 0.0;	   // azimuth in the vehicle frame
	// per solid: sorted (entry, exit) ranges along the ray
	std::vector<std::vector<std::pair<double, double>>> inside;
};

column_ray make_column(const scene &s, const pose2d &pose, const optics &o, int col)
{
	column_ray r;
	const double c = std::cos(pose.heading_rad);
	const double sn = std::sin(pose.heading_rad);
	r.ox = pose.x_m + c * o.mount_x_m;
	r.oy = pose.y_m + sn * o.mount_x_m;
	r.az_rad = (127.5 - col) * o.camera_hfov_deg / frame_width_px * deg;
	r.dx = std::cos(pose.heading_rad + r.az_rad);
	r.dy = std::sin(pose.heading_rad + r.az_rad);
	r.inside.resize(s.solids.size());
	std::vector<double> ts;
	for (size_t k = 0; k < s.solids.size(); ++k) {
		const auto &p = s.solids[k].footprint_m;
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
			const double wx = a[0] - r.ox;
			const double wy = a[1] - r.oy;
			const double t = (wx * ey - wy * ex) / den; // along the ray
			const double u = (wx * r.dy - wy * r.dx) / den; // along the edge
			if (t > 0.0 && t < far_m && u >= 0.0 && u < 1.0) {
				ts.push_back(t);
			}
		}
		std::sort(ts.begin(), ts.end());
		// an odd count means the camera stands inside (or grazes a vertex): start at 0
		size_t i = 0;
		if (ts.size() % 2 == 1) {
			r.inside[k].push_back({0.0, ts[0]});
			i = 1;
		}
		for (; i + 1 < ts.size(); i += 2) {
			r.inside[k].push_back({ts[i], ts[i + 1]});
		}
	}
	return r;
}

pixel_hit cast_row(const scene &s, const column_ray &r, const optics &o, int row)
{
	pixel_hit h;
	const double el = (o.camera_pitch_deg + (127.5 - row) * o.camera_vfov_deg /
						frame_height_px) *
			  deg;
	const double slope = std::tan(el); // dz per metre of horizontal range
	const double z0 = o.camera_z_m;
	double best = std::numeric_limits<double>::infinity();
	if (slope < 0.0) {
		best = -z0 / slope;
		h.kind = pixel_hit::floor;
	}
	for (size_t k = 0; k < s.solids.size(); ++k) {
		const double hgt = s.solids[k].height_m;
		for (const auto &iv : r.inside[k]) {
			if (iv.first >= best) {
				break;
			}
			const double z_in = z0 + slope * iv.first;
			if (z_in >= 0.0 && z_in <= hgt) {
				best = iv.first;
				h.kind = pixel_hit::face;
				h.solid = static_cast<int>(k);
				break;
			}
			if (z_in > hgt && slope < 0.0) {
				const double d_top = (hgt - z0) / slope;
				if (d_top > iv.first && d_top < iv.second && d_top < best) {
					best = d_top;
					h.kind = pixel_hit::top;
					h.solid = static_cast<int>(k);
					break;
				}
			}
		}
	}
	if (h.kind == pixel_hit::none) {
		return h;
	}
	h.range_m = best;
	h.z_m = z0 + slope * best;
	// lit: the projector, above the camera, sees the point inside its field
	const double el_p = std::atan2(h.z_m - o.projector_z_m, best) / deg;
	const double az_deg = r.az_rad / deg;
	h.lit = std::fabs(el_p - o.projector_pitch_deg) <= 0.5 * o.projector_vfov_deg &&
		std::fabs(az_deg) <= 0.5 * o.projector_hfov_deg;
	const double u_px = az_deg * frame_width_px / o.camera_hfov_deg; // + to the left
	const double p = o.code_period_px;
	// phase grows with the column (to the right); 0 at the frame's left edge
	h.code_phase_px = std::fmod(std::fmod(-u_px + 128.0, p) + p, p);
	return h;
}

} // namespace

geometric_camera::geometric_camera(const optics &o, const geometric_levels &lv) : o_(o), lv_(lv)
{
}

std::uint8_t geometric_camera::code_level(double phase_px) const
{
	const double q = phase_px * 16.0 / o_.code_period_px; // in a 16 px period
	const bool bar = (q >= 0.0 && q < 3.0) || (q >= 6.0 && q < 9.0);
	return bar ? lv_.bright : lv_.dark;
}

void geometric_camera::render(const scene &s, const pose2d &pose, double /*t_s*/, int rows_from,
			      int rows_to, frame &out)
{
	rows_from = std::max(0, rows_from);
	rows_to = std::min(frame_height_px - 1, rows_to);
	for (int c = 0; c < frame_width_px; ++c) {
		const column_ray r = make_column(s, pose, o_, c);
		for (int row = rows_from; row <= rows_to; ++row) {
			const pixel_hit h = cast_row(s, r, o_, row);
			std::uint8_t v = lv_.dark;
			if (h.lit && (h.kind == pixel_hit::face || h.kind == pixel_hit::top)) {
				v = code_level(h.code_phase_px);
			}
			out.row(row)[c] = v;
		}
	}
}

pixel_hit cast_pixel(const scene &s, const pose2d &pose, const optics &o, int row, int col)
{
	return cast_row(s, make_column(s, pose, o, col), o, row);
}

int lit_letterbox_columns(const scene &s, const pose2d &pose, const optics &o)
{
	int columns = 0;
	for (int c = 0; c < frame_width_px; ++c) {
		const column_ray r = make_column(s, pose, o, c);
		int lit = 0;
		for (int row = o.letterbox_row0; row < o.letterbox_row0 + o.letterbox_rows; ++row) {
			const pixel_hit h = cast_row(s, r, o, row);
			if (h.lit && (h.kind == pixel_hit::face || h.kind == pixel_hit::top)) {
				++lit;
			}
		}
		if (2 * lit >= o.letterbox_rows && lit > 0) {
			++columns;
		}
	}
	return columns;
}

} // namespace oa::sil
