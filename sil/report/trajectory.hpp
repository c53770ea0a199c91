// trajectory.png: the run seen from above. Aisle band, guide path (y = 0), metre grid, floor
// markings, obstacles (filled at their start place; moving ones also outlined at the end with
// their path), walls, the vehicle's trail coloured by who drives it, the vehicle's outline at
// start and end, markers (first seen, drives taken, given back, host re-acquired, collision,
// halted) with a legend, and a title with the scenario's name and outcome.
//
// The same drawing serves the live view of oa-sil run --view / --video / --gif (sil/view):
// draw_top_view() with a fixed window and the time of the frame.
#pragma once

#include "scenario/scenario.hpp"
#include "sim/run_result.hpp"

#include <opencv2/core.hpp>

#include <optional>
#include <string>
#include <vector>

namespace oa::sil
{

// A fixed part of the world (metres) drawn into a picture of a fixed size (pixels).
struct top_view_window {
	double x0 = 0.0, x1 = 4.0, y0 = -1.0, y1 = 1.0;
	int width = 1000, height = 400;
};

struct top_view_options {
	// Live: obstacles where they stand at now_s (moving ones outlined where they started),
	// the vehicle at the trail's last sample. Unset: trajectory.png (obstacles filled where
	// they started, moving ones outlined where they were at the end of the run).
	std::optional<double> now_s;
	// The window and picture size; unset: fitted to the run and its scenario.
	std::optional<top_view_window> window;
	// Replace the title (scenario name and outcome) and the line of metrics under it.
	std::optional<std::string> title, subtitle;
	// Obstacle footprints the firmware remembers (world frame, metres), drawn as hatched
	// outlines: the hook for the firmware's obstacle memory (issue 13); empty draws nothing.
	std::vector<std::vector<point2>> remembered;
};

// The top view of a run (a finished one, or one in progress for the live view).
cv::Mat draw_top_view(const scenario &sc, const run_result &r, const top_view_options &opt = {});

// The window of the live view at a trail's current end: the scenario's y extent (aisle,
// walls, obstacles) and a stretch of x as long as the picture's aspect allows, starting
// behind the start pose and moving on by half its length whenever the vehicle comes within
// 1 m of its far end (so that the picture does not jump every frame).
top_view_window live_top_view_window(const scenario &sc, const std::vector<trail_sample> &trail,
				     int width, int height);

// Draws and writes the PNG. Throws usage_error when the file cannot be written.
void write_trajectory_png(const scenario &sc, const run_result &r, const std::string &path);

} // namespace oa::sil
