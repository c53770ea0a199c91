// trajectory.png: the run seen from above. Aisle band, guide path (y = 0), metre grid, floor
// markings, obstacles (filled at their start place; moving ones also outlined at the end with
// their path), walls, the vehicle's trail coloured by who drives it, the vehicle's outline at
// start and end, markers (first seen, drives taken, given back, host re-acquired, collision,
// halted) with a legend, and a title with the scenario's name and outcome.
#pragma once

#include "scenario/scenario.hpp"
#include "sim/run_result.hpp"

#include <string>

namespace oa::sil
{

// Draws and writes the PNG. Throws usage_error when the file cannot be written.
void write_trajectory_png(const scenario &sc, const run_result &r, const std::string &path);

} // namespace oa::sil
