// The lock-step simulation loop (sil/sim/sim.hpp). One simulated clock in integer
// microseconds; per 1 ms tick, in this order (one named step each, as in ArduPilot's
// SITL_State):
//   frame      every 25 ms: the camera renders the letterbox rows of the view at that instant
//              and the sil board's digitiser captures it (dropped while the firmware holds
//              the frame store frozen); the ground truth "obstacle in the light" is taken
//              from the same instant;
//   serial     scripted terminal input and the live serial line;
//   firmware   oa_app_step(now_us) through the board (the I/O tap records every crossing);
//   drives     who holds the drives (the HOST/8031 line), to the referee;
//   host       every 20 ms: the line follower on the host side of the bus mux;
//   physics    the motor board (8255, mux, two HCTL-1100s, two DC drives) runs 2000 clocks of
//              its 2 MHz clock (each chip samples on its own 16(T+1)-clock period; the board
//              turns each motor's shaft angle into encoder edges), loaded by the world's drag;
//              then one 1 ms Box2D step with the body following the wheel speeds (worm drives
//              cannot be back-driven); contacts end the run.
// The rig (rig.hpp) holds the firmware and the motor board; the referee (referee.hpp) turns
// the samples into the outcome, events and metrics. No decision reads the wall clock;
// --realtime only sleeps between ticks.
#include "sim/sim.hpp"

#include "camera/geometric.hpp"
#include "common/units.hpp"
#include "host/host.hpp"
#include "render/render.hpp"
#include "render/scenario_scene.hpp"
#include "sim/faults.hpp"
#include "sim/referee.hpp"
#include "sim/overrides.hpp"
#include "sim/rig.hpp"
#include "sim/timing.hpp"
#include "world/noise.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <stdexcept>
#include <thread>

namespace oa::sil
{

namespace
{

constexpr std::int64_t tick_us = 1000;		// firmware and physics
constexpr std::int64_t frame_us = 25000;	// 40 frames/s
constexpr std::int64_t trail_us = 20000;	// trail sample
constexpr std::uint64_t clocks_per_tick = 2000; // 2 MHz
// World wheel 0 is the left wheel; the listing's motor A (chip 0) drives the right wheel.
constexpr unsigned chip_of_wheel[2] = {1, 0};

class board_host_bus : public hctl_bus
{
      public:
	explicit board_host_bus(hw::motor_board &b) : b_(b)
	{
	}
	void write(int chip, std::uint8_t addr, std::uint8_t value) override
	{
		b_.host_write(static_cast<unsigned>(chip), addr, value);
	}
	std::uint8_t read(int chip, std::uint8_t addr) override
	{
		return b_.host_read(static_cast<unsigned>(chip), addr).value_or(0xFF);
	}

