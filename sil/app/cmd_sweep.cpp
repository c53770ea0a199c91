// oa-sil sweep PATH...: many scenarios, each run independent and deterministic, on N worker
// threads (sil/README.md, "Scenarios and oa-sil run/sweep"). Every file is loaded and checked
// before any run starts; --seeds runs each file once per seed, --set changes a key of every
// file. Writes DIR/<name>/{summary.json,trajectory.png} (the folder made when its run starts),
// DIR/results.json, results.md, results.csv and index.html (failed first, a contact sheet of
// the trajectories); every file through a temporary file renamed into place. Prints the table
// and one totals line. Ctrl-C stops the runs and writes the table so far, marked interrupted.
// Exit 0 all expectations met (or only known failures failed), 1 one or more not met, 2 bad
// input (a file, or a scenario the simulation rejected), 130 interrupted.
#include "batch_common.hpp"
#include "command.hpp"
#include "run_common.hpp"
#include "sim/overrides.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace
{

using namespace oa::sil;
namespace fs = std::filesystem;

struct sweep_args {
	std::vector<std::string> paths;
	std::string out = "out/sweep";
	unsigned jobs = 0;
	std::string seeds;
	std::vector<std::string> sets;
};

enum class status { not_run, met, not_met, known_failure, error, interrupted };

const char *to_string(status s)
{
	switch (s) {
	case status::not_run:
		return "not_run";
	case status::met:
		return "met";
	case status::not_met:
		return "not_met";
	case status::known_failure:
		return "known_failure";
	case status::error:
		return "error";
	case status::interrupted:
		return "interrupted";
	}
	return "unknown";
}

// Failed first: errors, expectations not met, interrupted, known failures, not run, met.
int rank(status s)
{
	switch (s) {
	case status::error:
		return 0;
	case status::not_met:
		return 1;
	case status::interrupted:
		return 2;
	case status::known_failure:
		return 3;
	case status::not_run:
		return 4;
	case status::met:
		return 5;
	}
	return 6;
}

struct sweep_item {
	std::string file;
	std::string name; // the output folder: the scenario's name, with _seed<N> under --seeds
	std::optional<std::uint64_t> seed;
	scenario sc;
	status st = status::not_run;
	std::optional<run_result> result;
	std::string error;		   // the simulation rejected it
	std::vector<std::string> failures; // expectations not met
};

std::vector<std::string> collect_files(const std::vector<std::string> &paths)
{
	std::vector<std::string> files;
	for (const auto &p : paths) {
		std::error_code ec;
		if (fs::is_directory(p, ec)) {
			std::vector<std::string> here;
			for (const auto &e : fs::directory_iterator(p, ec)) {
				if (e.is_regular_file() && e.path().extension() == ".json") {
					here.push_back(e.path().string());
				}
			}
			if (ec) {
				throw usage_error(p + ": cannot list the directory (" +
						  ec.message() + ")");
			}
			std::sort(here.begin(), here.end());
			if (here.empty()) {
				throw usage_error(p +
						  ": no *.json scenario files in the directory");
			}
			files.insert(files.end(), here.begin(), here.end());
		} else if (fs::is_regular_file(p, ec)) {
			files.push_back(p);
		} else {
			throw usage_error(p + ": no such scenario file or directory");
		}
	}
	return files;
}

// "1-100", "3", "1,5,9-12": the seeds, in order, each 0..2^32-1, at most 100000 of them.
std::vector<std::uint64_t> parse_seeds(const std::string &spec)
{
	std::vector<std::uint64_t> seeds;
	std::stringstream in(spec);
	std::string part;
	auto number = [&](const std::string &s) {
		if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos ||
		    s.size() > 10 || std::stoull(s) > 4294967295ull) {
			throw usage_error("--seeds: '" + spec + "': '" + s +
					  "' is not a seed (an integer 0..4294967295)");
		}
		return std::stoull(s);
	};
	while (std::getline(in, part, ',')) {
		const auto dash = part.find('-');
		const std::uint64_t a = number(part.substr(0, dash));
		const std::uint64_t b =
		    dash == std::string::npos ? a : number(part.substr(dash + 1));
		if (b < a) {
			throw usage_error("--seeds: '" + part +
					  "': the range ends before it starts");
		}
		if (b - a >= 100000 || seeds.size() + (b - a + 1) > 100000) {
			throw usage_error("--seeds: '" + spec + "': more than 100000 seeds");
		}
		for (std::uint64_t s = a; s <= b; ++s) {
			seeds.push_back(s);
		}
	}
	if (seeds.empty()) {
		throw usage_error("--seeds: '" + spec + "': no seed (use A-B or A,B,C)");
	}
	return seeds;
}

