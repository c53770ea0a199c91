// Thesis 9.2 at the renderer level: the vehicle approaches each test object along the guide
// path in steps of one frame at the host's 0.1 m/s (2.5 mm), the camera renders the letterbox
// (auto-iris running in simulated time) and the firmware's own vision pipeline with its
// default template scans it. The detection rate over the approach is what is checked; the
// closed-loop versions of these cases are the sil scenarios sil/scenarios/thesis92_*.json.
#include "render/render.hpp"
#include "render/scenario_scene.hpp"

extern "C" {
#include "oa/vision.h"
}

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

using namespace oa::sil;

namespace
{

struct approach_result {
	int frames = 0;
	int detected = 0;
	double first_detect_m = -1.0; // camera-to-object distance at the first detection
	int saturated_px = 0;	      // letterbox pixels at 255 over all frames
	double rate() const
	{
		return frames ? static_cast<double>(detected) / frames : 0.0;
	}
};

// The installer's calibration (thesis 6.2) at the renderer level: a plain painted board
// filling the view board_m (1.0) m ahead, eight frames through the firmware's learn functions.
oa_vision_template learned_template(const optics &o = optics{}, double board_m = 1.0)
{
	rendered_camera cam(o, render_params{}, 99);
	oa_vision_cfg cfg{};
	oa_vision_cfg_default(&cfg);
	scene board;
	const double x0 = o.mount_x_m + board_m;
	solid b;
	b.footprint_m = {{x0, -1.5}, {x0 + 0.02, -1.5}, {x0 + 0.02, 1.5}, {x0, 1.5}};
	b.height_m = 1.0;
	b.material = "painted";
	board.solids.push_back(b);
	oa_vision_learn learn{};
	oa_vision_learn_begin(&learn);
	frame f;
	for (int k = 0; k < 8; ++k) {
		cam.render(board, pose2d{}, k * 0.025, 246, 253, f);
		oa_vision_result r{};
		EXPECT_EQ(oa_vision_process_lines(&cfg, &cfg.tmpl, f.row(246), &r), 0);
		EXPECT_EQ(oa_vision_learn_add(&learn, &cfg, &r), 0);
	}
	oa_vision_template t{};
	EXPECT_EQ(oa_vision_learn_finish(&learn, &t), 0);
	std::printf("    learned template T1 [%d,%d] T2 [%d,%d] T3 [%d,%d]\n", t.t1_min_px,
		    t.t1_max_px, t.t2_min_px, t.t2_max_px, t.t3_min_px, t.t3_max_px);
	return t;
}

// Drives the vehicle so that the camera goes from `from_m` to `to_m` short of x = object_x,
// one frame (25 ms of simulated time) per `step_m`.
approach_result approach(const scene &s, double object_x, double from_m, double to_m,
			 const oa_vision_template *tmpl = nullptr, double step_m = 0.005,
			 std::uint64_t seed = 1, const optics &o = optics{}, double y_m = 0.0)
{
	rendered_camera cam(o, render_params{}, seed);
	oa_vision_cfg cfg{};
	oa_vision_cfg_default(&cfg);
	if (tmpl) {
		cfg.tmpl = *tmpl;
	}
	approach_result res;
	frame f;
	const double step = step_m;
	int k = 0;
	for (double d = from_m; d >= to_m - 1e-9; d -= step, ++k) {
		const pose2d pose{object_x - d - o.mount_x_m, y_m, 0.0};
		cam.render(s, pose, k * 0.025, 246, 253, f);
		oa_vision_result r{};
		EXPECT_EQ(oa_vision_process_lines(&cfg, &cfg.tmpl, f.row(246), &r), 0);
		++res.frames;
		if (r.detected) {
			++res.detected;
			if (res.first_detect_m < 0.0) {
				res.first_detect_m = d;
			}
		}
		for (int row = 246; row <= 253; ++row) {
			for (int c = 0; c < frame_width_px; ++c) {
				res.saturated_px += f.row(row)[c] == 255;
			}
		}
	}
	std::printf("    approach %.2f -> %.2f m: %d of %d frames detected (%.0f %%), first at "
		    "%.3f m, %d saturated px\n",
		    from_m, to_m, res.detected, res.frames, 100.0 * res.rate(), res.first_detect_m,
		    res.saturated_px);
	return res;
}

solid box(double x_near, double y, double length, double width, double height,
	  const std::string &mat)
{
	solid b;
	b.footprint_m = {{x_near, y - width / 2},
			 {x_near + length, y - width / 2},
			 {x_near + length, y + width / 2},
			 {x_near, y + width / 2}};
	b.height_m = height;
	b.material = mat;
	return b;
}

// Thesis 3.4's wall of 40 mm uniform bars, 2 m high, 0.6 .. 0.7 m left of the guide path
// over its first 20 m.
solid bars_wall()
{
	solid w;
	w.footprint_m = {{0.0, 0.6}, {20.0, 0.6}, {20.0, 0.7}, {0.0, 0.7}};
	w.height_m = 2.0;
	w.material = "painted";
	w.texture = "uniform_bars";
	return w;
}

} // namespace

