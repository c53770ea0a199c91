// What oa-sil run and oa-sil sweep share: running one loaded scenario and writing its outputs.
#pragma once

#include "command.hpp"
#include "report/summary.hpp"
#include "report/trajectory.hpp"
#include "scenario/scenario.hpp"
#include "sim/sim.hpp"

#include <atomic>
#include <csignal>
#include <filesystem>
#include <ostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace oa::sil
{

// Creates `dir` (and its parents); usage_error naming the option when it cannot.
inline void make_output_dir(const std::string &dir, const char *option)
{
	std::error_code ec;
	std::filesystem::create_directories(dir, ec);
	if (ec || !std::filesystem::is_directory(dir)) {
		throw usage_error(std::string(option) + " " + dir +
				  ": cannot create the directory" +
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
		throw usage_error(sc.source +
				  ": the simulation rejected the scenario: " + e.what());
	}
}

// Set by SIGINT / SIGTERM while a stop_on_signals is alive; a run given it as
// run_options::stop ends with outcome interrupted.
inline std::atomic<bool> &stop_flag()
{
	static std::atomic<bool> flag{false};
	return flag;
}

extern "C" inline void oa_sil_on_stop_signal(int)
{
	stop_flag().store(true);
}

// Ctrl-C (and SIGTERM) request a clean stop for the lifetime of this object, then the
// previous handlers come back.
class stop_on_signals
{
      public:
	stop_on_signals()
	{
		stop_flag().store(false);
		old_int_ = std::signal(SIGINT, oa_sil_on_stop_signal);
		old_term_ = std::signal(SIGTERM, oa_sil_on_stop_signal);
	}
	~stop_on_signals()
	{
		std::signal(SIGINT, old_int_);
		std::signal(SIGTERM, old_term_);
	}
	stop_on_signals(const stop_on_signals &) = delete;
	stop_on_signals &operator=(const stop_on_signals &) = delete;

      private:
	void (*old_int_)(int) = SIG_DFL;
	void (*old_term_)(int) = SIG_DFL;
};

// Moves the finished temporary file `tmp` onto `path` (atomic on one file system: a reader
// sees the old file or the new one, never half of one); usage_error when it cannot.
inline void commit_file(const std::filesystem::path &tmp, const std::filesystem::path &path)
{
	std::error_code ec;
	std::filesystem::rename(tmp, path, ec);
	if (ec) {
		std::filesystem::remove(tmp, ec);
		throw usage_error(path.string() + ": cannot write (" + ec.message() + ")");
	}
}

// Writes DIR/summary.json and DIR/trajectory.png, each through a temporary file in DIR
// (".NAME.tmp.EXT", the extension kept for the image encoder) renamed into place.
inline void write_outputs(const scenario &sc, const run_result &r, const std::string &dir)
{
	const std::filesystem::path d(dir);
	write_summary(r, (d / ".summary.tmp.json").string());
	commit_file(d / ".summary.tmp.json", d / "summary.json");
	write_trajectory_png(sc, r, (d / ".trajectory.tmp.png").string());
	commit_file(d / ".trajectory.tmp.png", d / "trajectory.png");
}

// The scenario's expectations not met, and the line that reports them: a recorded known
// failure (expect.known_failure) is reported with its reason and does not fail the run.
inline void report_expect(const scenario &sc, const std::vector<std::string> &failed,
			  std::ostream &err)
{
	for (const auto &f : failed) {
		err << "oa-sil: " << sc.name << ": expect not met"
		    << (sc.expect.known_failure
			    ? " (known failure: " + *sc.expect.known_failure + ")"
			    : std::string())
		    << ": " << f << "\n";
	}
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
