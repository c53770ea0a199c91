// The geometric camera, checked against DESIGN.md section 4's geometry and against the
// firmware's own vision pipeline (fw/core/vision) reading the frame through the sil board.
#include "common/units.hpp"
#include "camera/geometric.hpp"

extern "C" {
#include "oa/err.h"
#include "oa/framestore.h"
#include "oa/vision.h"
#include "oa_board_sil.h"
}

#include <gtest/gtest.h>

#include <cmath>

using namespace oa::sil;

namespace
{

// A box facing the camera: its front face at `front_m` ahead of the camera (the mount is
// 0.5 m ahead of the vehicle centre at the origin), `width_m` wide, centred at y.
scene box_ahead(double front_m, double width_m = 0.4, double height_m = 0.5, double y = 0.0)
{
	const double x0 = 0.5 + front_m;
	solid s;
	s.footprint_m = {{x0, y - width_m / 2},
			 {x0 + 0.3, y - width_m / 2},
			 {x0 + 0.3, y + width_m / 2},
			 {x0, y + width_m / 2}};
	s.height_m = height_m;
	scene sc;
	sc.solids.push_back(s);
	return sc;
}

struct vision_run {
	oa_vision_result r{};
	int rc = 0;
};

uint8_t bus_read(void *, enum oa_pia_port)
{
	return 0;
}
void bus_write(void *, enum oa_pia_port, uint8_t)
{
}

// The firmware's scan of a frame, through the sil board's frame store.
vision_run scan(const frame &f)
{
	static oa_board_sil board; // 66 KB: not on the stack
	static const oa_pia_ops ops = {bus_write, bus_read};
	const oa_pia downstream = {&ops, nullptr};
	EXPECT_EQ(oa_board_sil_init(&board, &downstream, nullptr, nullptr), 0);
	EXPECT_EQ(oa_board_sil_capture(&board, f.px.data()), 0);
	oa_vision_cfg cfg;
	oa_vision_cfg_default(&cfg);
	oa_vision v;
	EXPECT_EQ(oa_vision_init(&v, &cfg), 0);
	const oa_framestore fs = oa_board_sil_framestore(&board);
	vision_run out;
	out.rc = oa_framestore_scan(&v, &fs, &out.r);
	return out;
}

frame render_letterbox(const scene &s, const pose2d &pose = {})
{
	geometric_camera cam;
	frame f;
	f.px.fill(77); // rows not asked for stay as they are
	cam.render(s, pose, 0.0, 246, 253, f);
	return f;
}

} // namespace

TEST(GeometricCamera, LetterboxRowsLookTwoToThreeDegreesDown)
{
	const optics o;
	// row 246 and row 253 elevations: 14 + (127.5 - r) * 35 / 256
	EXPECT_NEAR(14.0 + (127.5 - 246) * 35.0 / 256, -2.2, 0.05);
	EXPECT_NEAR(14.0 + (127.5 - 253) * 35.0 / 256, -3.16, 0.05);
	// bare floor: the letterbox meets the floor beyond the lit patch (0.70 .. 1.43 m)
	const scene bare;
	const pixel_hit h = cast_pixel(bare, {}, o, 249, 128);
	EXPECT_EQ(h.kind, pixel_hit::floor);
	EXPECT_GT(h.range_m, 1.43);
	EXPECT_FALSE(h.lit);
}

TEST(GeometricCamera, BareFloorGivesNoCode)
{
	const frame f = render_letterbox(scene{});
	for (int r = 246; r <= 253; ++r) {
		for (int c = 0; c < 256; ++c) {
			ASSERT_EQ(f.row(r)[c], 30);
		}
	}
	EXPECT_EQ(f.row(0)[0], 77); // untouched
	const vision_run v = scan(f);
	ASSERT_EQ(v.rc, 0);
	EXPECT_FALSE(v.r.detected);
	EXPECT_EQ(lit_letterbox_columns(scene{}, {}, optics{}), 0);
}

TEST(GeometricCamera, ObstacleAtOneMetreShowsTheCodeTheFirmwareAccepts)
{
	const scene s = box_ahead(1.0);
	const frame f = render_letterbox(s);
	// centre column sees the lit face: bright and dark levels alternate in the code
	int bright = 0;
	for (int c = 0; c < 256; ++c) {
		bright += f.row(249)[c] == 200;
	}
	// face 0.4 m wide at 1.0 m: atan(0.2) * 2 = 22.6 deg -> about 129 columns; 6 of 16 bright
	EXPECT_NEAR(bright, 129 * 6 / 16, 8);
	const vision_run v = scan(f);
	ASSERT_EQ(v.rc, 0);
	EXPECT_TRUE(v.r.detected);
	EXPECT_GE(v.r.code_count, 6);
	// lit columns 64..191; the last group has no closing minimum on the flat dark floor,
	// so codes run from 71 to 167: past the left threshold (85) only
	EXPECT_EQ(v.r.leftmost_col, 71);
	EXPECT_EQ(v.r.rightmost_col, 167);
	EXPECT_TRUE(v.r.left);
	EXPECT_FALSE(v.r.right);
	EXPECT_GT(lit_letterbox_columns(s, {}, optics{}), 100);
	// a narrow one in mid view is centre
	const vision_run n = scan(render_letterbox(box_ahead(1.0, 0.1)));
	ASSERT_EQ(n.rc, 0);
	EXPECT_TRUE(n.r.detected);
	EXPECT_TRUE(n.r.centre);
}

