// Benchmark (not a test): the listing's tuning (K = 05h, A = E5h, B = 40h, T = 20h at 2 MHz)
// on the emulated motor board with its default drive model. Prints, per case, overshoot,
// settling time and move duration in simulated time. Usage: hw_step_response [--csv FILE]
// (the CSV holds the step-response trace: t_ms, command, actual, motor command).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "hw/motor_board.hpp"
#include "hw/pia_adapter.hpp"

extern "C" {
#include "oa/hctl1100.h"
}

namespace hw = oa::sil::hw;

namespace
{

constexpr std::uint64_t clk_hz = 2'000'000;
const oa_hctl_cfg cfg = OA_HCTL_CFG_LISTING;

struct rig {
	hw::motor_board board;
	oa_hctl drv{};
	rig()
	{
		oa_pia pia = hw::make_pia(board);
		if (oa_hctl_init(&drv, &pia, &cfg) != 0 || oa_hctl_take_drives(&drv) != 0 ||
		    oa_hctl_configure_both(&drv) != 0) {
			std::fprintf(stderr, "driver init failed\n");
			std::exit(1);
		}
	}
};

struct result {
	double overshoot_counts = 0;
	double settle_ms = -1;	 // last entry into +/- band
	double finished_ms = -1; // oa_hctl_move_finished true
	std::int32_t final_error = 0;
	std::int32_t peak_mc = 0;
};

// Position-control step of @p step counts on motor A. Settling band: +/- 5 % of the step
// (at least 2 counts).
result position_step(std::int32_t step, FILE *csv)
{
	rig r;
	oa_hctl_start_position_control(&r.drv, OA_HCTL_MOTOR_A);
	oa_hctl_write_command_position(&r.drv, OA_HCTL_MOTOR_A, step);
	result res;
	const double band = std::max(2.0, 0.05 * step);
	const std::uint64_t sample = r.board.chip(0).sample_period_clocks();
	for (std::uint64_t n = 0; n < 20000; ++n) { // 5.3 s
		r.board.advance_clock(sample);
		const std::int32_t act = r.board.chip(0).actual_position();
		const double t_ms = 1000.0 * static_cast<double>(r.board.clock()) / clk_hz;
		res.overshoot_counts = std::max(res.overshoot_counts, double(act - step));
		res.peak_mc = std::max(res.peak_mc, std::abs(r.board.chip(0).motor_command()));
		if (std::abs(act - step) > band) {
			res.settle_ms = -1;
		} else if (res.settle_ms < 0) {
			res.settle_ms = t_ms;
		}
		if (csv && n % 4 == 0) {
			std::fprintf(csv, "%.3f,%d,%d,%d\n", t_ms, step, act,
				     r.board.chip(0).motor_command());
		}
		res.final_error = step - act;
	}
	return res;
}

// A trapezoidal move with the driver; polls oa_hctl_move_finished() every millisecond.
result move(std::int32_t right, std::int32_t left)
{
	rig r;
	oa_hctl_move_trapezoid(&r.drv, right, left);
	result res;
	const std::uint64_t ms = clk_hz / 1000;
	for (int t = 1; t <= 10000; ++t) {
		r.board.advance_clock(ms);
		const std::int32_t a = r.board.chip(0).actual_position();
		const std::int32_t b = r.board.chip(1).actual_position();
		res.overshoot_counts =
		    std::max({res.overshoot_counts, double(right > 0 ? a - right : right - a),
			      double(left > 0 ? b - left : left - b)});
		res.peak_mc = std::max(
		    {res.peak_mc,
		     static_cast<std::int32_t>(std::abs(r.board.chip(0).motor_command())),
		     static_cast<std::int32_t>(std::abs(r.board.chip(1).motor_command()))});
		bool done = false;
		if (res.finished_ms < 0 && oa_hctl_move_finished(&r.drv, &done) == 0 && done) {
			res.finished_ms = t;
		}
		if (res.finished_ms >= 0 && t >= res.finished_ms + 1000) {
			break;
		}
	}
	res.final_error = std::max(std::abs(right - r.board.chip(0).actual_position()),
				   std::abs(left - r.board.chip(1).actual_position()));
	return res;
}

} // namespace

int main(int argc, char **argv)
{
	FILE *csv = nullptr;
	if (argc == 3 && std::strcmp(argv[1], "--csv") == 0) {
		csv = std::fopen(argv[2], "w");
		if (!csv) {
			std::fprintf(stderr, "hw_step_response: cannot write %s\n", argv[2]);
			return 2;
		}
		std::fprintf(csv, "t_ms,command,actual,mc\n");
	} else if (argc != 1) {
		std::fprintf(stderr, "usage: hw_step_response [--csv FILE]\n");
		return 2;
	}
	const hw::dc_motor_params m;
	std::printf(
	    "drive model: %.0f V, R %.2f ohm, Kt %.3f N m/A, J %.2e kg m^2, Coulomb %.3f N m, "
	    "viscous %.1e N m s/rad, gear %.0f:1, %d lines\n",
	    m.supply_v, m.resistance_ohm, m.torque_constant_nm_per_a, m.inertia_kg_m2,
	    m.coulomb_friction_nm, m.viscous_friction_nm_s_per_rad, m.gear_ratio, m.encoder_lines);
	std::printf(
	    "tuning: K=%02Xh A=%02Xh B=%02Xh T=%02Xh (sample %.0f us), accel %04Xh, vmax %02Xh\n",
	    cfg.gain_k, cfg.zero_a, cfg.pole_b, cfg.sample_timer,
	    16.0 * (cfg.sample_timer + 1) * 1e6 / clk_hz, cfg.accel_q8_8, cfg.max_vel_counts);
	for (std::int32_t step : {0x40, 0x100, 0x290}) {
		const result r = position_step(step, step == 0x100 ? csv : nullptr);
		std::printf(
		    "position step %5d counts: overshoot %5.0f counts (%5.1f %%), settling (5 %%) "
		    "%7.1f ms, final error %d counts, peak |MC| %d\n",
		    step, r.overshoot_counts, 100.0 * r.overshoot_counts / step, r.settle_ms,
		    r.final_error, r.peak_mc);
	}
	struct {
		const char *name;
		std::int32_t right, left;
	} moves[] = {{"ADVANCE (+800h both)", 0x800, 0x800}, {"TURN (+290h/-290h)", 0x290, -0x290}};
	for (const auto &mv : moves) {
		const result r = move(mv.right, mv.left);
		std::printf(
		    "%-22s: finished (F0 clear, |error| < 40h) after %6.0f ms, overshoot %3.0f "
		    "counts, error 1 s later %d counts, peak |MC| %d\n",
		    mv.name, r.finished_ms, r.overshoot_counts, r.final_error, r.peak_mc);
	}
	// Emulation speed (the wall clock is read only to report it): both chips and both drives.
	{
		rig r;
		oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_A, 3 * 16);
		oa_hctl_start_prop_velocity(&r.drv, OA_HCTL_MOTOR_B, -3 * 16);
		const auto t0 = std::chrono::steady_clock::now();
		r.board.advance_clock(10 * clk_hz);
		const double wall_s =
		    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
		std::printf(
		    "emulation speed: 10 s of motor board (2 chips + 2 drives, %u clocks per "
		    "drive step) in %.3f s wall = %.1f x real time\n",
		    hw::motor_board_params{}.chunk_clocks, wall_s, 10.0 / wall_s);
	}
	if (csv) {
		std::fclose(csv);
	}
	return 0;
}