      private:
	hw::motor_board &b_;
};

// The I/O tap: forwards every record to the observer.
void tap_to_observer(void *ctx, const oa_board_sil_io *io)
{
	static_cast<observer *>(ctx)->on_fw_io(*io);
}

// The scenario's camera, and the ground truth "letterbox columns an obstacle face lights" in
// that camera's own model (the renderer's pinhole model and shadows, or the geometric
// camera's linear-angle model, which its render has just computed when `rendered`).
struct sim_camera {
	std::unique_ptr<camera> cam;
	std::function<int(const scene &, const pose2d &, bool rendered)> lit_columns;
};

// overrides.optics (in `o`) and overrides.render are checked for every camera, whether it
// uses them or not: a field the file names wrongly is an error on any camera.
sim_camera make_camera(const scenario &sc, const optics &o, std::uint64_t seed)
{
	const render_params rp = scenario_render_params(sc);
	if (sc.camera == "geometric") {
		auto geo = std::make_unique<geometric_camera>(o);
		const geometric_camera *g = geo.get();
		return {std::move(geo), [g, o](const scene &s, const pose2d &p, bool rendered) {
				return rendered ? g->last_lit_columns()
						: lit_letterbox_columns(s, p, o);
			}};
	}
	if (sc.camera == "rendered") {
		return {make_rendered_camera(o, rp, seed),
			[o](const scene &s, const pose2d &p, bool) {
				return rendered_lit_letterbox_columns(s, p, o);
			}};
	}
	throw scenario_error(sc.source + ": camera: unknown camera '" + sc.camera +
			     "' (geometric, rendered)");
}

host_params scenario_host(const scenario &sc, const vehicle_params &vp)
{
	host_params hp;
	hp.speed_m_s = sc.host_speed_m_s;
	hp.track_m = vp.track_m;
	hp.counts_per_m = vp.counts_per_wheel_rev() / (units::pi * vp.wheel_diameter_m);
	return hp;
}

// One run: the rig, the world, the host and the camera on the one clock.
class lock_step
{
      public:
	// `sc`: the scenario as the noise model perturbed it; `nz` that model (the identity
	// unless the scenario opts in, sil/world/noise.hpp).
	lock_step(const scenario &sc, const run_options &opt, std::uint64_t seed, noise_model &nz)
	    : sc_(sc), opt_(opt), nz_(nz), vp_(noisy_vehicle(sc, nz)), optic_(scenario_optics(sc)),
	      cam_(make_camera(sc, optic_, seed)), w_(make_world(vp_, sc, nz.world_seed(seed))),
	      rig_(rig_motor_board_params(vp_), firmware_config_of(sc),
		   opt.obs != nullptr ? tap_to_observer : nullptr, opt.obs),
	      host_bus_(rig_.motors()), hp_(noisy_host(sc, vp_, nz)), host_(hp_),
	      ref_(sc, *w_, 0.5 * vp_.length_m, 0.5 * vp_.width_m, hp_.range_m, opt.obs),
	      inj_(sc.faults, seed, rig_), cpu_(scenario_timing(sc))
	{
		fr_.px.fill(0);
	}

	// Steps the run to its end; wall_start: when the run began (setup included).
	run_result run(std::chrono::steady_clock::time_point wall_start)
	{
		const auto end_us = static_cast<std::int64_t>(std::llround(sc_.duration_s * 1e6));
		while (true) {
			const pose2d pose = w_->pose();
			if (!inj_.empty()) {
				for (const auto &tr : inj_.begin_tick(t_us_)) {
					ref_.on_fault(t_us_, tr.index, tr.started);
				}
			}
			if (t_us_ % frame_us == 0) {
				step_frame(pose);
			}
			release_frame();
			step_serial();
			if (t_us_ % hp_.cycle_us == 0) {
				step_guidance(pose);
			}
			step_firmware();
			const bool host_bus_now = step_drives(pose);
			if (t_us_ % hp_.cycle_us == 0) {
				step_host(pose, host_bus_now);
			}
			step_physics();
			t_us_ += tick_us;

			const pose2d p2 = w_->pose();
			ref_.on_pose(t_us_, p2, t_us_ % trail_us == 0);
			observe(p2);
			if (ref_.decide(t_us_, p2,
					host_.current_state() == host_follower::state::following) ||
			    t_us_ >= end_us) {
				break;
			}
			if (opt_.stop != nullptr && t_us_ % 10000 == 0 &&
			    opt_.stop->load(std::memory_order_relaxed)) {
				ref_.interrupt();
				break;
			}
			if (opt_.realtime > 0.0 && t_us_ % 10000 == 0) {
				pace(wall_start);
			}
		}
		run_result res = ref_.finish(t_us_, w_->pose());
		res.scenario = sc_.name;
		res.seed = opt_.seed.value_or(sc_.seed);
		const double wall =
		    std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start)
			.count();
		res.wall_time_s = wall;
		res.realtime_factor = wall > 0.0 ? res.sim_time_s / wall : 0.0;
		return res;
	}

      private:
	static vehicle_params noisy_vehicle(const scenario &sc, const noise_model &nz)
	{
		vehicle_params vp = scenario_vehicle(sc);
		nz.perturb(vp);
		return vp;
	}

