// Fault injection (sil/sim/faults.hpp).
#include "sim/faults.hpp"

#include "sim/rig.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace oa::sil
{

namespace
{

constexpr std::int64_t tick_us = 1000;

// The HCTL-1100 (and motor) of a wheel: the listing's motor A (chip 0) drives the right
// wheel, chip B the left (sim.cpp's chip_of_wheel).
unsigned chip_of(const std::string &wheel)
{
	return wheel == "right" ? 0u : 1u;
}

// Kinds that act once at their start (their end is the same instant).
bool instant(const std::string &kind)
{
	return kind == "encoder_jump" || kind == "hctl_reset";
}

std::int64_t to_us(double s)
{
	return static_cast<std::int64_t>(std::llround(s * 1e6));
}

} // namespace

fault_injector::fault_injector(const std::vector<fault> &faults, std::uint64_t seed, rig &r)
    : faults_(faults), rig_(r), st_(faults.size()), noisy_last_(faults.size(), 0)
{
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		const fault &f = faults_[i];
		rng_.emplace_back(noise_stream_seed(seed, "fault." + std::to_string(i)));
		st_[i].chip = chip_of(f.wheel);
		if (f.after_phase.empty()) {
			st_[i].start_us = to_us(f.t_s);
		}
	}
	if (!faults_.empty()) {
		last_ = std::make_unique<frame>();
		stuck_ = std::make_unique<frame>();
		work_ = std::make_unique<frame>();
	}
}

void fault_injector::on_phase(std::int64_t t_us, const std::string &phase)
{
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		if (st_[i].start_us < 0 && !faults_[i].after_phase.empty() &&
		    phase == faults_[i].after_phase) {
			// the phase is seen after this tick's step: count from the next tick
			st_[i].start_us = t_us + tick_us + to_us(faults_[i].t_s);
		}
	}
}

std::vector<fault_injector::transition> fault_injector::begin_tick(std::int64_t t_us)
{
	t_us_ = t_us;
	std::vector<transition> out;
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		entry &e = st_[i];
		if (!e.active && !e.done && e.start_us >= 0 && t_us >= e.start_us) {
			start(i, t_us);
			out.push_back({i, true});
		}
	}
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		entry &e = st_[i];
		if (e.active && t_us >= e.end_us) {
			end(i);
			out.push_back({i, false});
		}
	}
	// encoder noise: a fresh offset every tick on top of what the wheel had before
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		if (st_[i].active && faults_[i].kind == "encoder_noisy") {
			const int a = faults_[i].amplitude_counts;
			const auto span = static_cast<std::uint64_t>(2 * a + 1);
			const std::int64_t d =
			    static_cast<std::int64_t>(rng_[i].next() % span) - static_cast<int>(a);
			auto &mb = rig_.motors();
			mb.set_encoder_offset(st_[i].chip,
					      mb.encoder_offset(st_[i].chip) - noisy_last_[i] + d);
			noisy_last_[i] = d;
		}
	}
	return out;
}

void fault_injector::start(std::size_t i, std::int64_t t_us)
{
	const fault &f = faults_[i];
	entry &e = st_[i];
	e.active = true;
	e.start_us = t_us;
	e.end_us =
	    instant(f.kind) ? t_us : t_us + std::max<std::int64_t>(to_us(f.duration_s), tick_us);
	auto &mb = rig_.motors();
	if (f.kind == "camera_stuck") {
		// the digitiser keeps the last frame it captured (a black one if none yet)
		*stuck_ = have_last_ ? *last_ : frame{};
	} else if (f.kind == "encoder_stop") {
		mb.set_encoder_frozen(e.chip, true);
	} else if (f.kind == "encoder_jump") {
		mb.set_encoder_offset(e.chip, mb.encoder_offset(e.chip) + f.counts);
	} else if (f.kind == "hctl_no_ack" || f.kind == "hctl_readback") {
		apply_chip_bus(e.chip);
	} else if (f.kind == "hctl_reset") {
		mb.chip(e.chip).hard_reset();
	} else if (f.kind == "wheel_blocked") {
		mb.motor(e.chip).impose_wheel_speed(0.0);
	} else if (f.kind == "serial_burst") {
		e.burst_left = f.bytes;
		e.end_us = t_us + static_cast<std::int64_t>(f.bytes) * tick_us;
	} else if (f.kind == "bumper") {
		rig_.set_bumper(true);
	} else if (f.kind == "power_reset" || f.kind == "brown_out") {
		rig_.power_off();
		if (f.kind == "brown_out" && f.corrupt_nv) {
			rig_.corrupt_nv(rng_[i].next());
		}
		if (f.duration_s <= 0.0) {
			e.end_us = t_us; // a reset pulse: on again before this tick's step
		}
	}
}

