// oa-sil replay LOG.lcmlog: feeds a logged run's firmware inputs (OA_FW_IO) back into the
// firmware alone, on a sil board with nothing behind it, and checks that every logged firmware
// output (PIA writes, serial bytes, OA_SCAN, OA_AVOID) comes out bit for bit (sil/README.md,
// "Telemetry (LCM)"). Exit 0 identical, 1 with the first difference, 2 for a log it cannot use
// (not a log, damaged or incomplete: "log damaged/incomplete at record N").
#include "command.hpp"
#include "scenario/scenario.hpp"
#include "sim/firmware.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/replay.hpp"
#include "telemetry/replay_firmware.hpp"

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

namespace
{

// The scenario the run logged (OA_EVENT kind "scenario"), or the one given with --scenario.
oa::sil::scenario logged_scenario(const std::string &log_path, const std::string &override_path)
{
	if (!override_path.empty()) {
		return oa::sil::load_scenario(override_path);
	}
	oa::telemetry::log_reader log(log_path);
	while (auto ev = log.next()) {
		if (ev->channel != oa::telemetry::chan_event) {
			continue;
		}
		oa::event_t e;
		if (!oa::telemetry::decode(ev->data, e)) {
			throw oa::telemetry::log_damaged(log_path, log.records() - 1,
							 "OA_EVENT data is not an oa.event_t");
		}
		if (e.kind == oa::telemetry::event_kind_scenario) {
			return oa::sil::parse_scenario_text(e.detail,
							    log_path + " (logged scenario)");
		}
	}
	throw oa::sil::usage_error(log_path + ": no logged scenario (OA_EVENT kind \"scenario\"); "
					      "give --scenario FILE");
}

std::string seconds(int64_t utime)
{
	std::ostringstream os;
	os << std::fixed << std::setprecision(6) << static_cast<double>(utime) * 1e-6;
	return os.str();
}

int replay_command(const std::string &log_path, const std::string &scenario_path,
		   bool allow_incomplete)
{
	try {
		const oa::sil::scenario sc = logged_scenario(log_path, scenario_path);
		oa::telemetry::replay_firmware fw(sc);
		const auto wall_start = std::chrono::steady_clock::now(); /* to report speed only */
		oa::telemetry::replay_options ro;
		ro.allow_incomplete = allow_incomplete;
		const auto res = oa::telemetry::replay_log(log_path, fw, ro);
		if (!res.log.warning.empty()) {
			std::cerr << "oa-sil: warning: " << res.log.warning
				  << " (--allow-incomplete: replayed the " << res.log.records
				  << " records before it)\n";
		}
		const double wall_s =
		    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start)
			.count();
		if (res.first_difference) {
			const auto &d = *res.first_difference;
			std::cout << "replay: DIFFERENT at t=" << seconds(d.utime) << " s";
			if (d.step_count == -1) {
				std::cout << " (initialisation)";
			} else if (d.step_count >= 0) {
				std::cout << " (step " << d.step_count << ")";
			}
			std::cout << ": " << d.what << "\n";
			return 1;
		}
		std::cout << "replay: identical: " << res.steps << " steps, " << res.records
			  << " HAL records, " << res.scans << " scans, " << res.avoids
			  << " avoidance states (" << std::fixed << std::setprecision(2) << wall_s
			  << " s wall)\n";
		return 0;
	} catch (const oa::telemetry::telemetry_error &e) {
		throw oa::sil::usage_error(e.what());
	}
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto log = std::make_shared<std::string>();
	auto sc = std::make_shared<std::string>();
	auto *sub = app.add_subcommand("replay", "Replay a logged run into the firmware alone and "
						 "check its outputs bit for bit");
	sub->add_option("log", *log, "LCM log written by oa-sil run --log")->required();
	sub->add_option("--scenario", *sc,
			"Configure the firmware from this scenario instead of the logged one");
	sub->footer("Exit codes: 0 identical, 1 the firmware's outputs differ (first difference "
		    "printed), 2 a log it cannot use.\nExample: oa-sil replay out/run.lcmlog");
	auto incomplete = std::make_shared<bool>(false);
	sub->add_flag("--allow-incomplete", *incomplete,
		      "Replay a log without its end-of-run record or cut at its end (a killed "
		      "run) with a warning, instead of rejecting it");
	return oa::sil::command{
	    sub, [log, sc, incomplete] { return replay_command(*log, *sc, *incomplete); }};
});
