// oa-sil thesis --out DIR: every experiment of the thesis' chapters 8 and 9 that the harness
// sets up (the table `experiments` below, also in sil/README.md "oa-sil thesis"), each run with
// the thesis' policy (overrides.fw.policy 0) and with the default policy (SAFE), judged against
// what the thesis reports. Writes DIR/<id>/<policy>/<run>/{summary.json,trajectory.png},
// DIR/thesis.json and DIR/index.html (per experiment: the thesis' section, figure and number,
// the SIL's numbers with both policies, the trajectory pictures and the verdict). Runs are
// deterministic (same files, same results); progress on stderr.
// Exit 0 every experiment reproduced, or differs for the reason its row records; 1 one differs
// with no recorded reason; 2 bad input (an option, a scenario file, a run the simulation
// rejected); 130 interrupted.
#include "batch_common.hpp"
#include "command.hpp"
#include "run_common.hpp"
#include "sim/overrides.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace
{

using namespace oa::sil;
namespace fs = std::filesystem;

// How an experiment's runs are judged against the thesis' qualitative result.
enum class judge {
	detected,	   // every run: the unit took the drives for the obstacle
	not_detected,	   // every run: never took the drives, no false detection
	not_avoided,	   // every run: no TURN or ADVANCE, within 0.02 m of the path
	avoided,	   // every run: rejoined, no collision
	turn_limit_halt,   // halted_cannot_pass for the 90 degree turn limit, no collision
	smaller_deviation, // run 2 (the obstacle moved away) deviates less than run 1 (static)
	accuracy,	   // every run rejoined within `tolerance_m` of the path
	different_route,   // two runs: routes differ by >= tolerance_m, both back on the path
	repeatable,	   // two runs: routes within tolerance_m, both back on the path
	response_times,	   // 8031 timing: detection 0.8 s, first move 2.48 s within 15 %
};

const char *judge_name(judge j)
{
	switch (j) {
	case judge::detected:
		return "detected";
	case judge::not_detected:
		return "not_detected";
	case judge::not_avoided:
		return "not_avoided";
	case judge::avoided:
		return "avoided";
	case judge::turn_limit_halt:
		return "turn_limit_halt";
	case judge::smaller_deviation:
		return "smaller_deviation";
	case judge::accuracy:
		return "accuracy";
	case judge::different_route:
		return "different_route";
	case judge::repeatable:
		return "repeatable";
	case judge::response_times:
		return "response_times";
	}
	return "unknown";
}

// One row of the thesis' experiments. Scenario files are relative to --scenarios; each runs
// once per seed (none: the file's own seed).
struct experiment {
	const char *id;
	const char *section;
	const char *figure;
	const char *title;
	const char *thesis; // what the thesis reports, with its number
	const char *how;    // how the SIL's runs are judged (for people)
	std::vector<const char *> files;
	std::vector<std::uint64_t> seeds;
	judge kind;
	double tolerance_m;
	// Why the harness is known to give another result, when it is (the verdict "differs"
	// is then expected); empty: the experiment must reproduce.
	const char *known_difference;
	// A key set in every file of the experiment (KEY.PATH=VALUE, as sweep --set), after the
	// policy's; null: none.
	const char *set = nullptr;
};

const std::vector<experiment> &experiments()
{
	static const std::vector<experiment> table = {
	    {"fig832a",
	     "8.3",
	     "8.3.2a",
	     "Pascal model: one obstacle",
	     "the model goes round a single obstacle and back onto its path (screen dump, trail "
	     "shown)",
	     "rejoined, no collision",
	     {"thesis/fig832a_one.json"},
	     {},
	     judge::avoided,
	     0.0,
	     ""},
	    {"fig832b",
	     "8.3",
	     "8.3.2b",
	     "Pascal model: two obstacles",
	     "two obstacles avoided, back on the path",
	     "rejoined, no collision",
	     {"thesis/fig832b_two.json"},
	     {},
	     judge::avoided,
	     0.0,
	     ""},
	    {"fig832c",
	     "8.3",
	     "8.3.2c",
	     "Pascal model: three obstacles",
	     "three obstacles avoided, back on the path",
	     "rejoined, no collision",
	     {"thesis/fig832c_three.json"},
	     {},
	     judge::avoided,
	     0.0,
	     ""},
	    {"fig832_listing",
	     "8.3, appendix 3",
	     "8.3.2a-c",
	     "figure 8.3.2 in the listing's order (scan before each move)",
	     "figure 8.3.2 is the Pascal model, which scans after each move; the 8031 listing "
	     "scans before each turn and during each advance (setting listing_order 1)",
	     "all three rejoined, no collision; the numbers against fig832a-c's",
	     {"thesis/fig832a_one.json", "thesis/fig832b_two.json", "thesis/fig832c_three.json"},
	     {},
	     judge::avoided,
	     0.0,
	     "",
	     "overrides.fw.listing_order=1"},
	    {"t92_card",
	     "9.2",
	     "9.2.1, 9.2.2",
	     "the 50 x 20 mm test card",
	     "detected: a complete light code is reflected by the 50 mm x 20 mm card (the "
	     "design's smallest object, 5.1-5.2)",
	     "the unit takes the drives",
	     {"thesis92_card.json"},
	     {},
	     judge::detected,
	     0.0,
	     ""},
	    {"t92_matt_black",
	     "9.2",
	     "9.2.3",
	     "matt black radiator part, oblique",
	     "detected although matt black (lustreless) and oblique to the projector and camera",
	     "the unit takes the drives",
	     {"thesis92_matt_black.json"},
	     {},
	     judge::detected,
	     0.0,
	     ""},
	    {"t92_gloss_white",
	     "9.2",
	     "9.2.4",
	     "gloss white board",
	     "detected; the auto-iris prevents saturation, the codes stay clearly defined",
	     "the unit takes the drives",
	     {"thesis92_gloss_white.json"},
	     {},
	     judge::detected,
	     0.0,
	     ""},
	    {"t92_markings",
	     "9.2, 3.4",
	     "3.4.5",
	     "white floor markings",
	     "flat features on the floor are not obstacles (the structured light sees height, "
	     "unlike the lamp-and-edge systems of 2.x)",
	     "never takes the drives, no false detection",
	     {"thesis/thesis92_markings.json"},
	     {},
	     judge::not_detected,
	     0.0,
	     ""},
	    {"t92_spill",
	     "9.2, 3.4",
	     "-",
	     "spilt liquid (specular patch)",
	     "a spilt liquid on the floor is not an obstacle",
	     "never takes the drives, no false detection",
	     {"thesis/thesis92_spill.json"},
	     {},
	     judge::not_detected,
	     0.0,
	     ""},
	    {"t92_bars_default",
	     "3.4",
	     "3.4.5",
	     "uniform bars wall, EPROM default template",
	     "the coded mask keeps uniform vertical bars (railings, markings on walls) from being "
	     "taken for an obstacle",
	     "no avoidance move, stays within 0.02 m of its path",
	     {"thesis92_bars_wall_defaults.json"},
	     {},
	     judge::not_avoided,
	     0.0,
	     "the EPROM default template (T1, T2 2..6 px, T3 4..24 px) accepts the 8-12 px period "
	     "of uniform bars in about 35 % of frames: only a learned template tells them apart"},
	    {"t92_bars_learned",
	     "3.4",
	     "3.4.5",
	     "uniform bars wall, learned template",
	     "as above, with the template the installer learned (appendix 2's learning sequence)",
	     "no avoidance move, stays within 0.02 m of its path",
	     {"thesis92_bars_wall.json"},
	     {},
	     judge::not_avoided,
	     0.0,
	     ""},
	    {"t93_timing",
	     "9.3",
	     "9.3.1, 9.3.2",
	     "response times on the 8031 (timing model)",
	     "detection about 0.8 s; first avoidance move 2.4 s predicted, 2.48 s measured",
	     "timing 8031: detection and first move within 15 % of 0.8 s and 2.48 s",
	     {"thesis93_timing.json"},
	     {},
	     judge::response_times,
	     0.0,
	     ""},
	    {"t936",
	     "9.3",
	     "9.3.6, 9.3.7",
	     "obstacle pushed back into the path while turning",
	     "repeatedly repelled, turning in 5 degree steps until the software's 90 degree "
	     "limit, then halt",
	     "halted_cannot_pass for the turn limit, no collision",
	     {"thesis/thesis936_pushed.json"},
	     {},
	     judge::turn_limit_halt,
	     0.0,
	     ""},
	    {"t938",
	     "9.3",
	     "9.3.8",
	     "obstacle moved away after detection",
	     "deviates less than the run with the obstacle left fully in front",
	     "|max deviation| of the moved run < the static run's, no collision",
	     {"thesis/thesis938_static.json", "thesis/thesis938_moved_away.json"},
	     {},
	     judge::smaller_deviation,
	     0.0,
	     ""},
	    {"t939",
	     "9.3",
	     "9.3.9",
	     "a second obstacle met during the avoidance",
	     "both obstructions avoided in real time",
	     "rejoined, no collision",
	     {"thesis/thesis939_second.json"},
	     {},
	     judge::avoided,
	     0.0,
	     ""},
	    {"t94_accuracy",
	     "9.4",
	     "9.4.3",
	     "accuracy: 0.4 m from the reference wall",
	     "several runs: 0.38-0.42 m from the wall after the avoidance, about +/-0.02 m",
	     "5 seeds of the realistic noise: every run rejoined within 0.02 m of the path",
	     {"thesis/thesis94_accuracy.json"},
	     {1, 2, 3, 4, 5},
	     judge::accuracy,
	     0.02,
	     "the wall is no longer in view (thesis optics: the light ends 0.89 m ahead, so "
	     "the wall 0.65 m from the path is seen only at a heading of 24 degrees or more "
	     "towards it; in the harness optics, from 4.9 degrees, and the return never ended) "
	     "and every run rejoins; but the THESIS policy returns by dead reckoning alone and "
	     "the realistic noise preset leaves it 41-56 mm off the path, as without the wall "
	     "(next row)"},
	    {"t94_nowall",
	     "9.4",
	     "9.4.3",
	     "accuracy without the wall (same obstacle and noise)",
	     "about +/-0.02 m of the path after the avoidance",
	     "5 seeds of the realistic noise: every run rejoined within 0.02 m of the path",
	     {"thesis/thesis94_accuracy_nowall.json"},
	     {1, 2, 3, 4, 5},
	     judge::accuracy,
	     0.02,
	     "the THESIS policy returns by dead reckoning alone, and the realistic noise preset "
	     "(wheel diameters, slip: sil/README.md, Noise model) leaves it up to 45 mm off the "
	     "path after the 5 m detour; the thesis' +/-0.02 m needs better matched wheels than "
	     "the preset draws (the default policy's final approach on the guide wire sensor "
	     "comes within 5 mm)"},
	    {"t944",
	     "9.4",
	     "9.4.4",
	     "the same obstacle moved further into the path",
	     "a different route each time, back on the original path both times",
	     "max deviations differ by >= 0.05 m, both rejoined within 0.02 m",
	     {"thesis/thesis944_near.json", "thesis/thesis944_further.json"},
	     {},
	     judge::different_route,
	     0.05,
	     ""},
	    {"t945",
	     "9.4",
	     "9.4.5",
	     "repeatability: the same start twice",
	     "no significant difference in the paths taken",
	     "2 seeds of the realistic noise: max and final deviations within 0.05 m of each "
	     "other, both rejoined",
	     {"thesis/thesis945_repeat.json"},
	     {1, 2},
	     judge::repeatable,
	     0.05,
	     ""},
	};
	return table;
}

// The two policies every experiment is run with.
struct policy {
	const char *key;   // folder and JSON key
	const char *label; // for people
	const char *set;   // the key set in every file ("" none)
};
const policy policies[] = {
    {"thesis", "THESIS policy", "overrides.fw.policy=0"},
    {"default", "default policy (SAFE)", ""},
};
constexpr std::size_t n_policies = sizeof policies / sizeof policies[0];

struct thesis_args {
	std::string out = "out/thesis";
	std::string scenarios = "sil/scenarios";
	unsigned jobs = 0;
	std::vector<std::string> only;
};

struct run_item {
	std::size_t exp = 0;
	std::size_t pol = 0;
	std::string file; // relative to --scenarios
	std::optional<std::uint64_t> seed;
	std::string name; // the run's folder below DIR/<id>/<policy>/
	scenario sc;
	std::optional<run_result> result;
	std::string error;
};

// A judgement of one experiment's runs with one policy.
struct judgement {
	bool holds = false;
	std::string numbers; // the SIL's figures, for people
	std::string why;     // when it does not hold: what is missing
};

std::string fmt(const char *f, double v)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, f, v);
	return buf;
}

