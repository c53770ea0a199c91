// Calibration golden vectors: runs the firmware's learn sequence (oa_vision_learn_*) on the
// frames of each "calibrations" entry of tests/vectors/vectors.json and compares the template
// with the one the Python reference (tests/ref/vision_ref.py learn()) computed, or checks the
// rejection (-OA_EDOM, template in force untouched) where the reference rejects.
//
//   vision_learn_golden VECTOR_DIR
#include "pgm/pgm.hpp"

extern "C" {
#include "oa/err.h"
#include "oa/vision.h"
}

#include <nlohmann/json.hpp>

#include <fstream>
#include <iostream>
#include <string>

int main(int argc, char **argv)
{
	if (argc != 2) {
		std::cerr << "usage: vision_learn_golden VECTOR_DIR\n";
		return 2;
	}
	const std::string dir = argv[1];
	std::ifstream in(dir + "/vectors.json");
	const auto manifest = nlohmann::json::parse(in);
	int failures = 0;
	int count = 0;
	for (const auto &c : manifest.at("calibrations")) {
		const std::string name = c.at("name");
		oa_vision_cfg cfg;
		oa_vision_cfg_default(&cfg);
		cfg.grouping = c.at("grouping") == "listing" ? OA_VISION_GROUPING_LISTING
							     : OA_VISION_GROUPING_SLIDING;
		oa_vision v;
		if (oa_vision_init(&v, &cfg) != 0) {
			std::cout << name << ": init failed\n";
			return 1;
		}
		const oa_vision_template before = v.tmpl;
		oa_vision_learn learn;
		oa_vision_learn_begin(&learn);
		for (const auto &f : c.at("frames")) {
			const oa::sil::frame fr =
			    oa::sil::read_pgm(dir + "/" + f.get<std::string>());
			oa_vision_result r{};
			if (oa_vision_process_lines(&cfg, &v.tmpl, fr.row(cfg.row0), &r) != 0 ||
			    oa_vision_learn_add(&learn, &cfg, &r) != 0) {
				std::cout << name << ": frame " << f << " not accepted\n";
				failures++;
			}
		}
		const int err = oa_vision_learn_finish(&learn, &v.tmpl);
		const oa_vision_template &t = v.tmpl;
		const int got[6] = {t.t1_min_px, t.t1_max_px, t.t2_min_px,
				    t.t2_max_px, t.t3_min_px, t.t3_max_px};
		if (c.at("template").is_null()) {
			const bool kept =
			    before.t1_min_px == t.t1_min_px && before.t1_max_px == t.t1_max_px &&
			    before.t2_min_px == t.t2_min_px && before.t2_max_px == t.t2_max_px &&
			    before.t3_min_px == t.t3_min_px && before.t3_max_px == t.t3_max_px;
			if (err != -OA_EDOM || !kept) {
				std::cout << name << ": want rejection with the template kept, got "
					  << oa_strerror(err) << (kept ? "" : ", template changed")
					  << "\n";
				failures++;
			}
		} else if (err != 0) {
			std::cout << name << ": rejected (" << oa_strerror(err) << ")\n";
			failures++;
		} else {
			for (int i = 0; i < 6; i++) {
				if (got[i] != c.at("template").at(i).get<int>()) {
					std::cout << name << ": template value " << i << " is "
						  << got[i] << ", the reference says "
						  << c.at("template").at(i) << "\n";
					failures++;
				}
			}
		}
		count++;
	}
	std::cout << count << " calibrations, " << failures << " failures\n";
	return failures == 0 && count > 0 ? 0 : 1;
}
