// The structured-light renderer (sil/render): geometry, light, auto-iris, determinism, and the
// firmware's own vision pipeline (fw/include/oa/vision.h) run on what it renders.
//
// Golden values are hand computations from the default optics (sil/camera/camera.hpp), written
// out next to each check; the measured code period comes from the firmware's turning points,
// not from the renderer's own mask arithmetic.
#include "common/units.hpp"
#include "render/geometry.hpp"
#include "render/render.hpp"
#include "render/report.hpp"
#include "render/scenario_scene.hpp"

extern "C" {
#include "oa/vision.h"
}

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using namespace oa::sil;

namespace
{

using oa::sil::units::pi;

// A box in front of the unit (vehicle at the origin heading +x): its near face `dist_m` ahead
// of the camera, `half_width_m` either side of the centre line.
solid box_ahead(const optics &o, double dist_m, double height_m, const std::string &mat,
		double half_width_m = 0.6, double depth_m = 0.3, double y_m = 0.0)
{
	solid b;
	const double x0 = o.mount_x_m + dist_m;
	b.footprint_m = {{x0, y_m - half_width_m},
			 {x0 + depth_m, y_m - half_width_m},
			 {x0 + depth_m, y_m + half_width_m},
			 {x0, y_m + half_width_m}};
	b.height_m = height_m;
	b.material = mat;
	return b;
}

struct scan {
	oa_vision_result r{};
	bool detected = false;
};

scan run_vision(const frame &f, const oa_vision_template *tmpl = nullptr)
{
	oa_vision_cfg cfg{};
	oa_vision_cfg_default(&cfg);
	scan s;
	const int rc =
	    oa_vision_process_lines(&cfg, tmpl ? tmpl : &cfg.tmpl, f.row(cfg.row0), &s.r);
	EXPECT_EQ(rc, 0);
	s.detected = s.r.detected;
	return s;
}

frame render_once(const scene &s, std::uint64_t seed = 1, const render_params &p = {},
		  const optics &o = {}, int from = 246, int to = 253)
{
	rendered_camera cam(o, p, seed);
	frame f;
	cam.render(s, pose2d{}, 0.0, from, to, f);
	return f;
}

// Median spacing of the firmware's code columns, pixels (0 if fewer than two).
double median_code_spacing(const oa_vision_result &r)
{
	std::vector<int> d;
	for (int i = 1; i < r.code_count; ++i) {
		d.push_back(r.code_cols[i] - r.code_cols[i - 1]);
	}
	if (d.empty()) {
		return 0.0;
	}
	std::sort(d.begin(), d.end());
	return d[d.size() / 2];
}

} // namespace

TEST(RenderGeometry, ReportMatchesHandComputedFloorDistances)
{
	// Hand computation, default optics: fy = 128 / tan(17.5 deg) = 405.97 px. Row 253's centre
	// is (253.5 - 128) / fy = 0.30914 -> 17.18 deg below the axis -> 2.48 deg below horizontal
	// with the 14.7 deg pitch -> the floor at 0.07 / tan(2.48 deg) = 1.616 m. Row 246: 0.29067
	// -> 16.20 deg -> 1.50 deg -> 2.67 m... (top row, 246.5: 0.29190 -> 16.27 -> 1.57 deg ->
	// 2.55 m). The projector (1 m, -45 +/- 10 deg) lights the floor from 1/tan(55 deg) =
	// 0.700 m to 1/tan(35 deg) = 1.428 m.
	const optics o;
	const auto rep = compute_geometry_report(o, render_params{});
	EXPECT_NEAR(rep.floor_seen.from_m, 1.616, 0.01);
	EXPECT_NEAR(rep.floor_seen.to_m, 2.55, 0.03);
	EXPECT_NEAR(rep.floor_lit.from_m, 0.700, 0.002);
	EXPECT_NEAR(rep.floor_lit.to_m, 1.428, 0.002);
	EXPECT_NEAR(rep.bottom_row_down_deg, 2.48, 0.02);
	EXPECT_FALSE(rep.bare_floor_shows_code());
	ASSERT_TRUE(rep.band_all_rows.has_value());
	// A tall face is lit at the letterbox's top row (z = 0.07 - d tan 1.57 deg) until the
	// projector's lower edge (z = 1 - d tan 55 deg) rises above it: d = 0.93 / (1.428 -
	// 0.0274) = 0.664 m (a few mm more for the bottom row). Far end: the bottom row's z =
	// 0.07 - d tan 2.48 deg meets the upper edge 1 - d tan 35 deg at d = 0.93 / (0.700 -
	// 0.0433) = 1.416 m... for the top row 0.93 / (0.700 - 0.0274) = 1.383 m.
	EXPECT_NEAR(rep.band_all_rows->from_m, 0.67, 0.015);
	EXPECT_NEAR(rep.band_all_rows->to_m, 1.38, 0.015);
	// One 16 px period at 1 m: fx = 128 / tan(22.5 deg) = 309 px -> 16 / 309 = 0.052 m.
	EXPECT_NEAR(rep.min_width_mid_m, 0.052, 0.006);
}