std::string mm(const std::optional<double> &v)
{
	return v ? fmt("%.1f mm", *v * 1000.0) : std::string("-");
}

std::string run_numbers(const run_result &r)
{
	std::string s = std::string(to_string(r.outcome)) + ", ";
	s += r.first_detection_s ? "detected at " + fmt("%.2f s", *r.first_detection_s)
				 : std::string("not detected");
	if (r.false_detections != 0) {
		s += ", " + std::to_string(r.false_detections) + " false detections";
	}
	if (r.first_detection_s) {
		s += ", max deviation " + mm(r.max_deviation_m) + ", final " +
		     mm(r.final_deviation_m) + ", " + std::to_string(r.turns) + " turns, " +
		     std::to_string(r.advances) + " advances";
	}
	return s;
}

std::string cannot_pass_reason(const run_result &r)
{
	for (const auto &e : r.events) {
		if (e.kind == "cannot_pass") {
			return e.detail;
		}
	}
	return "";
}

double abs_or(const std::optional<double> &v, double none)
{
	return v ? std::fabs(*v) : none;
}

judgement judge_runs(const experiment &x, const std::vector<const run_result *> &runs)
{
	judgement j;
	std::ostringstream num;
	std::vector<std::string> missing;
	auto all = [&](const std::function<bool(const run_result &)> &ok, const char *what) {
		bool every = true;
		for (const auto *r : runs) {
			if (!ok(*r)) {
				every = false;
			}
		}
		if (!every) {
			missing.emplace_back(what);
		}
		return every;
	};
	if (runs.size() == 1) {
		num << run_numbers(*runs[0]);
	} else {
		for (std::size_t i = 0; i < runs.size(); ++i) {
			num << (i ? "; " : "") << runs[i]->scenario << " seed " << runs[i]->seed
			    << ": " << run_numbers(*runs[i]);
		}
	}
	const auto no_collision = [](const run_result &r) { return !r.collision; };
	const auto rejoined = [](const run_result &r) {
		return r.outcome == run_outcome::rejoined && !r.collision;
	};
	switch (x.kind) {
	case judge::detected:
		all([](const run_result &r) { return r.first_detection_s.has_value(); },
		    "not detected");
		break;
	case judge::not_detected:
		all([](const run_result &r) { return !r.first_detection_s; },
		    "the unit took the drives");
		all([](const run_result &r) { return r.false_detections == 0; },
		    "false detections");
		break;
	case judge::not_avoided:
		all(no_collision, "a collision");
		all([](const run_result &r) { return r.turns == 0 && r.advances == 0; },
		    "the unit made avoidance moves");
		all([](const run_result &r) { return abs_or(r.max_deviation_m, 0.0) <= 0.02; },
		    "the vehicle left its path");
		break;
	case judge::avoided:
		all(no_collision, "a collision");
		all(rejoined, "not back on the path (not rejoined)");
		break;
	case judge::turn_limit_halt:
		all(no_collision, "a collision");
		all(
		    [](const run_result &r) {
			    return r.outcome == run_outcome::halted_cannot_pass;
		    },
		    "no halt");
		all([](const run_result &r) { return cannot_pass_reason(r) == "turn_limit"; },
		    "not halted for the 90 degree turn limit");
		if (!runs.empty()) {
			const std::string why = cannot_pass_reason(*runs[0]);
			num << (why.empty() ? "" : ", halt: " + why);
		}
		break;
	case judge::smaller_deviation:
		all(no_collision, "a collision");
		if (runs.size() == 2) {
			const double st = abs_or(runs[0]->max_deviation_m, 0.0);
			const double mv = abs_or(runs[1]->max_deviation_m, 0.0);
			num.str("");
			num << "static: " << run_numbers(*runs[0])
			    << "; moved away: " << run_numbers(*runs[1]) << "; |max deviation| "
			    << fmt("%.0f", mv * 1000.0) << " mm against "
			    << fmt("%.0f", st * 1000.0) << " mm static";
			if (!runs[1]->first_detection_s) {
				missing.emplace_back("the moved obstacle was never detected");
			} else if (!(mv < st)) {
				missing.emplace_back("the moved run does not deviate less");
			}
		}
		break;
	case judge::accuracy: {
		all(no_collision, "a collision");
		all(rejoined, "not back on the path (not rejoined)");
		double lo = 1e9, hi = -1e9;
		bool any = false;
		for (const auto *r : runs) {
			if (r->final_deviation_m && r->outcome == run_outcome::rejoined) {
				lo = std::min(lo, *r->final_deviation_m);
				hi = std::max(hi, *r->final_deviation_m);
				any = true;
			}
		}
		std::string head;
		if (any) {
			head = "final deviations of the rejoined runs " +
			       fmt("%+.1f", lo * 1000.0) + " .. " + fmt("%+.1f mm", hi * 1000.0) +
			       "; ";
			if (std::fabs(lo) > x.tolerance_m || std::fabs(hi) > x.tolerance_m) {
				missing.emplace_back("a final deviation beyond the tolerance");
			}
		}
		num.str(head + num.str());
		break;
	}
	case judge::different_route:
	case judge::repeatable:
		all(no_collision, "a collision");
		all(rejoined, "not back on the path (not rejoined)");
		if (runs.size() == 2) {
			const double a = runs[0]->max_deviation_m.value_or(0.0);
			const double b = runs[1]->max_deviation_m.value_or(0.0);
			const double fa = runs[0]->final_deviation_m.value_or(0.0);
			const double fb = runs[1]->final_deviation_m.value_or(0.0);
			const double d = std::fabs(a - b);
			num.str("max deviations " + fmt("%.0f", a * 1000.0) + " and " +
				fmt("%.0f mm", b * 1000.0) + " (differ by " +
				fmt("%.0f mm", d * 1000.0) + "), final " +
				fmt("%.1f", fa * 1000.0) + " and " + fmt("%.1f mm", fb * 1000.0) +
				"; " + num.str());
			if (x.kind == judge::different_route) {
				if (d < x.tolerance_m) {
					missing.emplace_back("the same route both times");
				}
				if (std::fabs(fa) > 0.02 || std::fabs(fb) > 0.02) {
					missing.emplace_back("not within 0.02 m of the path");
				}
			} else if (d > x.tolerance_m || std::fabs(fa - fb) > x.tolerance_m) {
				missing.emplace_back("the routes differ significantly");
			}
		}
		break;
	case judge::response_times:
		for (const auto *r : runs) {
			if (!r->timing || !r->timing->detection_scan_s ||
			    !r->timing->avoidance_scan_s) {
				missing.emplace_back("no timing figures");
				continue;
			}
			const double det = *r->timing->detection_scan_s;
			const double av = *r->timing->avoidance_scan_s;
			num.str("detection " + fmt("%.3f s", det) + ", first move " +
				fmt("%.3f s", av) + "; " + num.str());
			if (std::fabs(det - 0.8) > 0.15 * 0.8) {
				missing.emplace_back("detection not within 15 % of 0.8 s");
			}
			if (std::fabs(av - 2.48) > 0.15 * 2.48) {
				missing.emplace_back("first move not within 15 % of 2.48 s");
			}
		}
		break;
	}
	j.holds = missing.empty();
	for (std::size_t i = 0; i < missing.size(); ++i) {
		j.why += (i ? "; " : "") + missing[i];
	}
	j.numbers = num.str();
	return j;
}

