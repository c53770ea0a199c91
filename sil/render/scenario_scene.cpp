#include "render/scenario_scene.hpp"
#include "common/units.hpp"

#include <cmath>
#include <functional>
#include <sstream>
#include <vector>

namespace oa::sil
{

namespace
{

// One settable field: its name, range (lo < v <= hi when lo_open, else lo <= v <= hi), whether
// it must be an integer, and how to set it.
template <class T> struct field {
	const char *name;
	double lo, hi;
	bool lo_open;
	bool integer;
	std::function<void(T &, double)> set;
	std::function<double(const T &)> get;
	const char *doc;
};

template <class T>
void apply(T &target, const override_map &m, const std::vector<field<T>> &fields,
	   const std::string &where)
{
	for (const auto &kv : m) {
		const field<T> *f = nullptr;
		for (const auto &c : fields) {
			if (kv.first == c.name) {
				f = &c;
			}
		}
		std::ostringstream msg;
		msg << where << "." << kv.first << ": ";
		if (f == nullptr) {
			msg << "unknown field (one of";
			for (const auto &c : fields) {
				msg << " " << c.name;
			}
			msg << ")";
			throw scenario_error(msg.str());
		}
		const double v = kv.second;
		const bool low_ok = f->lo_open ? v > f->lo : v >= f->lo;
		if (!std::isfinite(v) || !low_ok || v > f->hi) {
			msg << "must be " << (f->lo_open ? "> " : ">= ") << f->lo
			    << " and <= " << f->hi << ", got " << v;
			throw scenario_error(msg.str());
		}
		if (f->integer && v != std::floor(v)) {
			msg << "must be an integer, got " << v;
			throw scenario_error(msg.str());
		}
		f->set(target, v);
	}
}

#define OA_FIELD(T, member, lo, hi, lo_open, integer, doc)                                         \
	field<T>                                                                                   \
	{                                                                                          \
#member, lo, hi, lo_open, integer,                                                 \
			[](T &t, double v) { t.member = static_cast<decltype(t.member)>(v); },     \
			[](const T &t) { return static_cast<double>(t.member); }, doc               \
	}

template <class T> std::vector<override_field_info> infos(const std::vector<field<T>> &fields)
{
	const T defaults{};
	std::vector<override_field_info> out;
	for (const auto &f : fields) {
		out.push_back({f.name, f.lo, f.hi, f.lo_open, f.integer, f.get(defaults), f.doc});
	}
	return out;
}

const std::vector<field<optics>> &optics_fields()
{
	static const std::vector<field<optics>> fields = {
	    OA_FIELD(optics, mount_x_m, 0.0, 2.0, false, false,
		     "camera and projector ahead of the vehicle centre, m"),
	    OA_FIELD(optics, camera_z_m, 0.0, 2.0, true, false, "camera height above the floor, m"),
	    OA_FIELD(optics, camera_pitch_deg, -45.0, 45.0, false, false,
		     "camera pitch, degrees, positive up"),
	    OA_FIELD(optics, camera_hfov_deg, 5.0, 120.0, true, false,
		     "camera horizontal field of view, degrees"),
	    OA_FIELD(optics, camera_vfov_deg, 5.0, 120.0, true, false,
		     "camera vertical field of view, degrees"),
	    OA_FIELD(optics, projector_z_m, 0.0, 3.0, true, false,
		     "projector height above the floor (above the camera), m"),
	    OA_FIELD(optics, projector_pitch_deg, -89.0, 0.0, false, false,
		     "projector pitch, degrees, negative down"),
	    OA_FIELD(optics, projector_vfov_deg, 1.0, 90.0, true, false,
		     "projector vertical beam angle, degrees"),
	    OA_FIELD(optics, projector_hfov_deg, 5.0, 120.0, true, false,
		     "projector horizontal beam angle, degrees"),
	    OA_FIELD(optics, letterbox_row0, 0.0, 255.0, false, true,
		     "first frame row the firmware reads, px"),
	    OA_FIELD(optics, letterbox_rows, 1.0, 256.0, false, true,
		     "letterbox rows the firmware reads, px"),
	    OA_FIELD(optics, code_period_px, 2.0, 64.0, true, false,
		     "code period in the image at the detection range, px"),
	};
	return fields;
}

} // namespace

std::vector<override_field_info> optics_override_fields()
{
	return infos(optics_fields());
}

optics scenario_optics(const scenario &sc)
{
	const auto &fields = optics_fields();
	optics o;
	apply(o, sc.overrides_optics, fields, sc.source + ": overrides.optics");
	if (o.letterbox_row0 + o.letterbox_rows > frame_height_px) {
		throw scenario_error(sc.source + ": overrides.optics.letterbox_rows: rows " +
				     std::to_string(o.letterbox_row0) + ".." +
				     std::to_string(o.letterbox_row0 + o.letterbox_rows - 1) +
				     " lie outside the frame's rows 0..255");
	}
	return o;
}

namespace
{

const std::vector<field<render_params>> &render_fields()
{
	using R = render_params;
	static const std::vector<field<R>> fields = {
	    OA_FIELD(R, ambient, 0.0, 100.0, false, false, "ambient irradiance, relative units"),
	    OA_FIELD(R, projector_irradiance_1m, 0.0, 1000.0, false, false,
		     "projector irradiance at 1 m, clear mask, square to the beam, relative units"),
	    OA_FIELD(R, background_albedo, 0.0, 1.0, false, false,
		     "what a ray that hits nothing sees (far walls), albedo 0..1"),
	    OA_FIELD(R, projector_width_px, 16.0, 8192.0, false, true,
		     "projector mask width, mask px"),
	    OA_FIELD(R, projector_height_px, 2.0, 4096.0, false, true,
		     "projector mask height, mask px"),
	    OA_FIELD(R, mask_bar_frac, 0.0, 0.45, true, false,
		     "each bright bar of the code, fraction of a period"),
	    OA_FIELD(R, mask_gap_frac, 0.0, 0.45, true, false,
		     "narrow dark gap between the two bars, fraction of a period"),
	    OA_FIELD(R, mask_dark_transmission, 0.0, 1.0, false, false,
		     "transmission of the dark parts of the slide, 0..1"),
	    OA_FIELD(R, projector_blur_px, 0.0, 20.0, false, false,
		     "projector defocus (sigma), mask px"),
	    OA_FIELD(R, period_reference_m, 0.1, 5.0, false, false,
		     "distance at which the code period is code_period_px in the image, m"),
	    OA_FIELD(R, supersample, 1.0, 8.0, false, true,
		     "sub-rays per pixel along each axis (box filtered), count"),
	    OA_FIELD(R, optics_blur_px, 0.0, 10.0, false, false,
		     "horizontal lens blur (sigma), camera px; 0 for none"),
	    OA_FIELD(R, noise_grey, 0.0, 50.0, false, false,
		     "sensor noise (standard deviation), grey levels"),
	    OA_FIELD(R, iris_target_grey, 0.0, 255.0, true, false,
		     "mean grey the auto-iris holds, grey levels"),
	    OA_FIELD(R, iris_settle_s, 0.0, 10.0, true, false,
		     "auto-iris settling time (30x light step to 5 %), s"),
	    OA_FIELD(R, iris_gain_min, 0.0, 1e6, true, false,
		     "auto-iris gain fully closed, grey levels per unit radiance"),
	    OA_FIELD(R, iris_gain_max, 0.0, 1e6, true, false,
		     "auto-iris gain fully open (darkness), grey levels per unit radiance"),
	    OA_FIELD(R, iris_start_settled, 0.0, 1.0, false, true,
		     "1: the first frame at the settled exposure, 0: at iris_initial_gain, bool"),
	    OA_FIELD(R, iris_initial_gain, 0.0, 1e6, true, false,
		     "auto-iris gain of the first frame when not settled, grey levels per unit "
		     "radiance"),
	    OA_FIELD(R, bars_period_m, 0.001, 1.0, false, false,
		     "uniform_bars texture: one bright + one dark bar, m"),
	    OA_FIELD(R, bars_contrast, 0.0, 1.0, false, false,
		     "uniform_bars: dark bar albedo = (1 - contrast) * bright, 0..1"),
	    OA_FIELD(R, text_height_m, 0.005, 1.0, false, false, "text texture: cap height, m"),
	};
	return fields;
}

} // namespace

std::vector<override_field_info> render_override_fields()
{
	return infos(render_fields());
}

render_params scenario_render_params(const scenario &sc)
{
	using R = render_params;
	const auto &fields = render_fields();
	R p;
	apply(p, sc.overrides_render, fields, sc.source + ": overrides.render");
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