	static host_params noisy_host(const scenario &sc, const vehicle_params &vp,
				      const noise_model &nz)
	{
		host_params hp = scenario_host(sc, vp);
		hp.speed_m_s = nz.host_speed_m_s(hp.speed_m_s);
		return hp;
	}

	static std::unique_ptr<world> make_world(const vehicle_params &vp, const scenario &sc,
						 std::uint64_t seed)
	{
		try {
			return std::make_unique<world>(vp, sc, seed);
		} catch (const std::invalid_argument &e) {
			throw scenario_error(sc.source + ": " + e.what());
		}
	}

	// The camera frame and the ground truth of the same instant. With the 8031 timing model
	// the frame is captured only when the processor takes one, and reaches the firmware
	// (release_frame) when its scan time is up.
	void step_frame(const pose2d &pose)
	{
		const scene s = w_->scene_now();
		if (cpu_.enabled()) {
			const fw_status st = rig_.fw().status();
			const bool capture = cpu_.may_capture(t_us_, st.scanning);
			if (capture) {
				render_frame(s, pose);
				cpu_.captured(t_us_, st.next_scan_decides,
					      st.next_scan_past_listing);
				if (opt_.obs != nullptr) {
					opt_.obs->on_frame(t_us_, fr_);
				}
			}
			const int lit = cam_.lit_columns(s, pose, capture);
			ref_.on_light(t_us_, lit, pose);
			if (capture) {
				ref_.on_capture(t_us_, lit);
			}
			return;
		}
		const bool frozen = rig_.frozen();
		if (!frozen) {
			cam_.cam->render(s, pose, static_cast<double>(t_us_) * 1e-6,
					 optic_.letterbox_row0,
					 optic_.letterbox_row0 + optic_.letterbox_rows - 1, fr_);
			nz_.apply_camera(fr_, optic_.letterbox_row0,
					 optic_.letterbox_row0 + optic_.letterbox_rows - 1);
		}
		ref_.on_light(t_us_, cam_.lit_columns(s, pose, !frozen), pose);
		// what the digitiser gets: the camera's frame, or an injected fault's (or none)
		const frame *fed = frozen ? nullptr : inj_.camera(fr_);
		if (fed != nullptr) {
			offer(*fed);
			if (opt_.obs != nullptr) {
				opt_.obs->on_frame(t_us_, *fed);
			}
		}
	}

	void render_frame(const scene &s, const pose2d &pose)
	{
		cam_.cam->render(s, pose, static_cast<double>(t_us_) * 1e-6, optic_.letterbox_row0,
				 optic_.letterbox_row0 + optic_.letterbox_rows - 1, fr_);
		nz_.apply_camera(fr_, optic_.letterbox_row0,
				 optic_.letterbox_row0 + optic_.letterbox_rows - 1);
	}

	// The digitiser takes `f`. The camera writes only the letterbox rows of fr_ (its other
	// rows stay 0 from the start, as the board's store does): while the store's other rows
	// are those of fr_, only the letterbox rows are copied; a fault's frame is copied whole.
	void offer(const frame &f)
	{
		const int r0 = std::max(0, optic_.letterbox_row0);
		const int r1 = std::min(frame_height_px - 1,
					optic_.letterbox_row0 + optic_.letterbox_rows - 1);
		if (&f == &fr_ && store_outside_letterbox_is_fr_ && r0 <= r1) {
			rig_.offer_frame_rows(fr_, r0, r1 - r0 + 1);
			return;
		}
		if (rig_.offer_frame(f)) {
			store_outside_letterbox_is_fr_ = &f == &fr_;
		}
	}

	// 8031 timing: the held frame reaches the frame store when its scan time is up.
	void release_frame()
	{
		if (cpu_.release_due(t_us_)) {
			cpu_.offered(rig_.fw().status().scans);
			offer(fr_);
		}
	}

