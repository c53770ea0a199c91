// Benchmark (not a test): the realtime factor of one scenario, simulated seconds per second of
// this process's CPU time (one core) and per wall second, over a few runs.
//   sil_realtime_bench [SCENARIO.json] [RUNS]
#include "sim/sim.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <exception>
#include <string>

#ifndef OA_DEFAULT_SCENARIO
#define OA_DEFAULT_SCENARIO "sil/scenarios/default.json"
#endif

int main(int argc, char **argv)
{
	const std::string path = argc > 1 ? argv[1] : OA_DEFAULT_SCENARIO;
	const int runs = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
	try {
		const oa::sil::scenario sc = oa::sil::load_scenario(path);
		std::printf("scenario %s (camera %s), %d runs\n", sc.name.c_str(),
			    sc.camera.c_str(), runs);
		double best_cpu = 1e300, best_wall = 1e300, sim = 0.0;
		for (int i = 0; i < runs; ++i) {
			const std::clock_t c0 = std::clock();
			const auto w0 = std::chrono::steady_clock::now();
			const oa::sil::run_result r = oa::sil::run_scenario(sc, {});
			const double cpu = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
			const double wall =
			    std::chrono::duration<double>(std::chrono::steady_clock::now() - w0)
				.count();
			sim = r.sim_time_s;
			best_cpu = std::min(best_cpu, cpu);
			best_wall = std::min(best_wall, wall);
			std::printf("run %d: %s, sim %.1f s, cpu %.3f s, wall %.3f s\n", i + 1,
				    oa::sil::to_string(r.outcome), r.sim_time_s, cpu, wall);
		}
		std::printf("realtime factor: %.0f x per CPU second (best), %.0f x per wall second "
			    "(best)\n",
			    sim / best_cpu, sim / best_wall);
	} catch (const std::exception &e) {
		std::fprintf(stderr, "sil_realtime_bench: %s\n", e.what());
		return 2;
	}
	return 0;
}
