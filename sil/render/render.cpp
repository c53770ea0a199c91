// The structured-light renderer: see render.hpp for the model and sil/README.md for its
// parameters and the numbers it gives.
#include "render/render.hpp"
#include "common/units.hpp"
#include "imageio/image_file.hpp"

#include "render/geometry.hpp"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace oa::sil
{

using namespace render_geom;

namespace
{

const std::map<std::string, material_props> &materials()
{
	// Lambertian albedo of each material of DESIGN.md section 5, with a Phong lobe for the
	// shiny ones. matt_black is the thesis' lustreless radiator part (about 3 %), gloss_white
	// its gloss white board.
	static const std::map<std::string, material_props> m = {
	    {"matt_black", {0.03, 0.0, 1.0}}, {"cardboard", {0.45, 0.0, 1.0}},
	    {"wood", {0.35, 0.02, 5.0}},      {"steel", {0.45, 0.35, 12.0}},
	    {"copper", {0.40, 0.30, 10.0}},   {"plastic", {0.55, 0.08, 20.0}},
	    {"painted", {0.60, 0.04, 15.0}},  {"gloss_white", {0.85, 0.50, 40.0}},
	};
	return m;
}

// splitmix64: a tiny, portable mixing function; the noise is the same on every platform and
// library version (std:: distributions are not).
std::uint64_t mix64(std::uint64_t x)
{
	x += 0x9E3779B97F4A7C15ull;
	x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
	x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
	return x ^ (x >> 31);
}

double uniform01(std::uint64_t h)
{
	return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

// Approximately normal deviate of unit variance (Irwin-Hall, 4 uniforms), from one key.
double gauss(std::uint64_t key)
{
	double s = 0.0;
	for (std::uint64_t k = 0; k < 4; ++k) {
		key = mix64(key + k);
		s += uniform01(key);
	}
	return (s - 2.0) * std::sqrt(3.0);
}

double schlick(double cos_i, double f0)
{
	const double c = std::clamp(cos_i, 0.0, 1.0);
	return f0 + (1.0 - f0) * std::pow(1.0 - c, 5.0);
}

} // namespace

material_props material(const std::string &name)
{
	const auto &m = materials();
	const auto it = m.find(name);
	if (it == m.end()) {
		throw std::invalid_argument("unknown material '" + name + "'");
	}
	return it->second;
}

bool is_material(const std::string &name)
{
	return materials().count(name) != 0;
}

double code_mask_period_px(const optics &o, const render_params &p)
{
	// Mask pixels per camera pixel at the centre column, on a face square to the view at
	// period_reference_m, at the letterbox's centre row; times the wanted period. The point
	// need not be lit (the thesis optics light the letterbox only nearer than 0.90 m): the
	// projection is the same inside and outside the frustum.
	unit_geometry g(o);
	const double face_x = o.mount_x_m + p.period_reference_m;
	const double v = o.letterbox_row0 + 0.5 * o.letterbox_rows;
	auto mask_u = [&](double u) -> std::optional<double> {
		const ray r = g.camera_ray(u, v);
		if (r.dir.x <= 1e-9) {
			return std::nullopt;
		}
		const double t = (face_x - r.origin.x) / r.dir.x;
		const vec3 pt = r.origin + t * r.dir;
		const auto pp =
		    g.projector_pixel(pt, p.projector_width_px, p.projector_height_px, false);
		if (!pp) {
			return std::nullopt;
		}
		return (*pp)[0];
	};
	const auto a = mask_u(0.5 * frame_width_px - 4.0);
	const auto b = mask_u(0.5 * frame_width_px + 4.0);
	double per_cam_px = 0.0;
	if (a && b) {
		per_cam_px = std::fabs(*b - *a) / 8.0;
	} else {
		// The reference face is behind the projector: fall back to the ratio of the
		// focal lengths, still a well-defined mask.
		per_cam_px = (0.5 * p.projector_width_px /
			      std::tan(0.5 * o.projector_hfov_deg * units::pi / 180.0)) /
			     g.fx();
	}
	return o.code_period_px * per_cam_px;
}

struct rendered_camera::impl {
	optics o;
	render_params p;
	std::uint64_t seed;
	unit_geometry geom;
	cv::Mat mask;	  // CV_32F transmission 0..1, projector_height_px x projector_width_px
	cv::Mat text_tex; // CV_32F ink 0..1
	double text_tex_w_m = 0.0;
	double text_tex_h_m = 0.0;
	double period_px = 0.0;
	// Auto-iris state.
	bool started = false;
	double gain = 1.0;
	double last_t_s = 0.0;
	double last_mean = 0.0;

	impl(const optics &o_, const render_params &p_, std::uint64_t seed_)
	    : o(o_), p(p_), seed(seed_), geom(o_)
	{
		validate();
		period_px = compute_mask_period();
		build_mask();
		build_text_texture();
	}

	void validate() const
	{
		if (p.projector_width_px < 16 || p.projector_height_px < 2 || p.supersample < 1 ||
		    p.supersample > 8 || p.mask_bar_frac <= 0.0 || p.mask_gap_frac <= 0.0 ||
		    2.0 * p.mask_bar_frac + p.mask_gap_frac >= 1.0 || p.iris_settle_s <= 0.0 ||
		    p.iris_gain_min <= 0.0 || p.iris_gain_max < p.iris_gain_min ||
		    p.iris_target_grey <= 0.0 || o.code_period_px <= 0.0) {
			throw std::invalid_argument("render_params: value out of range");
		}
	}

	double compute_mask_period() const
	{
		return code_mask_period_px(o, p);
	}

	void build_mask()
	{
		const int over = 8;
		const int w = p.projector_width_px;
		cv::Mat hi(1, w * over, CV_32F);
		const double period = period_px * over;
		const double centre = 0.5 * w * over;
		for (int i = 0; i < hi.cols; ++i) {
			double ph = std::fmod((i + 0.5 - centre) / period, 1.0);
			if (ph < 0.0) {
				ph += 1.0;
			}
			const bool bright =
			    ph < p.mask_bar_frac || (ph >= p.mask_bar_frac + p.mask_gap_frac &&
						     ph < 2.0 * p.mask_bar_frac + p.mask_gap_frac);
			hi.at<float>(0, i) =
			    bright ? 1.0f : static_cast<float>(p.mask_dark_transmission);
		}
		cv::Mat row;
		cv::resize(hi, row, cv::Size(w, 1), 0, 0, cv::INTER_AREA);
		cv::repeat(row, p.projector_height_px, 1, mask);
		if (p.projector_blur_px > 0.0) {
			cv::GaussianBlur(mask, mask, cv::Size(0, 0), p.projector_blur_px,
					 p.projector_blur_px, cv::BORDER_REPLICATE);
		}
	}

	void build_text_texture()
	{
		// A printed label, tiled over the face: two lines of black text on the material.
		const int rows = 160;
		const int cols = 640;
		cv::Mat img(rows, cols, CV_8U, cv::Scalar(0));
		cv::putText(img, "FRAGILE  HANDLE WITH CARE", cv::Point(8, 62),
			    cv::FONT_HERSHEY_SIMPLEX, 1.4, cv::Scalar(255), 4, cv::LINE_AA);
		cv::putText(img, "LOT 4711  THIS WAY UP", cv::Point(8, 140),
			    cv::FONT_HERSHEY_SIMPLEX, 1.4, cv::Scalar(255), 4, cv::LINE_AA);
		img.convertTo(text_tex, CV_32F, 1.0 / 255.0);
		// FONT_HERSHEY_SIMPLEX at scale 1.4 has caps about 30 px tall.
		const double m_per_px = p.text_height_m / 30.0;
		text_tex_w_m = cols * m_per_px;
		text_tex_h_m = rows * m_per_px;
	}

	double mask_at(double u, double v) const
	{
		// Bilinear, pixel centres at +0.5.
		const double x = std::clamp(u - 0.5, 0.0, mask.cols - 1.0);
		const double y = std::clamp(v - 0.5, 0.0, mask.rows - 1.0);
		const int x0 = static_cast<int>(x);
		const int y0 = static_cast<int>(y);
		const int x1 = std::min(x0 + 1, mask.cols - 1);
		const int y1 = std::min(y0 + 1, mask.rows - 1);
		const double fx = x - x0;
		const double fy = y - y0;
		const double a = mask.at<float>(y0, x0) * (1 - fx) + mask.at<float>(y0, x1) * fx;
		const double b = mask.at<float>(y1, x0) * (1 - fx) + mask.at<float>(y1, x1) * fx;
		return a * (1 - fy) + b * fy;
	}

	double texture_factor(const solid &so, const hit &h) const
	{
		if (h.kind != hit_kind::side) {
			return 1.0;
		}
		if (so.texture == "uniform_bars") {
			double ph = std::fmod(h.face_s_m / p.bars_period_m, 1.0);
			return ph < 0.5 ? 1.0 : 1.0 - p.bars_contrast;
		}
		if (so.texture == "text") {
			double s = std::fmod(h.face_s_m, text_tex_w_m);
			double z = std::fmod(h.p.z, text_tex_h_m);
			const int c = std::clamp(static_cast<int>(s / text_tex_w_m * text_tex.cols),
						 0, text_tex.cols - 1);
			// Texture row 0 is the top of a tile.
			const int r =
			    std::clamp(static_cast<int>((1.0 - z / text_tex_h_m) * text_tex.rows),
				       0, text_tex.rows - 1);
			return 1.0 - 0.92 * text_tex.at<float>(r, c);
		}
		return 1.0;
	}

	// The scene of the current render call, prepared, with each solid's material.
	struct frame_scene {
		prepared_scene ps;
		std::vector<material_props> mats;
	};

	frame_scene prepare_frame(const scene &s) const
	{
		frame_scene fs{prepare(s), {}};
		for (const auto &so : s.solids) {
			fs.mats.push_back(is_material(so.material) ? material(so.material)
								   : material("painted"));
		}
		return fs;
	}

	// Radiance seen along ray r (unit direction), relative units.
	double shade(const frame_scene &fs, const ray &r, int depth) const
	{
		const scene &s = *fs.ps.s;
		const hit h = cast(fs.ps, r, 1e-9, 1e9, depth == 0);
		if (h.kind == hit_kind::none) {
			return p.ambient * p.background_albedo;
		}
		double albedo = s.floor_albedo;
		material_props mp{albedo, 0.0, 1.0};
		bool mirror = false;
		if (h.kind == hit_kind::floor) {
			if (h.index >= 0) {
				const auto &m = s.markings[static_cast<std::size_t>(h.index)];
				albedo = m.albedo;
				mirror = m.specular;
			}
			mp.albedo = albedo;
		} else {
			const solid &so = s.solids[static_cast<std::size_t>(h.index)];
			mp = fs.mats[static_cast<std::size_t>(h.index)];
			mp.albedo *= texture_factor(so, h);
		}
		double e_proj = 0.0; // projector irradiance through the mask, square to the beam
		vec3 l{};
		const vec3 pp = geom.projector_pos();
		const auto px = geom.projector_pixel(h.p, mask.cols, mask.rows);
		if (px) {
			const vec3 to_p = pp - h.p;
			const double d2 = dot(to_p, to_p);
			l = (1.0 / std::sqrt(d2)) * to_p;
			if (dot(h.n, l) > 0.0 && !occluded(fs.ps, pp, h.p)) {
				e_proj =
				    p.projector_irradiance_1m * mask_at((*px)[0], (*px)[1]) / d2;
			}
		}
		const double cos_i = e_proj > 0.0 ? dot(h.n, l) : 0.0;
		double out = mp.albedo * (p.ambient + e_proj * cos_i);
		if (e_proj > 0.0 && mp.specular > 0.0) {
			// Phong lobe about the mirror direction of the projector's light.
			const vec3 refl = 2.0 * cos_i * h.n - l;
			const double c = std::max(0.0, dot(refl, -1.0 * r.dir));
			out += mp.specular * e_proj * std::pow(c, mp.specular_exponent);
		}
		if (mirror && depth == 0) {
			// Spilt liquid: a film that mirrors the scene, Fresnel-weighted (water, F0
			// 2 %).
			const double fr = schlick(-r.dir.z, 0.02);
			ray rr{h.p, {r.dir.x, r.dir.y, -r.dir.z}};
			rr.origin.z = 1e-7;
			out = (1.0 - fr) * out + fr * shade(fs, rr, depth + 1);
		}
		return out;
	}

	// Auto-iris: meters the light falling on the CCD (a fixed sparse grid of the whole view,
	// unclipped: the thesis' iris responds to the average light, not to the video level),
	// then moves the exposure towards the target as a first-order loop in log exposure with
	// time constant iris_settle_s / 4, so that the thesis' test (dark to gloss white, a step
	// of about 30 times) comes within 5 % in about iris_settle_s.
	void meter(const frame_scene &s, double t_s)
	{
		double sum = 0.0;
		int n = 0;
		for (int v = 4; v < frame_height_px; v += 16) {
			for (int u = 4; u < frame_width_px; u += 8) {
				sum += shade(s, geom.camera_ray(u + 0.5, v + 0.5), 0);
				++n;
			}
		}
		const double mean_rad = sum / n;
		if (!started) {
			started = true;
			gain = p.iris_start_settled ? p.iris_target_grey / std::max(mean_rad, 1e-9)
						    : p.iris_initial_gain;
			gain = std::clamp(gain, p.iris_gain_min, p.iris_gain_max);
		} else if (t_s > last_t_s) {
			const double tau = p.iris_settle_s / 4.0;
			const double alpha = 1.0 - std::exp(-(t_s - last_t_s) / tau);
			const double err = std::log(p.iris_target_grey / std::max(last_mean, 1e-6));
			gain = std::clamp(gain * std::exp(alpha * err), p.iris_gain_min,
					  p.iris_gain_max);
		}
		last_mean = gain * mean_rad;
		last_t_s = t_s;
	}

	void render_row(const frame_scene &s, int v, double t_s, frame &out) const
	{
		const int ss = p.supersample;
		cv::Mat sub(ss, frame_width_px * ss, CV_64F);
		for (int j = 0; j < ss; ++j) {
			const double vv = v + (j + 0.5) / ss;
			for (int i = 0; i < frame_width_px * ss; ++i) {
				const double uu = (i + 0.5) / ss;
				sub.at<double>(j, i) = shade(s, geom.camera_ray(uu, vv), 0);
			}
		}
		cv::Mat row;
		cv::resize(sub, row, cv::Size(frame_width_px, 1), 0, 0, cv::INTER_AREA);
		if (p.optics_blur_px > 0.0) {
			const int k = 2 * static_cast<int>(std::ceil(3.0 * p.optics_blur_px)) + 1;
			cv::GaussianBlur(row, row, cv::Size(k, 1), p.optics_blur_px, 0.0,
					 cv::BORDER_REPLICATE);
		}
		const auto t_us = static_cast<std::uint64_t>(std::llround(t_s * 1e6));
		const std::uint64_t frame_key = mix64(seed ^ mix64(t_us));
		std::uint8_t *dst = out.row(v);
		for (int u = 0; u < frame_width_px; ++u) {
			const std::uint64_t key =
			    mix64(frame_key ^ static_cast<std::uint64_t>(v * frame_width_px + u));
			const double g = gain * row.at<double>(0, u) + p.noise_grey * gauss(key);
			dst[u] = static_cast<std::uint8_t>(std::clamp(std::lround(g), 0L, 255L));
		}
	}
};

rendered_camera::rendered_camera(const optics &o, const render_params &p, std::uint64_t seed)
    : d_(std::make_unique<impl>(o, p, seed))
{
}

rendered_camera::~rendered_camera() = default;

void rendered_camera::render(const scene &s, const pose2d &pose, double t_s, int rows_from,
			     int rows_to, frame &out)
{
	d_->geom.set_pose(pose);
	const auto fs = d_->prepare_frame(s);
	d_->meter(fs, t_s);
	const int a = std::max(0, rows_from);
	const int b = std::min(frame_height_px - 1, rows_to);
	for (int v = a; v <= b; ++v) {
		d_->render_row(fs, v, t_s, out);
	}
}

double rendered_camera::gain() const
{
	return d_->gain;
}

double rendered_camera::metered_grey() const
{
	return d_->last_mean;
}

double rendered_camera::mask_period_px() const
{
	return d_->period_px;
}

void rendered_camera::write_mask(const std::string &path) const
{
	cv::Mat img;
	d_->mask.convertTo(img, CV_8U, 255.0);
	if (!write_image_file(path, img)) {
		throw std::runtime_error("cannot write '" + path + "'");
	}
}

int rendered_lit_letterbox_columns(const scene &s, const pose2d &pose, const optics &o,
				   const render_params &p)
{
	unit_geometry g(o);
	g.set_pose(pose);
	const prepared_scene ps = prepare(s);
	int columns = 0;
	for (int u = 0; u < frame_width_px; ++u) {
		for (int v = o.letterbox_row0; v < o.letterbox_row0 + o.letterbox_rows; ++v) {
			const hit h = cast(ps, g.camera_ray(u + 0.5, v + 0.5), 1e-9, 1e9, true);
			if (h.kind != hit_kind::side && h.kind != hit_kind::top) {
				continue;
			}
			const vec3 to_p = g.projector_pos() - h.p;
			if (g.projector_pixel(h.p, p.projector_width_px, p.projector_height_px) &&
			    dot(h.n, to_p) > 0.0 && !occluded(ps, g.projector_pos(), h.p)) {
				++columns;
				break;
			}
		}
	}
	return columns;
}

std::unique_ptr<camera> make_rendered_camera(const optics &o, const render_params &p,
					     std::uint64_t seed)
{
	return std::make_unique<rendered_camera>(o, p, seed);
}

} // namespace oa::sil
