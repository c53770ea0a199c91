// The scene of a scenario at a time (sil/scenario/scene.hpp).
#include "scenario/scene.hpp"

#include <utility>
#include <vector>

namespace oa::sil
{

scene scenario_scene(const scenario &sc, double t_s)
{
	scene s;
	auto add = [&s](std::vector<point2> footprint, const auto &from) {
		solid so;
		so.footprint_m = std::move(footprint);
		so.height_m = from.height_m;
		so.material = from.material;
		so.texture = from.texture;
		s.solids.push_back(std::move(so));
	};
	for (const auto &o : sc.obstacles) {
		add(obstacle_footprint(o, t_s), o);
	}
	for (const auto &w : sc.walls) {
		add(wall_footprint(w), w);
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
