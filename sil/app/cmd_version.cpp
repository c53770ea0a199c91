// oa-sil version: prints the harness version and the git commit it was built from (also
// oa-sil --version). oa-sil help [CMD]: the help of oa-sil or of one command.
#include "command.hpp"
#include "oa_sil_version.hpp"

#include <iostream>

namespace oa::sil
{

std::string version_line()
{
	return std::string("oa-sil ") + version + " (commit " + git_commit + ")";
}

} // namespace oa::sil

OA_SIL_COMMAND([](CLI::App &app) {
	auto *sub = app.add_subcommand("version", "Print the harness version and git commit");
	sub->footer("Exit codes: 0 done.\nExample: oa-sil version");
	return oa::sil::command{sub, [] {
					std::cout << oa::sil::version_line() << "\n";
					return 0;
				}};
});

OA_SIL_COMMAND([](CLI::App &app) {
	auto cmd = std::make_shared<std::string>();
	auto *sub = app.add_subcommand("help", "Print the help of oa-sil or of one command");
	sub->add_option("command", *cmd, "The command (run, sweep, render, ...)");
	sub->footer("Exit codes: 0 done, 2 no such command.\nExample: oa-sil help sweep");
	CLI::App *root = &app;
	return oa::sil::command{sub, [cmd, root] {
					if (cmd->empty()) {
						std::cout << root->get_formatter()->make_help(
						    root, root->get_name(),
						    CLI::AppFormatMode::Normal);
						return 0;
					}
					for (const auto *s : root->get_subcommands({})) {
						if (s->get_name() == *cmd) {
							std::cout << s->help(root->get_name());
							return 0;
						}
					}
					throw oa::sil::usage_error("help: no command '" + *cmd +
								   "' (oa-sil help lists them)");
				}};
});