	// Scripted terminal input, one byte per tick while the queue takes it; the live line.
	void step_serial()
	{
		if (serial_next_ < opt_.serial.size() &&
		    static_cast<double>(t_us_) * 1e-6 >= opt_.serial[serial_next_].t_s) {
			const std::string &b = opt_.serial[serial_next_].bytes;
			if (serial_pos_ < b.size() &&
			    rig_.serial_feed(static_cast<std::uint8_t>(b[serial_pos_]))) {
				++serial_pos_;
			}
			if (serial_pos_ >= b.size()) {
				++serial_next_;
				serial_pos_ = 0;
			}
		}
		if (!inj_.empty()) {
			fault_bytes_.clear();
			inj_.serial(fault_bytes_);
			for (const std::uint8_t b : fault_bytes_) {
				(void)rig_.serial_feed(b); // a full queue drops it (an overrun)
			}
		}
		if (opt_.serial_live != nullptr) {
			const int c = opt_.serial_live->receive();
			if (c >= 0) {
				rig_.serial_feed(static_cast<std::uint8_t>(c));
			}
		}
	}

	void step_firmware()
	{
		if (!rig_.powered()) {
			return; // an injected power fault: the unit is off
		}
		rig_.step_firmware(static_cast<std::uint32_t>(t_us_));
		firmware &fw = rig_.fw();
		const fw_status now = fw.status();
		if (!inj_.empty()) {
			inj_.on_phase(t_us_, now.phase);
		}
		ref_.on_firmware(now);
		int serial_bytes = 0;
		for (int c; (c = rig_.serial_take()) >= 0; ++serial_bytes) {
			if (opt_.serial_live != nullptr) {
				opt_.serial_live->send(static_cast<std::uint8_t>(c));
			}
		}
		cpu_.after_step(t_us_, now.scans, serial_bytes);
		if (opt_.obs != nullptr) {
			scan_sample ss;
			ss.utime = t_us_;
			if (fw.take_scan(ss)) {
				opt_.obs->on_scan(ss);
			}
			avoid_sample as;
			as.utime = t_us_;
			const fw_status st = fw.status();
			as.turns = static_cast<int>(st.turns);
			as.advances = static_cast<int>(st.advances);
			if (fw.take_avoid(as)) {
				opt_.obs->on_avoid(as);
			}
		}
	}

	// The unit's guidance sensor: the host's pick-up (range, offset, + left of the wire) with
	// its noise, sampled at the host's cycle and held on the board between samples.
	void step_guidance(const pose2d &pose)
	{
		const double pickup_y = pose.y_m + hp_.pickup_x_m * std::sin(pose.heading_rad);
		const std::optional<double> m = host_.measure(nz_.guidance_y_m(pickup_y));
		rig_.set_guidance(m.has_value(),
				  m ? static_cast<int>(std::lround(*m * 1000.0)) : 0);
	}

	// Who holds the drives (the HOST/8031 line) and whether a profiled move started.
	bool step_drives(const pose2d &pose)
	{
		const hw::motor_board &mb = rig_.motors();
		const bool host_bus_now = mb.host_owns_bus();
		ref_.on_drives(t_us_, host_bus_now,
			       {mb.chip(0).profile_pin(), mb.chip(1).profile_pin()}, pose);
		return host_bus_now;
	}

	void step_host(const pose2d &pose, bool host_bus_now)
	{
		const double pickup_y = pose.y_m + hp_.pickup_x_m * std::sin(pose.heading_rad);
		ref_.on_host(t_us_,
			     host_.step(t_us_, host_bus_now, nz_.pickup_y_m(pickup_y), host_bus_),
			     pose, pickup_y);
	}

	// Motors and physics: the worm drives own the wheels' motion (they cannot be
	// back-driven); the body follows the wheels and loads the motors with its drag.
	void step_physics()
	{
		hw::motor_board &mb = rig_.motors();
		for (int wheel = 0; wheel < 2; ++wheel) {
			mb.set_wheel_load_torque(chip_of_wheel[wheel],
						 w_->wheel_load_torque_nm(wheel));
		}
		mb.advance_clock(clocks_per_tick);
		for (int wheel = 0; wheel < 2; ++wheel) {
			w_->set_wheel_speed(wheel,
					    mb.motor(chip_of_wheel[wheel]).wheel_speed_rad_s());
		}
		w_->step();
	}

