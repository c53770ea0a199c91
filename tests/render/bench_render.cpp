// Benchmark (not a test): wall time per rendered frame, letterbox rows only (what the harness
// renders every 25 ms) and the whole frame (oa-sil render), for a few scenes. Prints numbers;
// the figures are reported in sil/README.md ("Structured-light renderer").
//   bench_render [FRAMES]
#include "common/units.hpp"
#include "render/render.hpp"

#include <ctime>
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace oa::sil;

namespace
{

solid box(double x, double y, double l, double w, double h, const std::string &mat,
	  const std::string &tex = "none")
{
	solid b;
	b.footprint_m = {{x, y - w / 2}, {x + l, y - w / 2}, {x + l, y + w / 2}, {x, y + w / 2}};
	b.height_m = h;
	b.material = mat;
	b.texture = tex;
	return b;
}

// CPU time of this process per frame, ms (less disturbed than wall time on a shared machine).
double ms_per_frame(const scene &s, int rows_from, int rows_to, int frames)
{
	rendered_camera cam(optics{}, render_params{}, 1);
	frame f;
	const std::clock_t c0 = std::clock();
	for (int k = 0; k < frames; ++k) {
		// The vehicle creeps forward 2.5 mm a frame, as at 0.1 m/s.
		cam.render(s, pose2d{k * 0.0025, 0.0, 0.0}, k * 0.025, rows_from, rows_to, f);
	}
	const std::clock_t c1 = std::clock();
	return 1000.0 * static_cast<double>(c1 - c0) / CLOCKS_PER_SEC / frames;
}

} // namespace

int main(int argc, char **argv)
{
	const int frames = argc > 1 ? std::atoi(argv[1]) : 200;
	scene empty;
	scene one_box;
	one_box.solids.push_back(box(1.7, 0.05, 0.3, 0.4, 0.5, "cardboard"));
	scene aisle = one_box; // default-like: a box, two textured walls, a marking, a cylinder
	aisle.solids.push_back(box(0.0, 1.55, 20.0, 0.1, 2.0, "painted", "uniform_bars"));
	aisle.solids.push_back(box(0.0, -1.55, 20.0, 0.1, 2.0, "painted", "text"));
	solid cyl;
	for (int i = 0; i < 32; ++i) {
		const double a = oa::sil::units::two_pi * i / 32.0;
		cyl.footprint_m.push_back({3.0 + 0.15 * std::cos(a), -0.3 + 0.15 * std::sin(a)});
	}
	cyl.height_m = 0.9;
	cyl.material = "steel";
	aisle.solids.push_back(cyl);
	floor_marking m;
	m.footprint_m = {{2.0, -0.3}, {2.3, -0.3}, {2.3, 0.3}, {2.0, 0.3}};
	m.albedo = 0.95;
	aisle.markings.push_back(m);
	std::printf("render cost per frame, CPU ms, %d letterbox frames each\n", frames);
	std::printf("%-28s %12s %12s\n", "scene", "letterbox", "full frame");
	struct item {
		const char *name;
		const scene *s;
	} items[] = {{"bare floor", &empty}, {"one box", &one_box}, {"aisle (5 solids)", &aisle}};
	for (const auto &it : items) {
		const double lb = ms_per_frame(*it.s, 246, 253, frames);
		const double full = ms_per_frame(*it.s, 0, 255, std::max(1, frames / 10));
		std::printf("%-28s %12.3f %12.3f\n", it.name, lb, full);
	}
	std::printf("frame period 25 ms: letterbox realtime headroom = 25 / (letterbox ms)\n");
	return 0;
}
