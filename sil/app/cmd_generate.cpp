// oa-sil generate FAMILY --n N --seed S --out DIR: N scenario files of a generated family
// (sil/README.md, "Generated scenario families"), each with an expect block from the geometry.
// Deterministic in (FAMILY, N, S, --camera, --noise). Writes DIR/<FAMILY>_<i>.json (each through
// a temporary file and a rename) and prints one line. Exit 0 done, 2 bad input.
#include "command.hpp"
#include "run_common.hpp"
#include "scenario/generate.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

namespace
{

struct generate_args {
	oa::sil::generate_options g;
	std::string seed = "1";
	std::string out;
	bool list = false;
};

int generate_command(generate_args &a)
{
	using namespace oa::sil;
	namespace fs = std::filesystem;
	if (a.list || a.g.family == "list") {
		for (const auto &f : generator_families()) {
			std::cout << f << "\n";
		}
		return 0;
	}
	a.g.seed = parse_seed(a.seed);
	const auto files = generate_family(a.g); // checks the family and N before writing
	const std::string out = a.out.empty() ? "out/generated/" + a.g.family : a.out;
	make_output_dir(out, "--out");
	for (const auto &f : files) {
		const fs::path dst = fs::path(out) / (f.first + ".json");
		const fs::path tmp = fs::path(out) / ("." + f.first + ".json.tmp");
		{
			std::ofstream o(tmp);
			o << f.second.dump(2) << "\n";
			if (!o) {
				throw usage_error("--out " + out + ": cannot write " +
						  tmp.string());
			}
		}
		fs::rename(tmp, dst);
	}
	std::cout << "generated " << files.size() << " " << a.g.family << " scenarios (seed "
		  << a.g.seed << ") in " << out << std::endl;
	return 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto a = std::make_shared<generate_args>();
	auto *sub = app.add_subcommand("generate", "Write N scenario files of a generated family, "
						   "each with an expect block from its geometry");
	sub->add_option("family", a->g.family,
			"Family: single_clear wall_one_side staggered narrow_gap blocked "
			"moving_into moving_away thin (or 'list')")
	    ->required();
	sub->add_option("--n", a->g.n, "Number of files (1..100000)")->default_val(1);
	sub->add_option("--seed", a->seed, "Seed of the draws (default 1)");
	sub->add_option("--out", a->out, "Output directory (default: out/generated/<family>)");
	sub->add_option("--camera", a->g.camera,
			"camera of every file: geometric (default) or "
			"rendered");
	sub->add_option("--noise", a->g.noise,
			"world.noise of every file: realistic (default) "
			"or none");
	sub->footer("Exit codes: 0 the files were written, 2 bad input (an unknown family, --n "
		    "outside 1..100000, an unknown camera or noise preset, an unwritable --out).\n"
		    "Example: oa-sil generate thin --n 20 --seed 1 --out out/thin");
	return oa::sil::command{sub, [a] { return generate_command(*a); }};
});