// The names a run folder cannot have: they would leave the output folder or overwrite the
// sweep's own files.
void check_run_name(const std::string &name, const std::string &file)
{
	static const std::set<std::string> reserved = {"results",     "results.json", "results.md",
						       "results.csv", "index.html",   "index"};
	if (name.empty() || name.front() == '.' || name.find('/') != std::string::npos ||
	    name.find('\\') != std::string::npos) {
		throw usage_error(file + ": name '" + name +
				  "': a sweep's run folder cannot start with '.' (., .. and hidden "
				  "names) or hold a slash");
	}
	if (reserved.count(name) != 0) {
		throw usage_error(
		    file + ": name '" + name +
		    "' is reserved in a sweep's output folder (results.*, index.html)");
	}
}

std::string mm(const std::optional<double> &v, int decimals)
{
	if (!v) {
		return "-";
	}
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.*f", decimals, *v * 1000.0);
	return buf;
}

std::string expect_text(const sweep_item &it)
{
	std::string s;
	switch (it.st) {
	case status::not_run:
		return "not run (sweep interrupted)";
	case status::interrupted:
		return "interrupted";
	case status::error:
		return it.error;
	case status::met:
		s = it.sc.expect.empty() ? "-" : "met";
		break;
	case status::not_met:
		s = "NOT MET: ";
		break;
	case status::known_failure:
		s = "KNOWN FAILURE (" + *it.sc.expect.known_failure + "): ";
		break;
	}
	for (std::size_t i = 0; i < it.failures.size(); ++i) {
		s += (i ? "; " : "") + it.failures[i];
	}
	return s;
}

std::string table(const std::vector<sweep_item> &items, bool interrupted)
{
	std::ostringstream s;
	if (interrupted) {
		s << "**Interrupted**: the table holds the runs finished before the sweep was "
		     "stopped.\n\n";
	}
	s << "| scenario | outcome | final dev (mm) | max dev (mm) | turns | advances | sim (s) | "
	     "expect |\n";
	s << "|---|---|---:|---:|---:|---:|---:|---|\n";
	for (const auto &it : items) {
		s << "| " << it.name << " | ";
		if (!it.result) {
			s << to_string(it.st) << " | - | - | - | - | - | " << expect_text(it)
			  << " |\n";
			continue;
		}
		const auto &r = *it.result;
		char sim[32];
		std::snprintf(sim, sizeof sim, "%.1f", r.sim_time_s);
		s << to_string(r.outcome) << " | " << mm(r.final_deviation_m, 1) << " | "
		  << mm(r.max_deviation_m, 0) << " | " << r.turns << " | " << r.advances << " | "
		  << sim << " | " << expect_text(it) << " |\n";
	}
	return s.str();
}

std::string csv_field(const std::string &v)
{
	if (v.find_first_of(",\"\n\r") == std::string::npos) {
		return v;
	}
	std::string q = "\"";
	for (char c : v) {
		q += c == '"' ? std::string("\"\"") : std::string(1, c);
	}
	return q + "\"";
}

std::string num(const std::optional<double> &v, double scale, int decimals)
{
	if (!v) {
		return "";
	}
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.*f", decimals, *v * scale);
	return buf;
}

