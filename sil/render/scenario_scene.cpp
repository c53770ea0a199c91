#include "render/scenario_scene.hpp"
#include "common/units.hpp"

#include <cmath>

namespace oa::sil
{

const field_table<optics> &optics_fields()
{
	using O = optics;
	static const field_table<O> table{
	    O{},
	    {
		member_field("mount_x_m", &O::mount_x_m, 0.0, 2.0,
			     "camera and projector ahead of the vehicle centre, m"),
		member_field("camera_z_m", &O::camera_z_m, 0.0, 2.0,
			     "camera height above the floor, m", field_type::number, true),
		member_field("camera_pitch_deg", &O::camera_pitch_deg, -45.0, 45.0,
			     "camera pitch, degrees, positive up"),
		member_field("camera_hfov_deg", &O::camera_hfov_deg, 5.0, 120.0,
			     "camera horizontal field of view, degrees", field_type::number, true),
		member_field("camera_vfov_deg", &O::camera_vfov_deg, 5.0, 120.0,
			     "camera vertical field of view, degrees", field_type::number, true),
		member_field("projector_z_m", &O::projector_z_m, 0.0, 3.0,
			     "projector height above the floor (above the camera), m",
			     field_type::number, true),
		member_field("projector_pitch_deg", &O::projector_pitch_deg, -89.0, 0.0,
			     "projector pitch, degrees, negative down"),
		member_field("projector_vfov_deg", &O::projector_vfov_deg, 1.0, 90.0,
			     "projector vertical beam angle, degrees", field_type::number, true),
		member_field("projector_hfov_deg", &O::projector_hfov_deg, 5.0, 120.0,
			     "projector horizontal beam angle, degrees", field_type::number, true),
		member_field("letterbox_row0", &O::letterbox_row0, 0.0, 255.0,
			     "first frame row the firmware reads, px", field_type::integer),
		member_field("letterbox_rows", &O::letterbox_rows, 1.0, 256.0,
			     "letterbox rows the firmware reads, px", field_type::integer),
		member_field("code_period_px", &O::code_period_px, 2.0, 64.0,
			     "code period in the image at the detection range, px",
			     field_type::number, true),
	    }};
	return table;
}

std::optional<optics> optics_profile(const std::string &name)
{
	optics o;
	if (name == "harness") {
		return o;
	}
	if (name == "thesis") {
		// 5.1: 8 video lines about 20 mm on an object 1 m ahead. The letterbox rows
		// 246..253 lie at the frame's bottom edge, where the pinhole's rows are narrowest:
		// 40 deg gives 20.4 mm there (35: 18.1 mm), 2.8 mm per row at the centre (3.4.7:
		// about 3 x 3 mm per pixel at 1 m).
		o.camera_vfov_deg = 40.0;
		// The letterbox's bottom row meets the floor at 0.99 m: on a face 1 m ahead the 8
		// rows span the floor to 18.5 mm, where a 20 mm card stands.
		o.camera_pitch_deg = 15.6;
		// Rays 48..55 deg below horizontal from 1.0 m (7.3): the floor lit from 0.70 to
		// 0.90 m, ending 0.09 m (0.4 deg of camera pitch) before the letterbox's floor.
		o.projector_pitch_deg = -51.5;
		o.projector_vfov_deg = 7.0;
		// 5.2: 16 px at 1 m (51.8 mm); 17.2 px = 49 mm at the band's far end (0.88 m).
		o.code_period_px = 16.0;
		return o;
	}
	return std::nullopt;
}

const std::vector<std::string> &optics_profile_names()
{
	static const std::vector<std::string> names{"harness", "thesis"};
	return names;
}

std::string optics_profile_list()
{
	std::string known;
	for (const auto &n : optics_profile_names()) {
		known += (known.empty() ? "" : " ") + n;
	}
	return known;
}

optics scenario_optics(const scenario &sc)
{
	const auto base = optics_profile(sc.optics);
	if (!base) {
		throw scenario_error(sc.source + ": optics: unknown optics set \"" + sc.optics +
				     "\" (one of " + optics_profile_list() + ")");
	}
	optics o = *base;
	apply_fields(o, sc.overrides_optics, optics_fields(), sc.source + ": overrides.optics");
	if (o.letterbox_row0 + o.letterbox_rows > frame_height_px) {
		throw scenario_error(sc.source + ": overrides.optics.letterbox_rows: rows " +
				     std::to_string(o.letterbox_row0) + ".." +
				     std::to_string(o.letterbox_row0 + o.letterbox_rows - 1) +
				     " lie outside the frame's rows 0..255");
	}
	return o;
}

const field_table<render_params> &render_fields()
{
	using R = render_params;
	static const field_table<R> table{
	    R{},
	    {
		member_field("ambient", &R::ambient, 0.0, 100.0,
			     "ambient irradiance, relative units"),
		member_field(
		    "projector_irradiance_1m", &R::projector_irradiance_1m, 0.0, 1000.0,
		    "projector irradiance at 1 m, clear mask, square to the beam, relative units"),
		member_field("background_albedo", &R::background_albedo, 0.0, 1.0,
			     "what a ray that hits nothing sees (far walls), albedo 0..1"),
		member_field("projector_width_px", &R::projector_width_px, 16.0, 8192.0,
			     "projector mask width, mask px", field_type::integer),
		member_field("projector_height_px", &R::projector_height_px, 2.0, 4096.0,
			     "projector mask height, mask px", field_type::integer),
		member_field("mask_bar_frac", &R::mask_bar_frac, 0.0, 0.45,
			     "each bright bar of the code, fraction of a period",
			     field_type::number, true),
		member_field("mask_gap_frac", &R::mask_gap_frac, 0.0, 0.45,
			     "narrow dark gap between the two bars, fraction of a period",
			     field_type::number, true),
		member_field("mask_dark_transmission", &R::mask_dark_transmission, 0.0, 1.0,
			     "transmission of the dark parts of the slide, 0..1"),
		member_field("projector_blur_px", &R::projector_blur_px, 0.0, 20.0,
			     "projector defocus (sigma), mask px"),
		member_field("period_reference_m", &R::period_reference_m, 0.1, 5.0,
			     "distance at which the code period is code_period_px in the image, m"),
		member_field("supersample", &R::supersample, 1.0, 8.0,
			     "sub-rays per pixel along each axis (box filtered), count",
			     field_type::integer),
		member_field("optics_blur_px", &R::optics_blur_px, 0.0, 10.0,
			     "horizontal lens blur (sigma), camera px; 0 for none"),
		member_field("noise_grey", &R::noise_grey, 0.0, 50.0,
			     "sensor noise (standard deviation), grey levels"),
		member_field("iris_target_grey", &R::iris_target_grey, 0.0, 255.0,
			     "mean grey the auto-iris holds, grey levels", field_type::number,
			     true),
		member_field("iris_settle_s", &R::iris_settle_s, 0.0, 10.0,
			     "auto-iris settling time (30x light step to 5 %), s",
			     field_type::number, true),
		member_field("iris_gain_min", &R::iris_gain_min, 0.0, 1e6,
			     "auto-iris gain fully closed, grey levels per unit radiance",
			     field_type::number, true),
		member_field("iris_gain_max", &R::iris_gain_max, 0.0, 1e6,
			     "auto-iris gain fully open (darkness), grey levels per unit radiance",
			     field_type::number, true),
		member_field(
		    "iris_start_settled", &R::iris_start_settled, 0.0, 1.0,
		    "1: the first frame at the settled exposure, 0: at iris_initial_gain, bool",
		    field_type::integer),
		member_field(
		    "iris_initial_gain", &R::iris_initial_gain, 0.0, 1e6,
		    "auto-iris gain of the first frame when not settled, grey levels per unit "
		    "radiance",
		    field_type::number, true),
		member_field("bars_period_m", &R::bars_period_m, 0.001, 1.0,
			     "uniform_bars texture: one bright + one dark bar, m"),
		member_field("bars_contrast", &R::bars_contrast, 0.0, 1.0,
			     "uniform_bars: dark bar albedo = (1 - contrast) * bright, 0..1"),
		member_field("text_height_m", &R::text_height_m, 0.005, 1.0,
			     "text texture: cap height, m"),
	    }};
	return table;
}

render_params scenario_render_params(const scenario &sc)
{
	render_params p;
	apply_fields(p, sc.overrides_render, render_fields(), sc.source + ": overrides.render");
	if (p.iris_gain_max < p.iris_gain_min) {
		throw scenario_error(sc.source +
				     ": overrides.render.iris_gain_max: must be >= iris_gain_min");
	}
	if (2.0 * p.mask_bar_frac + p.mask_gap_frac >= 1.0) {
		throw scenario_error(sc.source +
				     ": overrides.render.mask_gap_frac: two bars and the gap must "
				     "leave room for the wide gap (2 bar + gap < 1)");
	}
	return p;
}

pose2d host_drive_pose(const scenario &sc, double t_s)
{
	const double h = units::deg_to_rad(sc.vehicle_heading_deg);
	const double d = sc.host_speed_m_s * t_s;
	return {sc.vehicle_x_m + d * std::cos(h), sc.vehicle_y_m + d * std::sin(h), h};
}

} // namespace oa::sil
