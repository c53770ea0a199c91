#include "report/summary.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

namespace oa::sil
{
namespace
{

using ojson = nlohmann::ordered_json;

// Rounds to `decimals` decimal places through text, so that the double written is the one
// nearest the short decimal (23.324, not 23.323999999999998).
double round_to(double v, int decimals)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
	const double r = std::strtod(buf, nullptr);
	return r == 0.0 ? 0.0 : r; // no -0
}

ojson opt(const std::optional<double> &v, int step)
{
	return v ? ojson(round_to(*v, step)) : ojson(nullptr);
}

constexpr int us = 6; // decimals of seconds: 1 us
constexpr int um = 6; // decimals of metres: 1 um

std::string fixed(double v, int decimals)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
	return buf;
}

std::string show(const std::optional<double> &v, double scale, int decimals, const char *unit)
{
	return v ? fixed(*v * scale, decimals) + " " + unit : std::string("null");
}

} // namespace

nlohmann::ordered_json summary_json(const run_result &r)
{
	ojson j;
	j["scenario"] = r.scenario;
	j["seed"] = r.seed;
	j["outcome"] = to_string(r.outcome);
	j["collision"] = r.collision;
	j["host_reacquired"] = r.host_reacquired;
	j["first_detection_s"] = opt(r.first_detection_s, us);
	j["detection_response_s"] = opt(r.detection_response_s, us);
	j["avoidance_response_s"] = opt(r.avoidance_response_s, us);
	j["final_deviation_m"] = opt(r.final_deviation_m, um);
	j["max_deviation_m"] = opt(r.max_deviation_m, um);
	j["rejoin_time_s"] = opt(r.rejoin_time_s, us);
	j["turns"] = r.turns;
	j["advances"] = r.advances;
	j["scans"] = r.scans;
	j["false_detections"] = r.false_detections;
	j["sim_time_s"] = round_to(r.sim_time_s, us);
	ojson ev = ojson::array();
	for (const auto &e : r.events) {
		ev.push_back(
		    {{"t_s", round_to(e.t_s, us)}, {"kind", e.kind}, {"detail", e.detail}});
	}
	j["events"] = ev;
	if (r.has_faults) {
		ojson fa = ojson::array();
		for (const auto &f : r.faults) {
			fa.push_back({{"kind", f.kind},
				      {"start_s", opt(f.start_s, us)},
				      {"end_s", opt(f.end_s, us)},
				      {"detected_at_s", opt(f.detected_at_s, us)},
				      {"detection_s", opt(f.detection_s, us)},
				      {"cause", f.cause ? ojson(*f.cause) : ojson(nullptr)},
				      {"stopped_s", opt(f.stopped_s, us)},
				      {"restarted", f.restarted}});
		}
		j["faults"] = fa;
	}
	if (r.timing) {
		const timing_figures &f = *r.timing;
		j["timing"] = {{"model", f.model},
			       {"detection_scan_s", opt(f.detection_scan_s, us)},
			       {"avoidance_scan_s", opt(f.avoidance_scan_s, us)},
			       {"turn_period_s", opt(f.turn_period_s, us)},
			       {"turn_periods", f.turn_periods},
			       {"advance_period_s", opt(f.advance_period_s, us)},
			       {"advance_periods", f.advance_periods}};
	}
	j["wall_time_s"] = round_to(r.wall_time_s, us);
	j["realtime_factor"] = round_to(r.realtime_factor, 1);
	return j;
}

const std::vector<std::string> &summary_wall_keys()
{
	static const std::vector<std::string> keys = {"wall_time_s", "realtime_factor"};
	return keys;
}

void write_summary(const run_result &r, const std::string &path)
{
	std::ofstream out(path, std::ios::binary | std::ios::trunc);
	out << summary_json(r).dump(2) << "\n";
	out.close();
	if (!out) {
		throw usage_error(path + ": cannot write the summary");
	}
}

