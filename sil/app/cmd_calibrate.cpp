// oa-sil calibrate SCENARIO.json: the installer's calibration (thesis 6.2). The real firmware
// (fw/app) boots on the sil board, offers its learning sequence on the serial terminal, and
// the command answers as an installer at a terminal would: any key but 'Q' to continue, then
// 'C' with a plain board filling the view; the firmware learns its template from eight frames
// of the rendered camera and prints it. The command prints the terminal dialogue and the
// learned template (T1MIN,T1MAX,T2MIN,T2MAX,T3MIN,T3MAX, as oa-sil detect --template takes).
//
// The board: a plain flat board square to the view, --distance ahead of the camera (default
// 1.0 m, inside the detection band of oa-sil render --report), wide and tall enough to fill
// the view, of --material (default painted). Everything runs in simulated time: 1 ms firmware
// ticks, a frame every 25 ms, the motor board clocked at 2 MHz.
#include "command.hpp"
#include "common/units.hpp"
#include "render/render.hpp"
#include "render/report.hpp"
#include "render/scenario_scene.hpp"
#include "scenario/scenario.hpp"
#include "sim/rig.hpp"

#include "oa/app.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <iostream>
#include <memory>
#include <string>

namespace
{

struct calibrate_options {
	std::string scenario_path;
	double distance_m = 1.0;
	std::string material = "painted";
	bool json = false;
	bool hide_dialogue = false;
};

// Printable form of the terminal's bytes: CR dropped, NUL delimiters dropped.
std::string printable(const std::string &raw)
{
	std::string s;
	for (char c : raw) {
		if (c != '\r' && c != '\0') {
			s += c;
		}
	}
	return s;
}

// Why a calibration frame gave the firmware's learning nothing to learn from (the harness's
// reading of the frame the firmware added, app->scan; the rule is oa_vision_learn_add's:
// groups of the code's phase, T1 < T3 and T2 < T3, ending at or before learn_last_col, with
// at least min_contrast_grey when that is set).
enum class frame_verdict { usable, no_group, out_of_phase, low_contrast, beyond_last_col };

frame_verdict diagnose(const oa_vision_cfg &cfg, const oa_vision_result &scan)
{
	bool any = false, in_phase = false, contrast = false;
	oa_vision_group g{};
	for (unsigned from = 0; from < OA_VISION_WIDTH &&
				oa_vision_group_at(scan.turning, scan.filtered,
						   static_cast<std::uint8_t>(from), &g) == 0;) {
		any = true;
		const bool phase = g.t1_px < g.t3_px && g.t2_px < g.t3_px;
		const bool strong =
		    cfg.min_contrast_grey == 0u ||
		    g.contrast_grey >= static_cast<std::int16_t>(cfg.min_contrast_grey);
		if (phase && strong && g.min2_col <= cfg.learn_last_col) {
			return frame_verdict::usable;
		}
		in_phase = in_phase || phase;
		contrast = contrast || (phase && strong);
		from =
		    cfg.grouping == OA_VISION_GROUPING_LISTING ? g.max2_col + 1u : g.max1_col + 1u;
	}
	if (!any) {
		return frame_verdict::no_group;
	}
	if (!in_phase) {
		return frame_verdict::out_of_phase;
	}
	return contrast ? frame_verdict::beyond_last_col : frame_verdict::low_contrast;
}

std::string fixed2(double v)
{
	char b[32];
	std::snprintf(b, sizeof b, "%.2f", v);
	return b;
}

// The reason for a rejection, one line, from the verdicts of the frames the firmware learned
// from and the board's place in the light (ground truth of the renderer's model).
std::string rejection_reason(const std::vector<frame_verdict> &v, double distance_m,
			     int lit_columns, const oa::sil::geometry_report &geo,
			     const oa_vision_cfg &cfg, const std::string &material)
{
	int n[5] = {0, 0, 0, 0, 0};
	for (auto x : v) {
		++n[static_cast<int>(x)];
	}
	const std::string of = " of " + std::to_string(v.size()) + " frames";
	std::string why;
	if (n[1] > 0 && lit_columns == 0) {
		if (!geo.band_any_row) {
			why =
			    "not_lit: the projector's light never reaches the letterbox rows on a "
			    "face with these optics";
		} else {
			const auto &b = *geo.band_any_row;
			why = std::string(distance_m < b.from_m ? "too_near" : "too_far") +
			      ": the board at " + fixed2(distance_m) + " m is " +
			      (distance_m < b.from_m ? "nearer" : "farther") +
			      " than where the light meets the letterbox rows on a face (" +
			      fixed2(b.from_m) + " .. " + fixed2(b.to_m) +
			      " m, oa-sil render --report): no code in " + std::to_string(n[1]) +
			      of;
		}
	} else if (n[1] > 0) {
		why = "no_code: the board is lit in the letterbox (" + std::to_string(lit_columns) +
		      " columns) but " + std::to_string(n[1]) + of +
		      " show no group of bars (too little contrast: the material " + material +
		      ", ambient light or the slide, overrides.render)";
	} else if (n[2] > 0) {
		why = "out_of_phase: " + std::to_string(n[2]) + of +
		      " show groups of bars, but none with its long gap last (T1 < T3 and T2 < "
		      "T3): the code does not look like the thesis' (the slide, "
		      "overrides.render.mask_*)";
	} else if (n[3] > 0) {
		why = "low_contrast: the code's groups in " + std::to_string(n[3]) + of +
		      " are below min_contrast_grey " + std::to_string(cfg.min_contrast_grey);
	} else if (n[4] > 0) {
		why = "beyond_last_col: the code's groups in " + std::to_string(n[4]) + of +
		      " all end after column " + std::to_string(cfg.learn_last_col) +
		      " (learn_last_col)";
	} else {
		why = "template: the averaged template has a minimum above its maximum";
	}
	return why;
}

int run_calibrate(const calibrate_options &co)
{
	using oa::sil::usage_error;
	if (!(co.distance_m >= 0.3 && co.distance_m <= 3.0)) {
		throw usage_error("--distance " + std::to_string(co.distance_m) +
				  ": must be 0.3..3.0 m");
	}
	if (!oa::sil::is_material(co.material)) {
		throw usage_error("--material '" + co.material +
				  "': not one of matt_black cardboard wood steel copper plastic "
				  "painted gloss_white");
	}
	const oa::sil::scenario sc = oa::sil::load_scenario(co.scenario_path);
	const oa::sil::optics o = oa::sil::scenario_optics(sc);
	const oa::sil::render_params rp = oa::sil::scenario_render_params(sc);
	const oa::sil::pose2d pose{sc.vehicle_x_m, sc.vehicle_y_m,
				   oa::sil::units::deg_to_rad(sc.vehicle_heading_deg)};

	// The plain board square to the view.
	oa::sil::scene board;
	{
		const double c = std::cos(pose.heading_rad), s = std::sin(pose.heading_rad);
		const double ahead = o.mount_x_m + co.distance_m;
		auto at = [&](double fwd, double left) {
			return std::array<double, 2>{pose.x_m + fwd * c - left * s,
						     pose.y_m + fwd * s + left * c};
		};
		oa::sil::solid b;
		b.footprint_m = {at(ahead, -3.0), at(ahead + 0.02, -3.0), at(ahead + 0.02, 3.0),
				 at(ahead, 3.0)};
		b.height_m = 2.0;
		b.material = co.material;
		board.solids.push_back(b);
	}

	// The firmware's own defaults, the learning-sequence offer on (the motor board idles).
	oa::sil::rig rig(oa::sil::hw::motor_board_params{},
			 oa::sil::firmware_config{"calibrate", {{"boot_dialogue", 1.0}}});
	const oa_app *app = &rig.fw().app();

	oa::sil::rendered_camera cam(o, rp, sc.seed);
	oa::sil::frame fr;
	std::string dialogue;
	std::string since_key; // output since the last key we typed
	bool sent_any = false, sent_c = false;
	const std::int64_t end_us = 30'000'000;
	std::int64_t t_us = 0;
	int result = -1;		     // 0 learned, 1 rejected
	std::vector<frame_verdict> verdicts; // of each frame the learning added
	unsigned frames_seen = 0;
	for (; t_us < end_us && result < 0; t_us += 1000) {
		if (t_us % 25000 == 0 && !rig.frozen()) {
			cam.render(board, pose, static_cast<double>(t_us) * 1e-6, o.letterbox_row0,
				   o.letterbox_row0 + o.letterbox_rows - 1, fr);
			rig.offer_frame(fr);
		}
		rig.step_firmware(static_cast<std::uint32_t>(t_us));
		rig.motors().advance_clock(2000);
		if (app->learn.frames > frames_seen) {
			frames_seen = app->learn.frames;
			verdicts.push_back(diagnose(app->cfg->vision, app->scan));
		} else if (app->learn.frames < frames_seen) {
			frames_seen = app->learn.frames; // a new learning sequence
			verdicts.clear();
		}
		for (int c; (c = rig.serial_take()) >= 0;) {
			dialogue += static_cast<char>(c);
			since_key += static_cast<char>(c);
		}
		const auto state = oa_app_get_state(app);
		if (!sent_any && state == OA_APP_STATE_OFFER &&
		    since_key.find("Press 'Q' Now") != std::string::npos) {
			rig.serial_feed('L');
			dialogue += "[installer types L]";
			since_key.clear();
			sent_any = true;
		} else if (sent_any && !sent_c && state == OA_APP_STATE_POSITION &&
			   since_key.find("Press 'C' To Continue") != std::string::npos) {
			rig.serial_feed('C');
			dialogue += "[installer types C]";
			since_key.clear();
			sent_c = true;
		} else if (sent_c && state != OA_APP_STATE_LEARN &&
			   state != OA_APP_STATE_POSITION) {
			uint32_t seq = 0;
			const auto ev = oa_app_last_event(app, &seq);
			if (ev == OA_APP_EVENT_LEARNED || ev == OA_APP_EVENT_LEARN_FAILED) {
				// Let the terminal drain the rest of the report.
				if (since_key.find("continue") != std::string::npos ||
				    since_key.find("Defaults") != std::string::npos) {
					result = ev == OA_APP_EVENT_LEARNED ? 0 : 1;
				}
			}
		}
	}
	if (result < 0) {
		throw std::runtime_error(
		    "calibrate: the firmware's learning sequence did not finish "
		    "within 30 s of simulated time (state " +
		    std::string(oa_app_state_name(oa_app_get_state(app))) + ")");
	}
	const oa_vision_template &t = *oa_app_template(app);
	std::string reason;
	if (result != 0) {
		reason = rejection_reason(
		    verdicts, co.distance_m,
		    oa::sil::rendered_lit_letterbox_columns(board, pose, o, rp),
		    oa::sil::compute_geometry_report(o, rp), app->cfg->vision, co.material);
	}
	if (co.json) {
		nlohmann::json j;
		j["learned"] = result == 0;
		if (result != 0) {
			j["reason"] = reason.substr(0, reason.find(':'));
			j["why"] = reason;
		}
		j["template"] = {t.t1_min_px, t.t1_max_px, t.t2_min_px,
				 t.t2_max_px, t.t3_min_px, t.t3_max_px};
		j["board"] = {{"distance_m", co.distance_m}, {"material", co.material}};
		j["sim_time_s"] = static_cast<double>(t_us) * 1e-6;
		j["dialogue"] = printable(dialogue);
		std::cout << j.dump(2) << "\n";
	} else {
		if (!co.hide_dialogue) {
			std::cout << printable(dialogue) << "\n";
		}
		if (result != 0) {
			std::cout << "rejected because " << reason << "\n";
		}
		std::cout << (result == 0 ? "learned" : "rejected (defaults kept)") << " template "
			  << int(t.t1_min_px) << "," << int(t.t1_max_px) << "," << int(t.t2_min_px)
			  << "," << int(t.t2_max_px) << "," << int(t.t3_min_px) << ","
			  << int(t.t3_max_px) << "\n";
	}
	return result == 0 ? 0 : 1;
}

} // namespace

OA_SIL_COMMAND([](CLI::App &app) {
	auto co = std::make_shared<calibrate_options>();
	auto *sub = app.add_subcommand("calibrate",
				       "Run the firmware's learning sequence on a plain board and "
				       "print the learned template");
	sub->add_option("scenario", co->scenario_path, "Scenario file (JSON): seed, start pose")
	    ->required();
	sub->add_option("--distance", co->distance_m,
			"Board distance ahead of the camera, m (default 1.0)");
	sub->add_option("--material", co->material, "Board material (default painted)");
	sub->add_flag("--json", co->json, "Print JSON (learned, template, dialogue)");
	sub->add_flag("--no-dialogue", co->hide_dialogue, "Do not print the terminal dialogue");
	sub->footer("Exit codes: 0 template learned, 1 the firmware rejected the board, 2 bad "
		    "input.\nExample: oa-sil calibrate sil/scenarios/default.json");
	return oa::sil::command{
	    sub, [co] {
		    try {
			    return run_calibrate(*co);
		    } catch (const std::runtime_error &e) {
			    if (dynamic_cast<const oa::sil::usage_error *>(&e)) {
				    throw;
			    }
			    std::cerr << "oa-sil: " << e.what() << "\n";
			    return 1;
		    }
	    }};
});