struct experiment_result {
	const experiment *x = nullptr;
	std::vector<const run_item *> runs[n_policies];
	judgement judged[n_policies];
	bool ran = false;    // every run finished
	std::string verdict; // "reproduced", "differs", "not run"
	std::string reason;
	bool unexpected = false; // differs with no recorded reason
};

std::vector<run_item> load_items(const thesis_args &a, std::vector<std::size_t> &chosen)
{
	const auto &table = experiments();
	std::set<std::string> ids;
	for (const auto &x : table) {
		ids.insert(x.id);
	}
	for (const auto &o : a.only) {
		if (ids.count(o) == 0) {
			std::string all;
			for (const auto &x : table) {
				all += (all.empty() ? "" : ", ") + std::string(x.id);
			}
			throw usage_error("--only: no experiment '" + o + "' (one of " + all + ")");
		}
	}
	std::error_code ec;
	if (!fs::is_directory(a.scenarios, ec)) {
		throw usage_error("--scenarios " + a.scenarios +
				  ": no such directory (the sil/scenarios folder of the source "
				  "tree; run from its top, or name it)");
	}
	std::vector<run_item> items;
	for (std::size_t e = 0; e < table.size(); ++e) {
		const auto &x = table[e];
		if (!a.only.empty() &&
		    std::find(a.only.begin(), a.only.end(), x.id) == a.only.end()) {
			continue;
		}
		chosen.push_back(e);
		for (std::size_t p = 0; p < n_policies; ++p) {
			for (const char *f : x.files) {
				const std::string path = (fs::path(a.scenarios) / f).string();
				if (!fs::is_regular_file(path, ec)) {
					throw usage_error(path +
							  ": no such scenario file (experiment " +
							  x.id + ")");
				}
				scenario sc = load_scenario(path);
				if (policies[p].set[0] != '\0' || x.set != nullptr) {
					auto doc = nlohmann::ordered_json::parse(read_text(path));
					if (policies[p].set[0] != '\0') {
						apply_set(doc, policies[p].set, "policy");
					}
					if (x.set != nullptr) {
						apply_set(doc, x.set, x.id);
					}
					sc = parse_scenario(doc, path);
				}
				check_overrides(sc);
				std::vector<std::optional<std::uint64_t>> seeds;
				for (auto s : x.seeds) {
					seeds.emplace_back(s);
				}
				if (seeds.empty()) {
					seeds.emplace_back(std::nullopt);
				}
				for (const auto &s : seeds) {
					run_item it;
					it.exp = e;
					it.pol = p;
					it.file = f;
					it.seed = s;
					it.sc = sc;
					it.name =
					    s ? sc.name + "_seed" + std::to_string(*s) : sc.name;
					items.push_back(std::move(it));
				}
			}
		}
	}
	return items;
}