TEST(GeometricCamera, ObstacleAtTwoMetresIsNotInTheLetterbox)
{
	const scene s = box_ahead(2.0);
	const vision_run v = scan(render_letterbox(s));
	ASSERT_EQ(v.rc, 0);
	EXPECT_FALSE(v.r.detected);
	EXPECT_EQ(lit_letterbox_columns(s, {}, optics{}), 0);
}

TEST(GeometricCamera, TallFaceIsLitBetweenAboutZeroSixFiveAndOneFourMetres)
{
	// DESIGN.md section 4: a tall obstacle shows the code from about 1.4 m in to 0.65 m
	auto in_view = [](double d) {
		return lit_letterbox_columns(box_ahead(d), {}, optics{}) > 0;
	};
	EXPECT_FALSE(in_view(1.5));
	EXPECT_TRUE(in_view(1.35));
	EXPECT_TRUE(in_view(1.0));
	EXPECT_TRUE(in_view(0.75));
	EXPECT_FALSE(in_view(0.6));
}

TEST(GeometricCamera, ObstacleOnTheLeftIsReportedFromTheLeft)
{
	// a narrow box 1.0 m ahead, 0.3 m to the left: columns 127.5 - atan(0.3)*256/45*57.3
	const scene s = box_ahead(1.0, 0.1, 0.5, 0.3);
	const vision_run v = scan(render_letterbox(s));
	ASSERT_EQ(v.rc, 0);
	ASSERT_TRUE(v.r.detected);
	EXPECT_TRUE(v.r.left);
	EXPECT_FALSE(v.r.right);
	EXPECT_LT(v.r.rightmost_col, 85);
}

TEST(GeometricCamera, CodeColumnsDoNotDependOnRange)
{
	const frame a = render_letterbox(box_ahead(0.8));
	const frame b = render_letterbox(box_ahead(1.2));
	for (int c = 100; c < 156; ++c) {
		EXPECT_EQ(a.row(250)[c], b.row(250)[c]) << "column " << c;
	}
}

TEST(GeometricCamera, VehicleHeadingTurnsTheView)
{
	// the box 1 m ahead seen with the vehicle turned 30 degrees left: out of the 22.5
	// degree half field
	const scene s = box_ahead(1.0, 0.2);
	pose2d p;
	p.heading_rad = oa::sil::units::deg_to_rad(30.0);
	EXPECT_EQ(lit_letterbox_columns(s, p, optics{}), 0);
}

TEST(GeometricCamera, RenderReportsTheSameLitColumnsAsTheTruthFunction)
{
	geometric_camera cam;
	frame f;
	for (double d : {0.7, 1.0, 1.3, 1.45}) {
		const scene s = box_ahead(d, 0.3);
		cam.render(s, {}, 0.0, 246, 253, f);
		EXPECT_EQ(cam.last_lit_columns(), lit_letterbox_columns(s, {}, optics{})) << d;
	}
	cam.render(box_ahead(1.0), {}, 0.0, 0, 10, f);
	EXPECT_EQ(cam.last_lit_columns(), -1);
}

// The camera's render (per-column tables of the azimuth and the code, columns whose ray enters
// no solid skipped) against the per-pixel path cast_pixel(), which computes every pixel's ray
// from scratch: random boxes and cylinders around random poses, every row of the frame.
TEST(GeometricCamera, RenderEqualsThePerPixelPath)
{
	std::uint64_t seed = 12345;
	auto uniform = [&seed](double lo, double hi) {
		seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
		return lo + (hi - lo) * static_cast<double>(seed >> 11) * 0x1.0p-53;
	};
	const optics o;
	geometric_camera cam(o);
	int lit_pixels = 0;
	for (int trial = 0; trial < 12; ++trial) {
		scene s;
		const int n = 1 + trial % 4;
		for (int k = 0; k < n; ++k) {
			const double x = uniform(0.6, 2.5);
			const double y = uniform(-0.8, 0.8);
			const double h = uniform(0.05, 0.8);
			if (k % 2 == 0) {
				s.solids.push_back(
				    box_ahead(x, uniform(0.05, 0.6), h, y).solids[0]);
			} else {
				solid c; // a cylinder as a 24-gon
				const double r = uniform(0.05, 0.3);
				for (int i = 0; i < 24; ++i) {
					const double a = 2.0 * oa::sil::units::pi * i / 24;
					c.footprint_m.push_back(
					    {x + r * std::cos(a), y + r * std::sin(a)});
				}
				c.height_m = h;
				s.solids.push_back(c);
			}
		}
		pose2d p;
		p.x_m = uniform(-0.2, 0.4);
		p.y_m = uniform(-0.3, 0.3);
		p.heading_rad = uniform(-0.4, 0.4);
		frame f;
		cam.render(s, p, 0.0, 0, 255, f);
		for (int r = 0; r < 256; r += trial % 3 + 1) {
			for (int c = 0; c < 256; ++c) {
				const pixel_hit h = cast_pixel(s, p, o, r, c);
				const bool lit = h.lit && (h.kind == pixel_hit::face ||
							   h.kind == pixel_hit::top);
				lit_pixels += lit ? 1 : 0;
				ASSERT_EQ(f.row(r)[c], lit ? cam.code_level(h.code_phase_px) : 30)
				    << "trial " << trial << " row " << r << " column " << c;
			}
		}
		cam.render(s, p, 0.0, 246, 253, f);
		EXPECT_EQ(cam.last_lit_columns(), lit_letterbox_columns(s, p, o)) << trial;
	}
	EXPECT_GT(lit_pixels, 1000); // the scenes put lit obstacles in view
}
