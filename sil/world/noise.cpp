// The world's noise model (sil/world/noise.hpp). The presets' values and their reasoning are
// in sil/README.md, "Noise model".
#include "world/noise.hpp"

#include <algorithm>
#include <cmath>

namespace oa::sil
{

std::uint64_t splitmix64(std::uint64_t x)
{
	x += 0x9E3779B97F4A7C15ULL;
	x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
	x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
	return x ^ (x >> 31);
}

std::uint64_t fnv1a64(const std::string &name)
{
	std::uint64_t h = 0xCBF29CE484222325ULL;
	for (const unsigned char c : name) {
		h ^= c;
		h *= 0x100000001B3ULL;
	}
	return h;
}

std::uint64_t noise_stream_seed(std::uint64_t run_seed, const std::string &name)
{
	return splitmix64(run_seed ^ fnv1a64(name));
}

std::uint64_t noise_rng::next()
{
	const std::uint64_t out = splitmix64(state_);
	state_ += 0x9E3779B97F4A7C15ULL;
	return out;
}

double noise_rng::uniform()
{
	return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0);
}

double noise_rng::normal()
{
	const double u1 = (static_cast<double>(next() >> 11) + 1.0) * (1.0 / 9007199254740993.0);
	const double u2 = uniform();
	return std::sqrt(-2.0 * std::log(u1)) * std::cos(6.283185307179586 * u2);
}

const field_table<noise_params> &noise_param_fields()
{
	using P = noise_params;
	static const field_table<P> table{
	    P{},
	    {
		member_field("wheel_diameter_ratio_sigma", &P::wheel_diameter_ratio_sigma, 0.0,
			     0.05, "right/left wheel diameter ratio - 1, std dev (one draw), 1"),
		member_field("slip_sigma", &P::slip_sigma, 0.0, 0.2,
			     "per-wheel slip fraction std dev (Gauss-Markov process), fraction"),
		member_field("slip_tau_s", &P::slip_tau_s, 0.001, 60.0,
			     "correlation time of the slip process, s"),
		member_field("lateral_mu_sigma", &P::lateral_mu_sigma, 0.0, 0.5,
			     "floor friction: relative std dev of lateral_mu (one draw), 1"),
		member_field("caster_drag_sigma", &P::caster_drag_sigma, 0.0, 0.9,
			     "relative std dev of both caster drags (one draw), 1"),
		member_field("host_pickup_noise_m", &P::host_pickup_noise_m, 0.0, 0.05,
			     "wire pick-up white noise per host cycle, std dev, m"),
		member_field("host_pickup_bias_m", &P::host_pickup_bias_m, 0.0, 0.05,
			     "wire pick-up offset (mounting), std dev (one draw), m"),
		member_field("host_speed_sigma", &P::host_speed_sigma, 0.0, 0.3,
			     "relative std dev of the host's speed (one draw), 1"),
		member_field("camera_noise_grey", &P::camera_noise_grey, 0.0, 50.0,
			     "added sensor noise per pixel, std dev, grey levels"),
		member_field("camera_gain_sigma", &P::camera_gain_sigma, 0.0, 0.5,
			     "relative std dev of the camera gain (one draw), 1"),
		member_field("obstacle_xy_sigma_m", &P::obstacle_xy_sigma_m, 0.0, 0.5,
			     "obstacle placement std dev, each axis (one draw each), m"),
		member_field("obstacle_yaw_sigma_deg", &P::obstacle_yaw_sigma_deg, 0.0, 45.0,
			     "box yaw std dev (one draw each), degrees"),
	    }};
	return table;
}

const noise_params &realistic_noise_params()
{
	static const noise_params p = [] {
		noise_params r;
		r.wheel_diameter_ratio_sigma = 0.001;
		r.slip_sigma = 0.003;
		r.slip_tau_s = 0.5;
		r.lateral_mu_sigma = 0.15;
		r.caster_drag_sigma = 0.25;
		r.host_pickup_noise_m = 0.002;
		r.host_pickup_bias_m = 0.002;
		r.host_speed_sigma = 0.02;
		r.camera_noise_grey = 2.0;
		r.camera_gain_sigma = 0.05;
		r.obstacle_xy_sigma_m = 0.01;
		r.obstacle_yaw_sigma_deg = 2.0;
		return r;
	}();
	return p;
}

noise_params make_noise_params(const std::string &preset, const override_map &overrides,
			       const std::string &source)
{
	noise_params p;
	if (preset == "realistic") {
		p = realistic_noise_params();
	} else if (preset != "none") {
		throw scenario_error(
		    source + ": world.noise: must be one of none, realistic, got '" + preset + "'");
	}
	apply_fields(p, overrides, noise_param_fields(), source + ": world.noise_overrides");
	return p;
}

namespace
{

// One draw of a stream: the first normal deviate of stream `name`.
double draw(std::uint64_t run_seed, const std::string &name)
{
	noise_rng r(noise_stream_seed(run_seed, name));
	return r.normal();
}

// A relative factor 1 + sigma * N(0, 1), kept within [0.05, 3] (a physical quantity stays
// positive whatever sigma is set to).
double factor(std::uint64_t run_seed, const std::string &name, double sigma)
{
	if (sigma <= 0.0) {
		return 1.0;
	}
	return std::clamp(1.0 + sigma * draw(run_seed, name), 0.05, 3.0);
}

} // namespace

