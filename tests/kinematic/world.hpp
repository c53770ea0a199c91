// A kinematic test world: a port of the thesis' Turbo Pascal model (appendix 6) as a fixture.
//
// A straight road between two edges, polygonal obstacles, the vehicle as a rectangle with the
// rectangle of the light pattern ahead of it. As in the model's detectcollision procedures, the
// pattern's front edge is sampled at 31 points split in thirds (right, centre, left) and its
// two side edges at 31 points each (left edge -> from left, right edge -> from right); a sample
// sees an obstacle when it lies inside an obstacle or beyond a road edge (the model drew both
// in the obstacle colour). TURN and ADVANCE are executed ideally: 5 degrees on the spot about
// the centre, 50 mm straight ahead.
//
// Coordinates: x along the path, y to the left, metres; heading anticlockwise, radians.
#pragma once

#include <functional>
#include <string>
#include <vector>

extern "C" {
#include "oa/avoid.h"
}

namespace oa::kinematic
{

struct point {
	double x, y;
};

using polygon = std::vector<point>;

struct pose {
	double x = 0, y = 0, heading = 0;
};

struct geometry {
	double length_m = 1.0;			 // body, thesis section 7.3
	double width_m = 0.5;			 // body and light pattern width
	double pattern_near_m = 0.5 + 1.0 / 3.0; // pattern from the centre, the model's 50/60
	double pattern_far_m = 0.5 + 2.0 / 3.0;	 // and 70/60 of the body length
	double advance_m = 0.05;		 // one ADVANCE
	double turn_rad = 5.0 * 3.14159265358979323846 / 180.0;
	double road_left_m = 2.0; // road edges (obstacle colour in the model)
	double road_right_m = -2.0;
};

// Corners of the vehicle body and of the light pattern at a pose.
polygon body_at(const geometry &g, const pose &p);
polygon pattern_at(const geometry &g, const pose &p);

bool inside(const polygon &poly, point q);
bool polygons_overlap(const polygon &a, const polygon &b);

// An axis-aligned box centred at (x, y) as a polygon.
polygon box(double x, double y, double length, double width);

struct outcome {
	enum oa_avoid_cmd end = OA_AVOID_CMD_STOP; // DONE or FAILED of the last avoidance
	enum oa_avoid_fail fail = OA_AVOID_FAIL_NONE;
	int avoidances = 0;
	int turns = 0;
	int advances = 0;
	bool collided = false;
	bool timed_out = false;
	struct oa_nav final_nav = {0, 0}; // firmware dead reckoning at the last DONE/FAILED
	pose final_pose;
	// per finished avoidance: true lateral displacement from where it started, metres, and
	// the advances it made (the dead-reckoning error is below 0.5 u per advance)
	std::vector<double> displacement_m;
	std::vector<int> advances_each;
};

class world
{
      public:
	world(geometry g, std::vector<polygon> obstacles);

	// Scan the light pattern at the current pose, as the model's detectcollision does.
	struct oa_avoid_scan scan() const;

	// Run: the host advances along the path; each detection starts the firmware's avoidance
	// machine, which is driven until DONE or FAILED; after DONE the host goes on. Stops at
	// x >= end_x_m, at a FAILED, or after max_moves.
	outcome run(const struct oa_avoid_cfg &cfg, double end_x_m, int max_moves = 20000);

	// Called after every move (obstacles may be moved: the "reappearing obstacle").
	std::function<void(world &, bool turned)> after_move;

	std::vector<polygon> obstacles;
	pose vehicle;
	geometry geo;
	std::vector<pose> trail;
	std::vector<pose> detections; // poses at which an avoidance started
	bool verbose = false;	      // print every step

	// Write the road, obstacles, trail and outlines of the vehicle as an SVG file.
	void write_svg(const std::string &path, const std::string &title) const;

      private:
	bool sees(point q) const;
	void move(enum oa_avoid_cmd cmd);
};

} // namespace oa::kinematic
