// The firmware as the simulation loop sees it: the real oa_app on the sil board, stepped at a
// fixed tick, and the few read-outs the metrics need. firmware.cpp binds it to fw/app.
#pragma once

#include "scenario/scenario.hpp"
#include "sim/observer.hpp"

extern "C" {
#include "oa_board_sil.h"
struct oa_app;
}

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace oa::sil
{

// What the firmware reports about itself (its telemetry accessors), sampled after each step.
struct fw_status {
	bool present = false;		 // false: no firmware linked (the host drives alone)
	int turns = 0;			 // TURN moves completed
	int advances = 0;		 // ADVANCE moves completed
	int scans = 0;			 // frames the vision processed
	bool halted_cannot_pass = false; // FAILED: cannot pass / aisle limit, keeps the drives
	bool halted_fault = false;	 // a safe stop on a fault, keeps the drives
	std::string phase = "idle";	 // the avoidance phase name
	std::string fail_reason;	 // why it halted, for the event detail
	int turnslog_steps = 0;
	int deviation_u = 0;
	bool poll_active = false;   // confirming (majority poll), vehicle stopped
	bool recovering = false;    // RECOVER
	bool avoiding = false;	    // TURNAGV / ADVANCEAGV
	std::string latch_cause;    // FAULT / HALTED: oa_app_cause_name() of why; empty otherwise
	bool stop_verified = false; // latched and both drives read back stopped
	bool scanning = false;	    // waits for a frame (SCAN, POLL, SETTLE, MOVE_POLL, LEARN)
	bool next_scan_decides = false; // the next scan completes a poll after a move (of
					// OA_POLL_SCANS, no early exit): the firmware decides on it
	// The next scan is one of a poll after a move that the listing's triplescan would not
	// make: an earlier scan of the poll was clear (it stops at the first clear scan).
	bool next_scan_past_listing = false;
};

class firmware
{
      public:
	virtual ~firmware() = default;
	virtual void step(std::uint32_t now_us) = 0;
	virtual fw_status status() const = 0;
	// The last scan, if one completed in the last step (for the observer).
	virtual bool take_scan(scan_sample &out) = 0;
	virtual bool take_avoid(avoid_sample &out) = 0;
	// The firmware's state, for its read-only accessors (oa/app.h: oa_app_get_state(), ...).
	virtual const oa_app &app() const = 0;
	// Injected power faults (sil/sim/faults.hpp): the unit starts again on the same board
	// (oa_app_init over whatever its RAM holds, the flash page and the bumper as at the first
	// start); clobber_ram overwrites the firmware's RAM (its struct oa_app) with seeded bytes
	// first, as a brown-out leaves it.
	virtual void restart() = 0;
	virtual void clobber_ram(std::uint64_t seed) = 0;
};

// A firmware configuration: oa_app_cfg_set() names and values, applied in order to
// oa_app_cfg_default(); `source` names the file in error messages.
struct firmware_config {
	std::string source;
	std::vector<std::pair<std::string, double>> fields;
};

// The harness's firmware configuration for a scenario as oa_app_cfg_set() names and values,
// to apply in order to oa_app_cfg_default(): boot_dialogue 0, turn_right_extra_counts 0 (the
// simulated vehicle is symmetric), aisle_limit_u from "aisle", identical_frames 2 for a
// camera with sensor noise (camera_sensor_noise_grey() >= min_sensor_noise_grey), then
// overrides.fw in file order. make_firmware() configures exactly this; a replay of a run's inputs
// (the target's golden vectors) must configure the same.
std::vector<std::pair<std::string, double>> firmware_overrides(const scenario &sc);
// The temporal sensor noise of the scenario's camera, grey levels rms per pixel: the rendered
// camera's own (overrides.render.noise_grey, default 1.5) and the noise model's
// camera_noise_grey, in quadrature; 0 for the geometric camera without the noise model.
double camera_sensor_noise_grey(const scenario &sc);
// At least this much sensor noise (grey levels rms) and no two frames of the camera are alike
// in the firmware's letterbox means (8 rows: 0.18 grey rms at the least, on 256 columns):
// firmware_overrides() then turns on the firmware's identical-frame rule.
constexpr double min_sensor_noise_grey = 0.5;
// firmware_overrides(sc), named after sc.source.
firmware_config firmware_config_of(const scenario &sc);

// One side's aisle limit in u for an aisle edge edge_m metres from the wire (> 0): the
// vehicle's centre may come within half its width (0.25 m) of it; clamped to 1..32000.
long aisle_side_limit_u(double edge_m);

// The thesis' one symmetric aisle limit, u: the nearer side's aisle_side_limit_u().
long aisle_limit_u(const scenario &sc);

// The firmware on the board, configured by `cfg`. Throws scenario_error naming
// "<source>: overrides.fw.<name>" for a name or value the firmware's configuration table
// rejects, or when it rejects the combination.
std::unique_ptr<firmware> make_firmware(oa_board_sil *board, const firmware_config &cfg);
// The firmware on the board, configured from the scenario (firmware_config_of(sc)).
std::unique_ptr<firmware> make_firmware(oa_board_sil *board, const scenario &sc);

} // namespace oa::sil