std::string run_dir(const run_item &it)
{
	return std::string(experiments()[it.exp].id) + "/" + policies[it.pol].key + "/" + it.name;
}

void decide(experiment_result &er)
{
	const experiment &x = *er.x;
	er.ran = true;
	for (std::size_t p = 0; p < n_policies; ++p) {
		std::vector<const run_result *> rs;
		for (const auto *it : er.runs[p]) {
			if (!it->result || it->result->outcome == run_outcome::interrupted) {
				er.ran = false;
			} else {
				rs.push_back(&*it->result);
			}
		}
		if (er.ran) {
			er.judged[p] = judge_runs(x, rs);
		}
	}
	if (!er.ran) {
		er.verdict = "not run";
		er.reason = "interrupted, or a run failed";
		return;
	}
	const judgement &th = er.judged[0];
	const judgement &df = er.judged[1];
	const bool known = x.known_difference[0] != '\0';
	if (th.holds) {
		er.verdict = "reproduced";
		er.reason = "THESIS policy: " + std::string(x.how);
		if (known) {
			er.reason += " (recorded as differing, but it now reproduces: " +
				     std::string(x.known_difference) + ")";
		}
	} else {
		er.verdict = "differs";
		er.reason = "THESIS policy: " + th.why +
			    (known ? ": " + std::string(x.known_difference)
				   : std::string(" (no recorded reason)"));
		er.unexpected = !known;
	}
	if (df.holds != th.holds) {
		er.reason += "; default policy " +
			     (df.holds ? std::string("reproduces it") : "differs: " + df.why);
	}
}