std::string csv(const std::vector<sweep_item> &items)
{
	std::ostringstream s;
	s << "scenario,file,seed,status,outcome,final_deviation_mm,max_deviation_mm,turns,advances,"
	     "sim_time_s,known_failure,detail\n";
	for (const auto &it : items) {
		const run_result *r = it.result ? &*it.result : nullptr;
		s << csv_field(it.name) << ',' << csv_field(it.file) << ','
		  << (r		? std::to_string(r->seed)
		      : it.seed ? std::to_string(*it.seed)
				: "")
		  << ',' << to_string(it.st) << ',' << (r ? to_string(r->outcome) : "") << ','
		  << (r ? num(r->final_deviation_m, 1000.0, 1) : "") << ','
		  << (r ? num(r->max_deviation_m, 1000.0, 1) : "") << ','
		  << (r ? std::to_string(r->turns) : "") << ','
		  << (r ? std::to_string(r->advances) : "") << ','
		  << (r ? num(r->sim_time_s, 1.0, 3) : "") << ','
		  << csv_field(it.sc.expect.known_failure.value_or("")) << ','
		  << csv_field(it.st == status::met ? std::string() : expect_text(it)) << "\n";
	}
	return s.str();
}

// index.html: the totals, the table (failed first) with links to each run's files, and a
// contact sheet of every trajectory picture in the same order. Self-contained, no script.
std::string index_html(std::vector<const sweep_item *> order, const std::string &totals,
		       bool interrupted)
{
	std::stable_sort(order.begin(), order.end(), [](const sweep_item *a, const sweep_item *b) {
		return rank(a->st) < rank(b->st);
	});
	std::ostringstream h;
	h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
	     "<title>oa-sil sweep</title>\n<style>\n"
	     "body{font-family:sans-serif;margin:1em}table{border-collapse:collapse}"
	     "td,th{border:1px solid #bbb;padding:2px 6px;text-align:left}"
	     "tr.error,tr.not_met,tr.interrupted{background:#fdd}tr.known_failure{background:#ffd}"
	     "tr.not_run{color:#888}.sheet{display:flex;flex-wrap:wrap;gap:8px}"
	     "figure{margin:0;width:280px}figure img{width:280px;border:1px solid #bbb}"
	     "figure.error img,figure.not_met img{border:3px solid #c00}"
	     "figcaption{font-size:small}\n</style></head><body>\n"
	     "<h1>oa-sil sweep</h1>\n";
	if (interrupted) {
		h << "<p id=\"interrupted\"><b>Interrupted</b>: only the runs finished before the "
		     "sweep "
		     "was stopped are in the table.</p>\n";
	}
	h << "<p id=\"totals\">" << html_escape(totals) << "</p>\n"
	  << "<p><a href=\"results.csv\">results.csv</a> · <a "
	     "href=\"results.json\">results.json</a>"
	     " · <a href=\"results.md\">results.md</a></p>\n"
	  << "<table id=\"results\"><thead><tr><th>scenario</th><th>status</th><th>outcome</th>"
	     "<th>final dev (mm)</th><th>max dev (mm)</th><th>turns</th><th>advances</th>"
	     "<th>sim (s)</th><th>expect</th><th>files</th></tr></thead><tbody>\n";
	for (const auto *it : order) {
		const std::string n = html_escape(it->name);
		h << "<tr class=\"" << to_string(it->st) << "\"><td>" << n << "</td><td>"
		  << to_string(it->st) << "</td>";
		if (it->result) {
			const auto &r = *it->result;
			h << "<td>" << to_string(r.outcome) << "</td><td>"
			  << mm(r.final_deviation_m, 1) << "</td><td>" << mm(r.max_deviation_m, 0)
			  << "</td><td>" << r.turns << "</td><td>" << r.advances << "</td><td>"
			  << num(r.sim_time_s, 1.0, 1) << "</td><td>"
			  << html_escape(expect_text(*it)) << "</td><td><a href=\"" << n
			  << "/summary.json\">summary</a> <a href=\"" << n
			  << "/trajectory.png\">trajectory</a></td>";
		} else {
			h << "<td>-</td><td></td><td></td><td></td><td></td><td></td><td>"
			  << html_escape(expect_text(*it)) << "</td><td></td>";
		}
		h << "</tr>\n";
	}
	h << "</tbody></table>\n<h2>Trajectories</h2>\n<div class=\"sheet\" id=\"sheet\">\n";
	for (const auto *it : order) {
		if (!it->result) {
			continue;
		}
		const std::string n = html_escape(it->name);
		h << "<figure class=\"" << to_string(it->st) << "\"><a href=\"" << n
		  << "/trajectory.png\"><img src=\"" << n << "/trajectory.png\" alt=\"" << n
		  << "\"></a><figcaption>" << n << ": " << to_string(it->st)
		  << "</figcaption></figure>\n";
	}
	h << "</div>\n</body></html>\n";
	return h.str();
}

