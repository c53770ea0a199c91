// What oa-sil run and oa-sil sweep share: running one loaded scenario and writing its outputs.
#pragma once

#include "command.hpp"
#include "report/summary.hpp"
#include "report/trajectory.hpp"
#include "scenario/scenario.hpp"
#include "sim/sim.hpp"

#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace oa::sil {

// Creates `dir` (and its parents); usage_error naming the option when it cannot.
inline void make_output_dir(const std::string &dir, const char *option)
{
	std::error_code ec;
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir)) {
		throw usage_error(std::string(option) + " " + dir + ": cannot create the directory" +
				  (ec ? " (" + ec.message() + ")" : std::string()));
	}
}

// Runs the scenario; anything the simulation rejects becomes a usage_error naming the file.
inline run_result run_checked(const scenario &sc, const run_options &opt)
{
	try {
		return run_scenario(sc, opt);
	} catch (const usage_error &e) {
		const std::string msg = e.what();
		if (msg.rfind(sc.source + ":", 0) == 0) {
			throw;
		}
		throw usage_error(sc.source + ": " + msg);
	} catch (const std::exception &e) {
		throw usage_error(sc.source + ": the simulation rejected the scenario: " + e.what());
	}
}

// Writes DIR/summary.json and DIR/trajectory.png.
inline void write_outputs(const scenario &sc, const run_result &r, const std::string &dir)
{
	write_summary(r, (std::filesystem::path(dir) / "summary.json").string());
	write_trajectory_png(sc, r, (std::filesystem::path(dir) / "trajectory.png").string());
}

// A strictly parsed unsigned seed ("--seed 12"); usage_error otherwise.
inline std::uint64_t parse_seed(const std::string &s)
{
	if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos || s.size() > 20) {
		throw usage_error("--seed: must be a non-negative integer, got '" + s + "'");
	}
	// The scenario file's range (schema.json "seed"): 0 .. 2^32 - 1.
	constexpr std::uint64_t max_seed = 4294967295u;
	std::uint64_t v = max_seed + 1;
	try {
		v = std::stoull(s);
	} catch (const std::exception &) {
		/* more than 64 bits: out of range below */
	}
	if (v > max_seed) {
		throw usage_error("--seed: must be <= 4294967295, got '" + s + "'");
	}
	return v;
}

} // namespace oa::sil
