// The geometric camera: a fast stand-in for the structured-light renderer. It casts one ray per
// pixel of the rows asked (at least the letterbox) from the camera of DESIGN.md section 4,
// finds the first obstacle face, obstacle top or floor it meets, and writes the projector's
// bar code where that point is lit by the projector and dark floor elsewhere. No shading, no
// materials, no noise: it answers "is the code in the letterbox, and in which columns".
//
// Geometry (vehicle frame, struct optics): camera at (mount_x_m, 0, camera_z_m) pitched up
// camera_pitch_deg; row r looks at elevation pitch + (127.5 - r) * vfov / 256, column c at
// azimuth (127.5 - c) * hfov / 256 (+ to the left), so 45 degrees over 256 px. The projector
// stands vertically above the camera at projector_z_m, a pinhole pitched projector_pitch_deg
// with +/- projector_vfov_deg / 2 vertical and +/- projector_hfov_deg / 2 horizontal field; a
// point is lit when it lies inside that frustum (whose edges are planes: the far edge of the
// lit band on the floor is a straight line across the view). Because the projector is directly
// above the camera, a point the camera sees on a face standing on the floor is never shadowed from
// the projector by another such face, and the code's phase depends only on the azimuth: the
// code stands at the same columns whatever the range (period code_period_px).
//
// The code: per period two bright bars of 3 px with a 3 px dark gap, then a 7 px dark gap
// (bright, dark levels below). After the firmware's 8-line average and recursive filter this
// gives T1 = T2 = 3 and T3 = 7 per group, inside the default template T1 [2,6], T2 [2,6],
// T3 [4,24] (checked against the firmware's vision in tests/world).
#pragma once

#include "camera/camera.hpp"

#include <cstdint>
#include <memory>
#include <vector>

namespace oa::sil
{

struct geometric_levels {
	std::uint8_t bright = 200; // a lit bar on an obstacle
	std::uint8_t dark = 30;	   // the dark gaps, the unlit floor, anything unlit
};

// What one pixel's ray meets.
struct geometric_columns;

struct pixel_hit {
	enum kind_t { none, floor, face, top } kind = none;
	int solid = -1;		    // index into scene::solids for face / top
	double range_m = 0.0;	    // horizontal distance from the camera
	double z_m = 0.0;	    // height of the hit point
	bool lit = false;	    // inside the projector's field
	double code_phase_px = 0.0; // position in the code period, 0 .. code_period_px
};

class geometric_camera : public camera
{
      public:
	explicit geometric_camera(const optics &o = optics{}, const geometric_levels &lv = {});
	void render(const scene &s, const pose2d &pose, double t_s, int rows_from, int rows_to,
		    frame &out) override;
	const optics &geometry() const
	{
		return o_;
	}

	// The code's intensity at phase p (0 <= p < code_period_px) on a lit obstacle.
	std::uint8_t code_level(double phase_px) const;

	// lit_letterbox_columns() of the view the last render() saw, as a by-product of it
	// when it rendered at least the letterbox rows (else -1).
	int last_lit_columns() const
	{
		return last_lit_columns_;
	}

      private:
	int last_lit_columns_ = -1;
	optics o_;
	geometric_levels lv_;
	// what depends only on the column (azimuth, its sine and cosine, the code's level)
	std::shared_ptr<const geometric_columns> cols_;
	std::vector<double> slope_; // per row rendered, reused from frame to frame
};

// Casts the ray of pixel (row, col) into the scene.
pixel_hit cast_pixel(const scene &s, const pose2d &pose, const optics &o, int row, int col);

// Ground truth "an obstacle stands in the light where the letterbox looks": the number of
// columns in which at least one letterbox row sees a lit obstacle face or top (one lit row
// of eight already gives the firmware's 8-line average a code of 1/8 the contrast).
int lit_letterbox_columns(const scene &s, const pose2d &pose, const optics &o);

} // namespace oa::sil
