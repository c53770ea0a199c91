// The geometry report of the structured-light unit (oa-sil render --report): for the configured
// optics, where an obstacle puts the code into the letterbox rows, the code period there, the
// smallest detectable object, and whether the bare floor shows the code (it must not: flat
// things are never obstacles). Distances are from the camera, along the view, metres.
#pragma once

#include "camera/camera.hpp"
#include "render/render.hpp"

#include <optional>
#include <string>

namespace oa::sil
{

struct range_m {
	double from_m = 0.0;
	double to_m = 0.0;
};

struct geometry_report {
	optics o;
	// Letterbox rows at the centre column: angle below horizontal, degrees (top row, bottom
	// row).
	double top_row_down_deg = 0.0;
	double bottom_row_down_deg = 0.0;
	// Where the letterbox rows meet the bare floor (bottom row .. top row); to_m is infinite
	// when the top row looks at or above the horizon.
	range_m floor_seen;
	// Where the projector's light meets the bare floor at the centre column.
	range_m floor_lit;
	// Letterbox pixels (every column and row) that see lit bare floor, and how many there are.
	int floor_lit_pixels = 0;
	int letterbox_pixels = 0;
	bool bare_floor_shows_code() const
	{
		return floor_lit_pixels > 0;
	}
	// A tall face square to the view: distances at which the code lights every letterbox row,
	// and at least one of them (nullopt: never).
	std::optional<range_m> band_all_rows;
	std::optional<range_m> band_any_row;
	// Code period in the image at the centre column, pixels: at the all-rows band's near end,
	// its middle and its far end (or at 1 m if there is no band).
	double period_near_px = 0.0;
	double period_mid_px = 0.0;
	double period_far_px = 0.0;
	double mask_period_px = 0.0; // the mask's period, projector pixels
	// Smallest object (a box square to the view) that lights every letterbox row, and half
	// of them, and at which distance that height suffices.
	std::optional<double> min_height_all_m;
	double min_height_all_at_m = 0.0;
	std::optional<double> min_height_half_m;
	double min_height_half_at_m = 0.0;
	// Width of one code period on the face, metres: at the band's middle and far end.
	double min_width_mid_m = 0.0;
	double min_width_far_m = 0.0;
	// The thesis' design point, on a face square to the view `design_distance_m` (1 m) ahead,
	// lit or not (5.2: a 16 px code period, about 50 mm; 5.1: 8 video lines, about 20 mm):
	// the code period there in image pixels and on the face, and the height on the face of
	// the letterbox's top edge and bottom edge (below 0: that edge meets the floor first).
	double design_distance_m = 1.0;
	double design_period_px = 0.0;
	double design_period_m = 0.0;
	double design_letterbox_top_m = 0.0;
	double design_letterbox_bottom_m = 0.0;
	double design_letterbox_span_m() const
	{
		return design_letterbox_top_m - design_letterbox_bottom_m;
	}
};

// Computes the report for the optics and render settings (pure geometry: no noise, no light).
geometry_report compute_geometry_report(const optics &o, const render_params &p);

// The report as the few lines oa-sil render --report prints.
std::string format_geometry_report(const geometry_report &r);

} // namespace oa::sil