// What a previous sweep into the same folder left of this sweep's outputs: its tables, and the
// files of the runs this sweep makes again (their folders are made again when they start).
void clear_previous(const fs::path &out, const std::vector<sweep_item> &items)
{
	std::error_code ec;
	for (const char *f : {"results.json", "results.md", "results.csv", "index.html"}) {
		fs::remove(out / f, ec);
	}
	for (const auto &it : items) {
		const fs::path d = out / it.name;
		for (const char *f : {"summary.json", "trajectory.png", ".summary.tmp.json",
				      ".trajectory.tmp.png"}) {
			fs::remove(d / f, ec);
		}
		fs::remove(d, ec); // only when empty
	}
}

std::vector<sweep_item> load_items(const sweep_args &a)
{
	const auto files = collect_files(a.paths);
	std::vector<std::optional<std::uint64_t>> seeds{std::nullopt};
	if (!a.seeds.empty()) {
		seeds.clear();
		for (auto s : parse_seeds(a.seeds)) {
			seeds.emplace_back(s);
		}
	}
	std::vector<sweep_item> items;
	std::map<std::string, std::string> names;
	for (const auto &f : files) {
		scenario sc = load_scenario(f);
		if (!a.sets.empty()) {
			auto doc = nlohmann::ordered_json::parse(read_text(f));
			for (const auto &s : a.sets) {
				apply_set(doc, s);
			}
			try {
				sc = parse_scenario(doc, f);
				check_overrides(sc);
			} catch (const std::exception &e) {
				throw usage_error(std::string(e.what()) + " (after --set)");
			}
		} else {
			// every override group by the tables a run applies, before any run starts
			check_overrides(sc);
		}
		for (const auto &seed : seeds) {
			sweep_item it;
			it.file = f;
			it.seed = seed;
			it.sc = sc;
			it.name = seed ? sc.name + "_seed" + std::to_string(*seed) : sc.name;
			check_run_name(it.name, f);
			if (auto d = names.find(it.name); d != names.end()) {
				throw usage_error(f + ": name '" + it.name +
						  "' is also the name of " + d->second +
						  " (outputs would collide)");
			}
			names[it.name] = f;
			items.push_back(std::move(it));
		}
	}
	return items;
}