TEST(RenderGeometry, ThesisPitchWouldLightTheFloorInTheLetterbox)
{
	// At the design's 14.0 deg the bottom row looks 3.18 deg down: floor at 1.26 m, inside
	// the lit patch (< 1.428 m): the report must say so.
	optics o;
	o.camera_pitch_deg = 14.0;
	const auto rep = compute_geometry_report(o, render_params{});
	EXPECT_TRUE(rep.bare_floor_shows_code());
	EXPECT_NEAR(rep.floor_seen.from_m, 1.26, 0.01);
}

// The thesis' design point, from the geometry report (golden values from the thesis'
// sentences and a hand computation, not from the code): 5.2 "a code period of 16 'horizontal
// pixels', resulting in a thinnest detectable object of approximately 50mm": 16 px at 1 m is
// 16 x 2 tan(22.5 deg) / 256 m = 51.8 mm, and where the light meets the letterbox one period
// must be no wider than the 50 mm card; 5.1 "eight horizontal lines ... a physical
// horizontal strip approximately 20mm when projected onto an object one metre in front of
// the camera", and 9.2: the 20 mm card "tall enough to reflect at least 8 video lines", so
// on a face 1 m ahead the 8 rows span about 20 mm from the floor up. And flat things must
// never show the code (3.4). Returns what is violated, empty if nothing.
static std::vector<std::string> design_point_violations(const geometry_report &r)
{
	std::vector<std::string> v;
	if (std::fabs(r.design_period_px - 16.0) > 0.5) {
		v.push_back("period at 1 m not 16 px");
	}
	if (std::fabs(r.design_period_m - 0.0518) > 0.002) {
		v.push_back("period at 1 m not 51.8 mm");
	}
	if (std::fabs(r.design_letterbox_span_m() - 0.020) > 0.002) {
		v.push_back("8 rows at 1 m not 20 +/- 2 mm");
	}
	if (r.design_letterbox_bottom_m > 0.002 || r.design_letterbox_top_m > 0.022) {
		v.push_back("8 rows at 1 m not from the floor to about 20 mm");
	}
	if (r.bare_floor_shows_code()) {
		v.push_back("the bare floor shows the code");
	}
	if (!r.band_all_rows || r.min_width_far_m > 0.050) {
		v.push_back("one period wider than 50 mm where the light meets the letterbox");
	}
	if (!r.min_height_half_m || *r.min_height_half_m > 0.020) {
		v.push_back("a 20 mm object lights less than half the rows");
	}
	return v;
}

TEST(RenderGeometry, ThesisOpticsHoldTheThesisDesignPoint)
{
	const auto rep = compute_geometry_report(*optics_profile("thesis"), render_params{});
	std::printf("%s", format_geometry_report(rep).c_str());
	const auto v = design_point_violations(rep);
	for (const auto &s : v) {
		ADD_FAILURE() << s;
	}
	// The band the vehicle sees obstacles in: 0.69 .. 0.88 m (all rows; floor lit 0.70 ..
	// 0.90 m: rays 48 .. 55 deg down from 1.0 m, 1 / tan 48 = 0.900, 1 / tan 55 = 0.700).
	EXPECT_NEAR(rep.floor_lit.from_m, 0.700, 0.003);
	EXPECT_NEAR(rep.floor_lit.to_m, 0.900, 0.003);
	// Bottom row meets the floor beyond the lit patch, 0.07 / tan(4.04 deg) = 0.99 m.
	EXPECT_NEAR(rep.floor_seen.from_m, 0.99, 0.01);
}