	// Ground truth and the motor controllers for the observer, at their sample periods.
	void observe(const pose2d &p2)
	{
		if (opt_.obs == nullptr) {
			return;
		}
		if (opt_.truth_period_us > 0 && t_us_ % opt_.truth_period_us == 0) {
			truth_sample ts;
			ts.utime = t_us_;
			ts.pose = p2;
			ts.speed_m_s = w_->forward_speed_m_s();
			ts.yaw_rate_rad_s = w_->yaw_rate_rad_s();
			for (int i = 0; i < 2; ++i) {
				ts.wheel_speed_m_s[static_cast<size_t>(i)] =
				    w_->wheel_ground_speed_m_s(i);
			}
			ts.contact = w_->in_contact();
			ts.obstacle_in_light = ref_.obstacle_in_light();
			ts.obstacle_poses = w_->obstacle_poses();
			opt_.obs->on_truth(ts);
		}
		if (opt_.motor_period_us > 0 && t_us_ % opt_.motor_period_us == 0) {
			const hw::motor_board &mb = rig_.motors();
			for (unsigned i = 0; i < 2; ++i) {
				const hw::hctl1100 &c = mb.chip(i);
				motor_sample ms;
				ms.utime = t_us_;
				ms.axis = static_cast<int>(i);
				ms.mode = static_cast<std::uint8_t>(c.current_mode());
				ms.flags = c.flags();
				ms.command_pos_counts = c.command_position();
				ms.actual_pos_counts = c.actual_position();
				// measured velocity over the sample period, counts per chip
				// sample, 12.4 (a position reset by the driver shows as one spike)
				const double samples =
				    static_cast<double>(opt_.motor_period_us) * 2.0 /
				    static_cast<double>(c.sample_period_clocks());
				ms.velocity_counts_per_sample_q4 = static_cast<std::int32_t>(
				    std::lround(16.0 * (c.actual_position() - last_motor_pos_[i]) /
						samples));
				last_motor_pos_[i] = c.actual_position();
				ms.motor_command = c.motor_command();
				ms.host_master = mb.host_owns_bus();
				opt_.obs->on_motor(ms);
			}
		}
	}

	void pace(std::chrono::steady_clock::time_point wall_start) const
	{
		const auto due =
		    wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
				     std::chrono::duration<double>(static_cast<double>(t_us_) *
								   1e-6 / opt_.realtime));
		std::this_thread::sleep_until(due);
	}

	const scenario &sc_;
	const run_options &opt_;
	noise_model &nz_;
	const vehicle_params vp_;
	const optics optic_;
	sim_camera cam_;
	std::unique_ptr<world> w_;
	rig rig_;
	board_host_bus host_bus_;
	const host_params hp_;
	host_follower host_;
	referee ref_;
	fault_injector inj_;
	std::vector<std::uint8_t> fault_bytes_;
	processor_time cpu_;
	frame fr_;
	// the frame store's rows outside the letterbox are fr_'s (both all 0 at the start)
	bool store_outside_letterbox_is_fr_ = true;
	std::int64_t t_us_ = 0;
	size_t serial_next_ = 0, serial_pos_ = 0;
	std::array<std::int32_t, 2> last_motor_pos_{0, 0};
};

} // namespace

run_result run_scenario(const scenario &sc, const run_options &opt)
{
	const auto wall_start = std::chrono::steady_clock::now();
	// every override group, whatever the camera uses, before anything is built
	check_overrides(sc);
	const std::uint64_t seed = opt.seed.value_or(sc.seed);
	noise_model nz(sc, seed);
	const scenario noisy = nz.perturb(sc);
	return lock_step(noisy, opt, seed, nz).run(wall_start);
}

} // namespace oa::sil
