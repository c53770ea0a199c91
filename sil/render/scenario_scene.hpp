// A scenario's scene at a simulated time, for the commands that render without running the
// simulation (oa-sil render, oa-sil calibrate): obstacles at their place after their motion,
// walls and floor markings as the camera seam (sil/camera/camera.hpp) holds them.
#pragma once

#include "camera/camera.hpp"
#include "scenario/scenario.hpp"

namespace oa::sil {

// The scene of `sc` at t_s (obstacles follow their motion waypoints).
scene scenario_scene(const scenario &sc, double t_s);

// The vehicle's pose at t_s if the host drove it along its start heading at host.speed_m_s
// (what happens until an obstacle is first detected): the pose oa-sil render uses without
// running the simulation.
pose2d host_drive_pose(const scenario &sc, double t_s);

} // namespace oa::sil