nlohmann::ordered_json thesis_json(const std::vector<experiment_result> &res,
				   const std::string &totals, bool interrupted)
{
	nlohmann::ordered_json j;
	j["totals"] = totals;
	j["interrupted"] = interrupted;
	auto &arr = j["experiments"] = nlohmann::ordered_json::array();
	for (const auto &er : res) {
		const experiment &x = *er.x;
		nlohmann::ordered_json e;
		e["id"] = x.id;
		e["section"] = x.section;
		e["figure"] = x.figure;
		e["title"] = x.title;
		e["thesis_reports"] = x.thesis;
		e["judge"] = judge_name(x.kind);
		e["how"] = x.how;
		e["files"] = x.files;
		e["seeds"] = x.seeds;
		e["set"] = x.set != nullptr ? nlohmann::ordered_json(x.set) : nullptr;
		e["known_difference"] =
		    x.known_difference[0] ? nlohmann::ordered_json(x.known_difference) : nullptr;
		for (std::size_t p = 0; p < n_policies; ++p) {
			nlohmann::ordered_json pj;
			pj["holds"] = er.ran ? nlohmann::ordered_json(er.judged[p].holds) : nullptr;
			pj["numbers"] = er.judged[p].numbers;
			pj["why"] = er.judged[p].why;
			auto &runs = pj["runs"] = nlohmann::ordered_json::array();
			for (const auto *it : er.runs[p]) {
				nlohmann::ordered_json rj;
				rj["file"] = it->file;
				rj["dir"] = run_dir(*it);
				rj["summary"] = it->result ? summary_json(*it->result)
							   : nlohmann::ordered_json();
				if (!it->error.empty()) {
					rj["error"] = it->error;
				}
				runs.push_back(std::move(rj));
			}
			e[policies[p].key] = std::move(pj);
		}
		e["verdict"] = er.verdict;
		e["reason"] = er.reason;
		arr.push_back(std::move(e));
	}
	return j;
}