void fault_injector::end(std::size_t i)
{
	const fault &f = faults_[i];
	entry &e = st_[i];
	e.active = false;
	e.done = true;
	auto &mb = rig_.motors();
	if (f.kind == "encoder_stop") {
		mb.set_encoder_frozen(e.chip, false);
	} else if (f.kind == "encoder_noisy") {
		mb.set_encoder_offset(e.chip, mb.encoder_offset(e.chip) - noisy_last_[i]);
		noisy_last_[i] = 0;
	} else if (f.kind == "hctl_no_ack" || f.kind == "hctl_readback") {
		apply_chip_bus(e.chip);
	} else if (f.kind == "wheel_blocked") {
		mb.motor(e.chip).release_wheel_speed();
	} else if (f.kind == "bumper") {
		rig_.set_bumper(active("bumper"));
	} else if (f.kind == "power_reset" || f.kind == "brown_out") {
		rig_.power_on(f.kind == "brown_out", rng_[i].next());
	}
}

bool fault_injector::active(const char *kind) const
{
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		if (st_[i].active && faults_[i].kind == kind) {
			return true;
		}
	}
	return false;
}

void fault_injector::apply_chip_bus(unsigned chip)
{
	bool no_ack = false;
	std::uint8_t mask = 0;
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		if (!st_[i].active || st_[i].chip != chip) {
			continue;
		}
		if (faults_[i].kind == "hctl_no_ack") {
			no_ack = true;
		} else if (faults_[i].kind == "hctl_readback") {
			mask = static_cast<std::uint8_t>(mask ^ faults_[i].xor_mask);
		}
	}
	rig_.motors().set_chip_bus_fault(chip, no_ack, mask);
}

const frame *fault_injector::camera(const frame &rendered)
{
	if (faults_.empty()) {
		return &rendered;
	}
	const frame *out = &rendered;
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		entry &e = st_[i];
		if (!e.active) {
			continue;
		}
		const fault &f = faults_[i];
		if (f.kind == "camera_off") {
			return nullptr;
		}
		if (f.kind == "camera_slow") {
			if (e.frames++ % static_cast<std::uint64_t>(f.factor) != 0) {
				return nullptr;
			}
		} else if (f.kind == "camera_stuck") {
			out = stuck_.get();
		} else if (f.kind == "camera_garbage") {
			for (std::size_t p = 0; p < work_->px.size(); p += 8) {
				const std::uint64_t r = rng_[i].next();
				std::memcpy(work_->px.data() + p, &r, 8);
			}
			out = work_.get();
		} else if (f.kind == "camera_dark" || f.kind == "camera_saturated") {
			if (out != work_.get()) {
				*work_ = *out;
			}
			const bool dark = f.kind == "camera_dark";
			const auto level = static_cast<std::uint8_t>(f.level);
			for (auto &px : work_->px) {
				px = dark ? static_cast<std::uint8_t>(
						std::lround(f.gain * static_cast<double>(px)))
					  : std::max(px, level);
			}
			out = work_.get();
		}
	}
	if (out == &rendered) {
		*last_ = rendered;
		have_last_ = true;
	}
	return out;
}

void fault_injector::serial(std::vector<std::uint8_t> &out)
{
	for (std::size_t i = 0; i < faults_.size(); ++i) {
		entry &e = st_[i];
		if (!e.active) {
			continue;
		}
		const fault &f = faults_[i];
		if (f.kind == "serial_garbage") {
			// a byte in this character time (1 ms, about 9600 baud) with p = rate x 1
			// ms
			const std::uint64_t r = rng_[i].next();
			if (static_cast<double>(r >> 11) * 0x1.0p-53 < f.rate_bytes_s * 1e-3) {
				out.push_back(static_cast<std::uint8_t>(rng_[i].next() >> 56));
			}
		} else if (f.kind == "serial_burst" && e.burst_left > 0) {
			--e.burst_left;
			out.push_back(static_cast<std::uint8_t>(rng_[i].next() >> 56));
		} else if (f.kind == "serial_break") {
			out.push_back(0x00); // a NUL with a framing error, every character time
		}
	}
}

} // namespace oa::sil
