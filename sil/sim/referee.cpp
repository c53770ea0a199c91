// The referee (sil/sim/referee.hpp): outcome, events and metrics of a run from its samples.
#include "sim/referee.hpp"

#include "world/world.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace oa::sil
{

namespace
{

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

} // namespace

referee::referee(const scenario &sc, const world &w, double front_m, double half_width_m,
		 double host_range_m, observer *obs)
    : sc_(sc), w_(w), front_m_(front_m), half_width_m_(half_width_m), host_range_m_(host_range_m),
      obs_(obs), fault_start_us_(sc.faults.size(), -1)
{
	res_.has_faults = !sc.faults.empty();
	for (const fault &f : sc.faults) {
		res_.faults.push_back({});
		res_.faults.back().kind = f.kind;
	}
}

void referee::on_fault(std::int64_t t_us, std::size_t index, bool started)
{
	const fault &f = sc_.faults[index];
	fault_record &r = res_.faults[index];
	const double t_s = static_cast<double>(t_us) * 1e-6;
	std::string detail = f.kind;
	if (f.kind.rfind("encoder_", 0) == 0 || f.kind.rfind("hctl_", 0) == 0 ||
	    f.kind == "wheel_blocked") {
		detail += " (" + f.wheel + " wheel)";
	}
	if (started) {
		fault_start_us_[index] = t_us;
		r.start_s = t_s;
		emit(t_us, "fault_start", detail + ", faults[" + std::to_string(index) + "]");
	} else {
		r.end_s = t_s;
		emit(t_us, "fault_end", detail + ", faults[" + std::to_string(index) + "]");
	}
}

// Per tick: the firmware's detection of each fault that has started (its FAULT latch), then
// whether the drives stopped and stayed stopped.
void referee::track_faults(std::int64_t t_us)
{
	const double t_s = static_cast<double>(t_us) * 1e-6;
	const double wheel_m_s = std::max(std::fabs(w_.wheel_ground_speed_m_s(0)),
					  std::fabs(w_.wheel_ground_speed_m_s(1)));
	for (std::size_t i = 0; i < res_.faults.size(); ++i) {
		fault_record &r = res_.faults[i];
		if (fault_start_us_[i] < 0) {
			continue;
		}
		if (!r.detected_at_s && st_.halted_fault) {
			r.detected_at_s = t_s;
			r.detection_s = static_cast<double>(t_us - fault_start_us_[i]) * 1e-6;
			r.cause = st_.latch_cause;
			emit(t_us, "fault_detected",
			     r.kind + ": " + st_.latch_cause + " after " + fmt(*r.detection_s) +
				 " s");
		}
		if (!r.detected_at_s) {
			continue;
		}
		if (!r.stopped_s && wheel_m_s < 0.001) {
			r.stopped_s = t_s;
		} else if (r.stopped_s && !r.restarted && (wheel_m_s > 0.005 || !fw_holds_)) {
			r.restarted = true;
			emit(t_us, "fault_restart",
			     r.kind + ": " +
				 (fw_holds_ ? std::string("a wheel turns again")
					    : std::string("the drives went back to the host")) +
				 " without the operator sequence");
		}
	}
}

void referee::emit(std::int64_t t_us, const std::string &kind, const std::string &detail)
{
	res_.events.push_back({static_cast<double>(t_us) * 1e-6, kind, detail});
	if (obs_ != nullptr) {
		obs_->on_event({t_us, kind, detail});
	}
}

void referee::add_marker(marker_kind k, std::int64_t t_us, double x, double y)
{
	res_.markers.push_back({k, static_cast<double>(t_us) * 1e-6, x, y});
	if (obs_ != nullptr) {
		obs_->on_marker(res_.markers.back());
	}
}

drive_phase referee::phase_now() const
{
	if (!fw_holds_) {
		return stranded_ ? drive_phase::stopped : drive_phase::host;
	}
	if (st_.halted_cannot_pass || st_.halted_fault) {
		return drive_phase::stopped;
	}
	if (st_.recovering) {
		return drive_phase::recovering;
	}
	if (st_.poll_active) {
		return drive_phase::polling;
	}
	return drive_phase::avoiding;
}

// Whether any obstacle, or any wall across the band the body sweeps along the wire, still lies
// ahead of the vehicle's front at the world's time, so the run goes on after a rejoin: a hand-back
// on the wire before the obstacle or the wall that blocks the aisle is reached (a false detection
// that the 2-of-3 poll gave back at once) is not yet a pass. A wall along the aisle's side never
// enters the band and does not hold the run.
bool referee::obstacle_ahead(const pose2d &p) const
{
	const double t_s = static_cast<double>(w_.time_ns()) * 1e-9;
	const double c = std::cos(p.heading_rad);
	const double sn = std::sin(p.heading_rad);
	const auto ahead = [&](double x, double y) {
		return (x - p.x_m) * c + (y - p.y_m) * sn > -front_m_;
	};
	for (const obstacle &o : sc_.obstacles) {
		for (const auto &q : obstacle_footprint(o, t_s)) {
			if (ahead(q[0], q[1])) {
				return true;
			}
		}
	}
	for (const wall &wl : sc_.walls) {
		// the part of the wall's centre line within |y| <= band; ahead is linear along it,
		// so its two ends decide
		const double band = half_width_m_ + 0.5 * wl.thickness_m;
		const double y0 = wl.from_m[1], dy = wl.to_m[1] - y0;
		double t_lo = 0.0, t_hi = 1.0;
		if (dy == 0.0) {
			if (std::fabs(y0) > band) {
				continue;
			}
		} else {
			const double ta = (-band - y0) / dy, tb = (band - y0) / dy;
			t_lo = std::max(t_lo, std::min(ta, tb));
			t_hi = std::min(t_hi, std::max(ta, tb));
			if (t_lo > t_hi) {
				continue;
			}
		}
		const double dx = wl.to_m[0] - wl.from_m[0];
		if (ahead(wl.from_m[0] + t_lo * dx, y0 + t_lo * dy) ||
		    ahead(wl.from_m[0] + t_hi * dx, y0 + t_hi * dy)) {
			return true;
		}
	}
	return false;
}

void referee::on_light(std::int64_t t_us, int lit_columns, const pose2d &pose)
{
	const bool now_in_light = lit_columns > 0;
	if (now_in_light && t_in_light_ < 0) {
		t_in_light_ = t_us;
		emit(t_us, "obstacle_in_light",
		     std::to_string(lit_columns) + " letterbox columns lit");
		add_marker(marker_kind::first_seen, t_us, pose.x_m, pose.y_m);
	}
	in_light_ = now_in_light;
}

void referee::on_drives(std::int64_t t_us, bool host_bus_now, const std::array<bool, 2> &profile,
			const pose2d &pose)
{
	if (host_had_bus_ && !host_bus_now) {
		fw_holds_ = true;
		if (t_taken_first_ < 0) {
			t_taken_first_ = t_us;
		}
		if (!in_light_) {
			++res_.false_detections;
		}
		emit(t_us, "drives_taken",
		     in_light_ ? "obstacle in the light" : "no obstacle in the light");
		add_marker(marker_kind::drives_taken, t_us, pose.x_m, pose.y_m);
	} else if (!host_had_bus_ && host_bus_now && fw_holds_) {
		fw_holds_ = false;
		emit(t_us, "drives_given", "deviation " + fmt(pose.y_m) + " m");
		add_marker(marker_kind::drives_given, t_us, pose.x_m, pose.y_m);
	}
	host_had_bus_ = host_bus_now;
	// first avoidance motor command: a profiled move started while the unit holds the drives
	if (fw_holds_ && (profile[0] || profile[1]) && !prev_profile_[0] && !prev_profile_[1]) {
		moves_.emplace_back(t_us, '?');
	}
	for (unsigned i = 0; i < 2; ++i) {
		if (fw_holds_ && profile[i] && !prev_profile_[i] && t_avoid_cmd_ < 0) {
			t_avoid_cmd_ = t_us;
			emit(t_us, "avoid_command", "first TURN/ADVANCE move");
		}
		prev_profile_[i] = profile[i];
	}
}

void referee::note_moves(const fw_status &st)
{
	const bool turned = st.turns > st_.turns, advanced = st.advances > st_.advances;
	if ((turned || advanced) && !moves_.empty() && moves_.back().second == '?') {
		moves_.back().second = turned ? 'T' : 'A';
	}
}

void referee::on_capture(std::int64_t t_us, int lit_columns)
{
	if (lit_columns > 0 && t_capture_lit_ < 0) {
		t_capture_lit_ = t_us;
	}
}

timing_figures referee::timing_now() const
{
	timing_figures f;
	f.model = sc_.timing;
	const std::int64_t t_seen = sc_.timing == "8031" ? t_capture_lit_ : t_in_light_;
	if (t_seen >= 0 && t_taken_first_ >= t_seen) {
		f.detection_scan_s = static_cast<double>(t_taken_first_ - t_seen) * 1e-6;
	}
	if (t_seen >= 0 && t_avoid_cmd_ >= t_seen) {
		f.avoidance_scan_s = static_cast<double>(t_avoid_cmd_ - t_seen) * 1e-6;
	}
	std::int64_t sum_turn = 0, sum_adv = 0;
	for (std::size_t i = 1; i < moves_.size(); ++i) {
		const char k = moves_[i - 1].second;
		if (k == moves_[i].second && (k == 'T' || k == 'A')) {
			const std::int64_t d = moves_[i].first - moves_[i - 1].first;
			(k == 'T' ? sum_turn : sum_adv) += d;
			++(k == 'T' ? f.turn_periods : f.advance_periods);
		}
	}
	if (f.turn_periods > 0) {
		f.turn_period_s = static_cast<double>(sum_turn) * 1e-6 / f.turn_periods;
	}
	if (f.advance_periods > 0) {
		f.advance_period_s = static_cast<double>(sum_adv) * 1e-6 / f.advance_periods;
	}
	return f;
}

void referee::on_host(std::int64_t t_us, host_event ev, const pose2d &pose, double pickup_y_m)
{
	switch (ev) {
	case host_event::none:
		return;
	case host_event::reacquired:
		t_reacquired_ = t_us;
		rejoined_once_ = true;
		dev_at_reacquire_ = pose.y_m;
		emit(t_us, to_string(ev), "deviation " + fmt(pose.y_m) + " m");
		add_marker(marker_kind::host_reacquired, t_us, pose.x_m, pose.y_m);
		return;
	case host_event::stranded:
	case host_event::lost_wire:
		stranded_ = true;
		emit(t_us, to_string(ev),
		     "pick-up " + fmt(pickup_y_m) + " m from the wire (range " +
			 fmt(host_range_m_, 2) + " m)");
		add_marker(marker_kind::halted, t_us, pose.x_m, pose.y_m);
		return;
	case host_event::started:
	case host_event::handed_over:
		emit(t_us, to_string(ev), "");
		return;
	}
}

void referee::on_pose(std::int64_t t_us, const pose2d &p, bool trail_sample)
{
	if (std::fabs(p.y_m) > std::fabs(max_dev_)) {
		max_dev_ = p.y_m;
	}
	if (trail_sample) {
		res_.trail.push_back(
		    {static_cast<double>(t_us) * 1e-6, p.x_m, p.y_m, p.heading_rad, phase_now()});
		if (obs_ != nullptr) {
			obs_->on_trail(res_.trail.back());
		}
	}
}

bool referee::decide(std::int64_t t_us, const pose2d &p, bool host_following)
{
	if (res_.has_faults) {
		track_faults(t_us);
	}
	if (w_.in_contact()) {
		const contact_record &cr = w_.contacts().front();
		outcome_ = run_outcome::collision;
		res_.collision = true;
		emit(t_us, "collision", cr.detail);
		add_marker(marker_kind::collision, t_us, cr.where_m[0], cr.where_m[1]);
		decided_ = true;
		return true;
	}
	if (fw_holds_ && (st_.halted_cannot_pass || st_.halted_fault)) {
		if (halted_since_ < 0) {
			halted_since_ = t_us;
			emit(t_us, st_.halted_cannot_pass ? "cannot_pass" : "fault",
			     st_.fail_reason);
			add_marker(marker_kind::halted, t_us, p.x_m, p.y_m);
		} else if (t_us - halted_since_ >= halt_confirm_us) {
			outcome_ = st_.halted_cannot_pass ? run_outcome::halted_cannot_pass
							  : run_outcome::halted_fault;
			decided_ = true;
			return true;
		}
	} else {
		halted_since_ = -1;
	}
	if (stranded_ && t_end_request_ < 0) {
		t_end_request_ = t_us + halt_confirm_us;
	}
	if (rejoined_once_ && !fw_holds_ && t_end_request_ < 0 && host_following &&
	    !obstacle_ahead(p)) {
		t_end_request_ = t_us + settle_after_rejoin_us;
	}
	return t_end_request_ >= 0 && t_us >= t_end_request_;
}

run_result referee::finish(std::int64_t t_us, const pose2d &pend)
{
	run_outcome outcome = outcome_;
	if (!decided_) {
		if (t_taken_first_ < 0) {
			outcome = stranded_ ? run_outcome::halted_fault : run_outcome::no_obstacle;
		} else if (stranded_) {
			outcome = run_outcome::halted_fault;
		} else if (rejoined_once_ && !fw_holds_) {
			outcome = run_outcome::rejoined;
		} else {
			outcome = run_outcome::timeout;
			emit(t_us, "timeout", "the unit still holds the drives");
		}
	}
	run_result res = std::move(res_);
	res.outcome = outcome;
	res.host_reacquired = rejoined_once_;
	if (t_taken_first_ >= 0) {
		res.first_detection_s = static_cast<double>(t_taken_first_) * 1e-6;
	}
	if (t_in_light_ >= 0 && t_taken_first_ >= t_in_light_) {
		res.detection_response_s = static_cast<double>(t_taken_first_ - t_in_light_) * 1e-6;
	}
	if (t_in_light_ >= 0 && t_avoid_cmd_ >= t_in_light_) {
		res.avoidance_response_s = static_cast<double>(t_avoid_cmd_ - t_in_light_) * 1e-6;
	}
	res.final_deviation_m = dev_at_reacquire_ ? *dev_at_reacquire_ : pend.y_m;
	res.max_deviation_m = max_dev_;
	if (t_reacquired_ >= 0 && t_taken_first_ >= 0) {
		res.rejoin_time_s = static_cast<double>(t_reacquired_ - t_taken_first_) * 1e-6;
	}
	if (sc_.timing_explicit) {
		res.timing = timing_now();
	}
	res.turns = st_.turns;
	res.advances = st_.advances;
	res.scans = st_.scans;
	res.sim_time_s = static_cast<double>(t_us) * 1e-6;
	res.trail.push_back({res.sim_time_s, pend.x_m, pend.y_m, pend.heading_rad, phase_now()});
	return res;
}

} // namespace oa::sil