std::string summary_line(const run_result &r)
{
	std::ostringstream s;
	s << r.scenario << ": " << to_string(r.outcome) << ", final deviation "
	  << show(r.final_deviation_m, 1000.0, 1, "mm") << ", " << r.turns << " turns, "
	  << r.advances << " advances, sim " << fixed(r.sim_time_s, 1) << " s, "
	  << fixed(r.realtime_factor, 0) << "x real time";
	return s.str();
}

std::vector<std::string> check_expect(const expectation &e, const run_result &r)
{
	std::vector<std::string> bad;
	auto yes_no = [](bool b) { return b ? std::string("true") : std::string("false"); };
	if (e.outcome && *e.outcome != to_string(r.outcome)) {
		bad.push_back("outcome: expected " + *e.outcome + ", got " + to_string(r.outcome));
	}
	if (e.collision && *e.collision != r.collision) {
		bad.push_back("collision: expected " + yes_no(*e.collision) + ", got " +
			      yes_no(r.collision));
	}
	if (e.host_reacquired && *e.host_reacquired != r.host_reacquired) {
		bad.push_back("host_reacquired: expected " + yes_no(*e.host_reacquired) + ", got " +
			      yes_no(r.host_reacquired));
	}
	if (e.detected && *e.detected != r.first_detection_s.has_value()) {
		bad.push_back(std::string("detected: expected ") +
			      (*e.detected ? "a detection, got none"
					   : "no detection, got one at " +
						 fixed(*r.first_detection_s, 3) + " s"));
	}
	if (e.max_final_deviation_m) {
		if (!r.final_deviation_m) {
			bad.push_back("max_final_deviation_m: expected |final_deviation_m| <= " +
				      fixed(*e.max_final_deviation_m, 4) + " m, got null");
		} else if (std::abs(*r.final_deviation_m) > *e.max_final_deviation_m) {
			bad.push_back("max_final_deviation_m: expected |final_deviation_m| <= " +
				      fixed(*e.max_final_deviation_m, 4) + " m, got " +
				      fixed(*r.final_deviation_m, 4) + " m");
		}
	}
	if (e.max_abs_deviation_m) {
		if (!r.max_deviation_m) {
			bad.push_back("max_abs_deviation_m: expected |max_deviation_m| <= " +
				      fixed(*e.max_abs_deviation_m, 4) + " m, got null");
		} else if (std::abs(*r.max_deviation_m) > *e.max_abs_deviation_m) {
			bad.push_back("max_abs_deviation_m: expected |max_deviation_m| <= " +
				      fixed(*e.max_abs_deviation_m, 4) + " m, got " +
				      fixed(*r.max_deviation_m, 4) + " m");
		}
	}
	if (e.avoid_side) {
		const double d = r.max_deviation_m.value_or(0.0);
		const std::string got = d > 0.0 ? "left" : d < 0.0 ? "right" : "none";
		if (got != *e.avoid_side) {
			bad.push_back("avoid_side: expected " + *e.avoid_side + ", got " + got +
				      " (max_deviation_m " + fixed(d, 4) + " m)");
		}
	}
	if (e.max_false_detections && r.false_detections > *e.max_false_detections) {
		bad.push_back(
		    "max_false_detections: expected <= " + std::to_string(*e.max_false_detections) +
		    ", got " + std::to_string(r.false_detections));
	}
	if (e.max_rejoin_time_s) {
		if (!r.rejoin_time_s) {
			bad.push_back("max_rejoin_time_s: expected a rejoin within " +
				      fixed(*e.max_rejoin_time_s, 1) + " s, got none");
		} else if (*r.rejoin_time_s > *e.max_rejoin_time_s) {
			bad.push_back(
			    "max_rejoin_time_s: expected <= " + fixed(*e.max_rejoin_time_s, 1) +
			    " s, got " + fixed(*r.rejoin_time_s, 1) + " s");
		}
	}
	return bad;
}

} // namespace oa::sil
