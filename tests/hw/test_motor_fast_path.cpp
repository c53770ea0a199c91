// Differential test of the motor model's fast path (issue 15): dc_motor's step(), set_duty()
// and encoder_counts() are inline and encoder_counts() keeps its last conversion; the motor
// board computes each chunk's step length once and a duty over a power-of-two chunk as a
// product with the reciprocal. Here a copy of the model as it was before (out of line, no
// cache, a division per call) and the present one take the same random sequences of duty,
// load, step length, imposed speeds and shaft angles; after every step the shaft angle, speed,
// current and encoder count must be equal bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>

#include "hw/motor.hpp"

using oa::sil::hw::dc_motor;
using oa::sil::hw::dc_motor_params;

namespace
{

// The model before issue 15's fast path, verbatim but for the names.
struct reference_motor {
	dc_motor_params p;
	double duty = 0.0, angle = 0.0, speed = 0.0, current = 0.0;
	bool imposed = false;
	double imposed_rad_s = 0.0;

	void set_duty(double d)
	{
		duty = std::isfinite(d) ? std::clamp(d, -1.0, 1.0) : 0.0;
	}
	std::int64_t encoder_counts() const
	{
		const double c = std::floor(angle / oa::sil::units::two_pi * (4 * p.encoder_lines));
		if (!std::isfinite(c)) {
			return 0;
		}
		return static_cast<std::int64_t>(std::clamp(c, -4.0e18, 4.0e18));
	}
	void step(double dt_s, double load)
	{
		if (!(dt_s > 0.0)) {
			return;
		}
		if (!std::isfinite(load)) {
			load = 0.0;
		}
		const double ke = p.torque_constant_nm_per_a;
		const double mag = std::fabs(duty);
		const double v = duty >= 0.0 ? p.supply_v : -p.supply_v;
		current = mag * (v - ke * speed) / p.resistance_ohm;
		if (imposed) {
			speed = std::isfinite(imposed_rad_s) ? imposed_rad_s * p.gear_ratio : 0.0;
			angle += speed * dt_s;
			return;
		}
		const double drive =
		    current * ke - p.viscous_friction_nm_s_per_rad * speed - load / p.gear_ratio;
		if (speed == 0.0) {
			if (std::fabs(drive) <= p.coulomb_friction_nm) {
				return;
			}
			const double net = drive - std::copysign(p.coulomb_friction_nm, drive);
			speed = net / p.inertia_kg_m2 * dt_s;
		} else {
			const double net = drive - std::copysign(p.coulomb_friction_nm, speed);
			const double next = speed + net / p.inertia_kg_m2 * dt_s;
			speed = (next > 0.0) != (speed > 0.0) ? 0.0 : next;
		}
		angle += speed * dt_s;
		if (!std::isfinite(angle)) {
			angle = 0.0;
		}
	}
};

bool same_bits(double a, double b)
{
	return std::memcmp(&a, &b, sizeof a) == 0;
}

} // namespace

TEST(MotorFastPath, SameShaftAsTheModelBefore)
{
	std::mt19937 g(20261222u);
	std::uniform_real_distribution<double> unit(-1.0, 1.0);
	const double nan = std::numeric_limits<double>::quiet_NaN();
	for (int run = 0; run < 40; ++run) {
		dc_motor m;
		reference_motor r;
		r.p = m.params();
		double duty = 0.0;
		double load = 0.0;
		for (int k = 0; k < 20000; ++k) {
			SCOPED_TRACE(testing::Message() << "run " << run << " step " << k);
			const unsigned what = g() % 1000u;
			if (what < 20u) {
				duty =
				    unit(g) * (what < 2u ? 3.0 : 1.0); // now and then out of range
			} else if (what < 24u) {
				duty = 0.0; // a stop: the shaft comes to rest and stays there
			} else if (what == 24u) {
				duty = nan;
			} else if (what < 40u) {
				load = unit(g) * (what < 27u ? 50.0 : 2.0);
			} else if (what == 40u) {
				load = nan;
			} else if (what == 41u) {
				const double w = unit(g) * 30.0;
				m.impose_wheel_speed(w);
				r.imposed = true;
				r.imposed_rad_s = w;
			} else if (what < 44u) {
				m.release_wheel_speed();
				r.imposed = false;
			} else if (what == 44u) {
				const double a = unit(g) * 1000.0;
				m.set_shaft_angle(a);
				r.angle = a;
			}
			// the board's duty: signed PULSE clocks over a chunk of 32, the product
			// with the reciprocal here, the quotient in the model before; now and then
			// a duty straight from the sequence (NaN, out of range)
			const double pulse = std::round(duty * 32.0);
			if (g() % 8u != 0u && std::isfinite(pulse)) {
				m.set_duty(pulse * (1.0 / 32));
				r.set_duty(pulse / 32);
			} else {
				m.set_duty(duty);
				r.set_duty(duty);
			}
			const double dt = (g() % 64u == 0u) ? (g() % 40u) / 2.0e6 : 32 / 2.0e6;
			m.step(dt, load);
			r.step(dt, load);
			ASSERT_TRUE(same_bits(m.shaft_angle_rad(), r.angle));
			ASSERT_TRUE(same_bits(m.shaft_speed_rad_s(), r.speed));
			ASSERT_TRUE(same_bits(m.motor_torque_nm(),
					      r.current * r.p.torque_constant_nm_per_a));
			ASSERT_EQ(m.encoder_counts(), r.encoder_counts());
			if (g() % 4u == 0u) {
				ASSERT_EQ(m.encoder_counts(), r.encoder_counts()); // from the cache
			}
		}
	}
}

// A duty over a power-of-two chunk, as a product with the reciprocal, is the quotient.
TEST(MotorFastPath, PowerOfTwoChunkDutyIsTheQuotient)
{
	for (std::uint32_t n = 1; n != 0u && n <= (1u << 24); n <<= 1) {
		const double inv = 1.0 / n;
		for (std::int64_t p = -static_cast<std::int64_t>(n);
		     p <= static_cast<std::int64_t>(n);
		     p += (n > 4096u ? static_cast<std::int64_t>(n / 4096u) : 1)) {
			const double x = static_cast<double>(p);
			ASSERT_TRUE(same_bits(x * inv, x / n)) << "n " << n << " pulse " << p;
		}
	}
}