std::string index_html(const std::vector<experiment_result> &res, const std::string &totals,
		       bool interrupted)
{
	std::ostringstream h;
	h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
	     "<title>oa-sil thesis</title>\n<style>\n"
	     "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
	     "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left;vertical-align:top}"
	     "tr.differs{background:#fdd}tr.reproduced{background:#dfd}tr.not_run{color:#888}"
	     "td.verdict{font-weight:bold}.pics{display:flex;flex-wrap:wrap;gap:8px}"
	     "figure{margin:0;width:300px}figure img{width:300px;border:1px solid #bbb}"
	     "figcaption{font-size:small}section{margin-top:1.5em}\n</style></head><body>\n"
	     "<h1>The thesis' experiments in the SIL</h1>\n"
	     "<p>Each experiment of chapters 8 and 9 run with the THESIS policy "
	     "(<code>overrides.fw.policy 0</code>) and the default policy (SAFE); the verdict "
	     "judges the THESIS policy's runs against what the thesis reports. Optics: the "
	     "thesis set (<code>\"optics\": \"thesis\"</code>: a 16 px code period, 51.8 mm, "
	     "and 8 letterbox rows, 20.4 mm, on a face 1 m ahead; floor lit 0.70-0.90 m; "
	     "sil/README.md, Optics sets) in every experiment but the two bars walls, which "
	     "keep the harness set (in the thesis set the letterbox sees only the floor 0.99-1.33 "
	     "m ahead and never a wall 0.65 m beside the path).</p>\n";
	if (interrupted) {
		h << "<p id=\"interrupted\"><b>Interrupted</b>: experiments not run are "
		     "marked.</p>\n";
	}
	h << "<p id=\"totals\">" << html_escape(totals)
	  << "</p>\n<p><a href=\"thesis.json\">thesis.json</a></p>\n"
	     "<table id=\"experiments\"><thead><tr><th>experiment</th><th>section</th>"
	     "<th>figure</th><th>thesis</th><th>SIL, THESIS policy</th>"
	     "<th>SIL, default policy</th><th>verdict</th></tr></thead><tbody>\n";
	for (const auto &er : res) {
		const experiment &x = *er.x;
		const std::string cls = er.verdict == "not run" ? "not_run" : er.verdict;
		h << "<tr class=\"" << cls << "\" id=\"row-" << x.id << "\"><td><a href=\"#" << x.id
		  << "\">" << html_escape(x.id) << "</a>: " << html_escape(x.title) << "</td><td>"
		  << html_escape(x.section) << "</td><td>" << html_escape(x.figure) << "</td><td>"
		  << html_escape(x.thesis) << "</td>";
		for (std::size_t p = 0; p < n_policies; ++p) {
			h << "<td>"
			  << (er.ran ? (er.judged[p].holds ? "holds: " : "does not hold: ")
				     : "not run")
			  << html_escape(er.judged[p].numbers) << "</td>";
		}
		h << "<td class=\"verdict\"><b>" << html_escape(er.verdict)
		  << "</b><br><small class=\"reason\">" << html_escape(er.reason)
		  << "</small></td></tr>\n";
	}
	h << "</tbody></table>\n";
	for (const auto &er : res) {
		const experiment &x = *er.x;
		h << "<section id=\"" << x.id << "\"><h2>" << html_escape(x.id) << ": "
		  << html_escape(x.title) << "</h2>\n<p>Thesis " << html_escape(x.section)
		  << ", figure " << html_escape(x.figure) << ": " << html_escape(x.thesis)
		  << ".</p>\n<p>Judged: " << html_escape(x.how) << ".</p>\n<p class=\"verdict\">"
		  << "<b>" << html_escape(er.verdict) << "</b>: " << html_escape(er.reason)
		  << "</p>\n";
		for (std::size_t p = 0; p < n_policies; ++p) {
			h << "<h3>" << policies[p].label << "</h3>\n<p>"
			  << html_escape(er.judged[p].numbers) << "</p>\n<div class=\"pics\">\n";
			for (const auto *it : er.runs[p]) {
				const std::string d = html_escape(run_dir(*it));
				if (!it->result) {
					h << "<p>" << html_escape(it->name) << ": "
					  << html_escape(it->error.empty() ? "not run" : it->error)
					  << "</p>\n";
					continue;
				}
				h << "<figure><a href=\"" << d << "/trajectory.png\"><img src=\""
				  << d << "/trajectory.png\" alt=\"" << d << "\"></a><figcaption>"
				  << html_escape(it->name) << ": " << to_string(it->result->outcome)
				  << " (<a href=\"" << d
				  << "/summary.json\">summary</a>)</figcaption></figure>\n";
			}
			h << "</div>\n";
		}
		h << "</section>\n";
	}
	h << "</body></html>\n";
	return h.str();
}