int sweep_command(const sweep_args &a)
{
	std::vector<sweep_item> items = load_items(a);
	const fs::path out(a.out);
	make_output_dir(a.out, "--out");
	clear_previous(out, items);

	std::atomic<bool> &stop_requested = stop_flag();
	auto signals = std::make_unique<stop_on_signals>();

	progress bar(items.size());
	run_parallel(items.size(), a.jobs, stop_requested, [&](std::size_t i) {
		auto &it = items[i];
		try {
			it.result =
			    run_into(it.sc, it.seed, (out / it.name).string(), stop_requested);
			if (it.result->outcome == run_outcome::interrupted) {
				it.st = status::interrupted;
			} else {
				it.failures = check_expect(it.sc.expect, *it.result);
				it.st = it.failures.empty()	     ? status::met
					: it.sc.expect.known_failure ? status::known_failure
								     : status::not_met;
			}
		} catch (const std::exception &e) {
			it.result.reset();
			it.error = e.what();
			it.st = status::error;
		}
		std::string what = it.result ? to_string(it.result->outcome) : "error";
		if (it.st == status::not_met) {
			what += ", expect not met";
		} else if (it.st == status::known_failure) {
			what += ", known failure";
		}
		bar.done(it.name, what);
	});
	const bool interrupted = stop_requested.load();
	if (interrupted) {
		bar.stopped();
	}

	std::map<status, std::size_t> count;
	std::size_t no_expect = 0;
	for (const auto &it : items) {
		++count[it.st];
		no_expect += it.st == status::met && it.sc.expect.empty() ? 1 : 0;
	}
	std::ostringstream tl;
	tl << "sweep: " << items.size() << " runs: " << count[status::met] << " met";
	if (no_expect != 0) {
		tl << " (" << no_expect << " without expect)";
	}
	tl << ", " << count[status::not_met] << " not met, " << count[status::known_failure]
	   << " known failures, " << count[status::error] << " errors";
	if (interrupted) {
		tl << "; INTERRUPTED: " << count[status::interrupted] << " stopped, "
		   << count[status::not_run] << " not run";
	}
	const std::string totals = tl.str();

	nlohmann::ordered_json results = nlohmann::ordered_json::array();
	for (const auto &it : items) {
		nlohmann::ordered_json j;
		j["file"] = it.file;
		j["scenario"] = it.sc.name;
		j["run"] = it.name;
		j["status"] = to_string(it.st);
		if (it.result) {
			j["summary"] = summary_json(*it.result);
		} else {
			j["summary"] = nullptr;
			if (it.st == status::error) {
				j["error"] = it.error;
			}
		}
		j["expect_checked"] = !it.sc.expect.empty();
		j["expect_met"] = it.st == status::met || it.st == status::not_met ||
					  it.st == status::known_failure
				      ? nlohmann::ordered_json(it.failures.empty())
				      : nlohmann::ordered_json(nullptr);
		j["expect_failures"] = it.failures;
		j["known_failure"] = it.sc.expect.known_failure
					 ? nlohmann::ordered_json(*it.sc.expect.known_failure)
					 : nlohmann::ordered_json(nullptr);
		results.push_back(std::move(j));
	}
	std::vector<const sweep_item *> order;
	for (const auto &it : items) {
		order.push_back(&it);
	}
	const std::string t = table(items, interrupted);
	write_text_atomic(out / "results.json", results.dump(2) + "\n");
	write_text_atomic(out / "results.md", t + "\n" + totals + "\n");
	write_text_atomic(out / "results.csv", csv(items));
	write_text_atomic(out / "index.html", index_html(order, totals, interrupted));
	signals.reset();

	std::cout << t << totals << "\n";
	for (const auto &it : items) {
		if (it.st == status::error) {
			std::cerr << "oa-sil: " << it.error << "\n";
		}
		report_expect(it.sc, it.failures, std::cerr);
	}
	std::cerr << "oa-sil: report: " << (out / "index.html").string() << "\n";
	if (interrupted) {
		return 130;
	}
	return count[status::error] ? 2 : count[status::not_met] ? 1 : 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto a = std::make_shared<sweep_args>();
	auto *sub =
	    app.add_subcommand("sweep", "Run many scenarios in parallel; write results.json, "
					"results.csv, index.html and a table");
	sub->add_option("paths", a->paths, "Scenario files and directories (their *.json, sorted)")
	    ->required();
	sub->add_option("--out", a->out, "Output directory (default: out/sweep)");
	sub->add_option("--jobs,-j", a->jobs, "Parallel runs (default: one per CPU core)")
	    ->check(CLI::Range(1u, 256u));
	sub->add_option("--seeds", a->seeds,
			"Run every file once per seed: A-B, or A,B,C (runs named <name>_seed<N>)")
	    ->type_name("UINT-UINT");
	sub->add_option("--set", a->sets,
			"Set a key of every file, KEY.PATH=VALUE (VALUE as JSON, else a string; "
			"repeatable), e.g. overrides.vehicle.slip_sigma=0.02")
	    ->type_name("KEY=VALUE");
	sub->footer("Exit codes: 0 every expectation met (or only known failures failed), 1 one or "
		    "more not met, 2 bad input or a run the simulation rejected, 130 interrupted "
		    "(Ctrl-C; the table so far is written).\n"
		    "Example: oa-sil sweep sil/scenarios --jobs 2 --out out/sweep");
	return oa::sil::command{sub, [a] { return sweep_command(*a); }};
});
