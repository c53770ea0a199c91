// The camera seam of the harness: what a simulated camera sees, and the geometry shared by the
// geometric stand-in (sil/camera/geometric.*, harness issue) and the structured-light renderer
// (sil/render, renderer issue). Both write the same 256 x 256 8-bit frame the firmware reads
// through its frame-store ops.
//
// Coordinates (DESIGN.md section 5): world x along the guide path, y to the left, z up, metres;
// heading anticlockwise positive (radians in code, degrees in files). The vehicle frame has x
// forward from the vehicle's centre, y to the left.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace oa::sil
{

constexpr int frame_width_px = 256;
constexpr int frame_height_px = 256;

// One camera frame, row-major, row 0 at the top.
struct frame {
	std::array<std::uint8_t, frame_width_px * frame_height_px> px{};
	std::uint8_t *row(int r)
	{
		return px.data() + r * frame_width_px;
	}
	const std::uint8_t *row(int r) const
	{
		return px.data() + r * frame_width_px;
	}
};

struct pose2d {
	double x_m = 0.0;
	double y_m = 0.0;
	double heading_rad = 0.0;
};

// Everything that stands up from the floor is a vertical prism: a footprint polygon (world
// coordinates, counter-clockwise, closed implicitly) extruded from z = 0 to height_m. Boxes,
// walls and cylinders (as polygons of many sides) all arrive this way.
struct solid {
	std::vector<std::array<double, 2>> footprint_m;
	double height_m = 0.0;
	std::string material = "painted"; // DESIGN.md section 5 materials
	std::string texture = "none";	  // none, uniform_bars, text
};

// A flat patch on the floor (a white marking, spilt liquid): never an obstacle.
struct floor_marking {
	std::vector<std::array<double, 2>> footprint_m;
	double albedo = 0.9;
	bool specular = false; // spilt liquid: a mirror-like film
};

struct scene {
	std::vector<solid> solids;
	std::vector<floor_marking> markings;
	double floor_albedo = 0.3;
};

// Camera and projector mounting and optics (defaults: DESIGN.md section 4). Positions are in
// the vehicle frame; pitch is positive upwards.
struct optics {
	double mount_x_m = 0.5; // both at the vehicle's front edge
	double camera_z_m = 0.07;
	// Pitched UP. 14.7 rather than DESIGN.md's "about 14": at 14.0 the lowest three letterbox
	// rows meet the bare floor inside the projector's lit patch (oa-sil render --report).
	double camera_pitch_deg = 14.7;
	double camera_hfov_deg = 45.0;
	double camera_vfov_deg = 35.0;
	double projector_z_m = 1.0;	    // vertically above the camera
	double projector_pitch_deg = -45.0; // pitched down
	double projector_vfov_deg = 20.0;   // +/- 10 degrees
	double projector_hfov_deg = 45.0;
	int letterbox_row0 = 246; // the rows the firmware reads (row0 .. row0 + rows - 1)
	int letterbox_rows = 8;
	double code_period_px = 16.0; // code period in the image at the detection range
};

// A camera renders the rows it is asked for (at least the letterbox) of the frame seen from
// the vehicle at `pose` at simulated time t_s. Deterministic for a given seed and call sequence.
class camera
{
      public:
	virtual ~camera() = default;
	// rows_from..rows_to (inclusive) are rendered; other rows of `out` are left as they are.
	virtual void render(const scene &s, const pose2d &pose, double t_s, int rows_from,
			    int rows_to, frame &out) = 0;
};

} // namespace oa::sil