TEST(Thesis92, TestCard50x20mmIsDetectedOnApproach)
{
	// Fig. 9.2.1: 50 mm wide, 20 mm tall, stood on the floor. Geometry report: a 20 mm object
	// reaches the letterbox's lower rows only beyond about 1.15 m, and the lit band ends at
	// 1.41 m, where one code period is 14-16 px = 62-68 mm: the card (50 mm) reflects less
	// than one complete code. EXPECTED FAILURE in the harness optics, recorded: the measured
	// rate is printed and checked to stay what it is, so that a change in either direction is
	// seen (the thesis optics set detects it: Thesis92ThesisOptics below).
	scene s;
	s.solids.push_back(box(3.0, 0.0, 0.005, 0.05, 0.02, "cardboard"));
	const auto r = approach(s, 3.0, 1.6, 0.6);
	EXPECT_EQ(r.detected, 0) << "the card is now detected: update the expectation";
}

TEST(Thesis92, MattBlackPartIsDetectedOnApproach)
{
	// Fig. 9.2.3: a matt black (albedo 0.03) radiator part, oblique to the view (yawed).
	scene s;
	solid b = box(3.0, 0.05, 0.3, 0.4, 0.25, "matt_black");
	s.solids.push_back(b);
	const auto r = approach(s, 3.0, 1.6, 0.6);
	EXPECT_GT(r.rate(), 0.5);
	EXPECT_GT(r.first_detect_m, 1.2);
}

TEST(Thesis92, GlossWhiteBoardDoesNotSaturateAndIsDetected)
{
	// Fig. 9.2.4: a large gloss white board; the auto-iris keeps the code readable.
	scene s;
	s.solids.push_back(box(3.0, 0.0, 0.02, 1.5, 1.0, "gloss_white"));
	const auto r = approach(s, 3.0, 1.6, 0.6);
	EXPECT_GT(r.rate(), 0.5);
	EXPECT_LT(r.saturated_px, r.frames * 8 * 256 / 100); // under 1 % clipped
}

TEST(Thesis92, WhiteFloorMarkingIsNeverDetected)
{
	scene s;
	floor_marking m;
	m.footprint_m = {{3.0, -0.3}, {3.3, -0.3}, {3.3, 0.3}, {3.0, 0.3}};
	m.albedo = 0.95;
	s.markings.push_back(m);
	// From the marking beyond the letterbox's reach to the camera passing over it.
	const auto r = approach(s, 3.0, 3.0, 0.0);
	EXPECT_EQ(r.detected, 0);
	const oa_vision_template t = learned_template();
	EXPECT_EQ(approach(s, 3.0, 3.0, 0.0, &t).detected, 0);
}

TEST(Thesis92, SpiltLiquidIsNeverDetected)
{
	scene s;
	floor_marking m;
	m.footprint_m = {{3.0, -0.25}, {3.6, -0.3}, {3.7, 0.2}, {3.1, 0.35}};
	m.albedo = 0.1;
	m.specular = true;
	s.markings.push_back(m);
	const auto r = approach(s, 3.0, 3.0, 0.0);
	EXPECT_EQ(r.detected, 0);
	const oa_vision_template t = learned_template();
	EXPECT_EQ(approach(s, 3.0, 3.0, 0.0, &t).detected, 0);
}

TEST(Thesis92, UniformBarsWallBesideTheAisleIsNotDetected)
{
	// Thesis 3.4: uniform markings on a wall can look like a code. A wall of 40 mm bars
	// 0.6 m to the left of the guide path (0.35 m clear of the vehicle's side), driven past.
	scene s;
	s.solids.push_back(bars_wall());
	// With the EPROM defaults (T1, T2 in [2,6], T3 in [4,24]) uniform bars of 8-12 px do
	// pass as a code: the thesis' false-alarm case, measured and recorded here.
	const auto with_defaults = approach(s, 10.0, 4.0, 2.0);
	EXPECT_GT(with_defaults.detected, 0) << "defaults no longer fooled: update the record";
	// With the template the installer learns (T3 > T1, T2 for this mask) they do not.
	const oa_vision_template t = learned_template();
	const auto learned = approach(s, 10.0, 4.0, 2.0, &t);
	EXPECT_EQ(learned.detected, 0);
}

TEST(Thesis92, LearnedTemplateStillDetectsAcrossTheBand)
{
	const oa_vision_template t = learned_template();
	scene s;
	s.solids.push_back(box(3.0, 0.0, 0.3, 0.6, 0.5, "cardboard"));
	const auto r = approach(s, 3.0, 1.6, 0.6, &t);
	EXPECT_GT(r.rate(), 0.5);
}

