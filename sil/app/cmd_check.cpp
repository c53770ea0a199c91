// oa-sil check FILE...: validates scenario files without running them: the schema and every
// key (as run reads them), then the set-up a run makes (overrides.fw, .vehicle, .optics,
// .render by name and range, the world and the camera), stopped before its first step.
// Prints "FILE: ok" per good file and one "oa-sil: FILE: ..." line per bad one.
// Exit 0 all good, 2 one or more bad.
#include "command.hpp"
#include "run_common.hpp"

#include <iostream>

namespace
{

int check_command(const std::vector<std::string> &files)
{
	using namespace oa::sil;
	int bad = 0;
	for (const auto &f : files) {
		try {
			const scenario sc = load_scenario(f);
			std::atomic<bool> stop_at_once{true};
			run_options opt;
			opt.stop = &stop_at_once;
			(void)run_checked(sc, opt);
			std::cout << f << ": ok (" << sc.name << ")\n";
		} catch (const std::exception &e) {
			std::cerr << "oa-sil: " << e.what() << "\n";
			++bad;
		}
	}
	return bad == 0 ? 0 : 2;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto files = std::make_shared<std::vector<std::string>>();
	auto *sub = app.add_subcommand("check", "Validate scenario files without running them");
	sub->add_option("files", *files, "Scenario files (JSON, sil/scenario/schema.json)")
	    ->required();
	sub->footer("Exit codes: 0 every file is good, 2 one or more bad (one line each, naming "
		    "the file and the key).\nExample: oa-sil check sil/scenarios/*.json");
	return oa::sil::command{sub, [files] { return check_command(*files); }};
});
