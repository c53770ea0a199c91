// Command registry of oa-sil. Each cmd_<name>.cpp defines one command and registers it with a
// file-scope OA_SIL_COMMAND(...) so main.cpp needs no edit when a command is added.
#pragma once

#include "common/error.hpp"

#include <CLI/CLI.hpp>

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace oa::sil
{

// Bad input throws usage_error (common/error.hpp): main prints "oa-sil: <message>", exits 2.

// "oa-sil VERSION (commit HASH)": oa-sil version, oa-sil --version.
std::string version_line();

// A registered command: its subcommand (owned by the app) and what runs it after parsing,
// returning the process exit code.
struct command {
	CLI::App *sub;
	std::function<int()> run;
};

// Adds the subcommand and its options to the app.
using command_setup = std::function<command(CLI::App &)>;

struct command_registry {
	static std::vector<command_setup> &all()
	{
		static std::vector<command_setup> commands;
		return commands;
	}
	explicit command_registry(command_setup setup)
	{
		all().push_back(std::move(setup));
	}
};

} // namespace oa::sil

#define OA_SIL_CONCAT2(a, b) a##b
#define OA_SIL_CONCAT(a, b)  OA_SIL_CONCAT2(a, b)
#define OA_SIL_COMMAND(...)                                                                        \
	static const oa::sil::command_registry OA_SIL_CONCAT(oa_sil_cmd_, __LINE__)(__VA_ARGS__)
