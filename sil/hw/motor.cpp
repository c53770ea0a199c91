#include "hw/motor.hpp"
#include "common/units.hpp"

#include <algorithm>
#include <cmath>

namespace oa::sil::hw
{

namespace
{
using units::two_pi;
}

dc_motor::dc_motor(const dc_motor_params &p) : params_(p)
{
	if (!(params_.gear_ratio > 0.0)) {
		params_.gear_ratio = 1.0;
	}
	if (!(params_.inertia_kg_m2 > 0.0)) {
		params_.inertia_kg_m2 = 1e-6;
	}
	if (!(params_.resistance_ohm > 0.0)) {
		params_.resistance_ohm = 1e-3;
	}
	if (params_.encoder_lines < 1) {
		params_.encoder_lines = 1;
	}
}

void dc_motor::set_duty(double duty)
{
	duty_ = std::isfinite(duty) ? std::clamp(duty, -1.0, 1.0) : 0.0;
}

std::int64_t dc_motor::encoder_counts() const
{
	const double c = std::floor(angle_ / two_pi * counts_per_motor_rev());
	if (!std::isfinite(c)) {
		return 0;
	}
	// far beyond any run; keeps the conversion defined
	return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
}

void dc_motor::step(double dt_s, double wheel_load_torque_nm)
{
	if (!(dt_s > 0.0)) {
		return;
	}
	if (!std::isfinite(wheel_load_torque_nm)) {
		wheel_load_torque_nm = 0.0;
	}
	const dc_motor_params &p = params_;
	const double ke = p.torque_constant_nm_per_a;
	const double mag = std::fabs(duty_);
	const double v = duty_ >= 0.0 ? p.supply_v : -p.supply_v;
	current_ = mag * (v - ke * speed_) / p.resistance_ohm;

	if (imposed_wheel_speed_) {
		speed_ = std::isfinite(*imposed_wheel_speed_) ? *imposed_wheel_speed_ * p.gear_ratio
							      : 0.0;
		angle_ += speed_ * dt_s;
		return;
	}

	const double drive = current_ * ke - p.viscous_friction_nm_s_per_rad * speed_ -
			     wheel_load_torque_nm / p.gear_ratio;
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

} // namespace oa::sil::hw
