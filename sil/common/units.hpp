// Physical constants and unit conversions of the harness, in one place. Files and the
// firmware's interfaces use degrees; the simulation works in radians.
#pragma once

namespace oa::sil::units
{

// pi to more digits than a double holds (the value of M_PI, which C++17 does not define).
inline constexpr double pi = 3.14159265358979323846;
inline constexpr double two_pi = 2.0 * pi;

// Degrees to radians and back, written as `d * pi / 180` so the result rounds the way the
// harness always computed it.
constexpr double deg_to_rad(double deg)
{
	return deg * pi / 180.0;
}
constexpr double rad_to_deg(double rad)
{
	return rad * 180.0 / pi;
}

} // namespace oa::sil::units
