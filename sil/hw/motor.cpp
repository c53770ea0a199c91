#include "hw/motor.hpp"
#include "common/units.hpp"

#include <algorithm>
#include <cmath>

namespace oa::sil::hw
{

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

} // namespace oa::sil::hw