int thesis_command(const thesis_args &a)
{
	std::vector<std::size_t> chosen;
	std::vector<run_item> items = load_items(a, chosen);
	const fs::path out(a.out);
	make_output_dir(a.out, "--out");
	std::error_code ec;
	for (const char *f : {"thesis.json", "index.html"}) {
		fs::remove(out / f, ec);
	}
	for (std::size_t e : chosen) {
		fs::remove_all(out / experiments()[e].id, ec);
	}

	std::atomic<bool> &stop_requested = stop_flag();
	auto signals = std::make_unique<stop_on_signals>();
	progress bar(items.size());
	run_parallel(items.size(), a.jobs, stop_requested, [&](std::size_t i) {
		auto &it = items[i];
		try {
			it.result =
			    run_into(it.sc, it.seed, (out / run_dir(it)).string(), stop_requested);
		} catch (const std::exception &e) {
			it.result.reset();
			it.error = e.what();
		}
		bar.done(std::string(experiments()[it.exp].id) + " " + policies[it.pol].key + " " +
			     it.name,
			 it.result ? to_string(it.result->outcome) : "error");
	});
	const bool interrupted = stop_requested.load();
	if (interrupted) {
		bar.stopped();
	}

	std::vector<experiment_result> res;
	for (std::size_t e : chosen) {
		experiment_result er;
		er.x = &experiments()[e];
		for (const auto &it : items) {
			if (it.exp == e) {
				er.runs[it.pol].push_back(&it);
			}
		}
		decide(er);
		res.push_back(std::move(er));
	}
	std::size_t reproduced = 0, differs = 0, known = 0, not_run = 0, unexpected = 0;
	for (const auto &er : res) {
		if (er.verdict == "reproduced") {
			++reproduced;
		} else if (er.verdict == "differs") {
			++differs;
			known += er.unexpected ? 0 : 1;
			unexpected += er.unexpected ? 1 : 0;
		} else {
			++not_run;
		}
	}
	std::ostringstream tl;
	tl << "thesis: " << res.size() << " experiments: " << reproduced << " reproduced, "
	   << differs << " differ (" << known << " for a recorded reason, " << unexpected
	   << " not)";
	if (not_run != 0) {
		tl << ", " << not_run << " not run";
	}
	const std::string totals = tl.str();
	write_text_atomic(out / "thesis.json",
			  thesis_json(res, totals, interrupted).dump(2) + "\n");
	write_text_atomic(out / "index.html", index_html(res, totals, interrupted));
	signals.reset();

	for (const auto &er : res) {
		std::cout << er.x->id << ": " << er.verdict << ": " << er.reason << "\n";
	}
	std::cout << totals << "\n";
	bool errors = false;
	for (const auto &it : items) {
		if (!it.error.empty()) {
			std::cerr << "oa-sil: " << it.error << "\n";
			errors = true;
		}
	}
	std::cerr << "oa-sil: report: " << (out / "index.html").string() << "\n";
	if (interrupted) {
		return 130;
	}
	return errors ? 2 : unexpected ? 1 : 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto a = std::make_shared<thesis_args>();
	auto *sub = app.add_subcommand(
	    "thesis", "Run the thesis' experiments with both policies; write index.html and "
		      "thesis.json (thesis' result, SIL's result, verdict)");
	sub->add_option("--out", a->out, "Output directory (default: out/thesis)");
	sub->add_option("--scenarios", a->scenarios,
			"The scenario folder the experiments' files are in (default: "
			"sil/scenarios)");
	sub->add_option("--jobs,-j", a->jobs, "Parallel runs (default: one per CPU core)")
	    ->check(CLI::Range(1u, 256u));
	sub->add_option("--only", a->only, "Run only this experiment (repeatable), e.g. t938")
	    ->type_name("ID");
	sub->footer("Exit codes: 0 every experiment reproduced or differs for its recorded reason, "
		    "1 one differs for no recorded reason, 2 bad input or a run the simulation "
		    "rejected, 130 interrupted (Ctrl-C; the report so far is written).\n"
		    "Example: oa-sil thesis --out out/thesis --jobs 2");
	return oa::sil::command{sub, [a] { return thesis_command(*a); }};
});
