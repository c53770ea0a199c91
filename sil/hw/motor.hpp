// DC motor + 5:1 worm gearbox + 500-line quadrature encoder behind an H-bridge (thesis 7.4,
// appendix A4.2), the drive of one wheel of the experimental vehicle.
//
// Electrical model: armature resistance R and back-EMF constant Ke (= torque constant Kt, SI
// units); the inductance is neglected (its time constant is far below the 264 us sample
// period). The H-bridge is driven sign-magnitude from the HCTL-1100's PULSE and SIGN pins:
// while PULSE is high the supply is across the armature (polarity from SIGN); while it is low
// every transistor is off and, with no inductance, no current flows. Averaged over a step the
// armature current is therefore duty * (s * V - Ke * w) / R, with duty in [0, 1] and s = +/-1.
//
// Mechanical model at the motor shaft: inertia J (rotor, worm and whatever load the world
// does not simulate itself), Coulomb friction with stiction and viscous friction (the worm
// gear's losses), and a load torque from the world at the wheel, divided by the gear ratio.
// Integration: semi-implicit Euler; a speed that would cross zero under friction stops at zero.
//
// Encoder: on the worm (motor) shaft; 500 lines -> 2000 quadrature counts per motor revolution,
// 10000 per wheel revolution. Positive rotation is the direction a positive voltage drives; the
// board wires the encoder so that it counts up in that direction.
//
// The world can either apply a load torque (step(dt, wheel_load_torque_nm)) and read the shaft,
// or impose the wheel speed (impose_wheel_speed) and read the torque the motor produces.
#pragma once

#include "common/units.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>

namespace oa::sil::hw
{

// Defaults: the thesis gives only "350 W DC motors", the 5:1 worm gearboxes, 500-line encoders
// and an 80 kg vehicle (7.3, 7.4). The rest is chosen, not measured: a 24 V supply; Kt = Ke =
// 0.15 N m/A and R = 0.3 ohm (no-load 160 rad/s at the motor, about 1.2 m/s at the wheel; about
// 480 W peak electrical input at half speed); J = rotor 3e-4 plus half the vehicle reflected
// through the gear (40 kg x (38.9 mm)^2 / 25 = 2.4e-3); Coulomb 0.3 N m and viscous
// 0.01 N m s/rad for the worm gear's losses. With these the listing's tuning gives the moves
// the thesis calls "almost critically damped" (sil/README.md lists the benchmark's numbers).
struct dc_motor_params {
	double supply_v = 24.0;			// H-bridge supply
	double resistance_ohm = 0.3;		// armature resistance
	double torque_constant_nm_per_a = 0.15; // Kt; the back-EMF constant Ke (V s/rad) equals it
	double inertia_kg_m2 = 2.7e-3;		// at the motor shaft, including reflected load
	double coulomb_friction_nm = 0.3;	// at the motor shaft
	double viscous_friction_nm_s_per_rad = 0.01; // at the motor shaft
	double gear_ratio = 5.0;		     // motor revolutions per wheel revolution
	int encoder_lines = 500;		     // lines per motor revolution (x4 counts)
};

class dc_motor
{
      public:
	explicit dc_motor(const dc_motor_params &p = {});

	// Average signed duty of the H-bridge, -1..1 (clamped); + drives positive rotation.
	// Inline (with step() and encoder_counts()): the motor board calls them for each motor
	// every 32 clocks, 250 000 times per simulated second.
	void set_duty(double duty)
	{
		duty_ = std::isfinite(duty) ? std::clamp(duty, -1.0, 1.0) : 0.0;
	}
	double duty() const
	{
		return duty_;
	}

