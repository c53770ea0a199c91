// A scenario's scene at a simulated time, for the commands that render without running the
// simulation (oa-sil render, oa-sil calibrate): obstacles at their place after their motion,
// walls and floor markings as the camera seam (sil/camera/camera.hpp) holds them.
#pragma once

#include "camera/camera.hpp"
#include "common/fields.hpp"
#include "render/render.hpp"
#include "scenario/scenario.hpp"
#include "scenario/scene.hpp"

#include <optional>
#include <string>
#include <vector>

namespace oa::sil
{

// scenario_scene(sc, t_s): scenario/scene.hpp.

// The named optics sets a scenario's "optics" selects (sil/README.md, Optics sets):
// "harness", struct optics' defaults (every scenario and campaign family), and "thesis", the
// mounting re-derived from the thesis' design point (5.1: 8 video lines about 20 mm on an
// object 1 m ahead; 5.2: a 16 px code period, a thinnest object of about 50 mm; 3.4.7: about
// 3 x 3 mm per pixel at 1 m; 7.3: projector about 1 m up, camera 70 mm). Nothing for an
// unknown name.
std::optional<optics> optics_profile(const std::string &name);
// The names optics_profile() knows, in the schema's order.
const std::vector<std::string> &optics_profile_names();
// Those names, one space between two, for an error message ("harness thesis").
std::string optics_profile_list();

// The scenario's optics: its optics set (optics_profile(sc.optics)) with overrides.optics
// applied by field name. Throws scenario_error naming "optics" for an unknown set and
// "overrides.optics.<name>" for an unknown name, a value out of its range or a non-integer
// where an integer is needed.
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
