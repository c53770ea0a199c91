// Every group of field overrides a scenario sets, on the one mechanism of sil/common/fields.hpp:
// overrides.fw (the firmware's by-name registry, fw/app/app_cfg.c), overrides.vehicle
// (sil/world/vehicle.cpp), overrides.optics and overrides.render
// (sil/render/scenario_scene.cpp) and world.noise_overrides (sil/world/noise.cpp). A run
// applies them through these tables, `oa-sil params` lists them, and check_overrides() checks
// them all before anything runs, whatever the camera.
#pragma once

#include "common/fields.hpp"
#include "scenario/scenario.hpp"
#include "sim/fw_config.hpp"

#include <string>
#include <vector>

namespace oa::sil
{

// One group as oa-sil params lists it.
struct override_group {
	std::string name; // fw, vehicle, optics, render, noise
	std::string key;  // the scenario's key: "overrides.fw", "world.noise_overrides"
	std::vector<field_info> fields; // the table, in its order, with each field's default
};

// fw, vehicle, optics, render, noise, in that order.
std::vector<override_group> override_groups();

// Checks every group of `sc` as a run applies it (names, ranges and the cross-field checks:
// world.noise_overrides, overrides.vehicle, .optics, .render, then .fw with the harness's own
// fields first, firmware_overrides()), whatever its camera. Throws scenario_error naming
// "<source>: <key>.<name>".
void check_overrides(const scenario &sc);

} // namespace oa::sil
