// A scenario's scene at a simulated time, for the commands that render without running the
// simulation (oa-sil render, oa-sil calibrate): obstacles at their place after their motion,
// walls and floor markings as the camera seam (sil/camera/camera.hpp) holds them.
#pragma once

#include "camera/camera.hpp"
#include "common/fields.hpp"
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

// The fields overrides.optics.<name> / overrides.render.<name> set (sil/common/fields.hpp):
// range, type, default and one line of doc with its unit.
const field_table<optics> &optics_fields();
const field_table<render_params> &render_fields();

// The vehicle's pose at t_s if the host drove it along its start heading at host.speed_m_s
// (what happens until an obstacle is first detected): the pose oa-sil render uses without
// running the simulation.
pose2d host_drive_pose(const scenario &sc, double t_s);

} // namespace oa::sil
