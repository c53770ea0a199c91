// The structured-light renderer (the "rendered" camera of DESIGN.md section 5): a pinhole
// projector throws a bar-code mask onto the floor and onto whatever stands in its light, and a
// pinhole camera images it with ambient light, Lambertian albedo per material (a specular lobe
// for the glossy ones), the projector's irradiance falling with distance, a first-order
// auto-iris, optical blur, seeded sensor noise and 8-bit quantisation.
//
// Deterministic: a frame depends only on (optics, params, seed, scene, pose, t_s) and on the
// auto-iris history (the sequence of frames rendered before it). Every row is computed on its
// own, so a row is bit-identical whether only the letterbox or the whole frame is rendered;
// the auto-iris meters a fixed sparse grid of the whole view, never the rows asked for.
//
// Units: metres, radians inside, degrees in optics; radiance in relative units where the
// ambient irradiance is `ambient` and the projector's irradiance on a surface square to it at
// 1 m, through a clear part of the mask, is `projector_irradiance_1m`.
#pragma once

#include "camera/camera.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace oa::sil
{

struct render_params {
	// Light.
	double ambient = 1.0;		      // ambient irradiance, relative units
	double projector_irradiance_1m = 2.0; // clear mask, square to the beam, at 1 m
	double background_albedo = 0.3;	      // what a ray that hits nothing sees (far walls)

	// Projector mask: a repeating code of two narrow bright bars and a wide dark gap
	// (thesis figure 3.4.8). Fractions of one period; the rest of the period is the wide gap.
	int projector_width_px = 1024;
	int projector_height_px = 256;
	double mask_bar_frac = 0.1875;	      // each bright bar (3 px of a 16 px period)
	double mask_gap_frac = 0.1875;	      // the narrow dark gap between the two bars
	double mask_dark_transmission = 0.03; // the dark parts of the slide are not opaque
	double projector_blur_px = 1.0;	      // defocus of the projector, mask pixels (sigma)
	// Distance (m, from the camera) of the face square to the view at which the code period
	// is made optics.code_period_px in the image.
	double period_reference_m = 1.0;

	// Camera.
	int supersample = 2;		// sub-rays per pixel along each axis (box filtered)
	double optics_blur_px = 0.6;	// horizontal lens blur, camera pixels (sigma); 0 for none
	double noise_grey = 1.5;	// sensor noise, grey levels (standard deviation)
	double iris_target_grey = 80.0; // the mean grey the auto-iris holds
	double iris_settle_s = 0.25;	// auto-iris: a 30x light step settles within 5 % (9.2)
	double iris_gain_min = 1.0;	// grey levels per unit radiance, fully closed
	double iris_gain_max = 4000.0;	// fully open (darkness)
	bool iris_start_settled = true; // the first frame is rendered at the settled exposure
	double iris_initial_gain = 4000.0; // used when iris_start_settled is false

	// Textures (DESIGN.md section 5: none, uniform_bars, text).
	double bars_period_m = 0.04; // uniform_bars: one bright + one dark bar
	double bars_contrast = 0.8;  // dark bar albedo = (1 - contrast) * bright
	double text_height_m = 0.05; // printed text: cap height
};

// Optical properties of a material of DESIGN.md section 5.
struct material_props {
	double albedo = 0.5;		// Lambertian reflectance, 0..1
	double specular = 0.0;		// Phong lobe weight (0: none)
	double specular_exponent = 1.0; // Phong lobe sharpness
};

// The properties of a material by name; throws std::invalid_argument for an unknown name.
material_props material(const std::string &name);

// True for a material name the renderer knows.
bool is_material(const std::string &name);

// The code period of the projector mask (mask pixels) that gives optics.code_period_px in the
// image on a face square to the view at p.period_reference_m, at the letterbox's centre row.
double code_mask_period_px(const optics &o, const render_params &p);

// The renderer, as the harness's camera (sil/camera/camera.hpp). Use make_rendered_camera()
// unless the extra read-outs are needed.
class rendered_camera : public camera
{
      public:
	rendered_camera(const optics &o, const render_params &p, std::uint64_t seed);
	~rendered_camera() override;
	rendered_camera(const rendered_camera &) = delete;
	rendered_camera &operator=(const rendered_camera &) = delete;

	void render(const scene &s, const pose2d &pose, double t_s, int rows_from, int rows_to,
		    frame &out) override;

	// Exposure the last frame was rendered with, grey levels per unit radiance.
	double gain() const;
	// Mean grey the auto-iris measured in the last frame: the light on the CCD times the
	// exposure, before noise, quantisation and clipping.
	double metered_grey() const;
	// The code period of the mask, projector pixels.
	double mask_period_px() const;
	// Writes the projector mask as an 8-bit image (PNG, PGM: by extension). Throws
	// std::runtime_error if it cannot be written.
	void write_mask(const std::string &path) const;

      private:
	struct impl;
	std::unique_ptr<impl> d_;
};

// Ground truth for the rendered camera's geometry: the number of image columns in which at
// least one letterbox row (pixel centre ray) meets an obstacle or wall face that the projector
// lights (inside its frustum, facing it, not shadowed). 0: no obstacle in the light. Uses the
// same pinhole model, mask size and shadowing as the renderer, so "obstacle in the light" and
// what the rendered camera can show agree frame for frame (the geometric camera's
// lit_letterbox_columns uses its own, linear-angle model).
int rendered_lit_letterbox_columns(const scene &s, const pose2d &pose, const optics &o,
				   const render_params &p = {});

// The factory the world calls when a scenario's "camera" is "rendered".
std::unique_ptr<camera> make_rendered_camera(const optics &o, const render_params &p,
					     std::uint64_t seed);

} // namespace oa::sil
