#include "world/vehicle.hpp"

namespace oa::sil
{

const field_table<vehicle_params> &vehicle_param_fields()
{
	using V = vehicle_params;
	static const field_table<V> table{
	    V{},
	    {
		member_field("mass_kg", &V::mass_kg, 5.0, 2000.0, "mass of the vehicle, kg"),
		member_field("length_m", &V::length_m, 0.2, 5.0,
			     "body length along the heading, m"),
		member_field("width_m", &V::width_m, 0.2, 3.0, "body width across, m, > track_m"),
		member_field("inertia_kg_m2", &V::inertia_kg_m2, 0.1, 5000.0,
			     "yaw moment of inertia (default: uniform slab), kg m^2"),
		member_field("track_m", &V::track_m, 0.1, 2.0,
			     "between the drive wheels' contact points, m"),
		member_field("wheel_diameter_m", &V::wheel_diameter_m, 0.02, 0.5,
			     "drive wheel diameter (default: 2048 counts = 50 mm), m"),
		member_field("wheel_diameter_ratio", &V::wheel_diameter_ratio, 0.9, 1.1,
			     "right wheel diameter / left wheel diameter, right / left"),
		member_field("gear_ratio", &V::gear_ratio, 1.0, 100.0,
			     "motor (worm) shaft turns per wheel turn, shaft / wheel turns"),
		member_field("encoder_counts_per_rev", &V::encoder_counts_per_rev, 4.0, 100000.0,
			     "quadrature counts per motor shaft turn, counts per shaft turn"),
		member_field("slip_sigma", &V::slip_sigma, 0.0, 0.2,
			     "standard deviation of the wheel slip fraction (encoder vs ground), "
			     "fraction"),
		member_field("slip_tau_s", &V::slip_tau_s, 0.001, 100.0,
			     "correlation time of the slip process, s"),
		member_field("caster_drag_n_s_m", &V::caster_drag_n_s_m, 0.0, 1000.0,
			     "linear drag of the idling casters, N s/m"),
		member_field("caster_drag_n_m_s", &V::caster_drag_n_m_s, 0.0, 1000.0,
			     "rotational drag of the casters, N m s/rad"),
		member_field("lateral_mu", &V::lateral_mu, 0.05, 2.0,
			     "friction limit of the side-slip impulse, 1"),
		member_field("gearbox_efficiency", &V::gearbox_efficiency, 0.05, 1.0,
			     "motor torque to wheel torque, 1"),
	    }};
	return table;
}

void set_vehicle_param(vehicle_params &p, const std::string &name, double value)
{
	apply_fields(p, {{name, value}}, vehicle_param_fields(), "overrides.vehicle");
}

vehicle_params scenario_vehicle(const scenario &sc)
{
	vehicle_params vp;
	apply_fields(vp, sc.overrides_vehicle, vehicle_param_fields(),
		     sc.source + ": overrides.vehicle");
	if (vp.width_m <= vp.track_m) {
		throw scenario_error(sc.source +
				     ": overrides.vehicle.width_m: must exceed track_m");
	}
	return vp;
}

} // namespace oa::sil
