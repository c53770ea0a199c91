// The lock-step simulation loop (sil/sim/sim.hpp). One simulated clock in integer
// microseconds; per 1 ms tick, in this order:
//   frame      every 25 ms: the camera renders the letterbox rows of the view at that instant
//              and the sil board's digitiser captures it (dropped while the firmware holds
//              the frame store frozen); the ground truth "obstacle in the light" is taken
//              from the same instant;
//   firmware   oa_app_step(now_us) through the board (the I/O tap records every crossing);
//   host       every 20 ms: the line follower on the host side of the bus mux;
//   motors     the motor board (8255, mux, two HCTL-1100s, two DC drives) runs 2000 clocks of
//              its 2 MHz clock (each chip samples on its own 16(T+1)-clock period; the board
//              turns each motor's shaft angle into encoder edges), loaded by the world's drag;
//   physics    one 1 ms Box2D step with the body following the wheel speeds (worm drives
//              cannot be back-driven); contacts end the run.
// No decision reads the wall clock; --realtime only sleeps between ticks.
#include "sim/sim.hpp"

#include "camera/geometric.hpp"
#include "host/host.hpp"
#include "hw/motor_board.hpp"
#include "render/render.hpp"
#include "render/scenario_scene.hpp"
#include "sim/firmware.hpp"
#include "world/noise.hpp"
#include "world/world.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace oa::sil {