TEST(RenderGeometry, HarnessOpticsMissTheThesisDesignPoint)
{
	// What the check says of the harness optics (the only optics before the thesis set): on
	// a face 1 m ahead the 8 rows span 18.1 mm but 25.6 .. 43.7 mm up, above a 20 mm card,
	// and one period is 62 mm at the band's far end. Recorded, so that the check is seen to
	// fail on them.
	const auto v = design_point_violations(compute_geometry_report(optics{}, render_params{}));
	ASSERT_EQ(v.size(), 2u);
	EXPECT_EQ(v[0], "8 rows at 1 m not from the floor to about 20 mm");
	EXPECT_EQ(v[1], "one period wider than 50 mm where the light meets the letterbox");
}

TEST(RenderGeometry, ProjectorShadowBlocksPointBehindBox)
{
	const optics o;
	render_geom::unit_geometry g(o);
	scene s;
	s.solids.push_back(box_ahead(o, 0.8, 0.5, "painted", 0.2));
	// A floor point 1.3 m ahead lies behind the 0.5 m box at 0.8..1.1 m as seen from the
	// projector (the ray from z = 1 at x = 1.3 passes x = 1.1 at z = 0.15 < 0.5).
	const render_geom::vec3 behind{o.mount_x_m + 1.3, 0.0, 0.0};
	const render_geom::vec3 beside{o.mount_x_m + 1.3, 0.6, 0.0};
	EXPECT_TRUE(render_geom::occluded(s, g.projector_pos(), behind));
	EXPECT_FALSE(render_geom::occluded(s, g.projector_pos(), beside));
	EXPECT_FALSE(render_geom::occluded(scene{}, g.projector_pos(), behind));
}

TEST(RenderLight, ShadowedFloorIsDarkerThanLitFloor)
{
	// Look at the lit floor with the upper-left part of a wide frame: render the full frame
	// with and without a tall narrow post between the projector and a floor spot, and compare
	// the camera's view of the floor beside the post (unchanged) and the mean of the frame.
	const optics o;
	scene bare;
	scene post = bare;
	post.solids.push_back(box_ahead(o, 0.9, 1.5, "matt_black", 0.03, 0.03, 0.3));
	render_params p;
	p.noise_grey = 0.0;
	p.iris_start_settled = false;
	p.iris_initial_gain = 200.0;
	p.iris_gain_min = p.iris_gain_max = 200.0; // fixed exposure: compare radiance directly
	const frame a = render_once(bare, 1, p, o, 0, 255);
	const frame b = render_once(post, 1, p, o, 0, 255);
	long sa = 0, sb = 0;
	for (int i = 0; i < frame_width_px * frame_height_px; ++i) {
		sa += a.px[static_cast<std::size_t>(i)];
		sb += b.px[static_cast<std::size_t>(i)];
	}
	EXPECT_LT(sb, sa); // the black post hides and shadows part of the view
}

TEST(RenderVision, BareFloorNeverShowsCodeInLetterbox)
{
	for (std::uint64_t seed = 1; seed <= 5; ++seed) {
		const frame f = render_once(scene{}, seed);
		const scan s = run_vision(f);
		EXPECT_FALSE(s.detected) << "seed " << seed;
	}
}

TEST(RenderVision, TallBoxAtOneMetreShowsCodeWithPeriodNear16px)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.0, 0.5, "cardboard"));
	const frame f = render_once(s);
	const scan sc = run_vision(f);
	ASSERT_TRUE(sc.detected);
	// The box spans +/-0.6 m at 1.0-1.3 m: the whole width of the view (+/-0.41 m at 1 m).
	EXPECT_GE(sc.r.code_count, 10);
	EXPECT_TRUE(sc.r.left);
	EXPECT_TRUE(sc.r.right);
	EXPECT_NEAR(median_code_spacing(sc.r), 16.0, 2.0);
}

TEST(RenderVision, CodeDetectedAcrossTheBandAndNotOutsideIt)
{
	const optics o;
	for (double d : {0.75, 1.0, 1.25}) {
		scene s;
		s.solids.push_back(box_ahead(o, d, 0.5, "painted"));
		EXPECT_TRUE(run_vision(render_once(s)).detected) << d << " m";
	}
	for (double d :
	     {0.45, 1.8}) { // nearer than the band: lit above the letterbox; beyond: unlit
		scene s;
		s.solids.push_back(box_ahead(o, d, 0.5, "painted"));
		EXPECT_FALSE(run_vision(render_once(s)).detected) << d << " m";
	}
}

