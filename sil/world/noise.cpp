// The world's noise model (sil/world/noise.hpp). The presets' values and their reasoning are
// in sil/README.md, "Noise model".
#include "world/noise.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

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

const std::vector<noise_param_field> &noise_param_fields()
{
	using p = noise_params;
	static const std::vector<noise_param_field> fields = {
	    {"wheel_diameter_ratio_sigma", &p::wheel_diameter_ratio_sigma, 0.0, 0.05, 0.001},
	    {"slip_sigma", &p::slip_sigma, 0.0, 0.2, 0.003},
	    {"slip_tau_s", &p::slip_tau_s, 0.001, 60.0, 0.5},
	    {"lateral_mu_sigma", &p::lateral_mu_sigma, 0.0, 0.5, 0.15},
	    {"caster_drag_sigma", &p::caster_drag_sigma, 0.0, 0.9, 0.25},
	    {"host_pickup_noise_m", &p::host_pickup_noise_m, 0.0, 0.05, 0.002},
	    {"host_pickup_bias_m", &p::host_pickup_bias_m, 0.0, 0.05, 0.002},
	    {"host_speed_sigma", &p::host_speed_sigma, 0.0, 0.3, 0.02},
	    {"camera_noise_grey", &p::camera_noise_grey, 0.0, 50.0, 2.0},
	    {"camera_gain_sigma", &p::camera_gain_sigma, 0.0, 0.5, 0.05},
	    {"obstacle_xy_sigma_m", &p::obstacle_xy_sigma_m, 0.0, 0.5, 0.01},
	    {"obstacle_yaw_sigma_deg", &p::obstacle_yaw_sigma_deg, 0.0, 45.0, 2.0},
	};
	return fields;
}

noise_params make_noise_params(const std::string &preset, const override_map &overrides,
			       const std::string &source)
{
	noise_params p;
	if (preset == "realistic") {
		for (const auto &f : noise_param_fields()) {
			p.*f.member = f.realistic;
		}
	} else if (preset != "none") {
		throw scenario_error(
		    source + ": world.noise: must be one of none, realistic, got '" + preset + "'");
	}
	for (const auto &kv : overrides) {
		const auto &fields = noise_param_fields();
		const auto it = std::find_if(fields.begin(), fields.end(),
					     [&](const auto &f) { return kv.first == f.name; });
		if (it == fields.end()) {
			throw scenario_error(source + ": world.noise_overrides." + kv.first +
					     ": unknown noise parameter");
		}
		if (!(kv.second >= it->min && kv.second <= it->max)) {
			std::ostringstream s;
			s << source << ": world.noise_overrides." << kv.first << ": must be in ["
			  << it->min << ", " << it->max << "], got " << kv.second;
			throw scenario_error(s.str());
		}
		p.*it->member = kv.second;
	}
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
	for (const auto &f : noise_param_fields()) {
		if (f.member != &noise_params::slip_tau_s && p_.*f.member != 0.0) {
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
