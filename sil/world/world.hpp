// The Box2D world of the harness: the vehicle of DESIGN.md section 4 seen from above (gravity
// off; x along the guide path, y to the left), static and moving obstacles, walls, and contact
// recording. One fixed physics step (1 ms by default) on integer nanoseconds of simulated time.
//
// The vehicle is one dynamic body (length x width, mass, inertia) with two drive wheels on the
// axle through its centre and idling casters. Each wheel pushes the body along its heading
// with the torque the motor model gives it, divided by the wheel's radius; its lateral
// (side-slip) velocity is removed each step with a friction-limited impulse, as in the usual
// Box2D top-down car. The wheels roll: each turns with the ground speed at its contact point
// over its own radius (the right wheel's diameter is wheel_diameter_ratio times the left's),
// and a seeded slip process (slip_sigma, slip_tau_s) makes each encoder see a little more or
// less than the ground moved, so dead reckoning drifts as thesis 9.4 describes.
#pragma once

#include "camera/camera.hpp"
#include "scenario/scenario.hpp"
#include "world/vehicle.hpp"

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace oa::sil
{

// A touch between the vehicle and something else.
struct contact_record {
	std::int64_t t_ns = 0;
	int obstacle = -1;		 // index into scenario obstacles, or -1 for a wall
	int wall = -1;			 // index into scenario walls, or -1
	std::array<double, 2> where_m{}; // world contact point
	std::string detail;		 // "obstacles[0] (box)", "walls[1]"
};

// Scene geometry (footprints, motion) comes from the scenario: obstacle_footprint(),
// obstacle_offset_at(), wall_footprint() (scenario.hpp) and scenario_scene() (scene.hpp).

class world
{
      public:
	// Builds the world at t = 0 with the vehicle at the scenario's start pose. Throws
	// std::invalid_argument for geometry Box2D cannot hold (a degenerate polygon).
	world(const vehicle_params &vp, const scenario &sc, std::uint64_t seed,
	      std::int64_t step_ns = 1'000'000);
	~world();
	world(const world &) = delete;
	world &operator=(const world &) = delete;

	// Force drive: torque at wheel `w` (0 left, 1 right) about its axle, N m, + drives
	// forward; held until set again. The body moves under the wheels' forces; the wheels roll.
	void set_wheel_torque(int w, double torque_nm);
	// Speed drive: wheel `w` turns at omega (rad/s, + forward), as a worm gearbox that cannot
	// be back-driven imposes; the body follows the wheels' ground speeds without side slip
	// (rolling with each wheel's own radius, less the seeded slip). Once used, the world stays
	// in speed drive. The simulation loop drives the world this way, from the motor models.
	void set_wheel_speed(int w, double omega_rad_s);
	// The resisting force of the casters on wheel w's share of the vehicle, as a torque at
	// that wheel, N m, + opposing forward rotation (the load the motor model sees).
	double wheel_load_torque_nm(int w) const;
	// Advances one physics step.
	void step();

	std::int64_t time_ns() const
	{
		return t_ns_;
	}
	std::int64_t step_ns() const
	{
		return step_ns_;
	}
	pose2d pose() const;
	double forward_speed_m_s() const;
	double lateral_speed_m_s() const;
	double yaw_rate_rad_s() const;
	// Wheel rotation as its encoder sees it (slip included), radians since t = 0, + forward.
	double wheel_angle_rad(int w) const
	{
		return wheel_angle_rad_[static_cast<size_t>(w)];
	}
	// Its rate over the last step, rad/s (what the motor's back-EMF sees, times gear_ratio).
	double wheel_omega_rad_s(int w) const
	{
		return wheel_omega_[static_cast<size_t>(w)];
	}
	// Ground speed at the wheel's contact point, m/s, + forward.
	double wheel_ground_speed_m_s(int w) const
	{
		return wheel_ground_[static_cast<size_t>(w)];
	}
	// Position of wheel w's contact point in the world.
	std::array<double, 2> wheel_position_m(int w) const;

	bool in_contact() const
	{
		return !contacts_.empty();
	}
	const std::vector<contact_record> &contacts() const
	{
		return contacts_;
	}

	// What the camera sees now: every obstacle (at its current place) and wall as a prism,
	// the floor markings as patches.
	scene scene_now() const;
	// Each obstacle's reference point now (DESIGN.md SIM_TRUTH "obstacle poses").
	std::vector<pose2d> obstacle_poses() const;

	const vehicle_params &params() const
	{
		return vp_;
	}

      private:
	void step_speed_drive(double dt, const double radius[2]);
	struct impl;
	std::unique_ptr<impl> impl_;
	vehicle_params vp_;
	const scenario &sc_;
	std::int64_t step_ns_;
	std::int64_t t_ns_ = 0;
	std::array<double, 2> torque_{};
	std::array<double, 2> speed_cmd_{};
	bool speed_drive_ = false;
	std::array<double, 2> wheel_angle_rad_{};
	std::array<double, 2> wheel_omega_{};
	std::array<double, 2> wheel_ground_{};
	std::array<double, 2> slip_{};
	std::vector<contact_record> contacts_;
};

} // namespace oa::sil
