// What the commands that run many scenarios share (oa-sil sweep, oa-sil thesis): a key of a
// scenario document set from the command line, text files written atomically, HTML escaping for
// their index.html, the progress line on stderr and the pool of worker threads.
#pragma once

#include "run_common.hpp"

#include <nlohmann/json.hpp>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace oa::sil
{

// Applies "a.b.c=VALUE" to the scenario document: VALUE as JSON (a number, true, "text", ...),
// else as a string; objects on the path are made when missing, a number indexes an array.
// `option` names the command-line option in the errors ("--set").
inline void apply_set(nlohmann::ordered_json &doc, const std::string &spec,
		      const std::string &option = "--set")
{
	const auto eq = spec.find('=');
	if (eq == std::string::npos || eq == 0) {
		throw usage_error(option + ": expected KEY.PATH=VALUE, got '" + spec + "'");
	}
	const std::string path = spec.substr(0, eq);
	const std::string text = spec.substr(eq + 1);
	nlohmann::ordered_json value;
	try {
		value = nlohmann::ordered_json::parse(text);
	} catch (const nlohmann::json::exception &) {
		value = text;
	}
	nlohmann::ordered_json *at = &doc;
	std::stringstream keys(path);
	std::string key;
	std::string walked;
	while (std::getline(keys, key, '.')) {
		if (key.empty()) {
			throw usage_error(option + ": '" + path + "': empty key");
		}
		walked += (walked.empty() ? "" : ".") + key;
		if (at->is_array()) {
			if (key.find_first_not_of("0123456789") != std::string::npos ||
			    key.size() > 6 || std::stoul(key) >= at->size()) {
				throw usage_error(option + ": '" + walked +
						  "': no such element of the array");
			}
			at = &(*at)[std::stoul(key)];
		} else if (at->is_object() || at->is_null()) {
			at = &(*at)[key];
		} else {
			throw usage_error(option + ": '" + walked +
					  "': " + walked.substr(0, walked.rfind('.')) +
					  " is not an object");
		}
	}
	*at = value;
}

// The whole file; usage_error naming it when it cannot be read.
inline std::string read_text(const std::string &path)
{
	std::ifstream in(path, std::ios::binary);
	std::ostringstream s;
	s << in.rdbuf();
	if (!in && !in.eof()) {
		throw usage_error(path + ": cannot read");
	}
	return s.str();
}

// Text for an HTML element or attribute value.
inline std::string html_escape(const std::string &v)
{
	std::string o;
	for (char c : v) {
		switch (c) {
		case '&':
			o += "&amp;";
			break;
		case '<':
			o += "&lt;";
			break;
		case '>':
			o += "&gt;";
			break;
		case '"':
			o += "&quot;";
			break;
		default:
			o += c;
		}
	}
	return o;
}

// Writes `text` to a temporary file beside `path` and renames it into place.
inline void write_text_atomic(const std::filesystem::path &path, const std::string &text)
{
	const std::filesystem::path tmp =
	    path.parent_path() / ("." + path.filename().string() + ".tmp");
	{
		std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
		out << text;
		out.close();
		if (!out) {
			std::error_code ec;
			std::filesystem::remove(tmp, ec);
			throw usage_error(path.string() + ": cannot write");
		}
	}
	commit_file(tmp, path);
}

// Progress on stderr: on a terminal one bar updated in place, otherwise one line per finished
// run ("[3/12] name: what"). Thread-safe.
class progress
{
      public:
	explicit progress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0)
	{
	}
	void done(const std::string &name, const std::string &what)
	{
		std::lock_guard<std::mutex> lock(m_);
		++done_;
		if (tty_) {
			const int width = 30;
			const int filled = static_cast<int>(width * done_ / total_);
			std::cerr << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
				  << std::string(static_cast<std::size_t>(width - filled), '.')
				  << "] " << done_ << "/" << total_ << "  " << name << ": " << what
				  << "\x1b[K" << std::flush;
			if (done_ == total_) {
				std::cerr << "\n";
			}
		} else {
			std::cerr << "[" << done_ << "/" << total_ << "] " << name << ": " << what
				  << "\n";
		}
	}
	void stopped()
	{
		std::lock_guard<std::mutex> lock(m_);
		if (tty_ && done_ != total_) {
			std::cerr << "\n";
		}
	}

      private:
	std::mutex m_;
	std::size_t total_;
	std::size_t done_ = 0;
	bool tty_;
};

// One scenario of a batch: its output folder `dir` made, the run with `seed` (stopped by
// `stop`; no seed: the scenario's), its summary.json and trajectory.png written there; returns the
// result.
inline run_result run_into(const scenario &sc, std::optional<std::uint64_t> seed,
			   const std::string &dir, const std::atomic<bool> &stop)
{
	make_output_dir(dir, "--out");
	run_options opt;
	opt.seed = seed;
	opt.stop = &stop;
	run_result r = run_checked(sc, opt);
	write_outputs(sc, r, dir);
	return r;
}

// Calls work(i) for i in 0..n-1 on `jobs` threads (0: one per CPU core), taking the next index
// as each finishes, until all are done or `stop` is set (the rest are not started).
template <class F>
void run_parallel(std::size_t n, unsigned jobs, const std::atomic<bool> &stop, F work)
{
	if (n == 0) {
		return;
	}
	jobs = jobs != 0 ? jobs : std::max(1u, std::thread::hardware_concurrency());
	jobs = std::min<unsigned>(jobs, static_cast<unsigned>(n));
	std::atomic<std::size_t> next{0};
	auto worker = [&]() {
		for (std::size_t i = next++; i < n && !stop.load(); i = next++) {
			work(i);
		}
	};
	std::vector<std::thread> pool;
	for (unsigned j = 0; j < jobs; ++j) {
		pool.emplace_back(worker);
	}
	for (auto &t : pool) {
		t.join();
	}
}

} // namespace oa::sil
