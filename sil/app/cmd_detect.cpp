// oa-sil detect FRAME.pgm: runs the firmware's vision pipeline (fw/core/vision) on one camera
// frame and prints its stages as one JSON object (DESIGN.md section 5): average, filtered,
// turning (0 none, 1 min, 2 max), codes (columns), left, centre, right, detected.
#include "command.hpp"
#include "pgm/pgm.hpp"

extern "C" {
#include "oa/vision.h"
}

#include <nlohmann/json.hpp>

#include <iostream>
#include <string>
#include <vector>

namespace
{

struct detect_options {
	std::string frame_path;
	std::vector<int> tmpl;
	std::string grouping = "sliding";
	int row0 = OA_VISION_ROW0_DEFAULT;
	int rows = 1 << OA_VISION_ROWS_LOG2_DEFAULT;
	int min_contrast = 0;
};

// Checks the options against the frame and fills the firmware configuration from them.
oa_vision_cfg make_cfg(const detect_options &o)
{
	using oa::sil::usage_error;
	oa_vision_cfg cfg;
	oa_vision_cfg_default(&cfg);
	cfg.grouping =
	    o.grouping == "listing" ? OA_VISION_GROUPING_LISTING : OA_VISION_GROUPING_SLIDING;
	if (o.rows < 1 || o.rows > 256 || (o.rows & (o.rows - 1)) != 0) {
		throw usage_error("--rows " + std::to_string(o.rows) +
				  ": the letterbox row count must be a power of two, 1..256");
	}
	if (o.row0 < 0 || o.row0 + o.rows > 256) {
		throw usage_error(
		    "--row0 " + std::to_string(o.row0) + " --rows " + std::to_string(o.rows) +
		    ": letterbox rows " + std::to_string(o.row0) + ".." +
		    std::to_string(o.row0 + o.rows - 1) + " lie outside the frame's rows 0..255");
	}
	cfg.row0 = static_cast<uint16_t>(o.row0);
	uint8_t log2 = 0;
	while ((1 << log2) < o.rows) {
		log2++;
	}
	cfg.rows_log2 = log2;
	if (o.min_contrast < 0 || o.min_contrast > 255) {
		throw usage_error("--min-contrast " + std::to_string(o.min_contrast) +
				  ": must be 0..255 grey levels");
	}
	cfg.min_contrast_grey = static_cast<uint8_t>(o.min_contrast);
	if (!o.tmpl.empty()) {
		if (o.tmpl.size() != 6) {
			throw usage_error("--template needs 6 values T1MIN,T1MAX,T2MIN,T2MAX,T3MIN,"
					  "T3MAX, got " +
					  std::to_string(o.tmpl.size()));
		}
		static const char *names[6] = {"T1MIN", "T1MAX", "T2MIN",
					       "T2MAX", "T3MIN", "T3MAX"};
		for (std::size_t i = 0; i < 6; i++) {
			if (o.tmpl[i] < 0 || o.tmpl[i] > 255) {
				throw usage_error(std::string("--template: ") + names[i] + " = " +
						  std::to_string(o.tmpl[i]) +
						  " is outside 0..255 pixels");
			}
		}
		for (std::size_t i = 0; i < 6; i += 2) {
			if (o.tmpl[i] > o.tmpl[i + 1]) {
				throw usage_error(std::string("--template: ") + names[i] + " " +
						  std::to_string(o.tmpl[i]) + " is above " +
						  names[i + 1] + " " +
						  std::to_string(o.tmpl[i + 1]));
			}
		}
		cfg.tmpl.t1_min_px = static_cast<uint8_t>(o.tmpl[0]);
		cfg.tmpl.t1_max_px = static_cast<uint8_t>(o.tmpl[1]);
		cfg.tmpl.t2_min_px = static_cast<uint8_t>(o.tmpl[2]);
		cfg.tmpl.t2_max_px = static_cast<uint8_t>(o.tmpl[3]);
		cfg.tmpl.t3_min_px = static_cast<uint8_t>(o.tmpl[4]);
		cfg.tmpl.t3_max_px = static_cast<uint8_t>(o.tmpl[5]);
	}
	if (oa_vision_cfg_check(&cfg) != 0) {
		throw usage_error("invalid vision configuration"); // unreachable after the checks
	}
	return cfg;
}

nlohmann::json to_json(const oa_vision_result &r)
{
	auto column_array = [](const uint8_t *a) {
		return std::vector<int>(a, a + OA_VISION_WIDTH);
	};
	nlohmann::json j;
	j["average"] = column_array(r.average);
	j["filtered"] = column_array(r.filtered);
	j["turning"] = column_array(r.turning);
	j["codes"] = std::vector<int>(r.code_cols, r.code_cols + r.code_count);
	j["left"] = r.left;
	j["centre"] = r.centre;
	j["right"] = r.right;
	j["detected"] = r.detected;
	return j;
}

int run_detect(const detect_options &o)
{
	const oa_vision_cfg cfg = make_cfg(o);
	oa::sil::frame f;
	try {
		f = oa::sil::read_pgm(o.frame_path);
	} catch (const oa::sil::pgm_error &e) {
		throw oa::sil::usage_error(e.what());
	}
	oa_vision_result r{};
	if (oa_vision_process_lines(&cfg, &cfg.tmpl, f.row(cfg.row0), &r) != 0) {
		throw oa::sil::usage_error("the vision pipeline rejected its configuration");
	}
	std::cout << to_json(r).dump() << "\n";
	return 0;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto o = std::make_shared<detect_options>();
	auto *sub = app.add_subcommand("detect", "Run the firmware's vision pipeline on one frame "
						 "and print its stages as JSON");
	sub->add_option("frame", o->frame_path, "Camera frame: binary PGM (P5), 256x256, 8-bit")
	    ->required();
	sub->add_option("--template", o->tmpl,
			"Code template T1MIN,T1MAX,T2MIN,T2MAX,T3MIN,T3MAX in pixels "
			"(default 2,6,2,6,4,24)")
	    ->delimiter(',');
	sub->add_option("--grouping", o->grouping,
			"sliding (every maximum starts a group) or listing (the 8031's)")
	    ->check(CLI::IsMember({"sliding", "listing"}));
	sub->add_option("--row0", o->row0, "First letterbox row (default 246)");
	sub->add_option("--rows", o->rows, "Letterbox rows, a power of two (default 8)");
	sub->add_option("--min-contrast", o->min_contrast,
			"Least group contrast in grey levels, 0 = off (default 0)");
	sub->footer("Exit codes: 0 done (detected or not), 2 bad input.\n"
		    "Example: oa-sil detect tests/vectors/sample_frame.pgm");
	return oa::sil::command{sub, [o] { return run_detect(*o); }};
});