	// Advances the motor by dt_s seconds with @p wheel_load_torque_nm opposing positive wheel
	// rotation (a torque the world applies at the wheel; 0 when the world simulates nothing).
	void step(double dt_s, double wheel_load_torque_nm = 0.0)
	{
		step_with_shaft_load(dt_s, shaft_load_nm(wheel_load_torque_nm));
	}
	// The load step() takes at the shaft: wheel_load_torque_nm / gear ratio (0 for a
	// non-finite load). A caller stepping many times under one load computes it once.
	double shaft_load_nm(double wheel_load_torque_nm) const
	{
		if (!std::isfinite(wheel_load_torque_nm)) {
			wheel_load_torque_nm = 0.0;
		}
		return wheel_load_torque_nm / params_.gear_ratio;
	}
	// step() with the load already at the shaft (shaft_load_nm()). With no duty the armature
	// current is mag * (...) = +/-0 (or NaN) as the quotient by R would be: no division.
	void step_with_shaft_load(double dt_s, double shaft_load_nm)
	{
		if (!(dt_s > 0.0)) {
			return;
		}
		const dc_motor_params &p = params_;
		const double ke = p.torque_constant_nm_per_a;
		const double mag = std::fabs(duty_);
		const double v = duty_ >= 0.0 ? p.supply_v : -p.supply_v;
		const double emf = mag * (v - ke * speed_);
		current_ = mag == 0.0 ? emf : emf / p.resistance_ohm;

		if (imposed_wheel_speed_) {
			speed_ = std::isfinite(*imposed_wheel_speed_)
				     ? *imposed_wheel_speed_ * p.gear_ratio
				     : 0.0;
			angle_ += speed_ * dt_s;
			return;
		}

		const double drive =
		    current_ * ke - p.viscous_friction_nm_s_per_rad * speed_ - shaft_load_nm;
		if (speed_ == 0.0) {
			if (std::fabs(drive) <= p.coulomb_friction_nm) {
				return; // stiction holds the shaft
			}
			const double net = drive - std::copysign(p.coulomb_friction_nm, drive);
			speed_ = net / p.inertia_kg_m2 * dt_s;
		} else {
			const double net = drive - std::copysign(p.coulomb_friction_nm, speed_);
			const double next = speed_ + net / p.inertia_kg_m2 * dt_s;
			speed_ = (next > 0.0) != (speed_ > 0.0) ? 0.0 : next;
		}
		angle_ += speed_ * dt_s;
		if (!std::isfinite(angle_)) {
			angle_ = 0.0;
		}
	}

	// Makes the wheel turn at @p rad_s whatever the torque (the world owns the motion);
	// release_wheel_speed() hands the motion back to the motor's own dynamics.
	void impose_wheel_speed(double rad_s)
	{
		imposed_wheel_speed_ = rad_s;
	}
	void release_wheel_speed()
	{
		imposed_wheel_speed_.reset();
	}

	double shaft_angle_rad() const
	{
		return angle_;
	}
	double shaft_speed_rad_s() const
	{
		return speed_;
	}
	double wheel_angle_rad() const
	{
		return angle_ / params_.gear_ratio;
	}
	double wheel_speed_rad_s() const
	{
		return speed_ / params_.gear_ratio;
	}
	double current_a() const
	{
		return current_;
	}
	// Electromagnetic torque at the motor shaft.
	double motor_torque_nm() const
	{
		return current_ * params_.torque_constant_nm_per_a;
	}
	// The drive torque the wheel receives (motor torque times the gear ratio, friction-free).
	double wheel_drive_torque_nm() const
	{
		return motor_torque_nm() * params_.gear_ratio;
	}

	int counts_per_motor_rev() const
	{
		return 4 * params_.encoder_lines;
	}
	int counts_per_wheel_rev() const
	{
		return static_cast<int>(4 * params_.encoder_lines * params_.gear_ratio + 0.5);
	}
	// Encoder position: floor(shaft angle / 2 pi * counts per revolution). The last angle
	// and its count are kept: a shaft at rest (most chunks of a stop-and-go run) costs no
	// division.
	std::int64_t encoder_counts() const
	{
		if (angle_ == counted_angle_) {
			return counted_;
		}
		counted_angle_ = angle_;
		counted_ = counts_of(angle_);
		return counted_;
	}

	void set_shaft_angle(double rad)
	{
		angle_ = rad;
	}
	const dc_motor_params &params() const
	{
		return params_;
	}

      private:
	dc_motor_params params_;
	double duty_ = 0.0;
	double angle_ = 0.0;
	double speed_ = 0.0;
	double current_ = 0.0;
	std::optional<double> imposed_wheel_speed_;
	mutable double counted_angle_ = 0.0; // the angle encoder_counts() last converted
	mutable std::int64_t counted_ = 0;   // ... and its count (floor(0) = 0)

	std::int64_t counts_of(double angle_rad) const
	{
		const double c = std::floor(angle_rad / units::two_pi * counts_per_motor_rev());
		if (!std::isfinite(c)) {
			return 0;
		}
		// far beyond any run; keeps the conversion defined
		return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
	}
};

} // namespace oa::sil::hw
