// oa-sil: the software-in-the-loop harness's command line (see sil/README.md).
// Exit codes: 0 done, 1 a run or sweep did not meet its expectations, 2 bad input.
#include "command.hpp"

#include <iostream>
#include <vector>

int main(int argc, char **argv)
{
	CLI::App app{"oa-sil: software-in-the-loop harness for the obstacle-avoidance firmware"};
	app.require_subcommand(1);
	app.set_version_flag("--version", oa::sil::version_line(),
			     "Print the version and git commit");
	app.footer(
	    "Exit codes: 0 done, 1 a run or sweep did not meet its expectations, 2 bad input.\n"
	    "Example: oa-sil run sil/scenarios/default.json --out out/default\n"
	    "oa-sil help CMD shows one command's options, exit codes and an example.");
	std::vector<oa::sil::command> commands;
	for (auto &setup : oa::sil::command_registry::all()) {
		commands.push_back(setup(app));
	}
	try {
		app.parse(argc, argv);
	} catch (const CLI::CallForHelp &e) {
		return app.exit(e);
	} catch (const CLI::CallForAllHelp &e) {
		return app.exit(e);
	} catch (const CLI::CallForVersion &e) {
		return app.exit(e);
	} catch (const CLI::ParseError &e) {
		std::cerr << "oa-sil: " << e.what() << "\n";
		return 2;
	}
	for (auto &c : commands) {
		if (c.sub->parsed()) {
			try {
				return c.run();
			} catch (const oa::sil::usage_error &e) {
				std::cerr << "oa-sil: " << e.what() << "\n";
				return 2;
			}
		}
	}
	return 2;
}