// The thesis optics (sil/render/scenario_scene.hpp optics_profile "thesis", sil/README.md
// "Optics sets"): the same objects, approached from 1.6 m to 0.6 m.
optics thesis_optics()
{
	return *optics_profile("thesis");
}

TEST(Thesis92ThesisOptics, TestCard50x20mmIsDetectedOnApproach)
{
	// Fig. 9.2.2: "a complete light code is reflected" and the card is detected. Whether a
	// whole code (bar, gap, bar, wide gap and the rise after it: a little more than one
	// period) falls on a card one period wide depends on where the code's phase meets it:
	// the card is stood at 5 mm steps across one period (50 mm) and must be detected at
	// some of them. Under the harness optics it is detected at none (test above).
	const optics o = thesis_optics();
	int positions_detected = 0;
	int frames_detected = 0;
	int frames = 0;
	for (int k = 0; k < 10; ++k) {
		const double y = 0.005 * k;
		scene s;
		s.solids.push_back(box(3.0, y, 0.005, 0.05, 0.02, "cardboard"));
		const auto r = approach(s, 3.0, 1.6, 0.6, nullptr, 0.005, 1, o);
		frames += r.frames;
		frames_detected += r.detected;
		positions_detected += r.detected > 0;
		if (r.detected > 0) {
			// Seen where the light meets the letterbox on a 20 mm card: 0.69-0.90 m.
			EXPECT_LE(r.first_detect_m, 0.91) << y;
			EXPECT_GE(r.first_detect_m, 0.65) << y;
		}
	}
	std::printf("    card at 10 lateral positions: detected at %d, %d of %d frames\n",
		    positions_detected, frames_detected, frames);
	EXPECT_GE(positions_detected, 3);
	// And at the scenario's place (y = 0, sil/scenarios/thesis92_card.json).
	scene s;
	s.solids.push_back(box(3.0, 0.0, 0.005, 0.05, 0.02, "cardboard"));
	EXPECT_GT(approach(s, 3.0, 1.6, 0.6, nullptr, 0.005, 1, o).detected, 0);
}

TEST(Thesis92ThesisOptics, FlatMarkingsAreNeverDetected)
{
	const optics o = thesis_optics();
	scene s;
	floor_marking m;
	m.footprint_m = {{3.0, -0.3}, {3.3, -0.3}, {3.3, 0.3}, {3.0, 0.3}};
	m.albedo = 0.95;
	s.markings.push_back(m);
	EXPECT_EQ(approach(s, 3.0, 3.0, 0.0, nullptr, 0.005, 1, o).detected, 0);
	scene spill;
	floor_marking w;
	w.footprint_m = {{3.0, -0.25}, {3.6, -0.3}, {3.7, 0.2}, {3.1, 0.35}};
	w.albedo = 0.1;
	w.specular = true;
	spill.markings.push_back(w);
	EXPECT_EQ(approach(spill, 3.0, 3.0, 0.0, nullptr, 0.005, 1, o).detected, 0);
	// The bare floor, every seed of five.
	for (std::uint64_t seed = 1; seed <= 5; ++seed) {
		EXPECT_EQ(approach(scene{}, 3.0, 1.6, 0.6, nullptr, 0.005, seed, o).detected, 0);
	}
}

TEST(Thesis92ThesisOptics, TallObjectsAreDetectedAndTheLearnedTemplateRejectsBars)
{
	const optics o = thesis_optics();
	scene mb;
	mb.solids.push_back(box(3.0, 0.05, 0.3, 0.4, 0.25, "matt_black"));
	EXPECT_GT(approach(mb, 3.0, 1.6, 0.6, nullptr, 0.005, 1, o).detected, 0);
	scene gw;
	gw.solids.push_back(box(3.0, 0.0, 0.02, 1.5, 1.0, "gloss_white"));
	const auto g = approach(gw, 3.0, 1.6, 0.6, nullptr, 0.005, 1, o);
	EXPECT_GT(g.detected, 0);
	EXPECT_LT(g.saturated_px, g.frames * 8 * 256 / 100);
	scene bars;
	bars.solids.push_back(bars_wall());
	const auto with_defaults = approach(bars, 10.0, 4.0, 2.0, nullptr, 0.005, 1, o);
	std::printf("    bars wall, EPROM defaults: %d of %d frames\n", with_defaults.detected,
		    with_defaults.frames);
	// The learned template comes from a board 0.85 m ahead, inside the thesis optics' band.
	const oa_vision_template t = learned_template(o, 0.85);
	EXPECT_EQ(approach(bars, 10.0, 4.0, 2.0, &t, 0.005, 1, o).detected, 0);
}
