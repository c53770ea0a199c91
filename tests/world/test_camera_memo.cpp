// The geometric camera's memo (a render of the same pose, rows and solids copies the last
// frame): every render of one long-lived camera must equal the render of a fresh camera,
// which has nothing to copy, through repeats and through every kind of change.
#include "camera/geometric.hpp"

#include <gtest/gtest.h>

using namespace oa::sil;

namespace {

scene box_at(double x, double y, double h)
{
	solid s;
	s.footprint_m = {{x, y - 0.2}, {x + 0.3, y - 0.2}, {x + 0.3, y + 0.2}, {x, y + 0.2}};
	s.height_m = h;
	scene sc;
	sc.solids.push_back(s);
	return sc;
}

struct shot {
	scene s;
	pose2d pose;
	int row0, row1;
};

void expect_as_fresh(geometric_camera &kept, const shot &k, int step)
{
	SCOPED_TRACE(step);
	frame a;
	frame b;
	a.px.fill(static_cast<std::uint8_t>(step)); // rows outside the asked ones stay as they are
	b.px.fill(static_cast<std::uint8_t>(step));
	kept.render(k.s, k.pose, 0.0, k.row0, k.row1, a);
	geometric_camera fresh;
	fresh.render(k.s, k.pose, 0.0, k.row0, k.row1, b);
	EXPECT_EQ(a.px, b.px);
	EXPECT_EQ(kept.last_lit_columns(), fresh.last_lit_columns());
}

} // namespace

TEST(GeometricCameraMemo, EveryRenderEqualsAFreshCameras)
{
	const shot base{box_at(1.5, 0.0, 0.5), {}, 246, 253};
	std::vector<shot> shots;
	shots.push_back(base);
	shots.push_back(base); // a repeat: copied
	shot moved = base;
	moved.pose.x_m = 0.01;
	shots.push_back(moved);
	shots.push_back(moved);
	shot turned = moved;
	turned.pose.heading_rad = 0.05;
	shots.push_back(turned);
	shot sideways = turned;
	sideways.pose.y_m = -0.02;
	shots.push_back(sideways);
	shot lower = sideways;
	lower.s.solids[0].height_m = 0.04; // below the letterbox rays at this range
	shots.push_back(lower);
	shot vertex = sideways;
	vertex.s.solids[0].footprint_m[3][1] = 0.35;
	shots.push_back(vertex);
	shot more = vertex;
	more.s.solids.push_back(box_at(1.2, 0.5, 0.5).solids[0]);
	shots.push_back(more);
	shot rows = more;
	rows.row0 = 200;
	shots.push_back(rows);
	shots.push_back(rows);
	shot none = rows;
	none.s.solids.clear();
	shots.push_back(none);
	shots.push_back(more);
	shots.push_back(base);

	geometric_camera kept;
	for (size_t i = 0; i < shots.size(); ++i) {
		expect_as_fresh(kept, shots[i], static_cast<int>(i));
	}
}

TEST(GeometricCameraMemo, TheChangesChangeTheFrame)
{
	// Each change above must change the letterbox, or the comparison proves nothing.
	auto letterbox = [](const scene &s, const pose2d &p) {
		geometric_camera c;
		frame f;
		c.render(s, p, 0.0, 246, 253, f);
		return f.px;
	};
	const scene s = box_at(1.5, 0.0, 0.5);
	const auto f0 = letterbox(s, {});
	EXPECT_NE(f0, letterbox(s, {0.01, 0.0, 0.05}));
	EXPECT_NE(f0, letterbox(box_at(1.5, 0.0, 0.04), {}));
	scene v = s;
	v.solids[0].footprint_m[3][1] = 0.35;
	EXPECT_NE(f0, letterbox(v, {}));
}
