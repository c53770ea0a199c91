// A scenario's scene at a simulated time, as the camera seam (sil/camera/camera.hpp) holds it:
// obstacles at their place after their motion, walls, floor markings. The one place scene
// geometry is made: the world (for the running camera and the referee), oa-sil render and
// oa-sil calibrate all ask this.
#pragma once

#include "camera/camera.hpp"
#include "scenario/scenario.hpp"

namespace oa::sil
{

// The scene of `sc` at t_s: obstacle_footprint(o, t_s), wall_footprint(), marking_footprint()
// (scenario.hpp), in scenario order: obstacles first, then walls.
scene scenario_scene(const scenario &sc, double t_s);

} // namespace oa::sil
