#include "sim/overrides.hpp"

#include "render/scenario_scene.hpp"
#include "world/noise.hpp"
#include "world/vehicle.hpp"

namespace oa::sil
{

std::vector<override_group> override_groups()
{
	return {
	    {"fw", "overrides.fw", fw_config_fields().infos()},
	    {"vehicle", "overrides.vehicle", vehicle_param_fields().infos()},
	    {"optics", "overrides.optics", optics_fields().infos()},
	    {"render", "overrides.render", render_fields().infos()},
	    {"noise", "world.noise_overrides", noise_param_fields().infos()},
	};
}

void check_overrides(const scenario &sc)
{
	(void)make_noise_params(sc.world_noise, sc.world_noise_overrides, sc.source);
	(void)scenario_vehicle(sc);
	(void)scenario_optics(sc);
	(void)scenario_render_params(sc);
	(void)firmware_app_cfg(firmware_config_of(sc));
}

} // namespace oa::sil
