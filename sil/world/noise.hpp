// The world's noise model (sil/README.md, "Noise model"): what makes the run's seed matter.
//
// A scenario opts in with `"world": {"noise": "realistic"}` and may set any parameter with
// `"world": {"noise_overrides": {"<name>": value}}` (names and ranges: sil/scenario/schema.json,
// the same table as noise_param_fields()). Without a `world` block, or with "noise": "none"
// and no overrides, every parameter is zero and the run is exactly what it was before the
// noise model existed (bit-identical summaries).
//
// Streams: each parameter draws from its own random stream, seeded with
//   stream_seed = splitmix64(run_seed ^ fnv1a64(stream name))
// so that adding a parameter (a new name) never reshuffles the draws of the others, and the
// same scenario + seed always gives the same draws. The generator is splitmix64 itself
// (Steele, Lea, Flood 2014), normals by Box-Muller written out (no library distribution, so
// results do not depend on the standard library's implementation).
#pragma once

#include "camera/camera.hpp"
#include "common/fields.hpp"
#include "scenario/scenario.hpp"
#include "world/vehicle.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace oa::sil
{

// splitmix64's output function applied to x (a bijective 64-bit mix).
std::uint64_t splitmix64(std::uint64_t x);
// FNV-1a, 64 bit, of the bytes of `name`: the stream id of a named stream.
std::uint64_t fnv1a64(const std::string &name);
// The seed of stream `name` for run seed `run_seed`: splitmix64(run_seed ^ fnv1a64(name)).
std::uint64_t noise_stream_seed(std::uint64_t run_seed, const std::string &name);

// A splitmix64 random stream.
class noise_rng
{
      public:
	explicit noise_rng(std::uint64_t seed) : state_(seed)
	{
	}
	std::uint64_t next();
	double uniform(); // [0, 1)
	double normal();  // standard normal deviate

      private:
	std::uint64_t state_;
};

// Every parameter is a standard deviation (or a fraction) and 0 means "off".
struct noise_params {
	double wheel_diameter_ratio_sigma =
	    0.0;			// right/left diameter ratio - 1, std dev (one draw)
	double slip_sigma = 0.0;	// per-wheel slip fraction std dev (Gauss-Markov process)
	double slip_tau_s = 0.5;	// its correlation time
	double lateral_mu_sigma = 0.0;	// floor friction: relative std dev of lateral_mu (one draw)
	double caster_drag_sigma = 0.0; // relative std dev of both caster drags (one draw)
	double host_pickup_noise_m = 0.0; // wire pick-up white noise per host cycle, std dev
	double host_pickup_bias_m = 0.0;  // wire pick-up offset (mounting), std dev (one draw)
	double host_speed_sigma = 0.0;	  // relative std dev of the host's speed (one draw)
	double camera_noise_grey = 0.0;	  // added sensor noise, grey levels std dev, per pixel
	double camera_gain_sigma = 0.0;	  // relative std dev of the camera gain (one draw)
	double obstacle_xy_sigma_m = 0.0; // obstacle placement std dev, each axis (one draw each)
	double obstacle_yaw_sigma_deg = 0.0; // box yaw std dev (one draw each)
};

// Every parameter (world.noise_overrides.<name>), in declaration order, with its range and doc
// (sil/common/fields.hpp); its defaults are the "none" preset.
const field_table<noise_params> &noise_param_fields();

// The "realistic" preset (its values and their reasoning: sil/README.md, "Noise model").
const noise_params &realistic_noise_params();

// The parameters of a preset ("none" or "realistic") with the overrides applied in order.
// Throws scenario_error naming "world.noise" or "world.noise_overrides.<name>".
noise_params make_noise_params(const std::string &preset, const override_map &overrides,
			       const std::string &source);

// The noise of one run: draws the constant perturbations from the run seed at construction;
// the processes (pick-up noise, camera noise) advance their own streams on each call.
class noise_model
{
      public:
	noise_model(const scenario &sc, std::uint64_t run_seed);

	// Whether any parameter is non-zero (if not, every method below is the identity).
	bool active() const
	{
		return active_;
	}
	const noise_params &params() const
	{
		return p_;
	}

	// The scenario with the obstacles jittered (x, y of every obstacle and its motion; box
	// yaw). The identity when obstacle jitter is off.
	scenario perturb(const scenario &sc) const;
	// The vehicle with its drawn wheel-diameter ratio, slip, friction and caster drags.
	void perturb(vehicle_params &vp) const;
	// The seed the world's slip process runs on: run_seed when the noise is off (as before),
	// else the "slip" stream.
	std::uint64_t world_seed(std::uint64_t run_seed) const;
	// The host's speed, with its drawn variation.
	double host_speed_m_s(double nominal) const;
	// The lateral offset the pick-up reports this host cycle for the true one (bias + white
	// noise added; exactly the true one when the noise is off).
	double pickup_y_m(double true_y_m);
	// The same pick-up as the unit's guidance sensor reads it (sil/README.md): the same bias,
	// white noise of the same deviation from its own stream ("guidance_pickup_noise"), so
	// that reading it never changes the host's draws.
	double guidance_y_m(double true_y_m);
	// Applies gain and sensor noise to rows row0..row1 (inclusive) of a camera frame.
	void apply_camera(frame &f, int row0, int row1);

      private:
	noise_params p_;
	bool active_ = false;
	std::uint64_t seed_;
	double wheel_ratio_ = 1.0, lateral_mu_factor_ = 1.0, caster_factor_ = 1.0;
	double host_speed_factor_ = 1.0, pickup_bias_m_ = 0.0, camera_gain_ = 1.0;
	noise_rng pickup_rng_;
	noise_rng guidance_rng_;
	noise_rng camera_rng_;
};

} // namespace oa::sil