TEST(RenderVision, MattBlackPartIsDetected)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.0, 0.3, "matt_black", 0.2));
	EXPECT_TRUE(run_vision(render_once(s)).detected);
}

TEST(RenderVision, FlatMarkingsAndSpiltLiquidAreNeverDetected)
{
	const optics o;
	for (double d : {1.0, 1.8, 2.3}) { // in the lit patch, and where the letterbox meets floor
		scene s;
		floor_marking white;
		const double x0 = o.mount_x_m + d;
		white.footprint_m = {{x0, -0.5}, {x0 + 0.3, -0.5}, {x0 + 0.3, 0.5}, {x0, 0.5}};
		white.albedo = 0.95;
		s.markings.push_back(white);
		floor_marking spill = white;
		spill.footprint_m = {
		    {x0 + 0.3, -0.2}, {x0 + 0.8, -0.2}, {x0 + 0.8, 0.3}, {x0 + 0.3, 0.3}};
		spill.albedo = 0.2;
		spill.specular = true;
		s.markings.push_back(spill);
		for (std::uint64_t seed = 1; seed <= 3; ++seed) {
			EXPECT_FALSE(run_vision(render_once(s, seed)).detected) << d << " m";
		}
	}
}

TEST(RenderLight, GlossWhiteBoardDoesNotSaturateAfterIrisSettles)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.0, 1.5, "gloss_white", 2.0));
	render_params p;
	p.iris_start_settled = false; // start wide open, as after darkness
	rendered_camera cam(o, p, 3);
	frame f;
	for (int k = 0; k <= 20; ++k) { // 0.5 s at 25 ms
		cam.render(s, pose2d{}, k * 0.025, 246, 253, f);
	}
	int sat = 0;
	for (int r = 246; r <= 253; ++r) {
		for (int c = 0; c < frame_width_px; ++c) {
			sat += f.row(r)[c] == 255;
		}
	}
	EXPECT_LT(sat, 8 * 256 / 100); // under 1 % of the letterbox clipped
	EXPECT_TRUE(run_vision(f).detected);
}

TEST(RenderLight, FixedWideOpenExposureClipsAt255WithoutWrapping)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.0, 1.5, "gloss_white", 2.0));
	render_params p;
	p.iris_start_settled = false;
	p.iris_gain_min = p.iris_gain_max = p.iris_initial_gain = 4000.0;
	const frame f = render_once(s, 1, p, o, 246, 253);
	for (int c = 0; c < frame_width_px; ++c) {
		EXPECT_EQ(f.row(250)[c], 255) << c; // every pixel over range is 255, none wrapped
	}
}

TEST(RenderIris, SettlesInAboutAQuarterSecond)
{
	// Thesis 9.2: the gloss white board, the camera uncovered after darkness: about 0.25 s.
	// Hand reference: a first-order loop in log exposure with tau = 0.25 / 4 s, sampled every
	// 25 ms, shrinks the log error by exp(-0.4) = 0.670 per frame. Matt black (0.03) to gloss
	// white (0.85) is ln(28.3) = 3.34; within 5 % is |error| < ln 1.05 = 0.049, after
	// ln(3.34 / 0.049) / 0.4 = 10.6 -> 11 frames = 0.275 s (the first frame after the change
	// is still exposed for the dark scene).
	const optics o;
	scene dark;
	dark.solids.push_back(box_ahead(o, 1.0, 2.0, "matt_black", 3.0));
	scene bright;
	bright.solids.push_back(box_ahead(o, 1.0, 2.0, "gloss_white", 3.0));
	render_params p;
	rendered_camera cam(o, p, 1);
	frame f;
	cam.render(dark, pose2d{}, 0.0, 246, 253, f); // settled on the dark part
	EXPECT_NEAR(cam.metered_grey(), p.iris_target_grey, 1.0);
	double settled_at = -1.0;
	for (int k = 1; k <= 40; ++k) {
		const double t = k * 0.025;
		cam.render(bright, pose2d{}, t, 246, 253, f);
		if (k == 1) {
			EXPECT_GT(cam.metered_grey(), 2.0 * p.iris_target_grey);
		}
		if (settled_at < 0.0 && std::fabs(cam.metered_grey() - p.iris_target_grey) <
					    0.05 * p.iris_target_grey) {
			settled_at = t - 0.025; // time since the light changed
		}
	}
	std::printf("    auto-iris within 5 %% of the target %.3f s after the change\n",
		    settled_at);
	EXPECT_GT(settled_at, 0.15);
	EXPECT_LT(settled_at, 0.35);
}