namespace {

constexpr std::int64_t tick_us = 1000;	     // firmware and physics
constexpr std::int64_t frame_us = 25000;     // 40 frames/s
constexpr std::int64_t trail_us = 20000;     // trail sample
constexpr std::uint64_t clocks_per_tick = 2000; // 2 MHz
constexpr std::uint32_t motor_chunk_clocks = 100; // one PWM period of the HCTL-1100
// World wheel 0 is the left wheel; the listing's motor A (chip 0) drives the right wheel.
constexpr unsigned chip_of_wheel[2] = {1, 0};
constexpr std::int64_t settle_after_rejoin_us = 3'000'000;
constexpr std::int64_t halt_confirm_us = 2'000'000;

std::string fmt(double v, int prec = 3)
{
	std::ostringstream s;
	s.setf(std::ios::fixed);
	s.precision(prec);
	s << v;
	return s.str();
}

class board_host_bus : public hctl_bus {
public:
	explicit board_host_bus(hw::motor_board &b) : b_(b) {}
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

void board_bus_write(void *ctx, enum oa_pia_port port, std::uint8_t v)
{
	static_cast<hw::motor_board *>(ctx)->cpu_write(static_cast<unsigned>(port), v);
}

std::uint8_t board_bus_read(void *ctx, enum oa_pia_port port)
{
	return static_cast<hw::motor_board *>(ctx)->cpu_read(static_cast<unsigned>(port));
}

std::unique_ptr<camera> make_camera(const scenario &sc, const optics &o, std::uint64_t seed)
{
	if (sc.camera == "geometric") {
		return std::make_unique<geometric_camera>(o);
	}
	if (sc.camera == "rendered") {
		return make_rendered_camera(o, scenario_render_params(sc), seed);
	}
	throw scenario_error(sc.source + ": camera: unknown camera '" + sc.camera +
			     "' (geometric, rendered)");
}

// Whether any obstacle (not a wall: the scene lists the obstacles first) still lies ahead of
// the vehicle's front, so the run goes on after a rejoin.
bool obstacle_ahead(const scene &s, size_t obstacles, const pose2d &p, double front_m)
{
	const double c = std::cos(p.heading_rad);
	const double sn = std::sin(p.heading_rad);
	for (size_t k = 0; k < obstacles && k < s.solids.size(); ++k) {
		for (const auto &q : s.solids[k].footprint_m) {
			const double ahead = (q[0] - p.x_m) * c + (q[1] - p.y_m) * sn;
			if (ahead > -front_m) {
				return true;
			}
		}
	}
	return false;
}

} // namespace

run_result run_scenario(const scenario &sc_file, const run_options &opt)
{
	const auto wall_start = std::chrono::steady_clock::now();
	run_result res;
	res.scenario = sc_file.name;
	res.seed = opt.seed.value_or(sc_file.seed);
	const std::uint64_t seed = res.seed;
	// the world's noise (sil/world/noise.hpp): the identity unless the scenario opts in
	noise_model nz(sc_file, seed);
	const scenario sc = nz.perturb(sc_file);

	vehicle_params vp;
	for (const auto &kv : sc.overrides_vehicle) {
		try {
			set_vehicle_param(vp, kv.first, kv.second);
		} catch (const std::invalid_argument &e) {
			throw scenario_error(sc.source + ": " + e.what());
		}
	}
	nz.perturb(vp);
	if (vp.width_m <= vp.track_m) {
		throw scenario_error(sc.source + ": overrides.vehicle.width_m: must exceed track_m");
	}

	// overrides.optics and overrides.render apply to the run as they do to oa-sil render.
	const optics optic = scenario_optics(sc);
	std::unique_ptr<camera> cam = make_camera(sc, optic, seed);
	const auto *geo = dynamic_cast<const geometric_camera *>(cam.get());

	std::unique_ptr<world> w;
	try {
		w = std::make_unique<world>(vp, sc, nz.world_seed(seed));
	} catch (const std::invalid_argument &e) {
		throw scenario_error(sc.source + ": " + e.what());
	}

	hw::motor_board_params mbp;
	// motors stepped once per PWM period (50 us): the duty averages exactly over it
	mbp.chunk_clocks = motor_chunk_clocks;
	mbp.motor.gear_ratio = vp.gear_ratio;
	mbp.motor.encoder_lines = static_cast<int>(vp.encoder_counts_per_rev / 4.0 + 0.5);
	hw::motor_board mb(mbp);
	board_host_bus host_bus(mb);

	auto board = std::make_unique<oa_board_sil>();
	const oa_board_sil_bus bus = {board_bus_write, board_bus_read, &mb};
	oa_board_sil_init(board.get(), &bus, opt.obs != nullptr ? tap_to_observer : nullptr,
			  opt.obs);
	std::unique_ptr<firmware> fw = make_firmware(board.get(), sc);

	host_params hp;
	hp.speed_m_s = nz.host_speed_m_s(sc.host_speed_m_s);
	hp.track_m = vp.track_m;
	hp.counts_per_m = vp.counts_per_wheel_rev() / (3.14159265358979323846 * vp.wheel_diameter_m);
	host_follower host(hp);
	const double pickup_ahead_m = hp.pickup_x_m;

	auto emit = [&](std::int64_t t_us, const std::string &kind, const std::string &detail) {
		res.events.push_back({static_cast<double>(t_us) * 1e-6, kind, detail});
		if (opt.obs != nullptr) {
			opt.obs->on_event({t_us, kind, detail});
		}
	};
	auto add_marker = [&](marker_kind k, std::int64_t t_us, double x, double y) {
		res.markers.push_back({k, static_cast<double>(t_us) * 1e-6, x, y});
	};

	frame fr;
	fr.px.fill(0);
	const std::int64_t end_us = static_cast<std::int64_t>(std::llround(sc.duration_s * 1e6));
	std::int64_t t_us = 0;
	std::int64_t t_in_light = -1, t_taken_first = -1, t_avoid_cmd = -1, t_reacquired = -1;
	std::int64_t t_end_request = -1;
	std::int64_t halted_since = -1;
	bool host_had_bus = true, fw_holds = false, in_light = false, stranded = false;
	bool rejoined_once = false;
	int light_columns = 0;
	double max_dev = 0.0;
	std::optional<double> dev_at_reacquire;
	run_outcome outcome = run_outcome::timeout;
	bool decided = false;
	size_t serial_next = 0, serial_pos = 0;
	std::array<bool, 2> prev_profile{false, false};
	std::array<std::int32_t, 2> last_motor_pos{0, 0};
	fw_status st;

	auto pickup_y = [&](const pose2d &p) {
		return p.y_m + pickup_ahead_m * std::sin(p.heading_rad);
	};
	auto phase_now = [&]() {
		if (!fw_holds) {
			return stranded ? drive_phase::stopped : drive_phase::host;
		}
		if (st.halted_cannot_pass || st.halted_fault) {
			return drive_phase::stopped;
		}
		if (st.recovering) {
			return drive_phase::recovering;
		}
		if (st.poll_active) {
			return drive_phase::polling;
		}
		return drive_phase::avoiding;
	};

	while (true) {
		const pose2d pose = w->pose();
		// ---- frame and ground truth
		if (t_us % frame_us == 0) {
			const scene s = w->scene_now();
			const bool frozen = oa_board_sil_is_frozen(board.get());
			if (!frozen) {
				cam->render(s, pose, static_cast<double>(t_us) * 1e-6,
					    optic.letterbox_row0,
					    optic.letterbox_row0 + optic.letterbox_rows - 1, fr);
				nz.apply_camera(fr, optic.letterbox_row0,
						optic.letterbox_row0 + optic.letterbox_rows - 1);
			}
			// the truth uses the geometry of the camera in use (the renderer's pinhole
			// model and shadows, or the geometric camera's linear-angle model, which
			// its render has just computed)
			if (geo != nullptr && !frozen) {
				light_columns = geo->last_lit_columns();
			} else if (geo != nullptr) {
				light_columns = lit_letterbox_columns(s, pose, optic);
			} else {
				light_columns = rendered_lit_letterbox_columns(s, pose, optic);
			}
			const bool now_in_light = light_columns > 0;
			if (now_in_light && t_in_light < 0) {
				t_in_light = t_us;
				emit(t_us, "obstacle_in_light",
				     std::to_string(light_columns) + " letterbox columns lit");
				add_marker(marker_kind::first_seen, t_us, pose.x_m, pose.y_m);
			}
			in_light = now_in_light;
			if (!frozen) {
				oa_board_sil_capture(board.get(), fr.px.data());
				if (opt.obs != nullptr) {
					opt.obs->on_frame(t_us, fr);
				}
			}
		}
		// ---- serial input
		if (serial_next < opt.serial.size() &&
		    static_cast<double>(t_us) * 1e-6 >= opt.serial[serial_next].t_s) {
			const std::string &b = opt.serial[serial_next].bytes;
			if (serial_pos < b.size()) {
				if (oa_board_sil_serial_feed(board.get(),
							     static_cast<std::uint8_t>(b[serial_pos])) ==
				    0) {
					++serial_pos;
				}
			}
			if (serial_pos >= b.size()) {
				++serial_next;
				serial_pos = 0;
			}
		}
		if (opt.serial_live != nullptr) {
			const int c = opt.serial_live->receive();
			if (c >= 0) {
				oa_board_sil_serial_feed(board.get(), static_cast<std::uint8_t>(c));
			}
		}
		// ---- firmware
		const auto now32 = static_cast<std::uint32_t>(t_us);
		oa_board_sil_tick(board.get(), now32);
		fw->step(now32);
		st = fw->status();
		for (int c; (c = oa_board_sil_serial_take(board.get())) >= 0;) {
			if (opt.serial_live != nullptr) {
				opt.serial_live->send(static_cast<std::uint8_t>(c));
			}
		}
		if (opt.obs != nullptr) {
			scan_sample ss;
			ss.utime = t_us;
			if (fw->take_scan(ss)) {
				opt.obs->on_scan(ss);
			}
			avoid_sample as;
			as.utime = t_us;
			if (fw->take_avoid(as)) {
				opt.obs->on_avoid(as);
			}
		}
		// ---- who holds the drives (the HOST/8031 line)
		const bool host_bus_now = mb.host_owns_bus();
		if (host_had_bus && !host_bus_now) {
			fw_holds = true;
			if (t_taken_first < 0) {
				t_taken_first = t_us;
			}
			if (!in_light) {
				++res.false_detections;
			}
			emit(t_us, "drives_taken",
			     in_light ? "obstacle in the light" : "no obstacle in the light");
			add_marker(marker_kind::drives_taken, t_us, pose.x_m, pose.y_m);
		} else if (!host_had_bus && host_bus_now && fw_holds) {
			fw_holds = false;
			emit(t_us, "drives_given", "deviation " + fmt(pose.y_m) + " m");
			add_marker(marker_kind::drives_given, t_us, pose.x_m, pose.y_m);
		}
		host_had_bus = host_bus_now;
		// first avoidance motor command: a profiled move started while the unit holds the
		// drives
		for (unsigned i = 0; i < 2; ++i) {
			const bool prof = mb.chip(i).profile_pin();
			if (fw_holds && prof && !prev_profile[i] && t_avoid_cmd < 0) {
				t_avoid_cmd = t_us;
				emit(t_us, "avoid_command", "first TURN/ADVANCE move");
			}
			prev_profile[i] = prof;
		}
		// ---- host
		if (t_us % hp.cycle_us == 0) {
			const std::string ev = host.step(t_us, host_bus_now,
							   nz.pickup_y_m(pickup_y(pose)), host_bus);
			if (ev == "host_reacquired") {
				t_reacquired = t_us;
				rejoined_once = true;
				dev_at_reacquire = pose.y_m;
				emit(t_us, ev, "deviation " + fmt(pose.y_m) + " m");
				add_marker(marker_kind::host_reacquired, t_us, pose.x_m, pose.y_m);
			} else if (ev == "host_stranded" || ev == "host_lost_wire") {
				stranded = true;
				emit(t_us, ev,
				     "pick-up " + fmt(pickup_y(pose)) + " m from the wire (range " +
					     fmt(hp.range_m, 2) + " m)");
				add_marker(marker_kind::halted, t_us, pose.x_m, pose.y_m);
			} else if (!ev.empty()) {
				emit(t_us, ev, "");
			}
		}
		// ---- motors and physics: the worm drives own the wheels' motion (they cannot be
		// back-driven); the body follows the wheels and loads the motors with its drag
		for (int wheel = 0; wheel < 2; ++wheel) {
			mb.set_wheel_load_torque(chip_of_wheel[wheel], w->wheel_load_torque_nm(wheel));
		}
		mb.advance_clock(clocks_per_tick);
		for (int wheel = 0; wheel < 2; ++wheel) {
			w->set_wheel_speed(wheel, mb.motor(chip_of_wheel[wheel]).wheel_speed_rad_s());
		}
		w->step();
		t_us += tick_us;

		const pose2d p2 = w->pose();
		if (std::fabs(p2.y_m) > std::fabs(max_dev)) {
			max_dev = p2.y_m;
		}
		if (t_us % trail_us == 0) {
			res.trail.push_back(
				{static_cast<double>(t_us) * 1e-6, p2.x_m, p2.y_m, p2.heading_rad, phase_now()});
		}
		if (opt.obs != nullptr && opt.truth_period_us > 0 && t_us % opt.truth_period_us == 0) {
			truth_sample ts;
			ts.utime = t_us;
			ts.pose = p2;
			ts.speed_m_s = w->forward_speed_m_s();
			ts.yaw_rate_rad_s = w->yaw_rate_rad_s();
			for (int i = 0; i < 2; ++i) {
				ts.wheel_speed_m_s[static_cast<size_t>(i)] = w->wheel_ground_speed_m_s(i);
			}
			ts.contact = w->in_contact();
			ts.obstacle_in_light = in_light;
			ts.obstacle_poses = w->obstacle_poses();
			opt.obs->on_truth(ts);
		}
		if (opt.obs != nullptr && opt.motor_period_us > 0 && t_us % opt.motor_period_us == 0) {
			for (unsigned i = 0; i < 2; ++i) {
				const hw::hctl1100 &c = mb.chip(i);
				motor_sample ms;
				ms.utime = t_us;
				ms.axis = static_cast<int>(i);
				ms.mode = static_cast<std::uint8_t>(c.current_mode());
				ms.flags = c.flags();
				ms.command_pos_counts = c.command_position();
				ms.actual_pos_counts = c.actual_position();
				// measured velocity over the sample period, counts per chip sample, 12.4
				// (a position reset by the driver shows as one spike)
				const double samples = static_cast<double>(opt.motor_period_us) * 2.0 /
						       static_cast<double>(c.sample_period_clocks());
				ms.velocity_counts_per_sample_q4 = static_cast<std::int32_t>(std::lround(
					16.0 * (c.actual_position() - last_motor_pos[i]) / samples));
				last_motor_pos[i] = c.actual_position();
				ms.motor_command = c.motor_command();
				ms.host_master = mb.host_owns_bus();
				opt.obs->on_motor(ms);
			}
		}

		// ---- outcome
		if (w->in_contact()) {
			const contact_record &cr = w->contacts().front();
			outcome = run_outcome::collision;
			res.collision = true;
			emit(t_us, "collision", cr.detail);
			add_marker(marker_kind::collision, t_us, cr.where_m[0], cr.where_m[1]);
			decided = true;
			break;
		}
		if (fw_holds && (st.halted_cannot_pass || st.halted_fault)) {
			if (halted_since < 0) {
				halted_since = t_us;
				emit(t_us, st.halted_cannot_pass ? "cannot_pass" : "fault",
				     st.fail_reason);
				add_marker(marker_kind::halted, t_us, p2.x_m, p2.y_m);
			} else if (t_us - halted_since >= halt_confirm_us) {
				outcome = st.halted_cannot_pass ? run_outcome::halted_cannot_pass
								: run_outcome::halted_fault;
				decided = true;
				break;
			}
		} else {
			halted_since = -1;
		}
		if (stranded && t_end_request < 0) {
			t_end_request = t_us + halt_confirm_us;
		}
		if (rejoined_once && !fw_holds && t_end_request < 0 &&
		    host.current_state() == host_follower::state::following &&
		    !obstacle_ahead(w->scene_now(), sc.obstacles.size(), p2, 0.5 * vp.length_m)) {
			t_end_request = t_us + settle_after_rejoin_us;
		}
		if (t_end_request >= 0 && t_us >= t_end_request) {
			break;
		}
		if (t_us >= end_us) {
			break;
		}
		if (opt.realtime > 0.0 && t_us % 10000 == 0) {
			const auto due = wall_start + std::chrono::duration_cast<
							      std::chrono::steady_clock::duration>(
							      std::chrono::duration<double>(
								      static_cast<double>(t_us) * 1e-6 /
								      opt.realtime));
			std::this_thread::sleep_until(due);
		}
	}

	const pose2d pend = w->pose();
	if (!decided) {
		if (t_taken_first < 0) {
			outcome = stranded ? run_outcome::halted_fault : run_outcome::no_obstacle;
		} else if (stranded) {
			outcome = run_outcome::halted_fault;
		} else if (rejoined_once && !fw_holds) {
			outcome = run_outcome::rejoined;
		} else {
			outcome = run_outcome::timeout;
			emit(t_us, "timeout", "the unit still holds the drives");
		}
	}
	res.outcome = outcome;
	res.host_reacquired = rejoined_once;
	if (t_taken_first >= 0) {
		res.first_detection_s = static_cast<double>(t_taken_first) * 1e-6;
	}
	if (t_in_light >= 0 && t_taken_first >= t_in_light) {
		res.detection_response_s = static_cast<double>(t_taken_first - t_in_light) * 1e-6;
	}
	if (t_in_light >= 0 && t_avoid_cmd >= t_in_light) {
		res.avoidance_response_s = static_cast<double>(t_avoid_cmd - t_in_light) * 1e-6;
	}
	res.final_deviation_m = dev_at_reacquire ? *dev_at_reacquire : pend.y_m;
	res.max_deviation_m = max_dev;
	if (t_reacquired >= 0 && t_taken_first >= 0) {
		res.rejoin_time_s = static_cast<double>(t_reacquired - t_taken_first) * 1e-6;
	}
	res.turns = st.turns;
	res.advances = st.advances;
	res.scans = st.scans;
	res.sim_time_s = static_cast<double>(t_us) * 1e-6;
	res.trail.push_back({res.sim_time_s, pend.x_m, pend.y_m, pend.heading_rad, phase_now()});
	const double wall =
		std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
	res.wall_time_s = wall;
	res.realtime_factor = wall > 0.0 ? res.sim_time_s / wall : 0.0;
	return res;
}

} // namespace oa::sil
