#include "render/report.hpp"
#include "common/units.hpp"

#include "render/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

namespace oa::sil
{

using namespace render_geom;

namespace
{

constexpr double rad_to_deg = 180.0 / units::pi;

struct face_probe {
	bool lit = false; // the ray meets the face above the floor, where the projector lights it
	double z_m = 0.0; // height at which the ray meets the face
	std::optional<double> mask_u;
};

// Centre-ish column ray of image point (u, v) against the plane x = cam.x + d (vehicle at the
// origin heading along +x), ignoring the floor beyond it. `clip` false: the face's projection
// whether the projector lights it or not, and below the floor too.
face_probe probe(const unit_geometry &g, const render_params &p, double u, double v, double d,
		 bool clip = true)
{
	face_probe f;
	const ray r = g.camera_ray(u, v);
	if (r.dir.x <= 1e-9) {
		return f;
	}
	const double t = d / r.dir.x;
	const vec3 pt = r.origin + t * r.dir;
	f.z_m = pt.z;
	if (clip && pt.z < 0.0) {
		return f; // the ray meets the floor before the face
	}
	const auto pp = g.projector_pixel(pt, p.projector_width_px, p.projector_height_px, clip);
	if (pp) {
		f.lit = true;
		f.mask_u = (*pp)[0];
	}
	return f;
}

// The code period in camera pixels of a face d ahead at row coordinate v, from the mask columns
// 8 pixels apart about the centre; 0 where it is not lit (`clip` false: its projection).
double period_at(const unit_geometry &g, const render_params &p, double mask_period, double v,
		 double d, bool clip = true)
{
	const double c = 0.5 * frame_width_px;
	const auto a = probe(g, p, c - 4.0, v, d, clip);
	const auto b = probe(g, p, c + 4.0, v, d, clip);
	if (!a.mask_u || !b.mask_u || *a.mask_u == *b.mask_u) {
		return 0.0;
	}
	return mask_period / (std::fabs(*b.mask_u - *a.mask_u) / 8.0);
}

} // namespace

geometry_report compute_geometry_report(const optics &o, const render_params &p)
{
	geometry_report rep;
	rep.o = o;
	unit_geometry g(o);
	const double c = 0.5 * frame_width_px;
	const int r0 = o.letterbox_row0;
	const int r1 = o.letterbox_row0 + o.letterbox_rows - 1;
	const ray top = g.camera_ray(c, r0 + 0.5);
	const ray bottom = g.camera_ray(c, r1 + 0.5);
	rep.top_row_down_deg = -std::asin(top.dir.z) * rad_to_deg;
	rep.bottom_row_down_deg = -std::asin(bottom.dir.z) * rad_to_deg;
	auto floor_dist = [](const ray &r) {
		if (r.dir.z >= 0.0) {
			return std::numeric_limits<double>::infinity();
		}
		return (-r.origin.z / r.dir.z) * std::hypot(r.dir.x, r.dir.y);
	};
	rep.floor_seen = {floor_dist(bottom), floor_dist(top)};

	// The lit floor patch straight ahead: scan the floor along the centre line.
	bool in = false;
	for (double d = 0.0; d < 10.0; d += 0.001) {
		const vec3 pt{o.mount_x_m + d, 0.0, 0.0};
		const bool lit =
		    g.projector_pixel(pt, p.projector_width_px, p.projector_height_px).has_value();
		if (lit && !in) {
			rep.floor_lit.from_m = d;
			in = true;
		}
		if (lit) {
			rep.floor_lit.to_m = d;
		}
	}

	// Every letterbox pixel against the bare floor.
	const scene bare;
	for (int v = r0; v <= r1; ++v) {
		for (int u = 0; u < frame_width_px; ++u) {
			const ray r = g.camera_ray(u + 0.5, v + 0.5);
			const hit h = cast(bare, r, 1e-9, 1e9, true);
			++rep.letterbox_pixels;
			if (h.kind == hit_kind::floor &&
			    g.projector_pixel(h.p, p.projector_width_px, p.projector_height_px)) {
				++rep.floor_lit_pixels;
			}
		}
	}

	// A tall face square to the view, swept in 5 mm steps.
	rep.mask_period_px = code_mask_period_px(o, p);
	const double step = 0.005;
	for (double d = 0.1; d <= 4.0 + 1e-9; d += step) {
		int lit = 0;
		std::vector<double> lit_z;
		for (int v = r0; v <= r1; ++v) {
			const auto f = probe(g, p, c, v + 0.5, d);
			if (f.lit) {
				++lit;
				lit_z.push_back(f.z_m);
			}
		}
		if (lit == o.letterbox_rows) {
			if (!rep.band_all_rows) {
				rep.band_all_rows = range_m{d, d};
			}
			rep.band_all_rows->to_m = d;
			const double h = *std::max_element(lit_z.begin(), lit_z.end());
			if (!rep.min_height_all_m || h < *rep.min_height_all_m) {
				rep.min_height_all_m = h;
				rep.min_height_all_at_m = d;
			}
		}
		if (lit > 0) {
			if (!rep.band_any_row) {
				rep.band_any_row = range_m{d, d};
			}
			rep.band_any_row->to_m = d;
		}
		const int half = (o.letterbox_rows + 1) / 2;
		if (lit >= half) {
			std::sort(lit_z.begin(), lit_z.end());
			const double h = lit_z[static_cast<std::size_t>(half - 1)];
			if (!rep.min_height_half_m || h < *rep.min_height_half_m) {
				rep.min_height_half_m = h;
				rep.min_height_half_at_m = d;
			}
		}
	}
	const double vmid = r0 + 0.5 * o.letterbox_rows;
	const range_m band = rep.band_all_rows ? *rep.band_all_rows : range_m{1.0, 1.0};
	const double mid = 0.5 * (band.from_m + band.to_m);
	rep.period_near_px = period_at(g, p, rep.mask_period_px, vmid, band.from_m);
	rep.period_mid_px = period_at(g, p, rep.mask_period_px, vmid, mid);
	rep.period_far_px = period_at(g, p, rep.mask_period_px, vmid, band.to_m);
	// Metres per image pixel at the centre column on a face at distance d: d / fx.
	rep.min_width_mid_m = rep.period_mid_px * mid / g.fx();
	rep.min_width_far_m = rep.period_far_px * band.to_m / g.fx();
	const double dd = rep.design_distance_m;
	rep.design_period_px = period_at(g, p, rep.mask_period_px, vmid, dd, false);
	rep.design_period_m = rep.design_period_px * dd / g.fx();
	rep.design_letterbox_top_m = probe(g, p, 0.5 * frame_width_px, r0, dd).z_m;
	rep.design_letterbox_bottom_m = probe(g, p, 0.5 * frame_width_px, r1 + 1.0, dd).z_m;
	return rep;
}

std::string format_geometry_report(const geometry_report &r)
{
	const optics &o = r.o;
	std::string s;
	char b[512];
	auto line = [&](const char *text) { s += text; };
	std::snprintf(
	    b, sizeof b,
	    "camera     %.3f m above the floor, pitch %+.1f deg, %.1f x %.1f deg, %d x %d px\n",
	    o.camera_z_m, o.camera_pitch_deg, o.camera_hfov_deg, o.camera_vfov_deg, frame_width_px,
	    frame_height_px);
	line(b);
	std::snprintf(b, sizeof b,
		      "projector  %.3f m above the floor, pitch %+.1f deg, %.1f x %.1f deg, code "
		      "period %.1f mask px\n",
		      o.projector_z_m, o.projector_pitch_deg, o.projector_hfov_deg,
		      o.projector_vfov_deg, r.mask_period_px);
	line(b);
	std::snprintf(b, sizeof b,
		      "letterbox  rows %d..%d look %.2f..%.2f deg below horizontal and meet the "
		      "floor from %.2f to %.2f m\n",
		      o.letterbox_row0, o.letterbox_row0 + o.letterbox_rows - 1, r.top_row_down_deg,
		      r.bottom_row_down_deg, r.floor_seen.from_m, r.floor_seen.to_m);
	line(b);
	std::snprintf(b, sizeof b, "floor lit  from %.2f to %.2f m ahead of the camera\n",
		      r.floor_lit.from_m, r.floor_lit.to_m);
	line(b);
	std::snprintf(
	    b, sizeof b,
	    "bare floor shows the code in the letterbox: %s (%d of %d letterbox pixels lit)\n",
	    r.bare_floor_shows_code() ? "YES - flat things would be seen as obstacles" : "no",
	    r.floor_lit_pixels, r.letterbox_pixels);
	line(b);
	if (r.band_all_rows) {
		std::snprintf(
		    b, sizeof b,
		    "detection  a tall obstacle lights all %d letterbox rows from %.2f to "
		    "%.2f m",
		    o.letterbox_rows, r.band_all_rows->from_m, r.band_all_rows->to_m);
		line(b);
	} else {
		line("detection  a tall obstacle never lights all the letterbox rows");
	}
	if (r.band_any_row) {
		std::snprintf(b, sizeof b, ", at least one row from %.2f to %.2f m\n",
			      r.band_any_row->from_m, r.band_any_row->to_m);
		line(b);
	} else {
		line(", and no row at any distance\n");
	}
	std::snprintf(b, sizeof b,
		      "period     %.1f px near, %.1f px mid, %.1f px far end of that band\n",
		      r.period_near_px, r.period_mid_px, r.period_far_px);
	line(b);
	if (r.min_height_all_m) {
		std::snprintf(b, sizeof b,
			      "height     smallest object filling all rows %.3f m (at %.2f m)",
			      *r.min_height_all_m, r.min_height_all_at_m);
		line(b);
	} else {
		line("height     no object fills all rows");
	}
	if (r.min_height_half_m) {
		std::snprintf(b, sizeof b, ", half the rows %.3f m (at %.2f m)\n",
			      *r.min_height_half_m, r.min_height_half_at_m);
		line(b);
	} else {
		line("\n");
	}
	std::snprintf(b, sizeof b,
		      "width      one code period is %.3f m mid band, %.3f m at its far end\n",
		      r.min_width_mid_m, r.min_width_far_m);
	line(b);
	std::snprintf(b, sizeof b,
		      "design     on a face %.2f m ahead: code period %.1f px = %.1f mm, the %d "
		      "letterbox rows span %.1f mm (%.1f .. %.1f mm above the floor)\n",
		      r.design_distance_m, r.design_period_px, 1000.0 * r.design_period_m,
		      o.letterbox_rows, 1000.0 * r.design_letterbox_span_m(),
		      1000.0 * r.design_letterbox_bottom_m, 1000.0 * r.design_letterbox_top_m);
	line(b);
	return s;
}

} // namespace oa::sil