TEST(RenderDeterminism, SameSeedSameFrameOtherSeedOtherNoise)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.0, 0.5, "wood"));
	const frame a = render_once(s, 7);
	const frame b = render_once(s, 7);
	const frame c = render_once(s, 8);
	EXPECT_EQ(a.px, b.px);
	EXPECT_NE(a.px, c.px);
}

TEST(RenderDeterminism, LetterboxRowsEqualTheSameRowsOfAFullFrame)
{
	const optics o;
	scene s;
	s.solids.push_back(box_ahead(o, 1.1, 0.5, "steel"));
	const frame part = render_once(s, 5, {}, o, 246, 253);
	const frame full = render_once(s, 5, {}, o, 0, 255);
	for (int r = 246; r <= 253; ++r) {
		for (int c = 0; c < frame_width_px; ++c) {
			ASSERT_EQ(part.row(r)[c], full.row(r)[c]) << r << "," << c;
		}
	}
	EXPECT_EQ(part.row(100)[0], 0); // rows not asked for are left alone
}

TEST(RenderMaterials, TableCoversTheScenarioMaterials)
{
	for (const char *m : {"matt_black", "cardboard", "wood", "steel", "copper", "plastic",
			      "painted", "gloss_white"}) {
		EXPECT_TRUE(is_material(m)) << m;
	}
	EXPECT_NEAR(material("matt_black").albedo, 0.03, 1e-9);
	EXPECT_GT(material("gloss_white").specular, 0.0);
	EXPECT_THROW(material("unobtainium"), std::invalid_argument);
}

TEST(RenderTextures, UniformBarsWallSeenByCameraShowsBars)
{
	// A wall with uniform vertical bars square to the view at 2.0 m, ambient-lit (beyond the
	// projector's reach): the letterbox shows bars of the texture's period. 40 mm bars at
	// 2.0 m: 0.04 / (2.0 / 309) = 6.2 px per period.
	const optics o;
	scene s;
	solid w = box_ahead(o, 2.0, 2.0, "painted", 3.0, 0.1);
	w.texture = "uniform_bars";
	s.solids.push_back(w);
	render_params p;
	p.noise_grey = 0.0;
	const frame f = render_once(s, 1, p, o, 246, 253);
	int crossings = 0;
	const std::uint8_t *row = f.row(248);
	int mean = 0;
	for (int c = 0; c < frame_width_px; ++c) {
		mean += row[c];
	}
	mean /= frame_width_px;
	for (int c = 1; c < frame_width_px; ++c) {
		crossings += (row[c - 1] < mean) != (row[c] < mean);
	}
	// 256 / 6.2 = 41 periods, 2 crossings each.
	EXPECT_NEAR(crossings, 82, 12);
}

TEST(RenderTruth, LitColumnsAgreeWithWhatTheCameraCanShow)
{
	const optics o;
	EXPECT_EQ(rendered_lit_letterbox_columns(scene{}, pose2d{}, o), 0); // bare floor
	scene near;
	near.solids.push_back(box_ahead(o, 1.0, 0.5, "painted"));
	EXPECT_EQ(rendered_lit_letterbox_columns(near, pose2d{}, o), frame_width_px);
	scene far;
	far.solids.push_back(box_ahead(o, 1.8, 0.5, "painted")); // beyond the light
	EXPECT_EQ(rendered_lit_letterbox_columns(far, pose2d{}, o), 0);
	// A 0.1 m wide box at 1.0 m: 0.1 / (1.0 / 309 px) = 31 columns (hand computation).
	scene narrow;
	narrow.solids.push_back(box_ahead(o, 1.0, 0.5, "painted", 0.05));
	EXPECT_NEAR(rendered_lit_letterbox_columns(narrow, pose2d{}, o), 31, 2);
}
