// oa-sil version: prints the harness version.
#include "command.hpp"

#include <iostream>

OA_SIL_COMMAND([](CLI::App &app) {
	auto *sub = app.add_subcommand("version", "Print the harness version");
	return oa::sil::command{sub, [] {
					std::cout << "oa-sil 0.1.0\n";
					return 0;
				}};
});
