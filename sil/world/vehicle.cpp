#include "world/vehicle.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace oa::sil
{

const std::vector<vehicle_param_field> &vehicle_param_fields()
{
	static const std::vector<vehicle_param_field> fields = {
	    {"mass_kg", &vehicle_params::mass_kg, 5.0, 2000.0, "kg"},
	    {"length_m", &vehicle_params::length_m, 0.2, 5.0, "m"},
	    {"width_m", &vehicle_params::width_m, 0.2, 3.0, "m, > track_m"},
	    {"inertia_kg_m2", &vehicle_params::inertia_kg_m2, 0.1, 5000.0, "kg m^2"},
	    {"track_m", &vehicle_params::track_m, 0.1, 2.0, "m"},
	    {"wheel_diameter_m", &vehicle_params::wheel_diameter_m, 0.02, 0.5, "m"},
	    {"wheel_diameter_ratio", &vehicle_params::wheel_diameter_ratio, 0.9, 1.1,
	     "right / left"},
	    {"gear_ratio", &vehicle_params::gear_ratio, 1.0, 100.0, "shaft / wheel turns"},
	    {"encoder_counts_per_rev", &vehicle_params::encoder_counts_per_rev, 4.0, 100000.0,
	     "counts per shaft turn"},
	    {"slip_sigma", &vehicle_params::slip_sigma, 0.0, 0.2, "fraction"},
	    {"slip_tau_s", &vehicle_params::slip_tau_s, 0.001, 100.0, "s"},
	    {"caster_drag_n_s_m", &vehicle_params::caster_drag_n_s_m, 0.0, 1000.0, "N s/m"},
	    {"caster_drag_n_m_s", &vehicle_params::caster_drag_n_m_s, 0.0, 1000.0, "N m s/rad"},
	    {"lateral_mu", &vehicle_params::lateral_mu, 0.05, 2.0, "1"},
	    {"gearbox_efficiency", &vehicle_params::gearbox_efficiency, 0.05, 1.0, "1"},
	};
	return fields;
}

void set_vehicle_param(vehicle_params &p, const std::string &name, double value)
{
	for (const auto &f : vehicle_param_fields()) {
		if (name != f.name) {
			continue;
		}
		if (!std::isfinite(value) || value < f.min || value > f.max) {
			std::ostringstream m;
			m << "overrides.vehicle." << name << ": must be in [" << f.min << ", "
			  << f.max << "] (" << f.unit_doc << "), got " << value;
			throw std::invalid_argument(m.str());
		}
		p.*(f.member) = value;
		return;
	}
	std::ostringstream m;
	m << "overrides.vehicle." << name << ": unknown vehicle parameter (known:";
	for (const auto &f : vehicle_param_fields()) {
		m << ' ' << f.name;
	}
	m << ')';
	throw std::invalid_argument(m.str());
}

} // namespace oa::sil
