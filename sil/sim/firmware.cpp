// The firmware binding: the real oa_app (fw/app) on the sil board.
#include "sim/firmware.hpp"
#include "sim/fw_config.hpp"

#include "oa/app.h"
#include "oa/err.h"
#include "render/render.hpp"
#include "world/noise.hpp"
#include "world/vehicle.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace oa::sil
{

namespace
{

constexpr double metres_per_u = 0.05 / 256.0; // 1 u = ADVANCE / 256

class app_firmware : public firmware
{
      public:
	app_firmware(oa_board_sil *board, const firmware_config &cfg) : cfg_(firmware_app_cfg(cfg))
	{
		board_ = board;
		if (!start()) {
			throw scenario_error(cfg.source + ": the firmware refused to start");
		}
	}

	void restart() override
	{
		last_scans_ = 0;
		have_avoid_ = false;
		if (!start()) {
			throw std::logic_error("firmware: a restart failed after a first start");
		}
	}

	void clobber_ram(std::uint64_t seed) override
	{
		auto *ram = reinterpret_cast<unsigned char *>(&app_);
		for (std::size_t i = 0; i < sizeof app_; ++i) {
			seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
			ram[i] = static_cast<unsigned char>(seed >> 56);
		}
	}

	void step(std::uint32_t now_us) override
	{
		oa_app_step(&app_, now_us);
	}

	fw_status status() const override
	{
		fw_status s;
		s.present = true;
		const struct oa_app_counts *c = oa_app_get_counts(&app_);
		s.turns = static_cast<int>(c->turns);
		s.advances = static_cast<int>(c->advances);
		s.scans = static_cast<int>(c->scans);
		const oa_app_state st = oa_app_get_state(&app_);
		s.halted_cannot_pass = st == OA_APP_STATE_HALTED;
		s.halted_fault = st == OA_APP_STATE_FAULT;
		const oa_avoid *av = oa_app_avoid(&app_);
		s.phase = oa_avoid_phase_name(av->phase);
		s.turnslog_steps = av->nav.heading_steps;
		s.deviation_u = av->nav.deviation_u;
		s.poll_active = st == OA_APP_STATE_POLL;
		s.recovering = av->phase == OA_AVOID_PHASE_RECOVER;
		s.avoiding = st == OA_APP_STATE_MOVING || st == OA_APP_STATE_SETTLE ||
			     st == OA_APP_STATE_MOVE_POLL || st == OA_APP_STATE_APPROACH;
		s.scanning = st == OA_APP_STATE_SCAN || st == OA_APP_STATE_POLL ||
			     st == OA_APP_STATE_SETTLE || st == OA_APP_STATE_MOVE_POLL ||
			     st == OA_APP_STATE_LEARN;
		s.next_scan_decides = st == OA_APP_STATE_MOVE_POLL && !cfg_.poll.early_exit &&
				      oa_app_poll(&app_)->scans + 1u >= OA_POLL_SCANS;
		s.next_scan_past_listing =
		    st == OA_APP_STATE_MOVE_POLL &&
		    oa_app_poll(&app_)->positives < oa_app_poll(&app_)->scans;
		if (s.halted_cannot_pass || s.halted_fault) {
			s.latch_cause = oa_app_cause_name(oa_app_latch_cause(&app_));
			s.stop_verified = oa_app_stop_verified(&app_);
		}
		if (s.halted_cannot_pass && oa_app_latch_cause(&app_) == OA_APP_EVENT_FAILED_WIRE) {
			s.fail_reason = oa_approach_fail_name(oa_app_approach(&app_)->fail);
		} else if (s.halted_cannot_pass) {
			s.fail_reason = oa_avoid_fail_name(av->fail);
		} else if (s.halted_fault) {
			s.fail_reason =
			    std::string(oa_app_event_text(oa_app_last_event(&app_, nullptr))) +
			    " (" + oa_strerror(oa_app_last_fault(&app_)) + ")";
		}
		return s;
	}

	bool take_scan(scan_sample &out) override
	{
		const struct oa_app_counts *c = oa_app_get_counts(&app_);
		if (c->scans == last_scans_) {
			return false;
		}
		last_scans_ = c->scans;
		const oa_vision_result *r = oa_app_last_scan(&app_);
		std::copy(r->average, r->average + frame_width_px, out.average.begin());
		std::copy(r->filtered, r->filtered + frame_width_px, out.filtered.begin());
		std::copy(r->turning, r->turning + frame_width_px, out.turning.begin());
		out.codes.assign(r->code_cols, r->code_cols + r->code_count);
		out.left = r->left;
		out.centre = r->centre;
		out.right = r->right;
		out.detected = r->detected;
		out.poll_positive = oa_app_poll(&app_)->positives;
		out.poll_total = oa_app_poll(&app_)->scans;
		return true;
	}

	bool take_avoid(avoid_sample &out) override
	{
		const oa_avoid *av = oa_app_avoid(&app_);
		const long key = static_cast<long>(av->phase) * 1000003L +
				 static_cast<long>(av->nav.heading_steps) * 40009L +
				 av->nav.deviation_u + (av->canpass ? 7L : 0L) +
				 (av->passedyet ? 13L : 0L);
		if (have_avoid_ && key == last_avoid_key_) {
			return false;
		}
		have_avoid_ = true;
		last_avoid_key_ = key;
		out.phase = oa_avoid_phase_name(av->phase);
		out.turnslog_steps = av->nav.heading_steps;
		out.deverror_u = av->nav.deviation_u;
		out.destheta_steps = av->destheta_deg / 5;
		out.errtheta_steps = av->errtheta_deg / 5;
		out.canpass = av->canpass;
		out.passedyet = av->passedyet;
		out.side = av->side == OA_SIDE_LEFT ? 1 : -1;
		return true;
	}

	const oa_app &app() const override
	{
		return app_;
	}

      private:
	// oa_app_init() on the board, then its flash page (erased at the start of a run: a
	// first start; kept over a restart), its drive-power relay and its bumper.
	bool start()
	{
		const oa_app_board hw = {oa_board_sil_pia(board_), oa_board_sil_framestore(board_),
					 oa_board_sil_serial(board_)};
		if (oa_app_init(&app_, &cfg_, &hw) != 0) {
			return false;
		}
		// The host's guidance sensor (the harness sets its reading every host cycle).
		const oa_guidance g = oa_board_sil_guidance(board_);
		(void)oa_app_use_guidance(&app_, &g);
		const oa_nvpage nv = oa_board_sil_nvpage(board_);
		(void)oa_app_use_nvpage(&app_, &nv);
		const oa_output relay = oa_board_sil_drive_relay(board_);
		(void)oa_app_use_drive_relay(&app_, &relay);
		const oa_input bumper = oa_board_sil_bumper(board_);
		return oa_app_use_bumper(&app_, &bumper) == 0;
	}

	oa_board_sil *board_ = nullptr;
	oa_app_cfg cfg_{};
	oa_app app_{};
	uint32_t last_scans_ = 0;
	long last_avoid_key_ = 0;
	bool have_avoid_ = false;
};

} // namespace

long aisle_side_limit_u(double edge_m)
{
	const long limit_u = std::lround(std::max(0.0, edge_m - 0.25) / metres_per_u);
	return std::clamp(limit_u, 1L, 32000L);
}

long aisle_limit_u(const scenario &sc)
{
	return aisle_side_limit_u(std::min(sc.aisle_left_m, -sc.aisle_right_m));
}

std::vector<std::pair<std::string, double>> firmware_overrides(const scenario &sc)
{
	std::vector<std::pair<std::string, double>> out;
	// No operator sits at the terminal of a simulated run: start scanning at once
	// (overrides.fw.boot_dialogue = 1 brings the learning-sequence offer back).
	out.emplace_back("boot_dialogue", 0.0);
	// The listing adds 28h counts to right turns to correct the 1992 vehicle's own
	// asymmetry; the simulated vehicle is symmetric, so its board configuration has none
	// (overrides.fw.turn_right_extra_counts = 40 brings the listing's back).
	out.emplace_back("turn_right_extra_counts", 0.0);
	// The aisle: the vehicle's centre may stray as far as the nearer edge of the band less
	// half the vehicle's width (the thesis' one limit), and, for the SAFE policy, as far as
	// each side's own edge (aisle_limit_left_u / _right_u, given only when the aisle is
	// asymmetric: a symmetric aisle is the one limit, and the recorded replay vectors keep
	// their configuration).
	out.emplace_back("aisle_limit_u", static_cast<double>(aisle_limit_u(sc)));
	const long left_u = aisle_side_limit_u(sc.aisle_left_m);
	const long right_u = aisle_side_limit_u(-sc.aisle_right_m);
	if (left_u != right_u) {
		out.emplace_back("aisle_limit_left_u", static_cast<double>(left_u));
		out.emplace_back("aisle_limit_right_u", static_cast<double>(right_u));
	}
	// The odometry's wheel geometry from the scenario's nominal vehicle (what the unit's
	// installer would measure; the noise model's diameter mismatch is not in it), given only
	// when it differs from the firmware's defaults by more than 0.01 % (the default vehicle's
	// 40960.7 counts/m is the firmware's 40960), so that recorded vectors keep their
	// configuration. A bad vehicle override is the same scenario_error here as in the world.
	const vehicle_params vp = scenario_vehicle(sc);
	const double counts_per_m = vp.counts_per_wheel_rev() / (M_PI * vp.wheel_diameter_m);
	const double track_um = vp.track_m * 1e6;
	if (std::fabs(counts_per_m / 40960.0 - 1.0) > 1e-4) {
		out.emplace_back("odo_counts_per_m",
				 static_cast<double>(std::lround(counts_per_m)));
	}
	if (std::fabs(track_um / 367000.0 - 1.0) > 1e-4) {
		out.emplace_back("odo_track_um", static_cast<double>(std::lround(track_um)));
	}
	// A camera with temporal sensor noise never delivers one frame twice, so two repeats of
	// a frame are a frozen camera whatever the scene shows (identical_frames; off in the
	// firmware's defaults, which cannot know the camera). The geometric camera without the
	// noise model is noiseless (a still scene or a bare floor gives one frame again and
	// again): the rule stays off there, and the recorded vectors keep their configuration.
	if (camera_sensor_noise_grey(sc) >= min_sensor_noise_grey) {
		out.emplace_back("identical_frames", 2.0);
	}
	out.insert(out.end(), sc.overrides_fw.begin(), sc.overrides_fw.end());
	return out;
}

double camera_sensor_noise_grey(const scenario &sc)
{
	double world = make_noise_params(sc.world_noise, sc.world_noise_overrides, sc.source)
			   .camera_noise_grey;
	double own = 0.0;
	if (sc.camera == "rendered") {
		own = render_params{}.noise_grey;
		for (const auto &[name, v] : sc.overrides_render) {
			if (name == "noise_grey") {
				own = v;
			}
		}
	}
	return std::sqrt(world * world + own * own);
}

firmware_config firmware_config_of(const scenario &sc)
{
	return {sc.source, firmware_overrides(sc)};
}

std::unique_ptr<firmware> make_firmware(oa_board_sil *board, const firmware_config &cfg)
{
	return std::make_unique<app_firmware>(board, cfg);
}

std::unique_ptr<firmware> make_firmware(oa_board_sil *board, const scenario &sc)
{
	return make_firmware(board, firmware_config_of(sc));
}

} // namespace oa::sil
