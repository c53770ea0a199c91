// Generated scenario families (sil/scenario/generate.hpp): deterministic, every file valid,
// and the expectation rule on geometry built by hand (gaps worked out on paper below).
#include "scenario/generate.hpp"

#include <gtest/gtest.h>

using namespace oa::sil;

namespace
{

obstacle box_at(double x, double y, double length, double width)
{
	obstacle o;
	o.x_m = x;
	o.y_m = y;
	o.length_m = length;
	o.width_m = width;
	o.height_m = 0.5;
	return o;
}

scenario aisle(double left, double right)
{
	scenario sc;
	sc.name = "t";
	sc.source = "t";
	sc.aisle_left_m = left;
	sc.aisle_right_m = right;
	return sc;
}

} // namespace

TEST(Generate, RuleOnConstructedGeometry)
{
	using k = geometry_verdict::kind;
	// nothing ahead
	EXPECT_EQ(judge_geometry(aisle(1.5, -1.5), 0.5, 0.05).verdict, k::clear);
	// a 0.4 m box on the wire in +/-1.5: 1.3 m free on each side >= 0.6
	scenario a = aisle(1.5, -1.5);
	a.obstacles.push_back(box_at(2.5, 0.0, 0.3, 0.4));
	auto g = judge_geometry(a, 0.5, 0.05);
	EXPECT_EQ(g.verdict, k::pass);
	EXPECT_NEAR(g.narrowest_widest_gap_m, 1.3, 1e-9);
	// behind the vehicle: does not count
	scenario behind = aisle(1.5, -1.5);
	behind.obstacles.push_back(box_at(-2.0, 0.0, 0.3, 2.9));
	EXPECT_EQ(judge_geometry(behind, 0.5, 0.05).verdict, k::clear);
	// narrow_gap.json: boxes 0.5 wide at +/-0.45 in +/-0.8: gaps 0.1, 0.4, 0.1 -> blocked
	scenario n = aisle(0.8, -0.8);
	n.obstacles.push_back(box_at(2.5, 0.45, 0.3, 0.5));
	n.obstacles.push_back(box_at(2.5, -0.45, 0.3, 0.5));
	g = judge_geometry(n, 0.5, 0.05);
	EXPECT_EQ(g.verdict, k::blocked);
	EXPECT_NEAR(g.narrowest_widest_gap_m, 0.4, 1e-9);
	// the same with the gap widened to 0.55: between width and width + 2 margin
	n.obstacles[0].y_m = 0.525;
	n.obstacles[1].y_m = -0.525;
	n.aisle_left_m = 0.825;
	n.aisle_right_m = -0.825;
	g = judge_geometry(n, 0.5, 0.05);
	EXPECT_EQ(g.verdict, k::ambiguous);
	EXPECT_NEAR(g.narrowest_widest_gap_m, 0.55, 1e-9);
	// a wall across the aisle: blocked
	scenario w = aisle(1.5, -1.5);
	wall across;
	across.from_m = {2.5, -1.6};
	across.to_m = {2.5, 1.6};
	w.walls.push_back(across);
	EXPECT_EQ(judge_geometry(w, 0.5, 0.05).verdict, k::blocked);
	// two boxes 2 m apart: two clusters, each passable on its own side
	scenario s = aisle(1.0, -1.0);
	s.obstacles.push_back(box_at(2.5, 0.5, 0.3, 1.0));  // leaves 1.0 on the right
	s.obstacles.push_back(box_at(4.5, -0.5, 0.3, 1.0)); // leaves 1.0 on the left
	g = judge_geometry(s, 0.5, 0.05);
	EXPECT_EQ(g.verdict, k::pass);
	EXPECT_EQ(g.clusters, 2);
	// the same two 0.5 m apart along x: one cluster, no way through
	s.obstacles[1].x_m = 3.3;
	g = judge_geometry(s, 0.5, 0.05);
	EXPECT_EQ(g.clusters, 1);
	EXPECT_EQ(g.verdict, k::blocked);
	// a moving obstacle counts where its motion ends: from the wire to the aisle's side
	scenario m = aisle(1.5, -1.5);
	m.obstacles.push_back(box_at(2.5, 0.0, 0.3, 2.8));
	EXPECT_EQ(judge_geometry(m, 0.5, 0.05).verdict, k::blocked);
	m.obstacles[0].width_m = 0.4;
	m.obstacles[0].motion = {{5.0, 2.5, 0.0}, {10.0, 2.5, 1.2}};
	g = judge_geometry(m, 0.5, 0.05);
	EXPECT_EQ(g.verdict, k::pass);
	EXPECT_NEAR(g.narrowest_widest_gap_m, 2.5, 1e-9);
}

TEST(Generate, DeterministicValidAndFollowingTheRule)
{
	for (const auto &fam : generator_families()) {
		generate_options o;
		o.family = fam;
		o.n = 6;
		o.seed = 11;
		const auto a = generate_family(o);
		const auto b = generate_family(o);
		o.seed = 12;
		const auto c = generate_family(o);
		ASSERT_EQ(a.size(), 6U);
		for (size_t i = 0; i < a.size(); ++i) {
			EXPECT_EQ(a[i].second.dump(), b[i].second.dump()) << fam;
			EXPECT_NE(a[i].second.dump(), c[i].second.dump()) << fam;
			const scenario sc =
			    parse_scenario(a[i].second, a[i].first); // throws if invalid
			EXPECT_EQ(sc.world_noise, "realistic");
			const auto g = judge_geometry(sc, 0.5, generator_margin_m);
			if (fam == "moving_away") {
				EXPECT_FALSE(sc.expect.outcome.has_value());
				EXPECT_EQ(sc.expect.collision, false);
			} else if (fam == "narrow_gap" || fam == "blocked") {
				EXPECT_EQ(g.verdict, geometry_verdict::kind::blocked) << a[i].first;
				EXPECT_EQ(sc.expect.outcome, "halted_cannot_pass");
			} else {
				EXPECT_EQ(g.verdict, geometry_verdict::kind::pass) << a[i].first;
				EXPECT_EQ(sc.expect.outcome, "rejoined");
			}
		}
	}
	// a file does not depend on how many are asked for
	generate_options few, many;
	few.family = many.family = "thin";
	few.n = 2;
	many.n = 5;
	EXPECT_EQ(generate_family(few)[1].second.dump(), generate_family(many)[1].second.dump());
}

// The thesis' thinnest detectable object is about 50 mm across (5.2): `thin` draws down to it,
// not below (before, poles of 20 .. 50 mm were drawn, and 7 of the 9 under 45 mm in a 30-run
// campaign were never seen and hit).
TEST(Generate, ThinObjectsAreAtLeastTheDesignMinimumAcross)
{
	generate_options o;
	o.family = "thin";
	o.n = 300;
	int poles = 0;
	for (const auto &f : generate_family(o)) {
		for (const auto &ob : f.second["obstacles"]) {
			if (ob["shape"] == "cylinder") {
				++poles;
				EXPECT_GE(2.0 * ob["radius_m"].get<double>(), 0.05) << f.first;
			} else {
				EXPECT_GE(ob["width_m"].get<double>(), 0.05) << f.first;
			}
		}
	}
	EXPECT_GT(poles, 50);
}

TEST(Generate, BadInputNamesIt)
{
	generate_options o;
	o.family = "flying_saucer";
	EXPECT_THROW(generate_family(o), usage_error);
	o.family = "thin";
	o.n = 0;
	EXPECT_THROW(generate_family(o), usage_error);
	o.n = 1;
	o.camera = "fisheye";
	EXPECT_THROW(generate_family(o), usage_error);
}
