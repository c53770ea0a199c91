// The simulated vehicle's parameters (DESIGN.md section 4) and the name table that
// `overrides.vehicle.<name>` in a scenario file sets them through, with range checks.
#pragma once

#include "common/fields.hpp"
#include "scenario/scenario.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace oa::sil
{

struct vehicle_params {
	double mass_kg = 80.0;
	double length_m = 1.0;
	double width_m = 0.5;
	double inertia_kg_m2 = 80.0 * (1.0 * 1.0 + 0.5 * 0.5) / 12.0; // uniform slab: 8.33
	double track_m = 0.367;			// between the drive wheels' contact points
	double wheel_diameter_m = 0.0777111;	// 2048 counts = 50 mm: circumference 0.244140625 m
	double wheel_diameter_ratio = 1.0;	// right wheel diameter / left wheel diameter
	double gear_ratio = 5.0;		// motor (worm) shaft turns per wheel turn
	double encoder_counts_per_rev = 2000.0; // quadrature counts per motor shaft turn
	double slip_sigma = 0.0;	 // std dev of the wheel slip fraction (encoder vs ground)
	double slip_tau_s = 0.5;	 // correlation time of the slip process
	double caster_drag_n_s_m = 4.0;	 // linear drag of the idling casters
	double caster_drag_n_m_s = 1.0;	 // rotational drag of the casters (N m per rad/s)
	double lateral_mu = 0.8;	 // friction limit of the side-slip impulse
	double gearbox_efficiency = 0.7; // motor torque to wheel torque

	// Quadrature counts per wheel revolution (10000 with the defaults).
	double counts_per_wheel_rev() const
	{
		return encoder_counts_per_rev * gear_ratio;
	}
};

// Every settable parameter (overrides.vehicle.<name>), in declaration order, with its range
// and doc (sil/common/fields.hpp).
const field_table<vehicle_params> &vehicle_param_fields();

// Sets one parameter by name. Throws scenario_error naming "overrides.vehicle.<name>" for an
// unknown name or a value out of range.
void set_vehicle_param(vehicle_params &p, const std::string &name, double value);

// The vehicle of a scenario: the defaults with overrides.vehicle applied in file order. Throws
// scenario_error naming "<source>: overrides.vehicle.<name>" for a name or value the table
// rejects, or a width that does not exceed the track.
vehicle_params scenario_vehicle(const scenario &sc);

} // namespace oa::sil