noise_model::noise_model(const scenario &sc, std::uint64_t run_seed)
    : p_(make_noise_params(sc.world_noise, sc.world_noise_overrides, sc.source)), seed_(run_seed),
      pickup_rng_(noise_stream_seed(run_seed, "host_pickup_noise")),
      guidance_rng_(noise_stream_seed(run_seed, "guidance_pickup_noise")),
      camera_rng_(noise_stream_seed(run_seed, "camera_noise"))
{
	for (const auto &f : noise_param_fields().fields) {
		if (f.name != "slip_tau_s" && f.get(p_) != 0.0) {
			active_ = true;
		}
	}
	wheel_ratio_ = factor(run_seed, "wheel_diameter_ratio", p_.wheel_diameter_ratio_sigma);
	lateral_mu_factor_ = factor(run_seed, "lateral_mu", p_.lateral_mu_sigma);
	caster_factor_ = factor(run_seed, "caster_drag", p_.caster_drag_sigma);
	host_speed_factor_ = factor(run_seed, "host_speed", p_.host_speed_sigma);
	camera_gain_ = factor(run_seed, "camera_gain", p_.camera_gain_sigma);
	if (p_.host_pickup_bias_m > 0.0) {
		pickup_bias_m_ = p_.host_pickup_bias_m * draw(run_seed, "host_pickup_bias");
	}
}

scenario noise_model::perturb(const scenario &sc) const
{
	scenario out = sc;
	if (p_.obstacle_xy_sigma_m <= 0.0 && p_.obstacle_yaw_sigma_deg <= 0.0) {
		return out;
	}
	noise_rng r(noise_stream_seed(seed_, "obstacle_pose"));
	for (auto &o : out.obstacles) {
		// three draws per obstacle whatever is on, so that obstacle k's jitter does not
		// depend on which of the two parameters is set
		const double dx = p_.obstacle_xy_sigma_m * r.normal();
		const double dy = p_.obstacle_xy_sigma_m * r.normal();
		const double dyaw = p_.obstacle_yaw_sigma_deg * r.normal();
		o.x_m += dx;
		o.y_m += dy;
		for (auto &q : o.points_m) {
			q[0] += dx;
			q[1] += dy;
		}
		for (auto &wp : o.motion) {
			wp.x_m += dx;
			wp.y_m += dy;
		}
		if (o.shape == shape_kind::box) {
			o.yaw_deg += dyaw;
		}
	}
	return out;
}

void noise_model::perturb(vehicle_params &vp) const
{
	if (!active_) {
		return;
	}
	vp.wheel_diameter_ratio *= wheel_ratio_;
	if (p_.slip_sigma > 0.0) {
		vp.slip_sigma = p_.slip_sigma;
		vp.slip_tau_s = p_.slip_tau_s;
	}
	vp.lateral_mu *= lateral_mu_factor_;
	vp.caster_drag_n_s_m *= caster_factor_;
	vp.caster_drag_n_m_s *= caster_factor_;
}

std::uint64_t noise_model::world_seed(std::uint64_t run_seed) const
{
	return active_ ? noise_stream_seed(run_seed, "slip") : run_seed;
}

double noise_model::host_speed_m_s(double nominal) const
{
	return active_ ? nominal * host_speed_factor_ : nominal;
}

double noise_model::pickup_y_m(double true_y_m)
{
	if (p_.host_pickup_noise_m <= 0.0 && p_.host_pickup_bias_m <= 0.0) {
		return true_y_m;
	}
	double e = pickup_bias_m_;
	if (p_.host_pickup_noise_m > 0.0) {
		e += p_.host_pickup_noise_m * pickup_rng_.normal();
	}
	return true_y_m + e;
}

double noise_model::guidance_y_m(double true_y_m)
{
	if (p_.host_pickup_noise_m <= 0.0 && p_.host_pickup_bias_m <= 0.0) {
		return true_y_m;
	}
	double e = pickup_bias_m_;
	if (p_.host_pickup_noise_m > 0.0) {
		e += p_.host_pickup_noise_m * guidance_rng_.normal();
	}
	return true_y_m + e;
}

void noise_model::apply_camera(frame &f, int row0, int row1)
{
	if (p_.camera_noise_grey <= 0.0 && camera_gain_ == 1.0) {
		return;
	}
	row0 = std::max(row0, 0);
	row1 = std::min(row1, frame_height_px - 1);
	for (int r = row0; r <= row1; ++r) {
		std::uint8_t *px = f.row(r);
		for (int c = 0; c < frame_width_px; ++c) {
			double v = camera_gain_ * px[c];
			if (p_.camera_noise_grey > 0.0) {
				v += p_.camera_noise_grey * camera_rng_.normal();
			}
			px[c] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
		}
	}
}

} // namespace oa::sil
