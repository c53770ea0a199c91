// A scenario's scene at a simulated time, for the commands that render without running the
// simulation (oa-sil render, oa-sil calibrate): obstacles at their place after their motion,
// walls and floor markings as the camera seam (sil/camera/camera.hpp) holds them.
#pragma once

#include "camera/camera.hpp"
#include "render/render.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scene.hpp"

#include <string>
#include <vector>

namespace oa::sil
{

// scenario_scene(sc, t_s): scenario/scene.hpp.

// The scenario's optics: the defaults of sil/camera/camera.hpp with overrides.optics applied
// by field name. Throws scenario_error naming "overrides.optics.<name>" for an unknown name, a
// value out of its range or a non-integer where an integer is needed.
optics scenario_optics(const scenario &sc);

// The scenario's renderer settings: render_params defaults with overrides.render applied by
// field name (errors as scenario_optics, naming "overrides.render.<name>").
render_params scenario_render_params(const scenario &sc);

// One field settable by overrides.optics.<name> / overrides.render.<name>, as oa-sil params
// lists it: range (lo < v <= hi when lo_open, else lo <= v <= hi), integer or not, default,
// and one line of doc with its unit.
struct override_field_info {
	std::string name;
	double lo = 0.0;
	double hi = 0.0;
	bool lo_open = false;
	bool integer = false;
	double default_value = 0.0;
	std::string doc;
};
std::vector<override_field_info> optics_override_fields();
std::vector<override_field_info> render_override_fields();

// The vehicle's pose at t_s if the host drove it along its start heading at host.speed_m_s
// (what happens until an obstacle is first detected): the pose oa-sil render uses without
// running the simulation.
pose2d host_drive_pose(const scenario &sc, double t_s);

} // namespace oa::sil
