// The scene of a scenario at a time (sil/scenario/scene.hpp).
#include "scenario/scene.hpp"

#include <utility>

namespace oa::sil {

scene scenario_scene(const scenario &sc, double t_s)
{
	scene s;
	for (const auto &o : sc.obstacles) {
		solid so;
		so.footprint_m = obstacle_footprint(o, t_s);
		so.height_m = o.height_m;
		so.material = o.material;
		so.texture = o.texture;
		s.solids.push_back(std::move(so));
	}
	for (const auto &w : sc.walls) {
		solid so;
		so.footprint_m = wall_footprint(w);
		so.height_m = w.height_m;
		so.material = w.material;
		so.texture = w.texture;
		s.solids.push_back(std::move(so));
	}
	for (const auto &m : sc.floor_markings) {
		floor_marking fm;
		fm.footprint_m = marking_footprint(m);
		fm.albedo = m.albedo;
		fm.specular = m.specular;
		s.markings.push_back(std::move(fm));
	}
	return s;
}

} // namespace oa::sil
