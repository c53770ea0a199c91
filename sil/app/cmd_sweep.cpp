// oa-sil sweep PATH...: many scenarios, each run independent and deterministic, on N worker
// threads (sil/README.md, "Scenarios and oa-sil run/sweep"). Every file is loaded and checked
// before any run starts. Writes DIR/<name>/{summary.json,trajectory.png}, DIR/results.json and
// DIR/results.md; prints the table. Exit 0 all expectations met, 1 one or more not met, 2 bad
// input (a file, or a scenario the simulation rejected).
#include "command.hpp"
#include "run_common.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <thread>

namespace {

using namespace oa::sil;
namespace fs = std::filesystem;

struct sweep_args {
	std::vector<std::string> paths;
	std::string out = "out/sweep";
	unsigned jobs = 0;
};

struct sweep_item {
	std::string file;
	scenario sc;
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
				throw usage_error(p + ": cannot list the directory (" + ec.message() + ")");
			}
			std::sort(here.begin(), here.end());
			if (here.empty()) {
				throw usage_error(p + ": no *.json scenario files in the directory");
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

std::string mm(const std::optional<double> &v, int decimals)
{
	if (!v) {
		return "-";
	}
	char buf[32];
	std::snprintf(buf, sizeof buf, "%.*f", decimals, *v * 1000.0);
	return buf;
}

std::string table(const std::vector<sweep_item> &items)
{
	std::ostringstream s;
	s << "| scenario | outcome | final dev (mm) | max dev (mm) | turns | advances | sim (s) | "
	     "expect |\n";
	s << "|---|---|---:|---:|---:|---:|---:|---|\n";
	for (const auto &it : items) {
		s << "| " << it.sc.name << " | ";
		if (!it.result) {
			s << "error | - | - | - | - | - | " << it.error << " |\n";
			continue;
		}
		const auto &r = *it.result;
		char sim[32];
		std::snprintf(sim, sizeof sim, "%.1f", r.sim_time_s);
		s << to_string(r.outcome) << " | " << mm(r.final_deviation_m, 1) << " | "
		  << mm(r.max_deviation_m, 0) << " | " << r.turns << " | " << r.advances << " | "
		  << sim << " | ";
		if (it.sc.expect.empty()) {
			s << "-";
		} else if (it.failures.empty()) {
			s << "met";
		} else {
			s << "NOT MET: ";
			for (std::size_t i = 0; i < it.failures.size(); ++i) {
				s << (i ? "; " : "") << it.failures[i];
			}
		}
		s << " |\n";
	}
	return s.str();
}

void write_text(const std::string &path, const std::string &text)
{
	std::ofstream out(path, std::ios::binary | std::ios::trunc);
	out << text;
	out.close();
	if (!out) {
		throw usage_error(path + ": cannot write");
	}
}

class progress {
public:
	explicit progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
	void done(const sweep_item &it)
	{
		std::lock_guard<std::mutex> lock(m_);
		++done_;
		std::string what = it.result ? to_string(it.result->outcome) : "error";
		if (!it.failures.empty()) {
			what += ", expect not met";
		}
		if (tty_) {
			const int width = 30;
			const int filled = static_cast<int>(width * done_ / total_);
			std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
				  << std::string(static_cast<std::size_t>(width - filled), '.') << "] "
				  << done_ << "/" << total_ << "  " << it.sc.name << ": " << what
				  << "\x1b[K" << std::flush;
			if (done_ == total_) {
				std::cerr << "\n";
			}
		} else {
			std::cerr << "[" << done_ << "/" << total_ << "] " << it.sc.name << ": " << what
				  << "\n";
		}
	}

private:
	std::mutex m_;
	std::size_t total_;
	std::size_t done_ = 0;
	bool tty_;
};

int sweep_command(const sweep_args &a)
{
	const auto files = collect_files(a.paths);
	std::vector<sweep_item> items;
	std::map<std::string, std::string> names;
	for (const auto &f : files) {
		sweep_item it;
		it.file = f;
		it.sc = load_scenario(f);
		if (auto d = names.find(it.sc.name); d != names.end()) {
			throw usage_error(f + ": name '" + it.sc.name + "' is also the name of " +
					  d->second + " (outputs would collide)");
		}
		names[it.sc.name] = f;
		items.push_back(std::move(it));
	}
	make_output_dir(a.out, "--out");
	for (const auto &it : items) {
		make_output_dir((fs::path(a.out) / it.sc.name).string(), "--out");
	}

	unsigned jobs = a.jobs != 0 ? a.jobs : std::max(1u, std::thread::hardware_concurrency());
	jobs = std::min<unsigned>(jobs, static_cast<unsigned>(items.size()));
	progress bar(items.size());
	std::atomic<std::size_t> next{0};
	auto worker = [&]() {
		for (std::size_t i = next++; i < items.size(); i = next++) {
			auto &it = items[i];
			try {
				it.result = run_checked(it.sc, run_options{});
				write_outputs(it.sc, *it.result, (fs::path(a.out) / it.sc.name).string());
				it.failures = check_expect(it.sc.expect, *it.result);
			} catch (const std::exception &e) {
				it.result.reset();
				it.error = e.what();
			}
			bar.done(it);
		}
	};
	std::vector<std::thread> pool;
	for (unsigned j = 0; j < jobs; ++j) {
		pool.emplace_back(worker);
	}
	for (auto &t : pool) {
		t.join();
	}

	nlohmann::ordered_json results = nlohmann::ordered_json::array();
	bool any_error = false, any_failed = false;
	for (const auto &it : items) {
		nlohmann::ordered_json j;
		j["file"] = it.file;
		j["scenario"] = it.sc.name;
		if (it.result) {
			j["summary"] = summary_json(*it.result);
		} else {
			j["summary"] = nullptr;
			j["error"] = it.error;
			any_error = true;
		}
		j["expect_checked"] = !it.sc.expect.empty();
		j["expect_met"] = it.result ? nlohmann::ordered_json(it.failures.empty())
					    : nlohmann::ordered_json(nullptr);
		j["expect_failures"] = it.failures;
		any_failed = any_failed || !it.failures.empty();
		results.push_back(std::move(j));
	}
	write_text((fs::path(a.out) / "results.json").string(), results.dump(2) + "\n");
	const std::string t = table(items);
	write_text((fs::path(a.out) / "results.md").string(), t);
	std::cout << t;
	for (const auto &it : items) {
		if (!it.result) {
			std::cerr << "oa-sil: " << it.error << "\n";
		}
		for (const auto &f : it.failures) {
			std::cerr << "oa-sil: " << it.sc.name << ": expect not met: " << f << "\n";
		}
	}
	return any_error ? 2 : any_failed ? 1 : 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto a = std::make_shared<sweep_args>();
	auto *sub = app.add_subcommand("sweep", "Run many scenarios in parallel; write results.json "
						"and a table");
	sub->add_option("paths", a->paths, "Scenario files and directories (their *.json, sorted)")
		->required();
	sub->add_option("--out", a->out, "Output directory (default: out/sweep)");
	sub->add_option("--jobs,-j", a->jobs, "Parallel runs (default: one per CPU core)")
		->check(CLI::Range(1u, 256u));
	return oa::sil::command{sub, [a] { return sweep_command(*a); }};
});
