// The Box2D world and vehicle: straight running, the TURN constant, slip and mismatch,
// moving obstacles, contacts. Golden values are hand computed from DESIGN.md section 4.
#include "common/units.hpp"
#include "world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

using namespace oa::sil;

namespace
{

using oa::sil::units::pi;

double counts(const world &w, int i)
{
	return w.wheel_angle_rad(i) / (2.0 * pi) * w.params().counts_per_wheel_rev();
}

// A stiff PD position loop per wheel on its encoder counts, standing in for the HCTL-1100.
void drive_to(world &w, double left_counts, double right_counts, double seconds)
{
	const int steps = static_cast<int>(seconds * 1000.0);
	for (int k = 0; k < steps; ++k) {
		const double tgt[2] = {left_counts, right_counts};
		for (int i = 0; i < 2; ++i) {
			const double e = tgt[i] - counts(w, i);
			const double v = w.wheel_omega_rad_s(i);
			double tq = 0.05 * e - 40.0 * v;
			tq = std::max(-20.0, std::min(20.0, tq));
			w.set_wheel_torque(i, tq);
		}
		w.step();
	}
}

scenario empty_scenario()
{
	scenario sc;
	sc.name = "t";
	return sc;
}

} // namespace

TEST(World, DrivesStraightAtEqualWheelTorques)
{
	const scenario sc = empty_scenario();
	world w(vehicle_params{}, sc, 1);
	for (int k = 0; k < 5000; ++k) {
		w.set_wheel_torque(0, 2.0);
		w.set_wheel_torque(1, 2.0);
		w.step();
	}
	const pose2d p = w.pose();
	EXPECT_GT(p.x_m, 0.5);
	EXPECT_NEAR(p.y_m, 0.0, 1e-4);
	EXPECT_NEAR(p.heading_rad, 0.0, 1e-5);
	EXPECT_NEAR(w.wheel_angle_rad(0), w.wheel_angle_rad(1), 1e-6);
	// the wheels roll: travelled distance = angle * radius
	EXPECT_NEAR(w.wheel_angle_rad(0) * 0.5 * w.params().wheel_diameter_m, p.x_m, 2e-3);
	EXPECT_EQ(w.time_ns(), 5'000'000'000);
}

TEST(World, AdvanceConstantMoves50mm)
{
	const scenario sc = empty_scenario();
	world w(vehicle_params{}, sc, 1);
	drive_to(w, 0x800, 0x800, 4.0); // the listing's ADVANCE: 2048 counts
	EXPECT_NEAR(w.pose().x_m, 0.050, 0.0005);
	EXPECT_NEAR(w.pose().heading_rad, 0.0, 1e-4);
}

TEST(World, TurnConstantTurnsFiveDegrees)
{
	const scenario sc = empty_scenario();
	world w(vehicle_params{}, sc, 1);
	// the listing's TURN: +/-0x290 counts; left wheel back, right forward: anticlockwise
	drive_to(w, -0x290, 0x290, 4.0);
	const double deg = w.pose().heading_rad * 180.0 / pi;
	EXPECT_NEAR(deg, 5.0, 0.05);
	EXPECT_NEAR(w.pose().x_m, 0.0, 1e-3);
	EXPECT_NEAR(w.pose().y_m, 0.0, 1e-3);
}

TEST(World, WheelDiameterMismatchCurvesThePathToTheSmallerWheel)
{
	const scenario sc = empty_scenario();
	vehicle_params vp;
	set_vehicle_param(vp, "wheel_diameter_ratio", 1.01); // right wheel 1 % larger
	world w(vp, sc, 1);
	drive_to(w, 10000, 10000, 12.0); // one wheel turn each by the encoders
	// right wheel travels 1 % further: heading = (dR - dL) / track
	const double d_left = 0.5 * vp.wheel_diameter_m * 2.0 * pi;
	const double expect = 0.01 * d_left / vp.track_m;
	EXPECT_NEAR(w.pose().heading_rad, expect, 0.1 * expect);
	EXPECT_GT(w.pose().y_m, 0.0);
}

TEST(World, SlipNoiseIsRepeatablePerSeedAndDiffersBetweenSeeds)
{
	const scenario sc = empty_scenario();
	vehicle_params vp;
	vp.slip_sigma = 0.02;
	auto run = [&](std::uint64_t seed) {
		world w(vp, sc, seed);
		drive_to(w, 20000, 20000, 15.0);
		return w.pose();
	};
	const pose2d a = run(7);
	const pose2d b = run(7);
	const pose2d c = run(8);
	EXPECT_EQ(a.x_m, b.x_m);
	EXPECT_EQ(a.y_m, b.y_m);
	EXPECT_EQ(a.heading_rad, b.heading_rad);
	EXPECT_NE(a.heading_rad, c.heading_rad);
	// the encoders were driven to the same count; the ground distance is not what they say
	EXPECT_GT(std::fabs(a.heading_rad) + std::fabs(c.heading_rad), 1e-4);
}

TEST(World, KinematicObstacleFollowsWaypointsLinearlyInTime)
{
	scenario sc = empty_scenario();
	obstacle o;
	o.shape = shape_kind::box;
	o.x_m = 5.0;
	o.y_m = 1.0;
	o.length_m = 0.2;
	o.width_m = 0.2;
	o.height_m = 0.5;
	o.motion = {{2.0, 5.0, 0.0}, {4.0, 6.0, 0.0}};
	sc.obstacles.push_back(o);
	world w(vehicle_params{}, sc, 1);
	auto at = [&](double t) {
		while (w.time_ns() < static_cast<std::int64_t>(t * 1e9 + 0.5)) {
			w.step();
		}
		return w.obstacle_poses()[0];
	};
	EXPECT_NEAR(at(0.0).y_m, 1.0, 1e-9);
	EXPECT_NEAR(at(1.0).y_m, 0.5, 1e-9); // from the declared place to the first waypoint
	const pose2d p3 = at(3.0);
	EXPECT_NEAR(p3.x_m, 5.5, 1e-9);
	EXPECT_NEAR(p3.y_m, 0.0, 1e-9);
	EXPECT_NEAR(at(10.0).x_m, 6.0, 1e-9);
	// the footprint the camera sees moves with it
	const scene s = w.scene_now();
	EXPECT_NEAR(s.solids[0].footprint_m[0][0], 5.9, 1e-9);
}

TEST(World, TouchingAnObstacleIsRecordedAsAContact)
{
	scenario sc = empty_scenario();
	obstacle o;
	o.shape = shape_kind::cylinder;
	o.x_m = 1.2;
	o.radius_m = 0.1;
	o.height_m = 0.5;
	sc.obstacles.push_back(o);
	world w(vehicle_params{}, sc, 1);
	for (int k = 0; k < 8000 && !w.in_contact(); ++k) {
		w.set_wheel_torque(0, 2.0);
		w.set_wheel_torque(1, 2.0);
		w.step();
	}
	ASSERT_TRUE(w.in_contact());
	EXPECT_EQ(w.contacts()[0].obstacle, 0);
	// front edge 0.5 m ahead of the centre meets the cylinder at x = 1.1 (Box2D skin 1 cm)
	EXPECT_NEAR(w.pose().x_m, 0.6, 0.02);
}

TEST(World, NoContactWhenPassingBesideAWall)
{
	scenario sc = empty_scenario();
	wall wl;
	wl.from_m = {0.0, 0.5};
	wl.to_m = {5.0, 0.5};
	sc.walls.push_back(wl);
	world w(vehicle_params{}, sc, 1);
	for (int k = 0; k < 3000; ++k) {
		w.set_wheel_torque(0, 2.0);
		w.set_wheel_torque(1, 2.0);
		w.step();
	}
	EXPECT_FALSE(w.in_contact());
	EXPECT_GT(w.pose().x_m, 0.1);
}

TEST(World, ConcavePolygonObstacleIsSolid)
{
	scenario sc = empty_scenario();
	obstacle o;
	o.shape = shape_kind::polygon;
	// a C open towards the vehicle, its mouth (|y| < 0.3) wider than the vehicle (0.5): the
	// vehicle drives into it and meets its back at x = 1.4 (its convex hull would stop it
	// at x = 1.0)
	o.points_m = {{1.0, -0.5}, {1.6, -0.5}, {1.6, 0.5},  {1.0, 0.5},
		      {1.0, 0.3},  {1.4, 0.3},	{1.4, -0.3}, {1.0, -0.3}};
	o.height_m = 0.5;
	sc.obstacles.push_back(o);
	world w(vehicle_params{}, sc, 1);
	for (int k = 0; k < 8000 && !w.in_contact(); ++k) {
		w.set_wheel_torque(0, 2.0);
		w.set_wheel_torque(1, 2.0);
		w.step();
	}
	ASSERT_TRUE(w.in_contact());
	EXPECT_NEAR(w.pose().x_m, 0.9, 0.03);
}

TEST(VehicleParams, UnknownOrOutOfRangeOverrideNamesTheKey)
{
	vehicle_params vp;
	try {
		set_vehicle_param(vp, "wheel_diameter_ratio", 1.5);
		FAIL() << "accepted an out-of-range value";
	} catch (const scenario_error &e) {
		EXPECT_NE(std::string(e.what()).find("overrides.vehicle.wheel_diameter_ratio"),
			  std::string::npos);
	}
	try {
		set_vehicle_param(vp, "wheels", 3);
		FAIL() << "accepted an unknown name";
	} catch (const scenario_error &e) {
		EXPECT_NE(std::string(e.what()).find("overrides.vehicle.wheels"),
			  std::string::npos);
	}
	set_vehicle_param(vp, "mass_kg", 100.0);
	EXPECT_EQ(vp.mass_kg, 100.0);
}

TEST(World, SpeedDriveTurnsOnTheSpotByTheWheelArcs)
{
	const scenario sc = empty_scenario();
	world w(vehicle_params{}, sc, 1);
	// 656 counts per wheel at 0.5 rad/s: angle 656 / 10000 * 2 pi = 0.41218 rad each
	const double wheel_rad = 656.0 / 10000.0 * 2.0 * pi;
	const int steps = static_cast<int>(std::lround(wheel_rad / 0.5 * 1000.0));
	for (int k = 0; k < steps; ++k) {
		w.set_wheel_speed(0, -0.5);
		w.set_wheel_speed(1, 0.5);
		w.step();
	}
	const double arc_m = 0.5 * steps * 1e-3 * 0.5 * w.params().wheel_diameter_m;
	EXPECT_NEAR(w.pose().heading_rad, 2.0 * arc_m / 0.367, 1e-5);
	EXPECT_NEAR(w.pose().heading_rad * 180.0 / pi, 5.0, 0.01);
	EXPECT_NEAR(w.pose().x_m, 0.0, 1e-5);
	EXPECT_NEAR(w.wheel_angle_rad(1), steps * 1e-3 * 0.5, 1e-9);
}

TEST(World, SpeedDriveWithALargerRightWheelCurvesLeftAndSlipShortensTheTrip)
{
	const scenario sc = empty_scenario();
	vehicle_params vp;
	vp.wheel_diameter_ratio = 1.01;
	world a(vp, sc, 1);
	vehicle_params slippy;
	slippy.slip_sigma = 0.05;
	world b(slippy, sc, 3);
	world c(vehicle_params{}, sc, 1);
	for (int k = 0; k < 10000; ++k) {
		for (world *w : {&a, &b, &c}) {
			w->set_wheel_speed(0, 2.0);
			w->set_wheel_speed(1, 2.0);
			w->step();
		}
	}
	// 20 rad at r = 38.86 mm: 0.7771 m; right wheel 1 % further
	const double r = 0.5 * vp.wheel_diameter_m;
	EXPECT_NEAR(c.pose().x_m, 20.0 * r, 1e-4);
	EXPECT_NEAR(a.pose().heading_rad, 0.01 * 20.0 * r / vp.track_m, 1e-4);
	EXPECT_GT(a.pose().y_m, 0.0);
	// same encoder angle, different ground distance and heading
	EXPECT_EQ(b.wheel_angle_rad(0), c.wheel_angle_rad(0));
	EXPECT_GT(std::fabs(b.pose().x_m - c.pose().x_m) + std::fabs(b.pose().heading_rad), 1e-4);
}
