#include "hw/hctl1100.hpp"

#include <algorithm>
#include <cstdlib>

namespace oa::sil::hw
{

namespace
{

constexpr std::size_t max_events = 1000;

// Register addresses (the data sheet's R00H..R3CH), named as the firmware driver's private
// header names them; the emulator keeps its own copy so that it stays an independent model.
constexpr std::uint8_t HCTL_REG_FLAG = 0x00;
constexpr std::uint8_t HCTL_REG_PC = 0x05;
constexpr std::uint8_t HCTL_REG_STATUS = 0x07;
constexpr std::uint8_t HCTL_REG_MOTOR_CMD = 0x08;
constexpr std::uint8_t HCTL_REG_PWM = 0x09;
constexpr std::uint8_t HCTL_REG_CMD_POS_MSB = 0x0C;
constexpr std::uint8_t HCTL_REG_CMD_POS_MID = 0x0D;
constexpr std::uint8_t HCTL_REG_CMD_POS_LSB = 0x0E;
constexpr std::uint8_t HCTL_REG_SAMPLE_TIMER = 0x0F;
constexpr std::uint8_t HCTL_REG_ACT_POS_MSB = 0x12;
constexpr std::uint8_t HCTL_REG_ACT_POS_MID = 0x13;
constexpr std::uint8_t HCTL_REG_ACT_POS_LSB = 0x14;
constexpr std::uint8_t HCTL_REG_PRESET_MSB = 0x15;
constexpr std::uint8_t HCTL_REG_PRESET_MID = 0x16;
constexpr std::uint8_t HCTL_REG_PRESET_LSB = 0x17;
constexpr std::uint8_t HCTL_REG_COMMUT_RING = 0x18;
constexpr std::uint8_t HCTL_REG_COMMUT_VTIM = 0x19;
constexpr std::uint8_t HCTL_REG_COMMUT_X = 0x1A;
constexpr std::uint8_t HCTL_REG_COMMUT_Y = 0x1B;
constexpr std::uint8_t HCTL_REG_COMMUT_OFS = 0x1C;
constexpr std::uint8_t HCTL_REG_COMMUT_MAXAD = 0x1F;
constexpr std::uint8_t HCTL_REG_FILTER_A = 0x20;
constexpr std::uint8_t HCTL_REG_FILTER_B = 0x21;
constexpr std::uint8_t HCTL_REG_FILTER_K = 0x22;
constexpr std::uint8_t HCTL_REG_CMD_VEL_LSB = 0x23;
constexpr std::uint8_t HCTL_REG_CMD_VEL_MSB = 0x24;
constexpr std::uint8_t HCTL_REG_ACCEL_LSB = 0x26;
constexpr std::uint8_t HCTL_REG_ACCEL_MSB = 0x27;
constexpr std::uint8_t HCTL_REG_MAX_VEL = 0x28;
constexpr std::uint8_t HCTL_REG_FINAL_LSB = 0x29;
constexpr std::uint8_t HCTL_REG_FINAL_MID = 0x2A;
constexpr std::uint8_t HCTL_REG_FINAL_MSB = 0x2B;
constexpr std::uint8_t HCTL_REG_ACT_VEL_LSB = 0x34;
constexpr std::uint8_t HCTL_REG_ACT_VEL_MSB = 0x35;
constexpr std::uint8_t HCTL_REG_INT_VEL = 0x3C;

std::int32_t wrap24(std::int64_t v)
{
	const std::int64_t m = std::int64_t{1} << 24;
	std::int64_t r = ((v % m) + m) % m;
	if (r >= (m >> 1)) {
		r -= m;
	}
	return static_cast<std::int32_t>(r);
}

std::int32_t sext24(std::uint8_t msb, std::uint8_t mid, std::uint8_t lsb)
{
	return wrap24((std::int64_t{msb} << 16) | (std::int64_t{mid} << 8) | lsb);
}

std::uint8_t byte_of(std::int32_t v, unsigned shift)
{
	return static_cast<std::uint8_t>((static_cast<std::uint32_t>(v) >> shift) & 0xFFu);
}

std::string hex(unsigned v)
{
	static const char digits[] = "0123456789ABCDEF";
	std::string s;
	s += digits[(v >> 4) & 15u];
	s += digits[v & 15u];
	return s + "h";
}

// Position of a CHA/CHB state along the counting-up sequence (B leads A): 00, 01, 11, 10.
int quad_pos(bool a, bool b)
{
	if (!a) {
		return b ? 1 : 0;
	}
	return b ? 2 : 3;
}

bool plain_rw(std::uint8_t addr)
{
	switch (addr) {
	// commutator
	case HCTL_REG_COMMUT_RING:
	case HCTL_REG_COMMUT_VTIM:
	case HCTL_REG_COMMUT_X:
	case HCTL_REG_COMMUT_Y:
	case HCTL_REG_COMMUT_OFS:
	case HCTL_REG_COMMUT_MAXAD:
	// filter A, B, K
	case HCTL_REG_FILTER_A:
	case HCTL_REG_FILTER_B:
	case HCTL_REG_FILTER_K:
	// command velocity
	case HCTL_REG_CMD_VEL_LSB:
	case HCTL_REG_CMD_VEL_MSB:
	// accel, max velocity
	case HCTL_REG_ACCEL_LSB:
	case HCTL_REG_ACCEL_MSB:
	case HCTL_REG_MAX_VEL:
	// final position
	case HCTL_REG_FINAL_LSB:
	case HCTL_REG_FINAL_MID:
	case HCTL_REG_FINAL_MSB:
	// integral velocity
	case HCTL_REG_INT_VEL:
		return true;
	default:
		return false;
	}
}

} // namespace

hctl1100::hctl1100(const hctl1100_params &p) : params_(p)
{
	if (params_.pwm_period_clocks == 0) {
		params_.pwm_period_clocks = 1;
	}
	if (params_.pwm_full_scale == 0) {
		params_.pwm_full_scale = 1;
	}
	hard_reset();
}

void hctl1100::log(const std::string &what)
{
	if (events_.size() < max_events) {
		events_.push_back({clock_, what});
	}
}

void hctl1100::illegal(const std::string &what)
{
	++illegal_;
	log(what);
}

void hctl1100::load_reset_values()
{
	sample_timer_ = params_.reset_sample_timer;
	regs_[HCTL_REG_FILTER_A] = params_.reset_zero_a;
	regs_[HCTL_REG_FILTER_B] = params_.reset_pole_b;
	regs_[HCTL_REG_FILTER_K] = params_.reset_gain_k;
	flags_ = 0;
	status_low_ = 0;
	mc_ = 0;
	pwm_cmd_ = 0;
}

void hctl1100::hard_reset()
{
	std::fill(std::begin(regs_), std::end(regs_), std::uint8_t{0});
	load_reset_values();
	cmd_pos_ = 0;
	actual_ = 0;
	actual_prev_ = 0;
	actual_vel_ = 0;
	int_vel_prev_cmd_ = 0;
	sample_clock_ = 0;
	enter_init_idle();
}

void hctl1100::enter_init_idle()
{
	state_ = state::init_idle;
	last_mode_ = mode::none;
	x_prev_ = 0;
	mc_prev_ = 0;
	align_count_ = 0;
	if (params_.idle_zeroes_output) {
		mc_ = 0;
		pwm_cmd_ = 0;
	}
}

hctl1100::mode hctl1100::current_mode() const
{
	if (state_ != state::control) {
		return mode::none;
	}
	// [INF] priority when the user breaks "only one control flag at a time": F0, F3, F5.
	if (flags_ & 0x01u) {
		return mode::trapezoid;
	}
	if (flags_ & 0x08u) {
		return mode::prop_velocity;
	}
	if (flags_ & 0x20u) {
		return mode::integral_velocity;
	}
	return mode::position;
}

std::uint8_t hctl1100::motor_command_port() const
{
	if ((flags_ & 0x04u) && state_ == state::control) {
		const std::int32_t mag = std::min<std::int32_t>(std::abs(mc_), 127);
		return static_cast<std::uint8_t>(0x80 + mag);
	}
	return static_cast<std::uint8_t>((mc_ + 0x80) & 0xFF);
}

std::int64_t hctl1100::take_signed_pulse_clocks()
{
	const std::int64_t v = signed_pulse_clocks_;
	signed_pulse_clocks_ = 0;
	return v;
}

// ---- registers ---------------------------------------------------------------------------

void hctl1100::bus_write(std::uint8_t addr, std::uint8_t value)
{
	addr_latch_ = addr;
	write_reg(addr, value);
}

std::uint8_t hctl1100::bus_read(std::uint8_t addr)
{
	addr_latch_ = addr;
	return read_reg(addr);
}

void hctl1100::write_reg(std::uint8_t addr, std::uint8_t v)
{
	switch (addr) {
	case HCTL_REG_FLAG: {
		const unsigned n = v & 7u;
		const bool set = (v & 0x08u) != 0;
		if (n == 1) {
			illegal("R00H: F1 belongs to the controller; write ignored");
			return;
		}
		if (n > 5) {
			illegal("R00H: no flag F" + std::to_string(n) + "; write ignored");
			return;
		}
		const std::uint8_t bit = static_cast<std::uint8_t>(1u << n);
		const std::uint8_t control_flags = 0x29; // F0, F3, F5
		if (set && (bit & control_flags) && (flags_ & control_flags & ~bit)) {
			illegal("R00H: F" + std::to_string(n) +
				" set while another control flag is set (only one at a time)");
		}
		flags_ = set ? static_cast<std::uint8_t>(flags_ | bit)
			     : static_cast<std::uint8_t>(flags_ & ~bit);
		return;
	}
	case HCTL_REG_PC:
		switch (v) {
		case 0x00:
			log("R05H = 00h: software reset");
			if (params_.soft_reset_loads_defaults) {
				load_reset_values();
			}
			if (params_.soft_reset_clears_position) {
				actual_ = 0;
				actual_prev_ = 0;
			}
			state_ = state::reset;
			enter_init_idle();
			return;
		case 0x01:
			enter_init_idle();
			return;
		case 0x02:
		case 0x03:
			if (state_ != state::init_idle && !params_.pc_outside_idle_obeyed) {
				illegal("R05H = " + hex(v) + " outside Init/Idle; ignored");
				return;
			}
			x_prev_ = 0;
			mc_prev_ = 0;
			last_mode_ = mode::none;
			align_count_ = 0;
			state_ = v == 0x02 ? state::align : state::control;
			return;
		default:
			illegal("R05H = " + hex(v) + " is not a program-counter value; ignored");
			return;
		}
	case HCTL_REG_STATUS:
		if (v & 0x08u) {
			illegal("R07H: bit 3 must be written 0");
		}
		status_low_ = static_cast<std::uint8_t>(v & 0x07u);
		return;
	case HCTL_REG_MOTOR_CMD:
		if (state_ == state::control || state_ == state::align) {
			illegal("R08H written outside Init/Idle; the controller overwrites it");
		}
		mc_ = static_cast<std::int32_t>(v) - 0x80;
		return;
	case HCTL_REG_PWM:
		pwm_cmd_ = static_cast<std::int8_t>(v);
		return;
	case HCTL_REG_CMD_POS_MSB:
		cmd_stage_[0] = v;
		return;
	case HCTL_REG_CMD_POS_MID:
		cmd_stage_[1] = v;
		return;
	case HCTL_REG_CMD_POS_LSB: {
		if (f0() && state_ == state::control) {
			illegal("R0EH: command position written while the profile flag is high");
		}
		cmd_pos_ = sext24(cmd_stage_[0], cmd_stage_[1], v);
		const mode m = current_mode();
		if (m == mode::trapezoid || m == mode::integral_velocity) {
			prof_pos_q8_ = std::int64_t{cmd_pos_} * 256;
		}
		return;
	}
	case HCTL_REG_SAMPLE_TIMER:
		sample_timer_ = v;
		return;
	case HCTL_REG_ACT_POS_MSB:
	case HCTL_REG_ACT_POS_LSB:
	case HCTL_REG_ACT_VEL_LSB:
	case HCTL_REG_ACT_VEL_MSB:
		illegal("R" + hex(addr) + " is read-only; write ignored");
		return;
	case HCTL_REG_ACT_POS_MID:
		// Any value written to R13H clears the actual position, in any mode.
		actual_prev_ = wrap24(std::int64_t{actual_prev_} - actual_);
		actual_ = 0;
		return;
	case HCTL_REG_PRESET_MSB:
		preset_stage_[0] = v;
		return;
	case HCTL_REG_PRESET_MID:
		preset_stage_[1] = v;
		return;
	case HCTL_REG_PRESET_LSB:
		if (state_ != state::init_idle) {
			illegal("R17H: preset outside Init/Idle; ignored");
			return;
		}
		actual_ = sext24(preset_stage_[0], preset_stage_[1], v);
		actual_prev_ = actual_;
		return;
	case HCTL_REG_ACCEL_MSB:
	case HCTL_REG_MAX_VEL:
		if (v & 0x80u) {
			illegal("R" + hex(addr) + ": above 7Fh; bit 7 dropped");
		}
		regs_[addr] = static_cast<std::uint8_t>(v & 0x7Fu);
		return;
	case HCTL_REG_INT_VEL: {
		const std::int32_t nv = static_cast<std::int8_t>(v);
		if (std::abs(nv - int_vel_prev_cmd_) > 127) {
			illegal("R3CH: step from " + std::to_string(int_vel_prev_cmd_) + " to " +
				std::to_string(nv) + " exceeds 127");
			if (params_.reject_integral_velocity_step) {
				return;
			}
		}
		int_vel_prev_cmd_ = nv;
		regs_[addr] = v;
		return;
	}
	default:
		if (addr < 64 && plain_rw(addr)) {
			regs_[addr] = v;
			return;
		}
		illegal("R" + hex(addr) + " is not a register; write ignored");
		return;
	}
}

std::uint8_t hctl1100::read_reg(std::uint8_t addr)
{
	switch (addr) {
	case HCTL_REG_FLAG:
		return params_.flag_register_readable ? static_cast<std::uint8_t>(flags_ & 0x3Fu)
						      : params_.unreadable_value;
	case HCTL_REG_PC:
		return params_.program_counter_readable ? static_cast<std::uint8_t>(state_)
							: params_.unreadable_value;
	case HCTL_REG_STATUS: {
		unsigned s = status_low_;
		s |= f0() ? 0x10u : 0u;
		s |= state_ == state::init_idle ? 0x20u : 0u;
		s |= stop_pin_ ? 0x40u : 0u;
		s |= limit_pin_ ? 0x80u : 0u;
		return static_cast<std::uint8_t>(s);
	}
	case HCTL_REG_MOTOR_CMD:
		return motor_command_port();
	case HCTL_REG_PWM:
		return static_cast<std::uint8_t>(pwm_cmd_ & 0xFF);
	case HCTL_REG_CMD_POS_MSB:
		return byte_of(cmd_pos_, 16);
	case HCTL_REG_CMD_POS_MID:
		return byte_of(cmd_pos_, 8);
	case HCTL_REG_CMD_POS_LSB:
		return byte_of(cmd_pos_, 0);
	case HCTL_REG_SAMPLE_TIMER:
		return sample_timer_;
	case HCTL_REG_ACT_POS_MSB:
		return act_latch_[0];
	case HCTL_REG_ACT_POS_MID:
		return act_latch_[1];
	case HCTL_REG_ACT_POS_LSB:
		// Reading the LSB latches the three bytes, so that R13H and R12H belong to it.
		act_latch_[0] = byte_of(actual_, 16);
		act_latch_[1] = byte_of(actual_, 8);
		return byte_of(actual_, 0);
	case HCTL_REG_ACT_VEL_LSB:
		return static_cast<std::uint8_t>(actual_vel_ & 0xFF);
	case HCTL_REG_ACT_VEL_MSB:
		return static_cast<std::uint8_t>((actual_vel_ >> 8) & 0xFF);
	case HCTL_REG_PRESET_MSB:
	case HCTL_REG_PRESET_MID:
	case HCTL_REG_PRESET_LSB:
		illegal("R" + hex(addr) + " is write-only; read returns " +
			hex(params_.unreadable_value));
		return params_.unreadable_value;
	default:
		if (addr < 64 && plain_rw(addr)) {
			return regs_[addr];
		}
		illegal("R" + hex(addr) + " is not a register; read returns " +
			hex(params_.unreadable_value));
		return params_.unreadable_value;
	}
}

void hctl1100::set_bus_pins(const bus_pins &p)
{
	const bus_pins old = pins_;
	// Field by field: callers build p byte by byte on the stack, and a whole-struct copy
	// (one 4-byte load) of just-stored bytes stalls on store forwarding, which made this the
	// hottest function of a run.
	pins_.ad = p.ad;
	pins_.ale = p.ale;
	pins_.cs_n = p.cs_n;
	pins_.oe_n = p.oe_n;
	pins_.rw = p.rw;
	if (old.ale && !p.ale) {
		addr_latch_ = p.ad;
	}
	if (!old.cs_n && p.cs_n) {
		if (!p.rw) {
			write_reg(addr_latch_, p.ad);
		} else {
			out_latch_ = read_reg(addr_latch_);
		}
	}
	if (old.oe_n && !p.oe_n && !p.cs_n && p.rw) {
		out_latch_ = read_reg(addr_latch_);
	}
}

// ---- encoder -------------------------------------------------------------------------------

void hctl1100::set_encoder(bool cha, bool chb)
{
	if (cha != enc_in_a_ || chb != enc_in_b_) {
		enc_in_a_ = cha;
		enc_in_b_ = chb;
		enc_stable_ = 0;
	}
}

void hctl1100::inject_counts(std::int32_t delta)
{
	actual_ = wrap24(std::int64_t{actual_} + delta);
}

void hctl1100::encoder_accept(bool a, bool b)
{
	const int d = (quad_pos(a, b) - quad_pos(enc_a_, enc_b_) + 4) % 4;
	enc_a_ = a;
	enc_b_ = b;
	if (d == 1) {
		actual_ = wrap24(std::int64_t{actual_} + 1);
	} else if (d == 3) {
		actual_ = wrap24(std::int64_t{actual_} - 1);
	} else if (d == 2) {
		++encoder_errors_;
		log("encoder: both channels changed at once; no count");
	}
}

// ---- time ----------------------------------------------------------------------------------

void hctl1100::advance_clock(std::uint64_t clocks)
{
	const std::uint32_t pwm_period = params_.pwm_period_clocks;
	while (clocks > 0) {
		const std::uint32_t period = sample_period_clocks();
		std::uint64_t step = clocks;
		step = std::min<std::uint64_t>(step,
					       period > sample_clock_ ? period - sample_clock_ : 1);
		step = std::min<std::uint64_t>(step, pwm_period - pwm_clock_);
		const bool enc_pending = enc_in_a_ != enc_a_ || enc_in_b_ != enc_b_;
		if (enc_pending && enc_stable_ < params_.encoder_filter_clocks) {
			step = std::min<std::uint64_t>(step,
						       params_.encoder_filter_clocks - enc_stable_);
		}

		// Pulse is high for the first pwm_duty_ clocks of each PWM period.
		const std::uint64_t from = pwm_clock_;
		const std::uint64_t to = from + step;
		const std::uint64_t hi_end = std::min<std::uint64_t>(to, pwm_duty_);
		const std::uint64_t high = hi_end > from ? hi_end - from : 0;
		signed_pulse_clocks_ +=
		    sign_ ? -static_cast<std::int64_t>(high) : static_cast<std::int64_t>(high);
		pulse_ = to < pwm_duty_;

		clock_ += step;
		clocks -= step;
		pwm_clock_ = static_cast<std::uint32_t>(to);
		sample_clock_ += static_cast<std::uint32_t>(step);

		if (enc_pending) {
			enc_stable_ += static_cast<std::uint32_t>(step);
			if (enc_stable_ >= params_.encoder_filter_clocks) {
				encoder_accept(enc_in_a_, enc_in_b_);
			}
		}
		if (pwm_clock_ >= pwm_period) {
			pwm_clock_ = 0;
			const bool neg = pwm_cmd_ < 0;
			const std::uint32_t mag = std::min<std::uint32_t>(
			    static_cast<std::uint32_t>(std::abs(pwm_cmd_)), params_.pwm_full_scale);
			std::uint32_t duty = static_cast<std::uint32_t>(
			    std::uint64_t{mag} * pwm_period / params_.pwm_full_scale);
			if (mag != 0 && neg != sign_) {
				sign_ = neg;
				if (status_low_ & 0x01u) {
					inhibit_left_ = params_.sign_inhibit_periods;
				}
			}
			if (inhibit_left_ > 0) {
				--inhibit_left_;
				duty = 0;
			}
			pwm_duty_ = duty;
			pulse_ = duty > 0;
		}
		if (sample_clock_ >= period) {
			sample_clock_ = 0;
			do_sample();
		}
	}
}

void hctl1100::step_samples(std::uint32_t n)
{
	for (std::uint32_t i = 0; i < n; ++i) {
		const std::uint32_t period = sample_period_clocks();
		advance_clock(period > sample_clock_ ? period - sample_clock_ : 1);
	}
}

std::int64_t hctl1100::round_div(std::int64_t num, std::int64_t den) const
{
	switch (params_.rounding) {
	case hctl_rounding::floor: {
		std::int64_t q = num / den;
		if ((num % den != 0) && ((num < 0) != (den < 0))) {
			--q;
		}
		return q;
	}
	case hctl_rounding::nearest: {
		const std::int64_t n2 = num * 2 + den;
		std::int64_t q = n2 / (2 * den);
		if ((n2 % (2 * den) != 0) && (n2 < 0)) {
			--q;
		}
		return q;
	}
	case hctl_rounding::toward_zero:
	default:
		return num / den;
	}
}

void hctl1100::set_mc(std::int64_t mc)
{
	mc_ = static_cast<std::int32_t>(std::clamp<std::int64_t>(mc, -128, 127));
	if (params_.pwm_follows_mc) {
		pwm_cmd_ = mc_;
	}
}

void hctl1100::run_filter(std::int32_t x)
{
	// MC(n) = (K/4) X(n) - (A/256)(K/4) X(n-1) - (B/256) MC(n-1), scaled by 1024.
	const std::int64_t k = regs_[HCTL_REG_FILTER_K];
	const std::int64_t a = regs_[HCTL_REG_FILTER_A];
	const std::int64_t b = regs_[HCTL_REG_FILTER_B];
	const std::int64_t num = k * (256 * std::int64_t{x} - a * x_prev_) - 4 * b * mc_prev_;
	const std::int64_t mc = round_div(num, 1024);
	x_prev_ = x;
	mc_prev_ =
	    params_.store_clamped_mc
		? static_cast<std::int32_t>(std::clamp<std::int64_t>(mc, -128, 127))
		: static_cast<std::int32_t>(std::clamp<std::int64_t>(mc, -(1 << 24), 1 << 24));
	set_mc(mc);
}

void hctl1100::profile_step()
{
	const std::int64_t final_q8 =
	    std::int64_t{sext24(regs_[HCTL_REG_FINAL_MSB], regs_[HCTL_REG_FINAL_MID],
				regs_[HCTL_REG_FINAL_LSB])} *
	    256;
	const std::int64_t acc =
	    (std::int64_t{regs_[HCTL_REG_ACCEL_MSB]} << 8) | regs_[HCTL_REG_ACCEL_LSB];
	const std::int64_t vmax = std::int64_t{regs_[HCTL_REG_MAX_VEL] & 0x7F} << 8;
	const std::int64_t dist = final_q8 - prof_pos_q8_;
	const std::int64_t rem = dist < 0 ? -dist : dist;
	if (rem != 0 && acc > 0) {
		// [INF] decelerate once the stopping distance v^2/(2a) reaches what is left.
		if (prof_vel_q8_ * prof_vel_q8_ >= 2 * acc * rem) {
			prof_vel_q8_ = std::max(prof_vel_q8_ - acc, acc);
		} else if (prof_vel_q8_ < vmax) {
			prof_vel_q8_ = std::min(prof_vel_q8_ + acc, vmax);
		} else if (prof_vel_q8_ > vmax) {
			prof_vel_q8_ = vmax;
		}
	}
	const std::int64_t step = std::min(prof_vel_q8_, rem);
	prof_pos_q8_ += dist < 0 ? -step : step;
	if (prof_pos_q8_ == final_q8) {
		// The last position command: F0 clears, the chip holds the final position.
		cmd_pos_ = wrap24(final_q8 / 256);
		flags_ = static_cast<std::uint8_t>(flags_ & ~0x01u);
		prof_vel_q8_ = 0;
	} else {
		cmd_pos_ = wrap24(prof_pos_q8_ >> 8);
	}
}

void hctl1100::integral_step()
{
	const std::int64_t target =
	    std::int64_t{static_cast<std::int8_t>(regs_[HCTL_REG_INT_VEL])} * 256;
	const std::int64_t acc =
	    (std::int64_t{regs_[HCTL_REG_ACCEL_MSB]} << 8) | regs_[HCTL_REG_ACCEL_LSB];
	if (prof_vel_q8_ < target) {
		prof_vel_q8_ = std::min(prof_vel_q8_ + acc, target);
	} else if (prof_vel_q8_ > target) {
		prof_vel_q8_ = std::max(prof_vel_q8_ - acc, target);
	}
	prof_pos_q8_ += prof_vel_q8_;
	cmd_pos_ = wrap24(prof_pos_q8_ >> 8);
}

void hctl1100::do_sample()
{
	++samples_;
	const std::int32_t diff = wrap24(std::int64_t{actual_} - actual_prev_);
	actual_prev_ = actual_;
	sample_vel_ = diff;
	switch (state_) {
	case state::reset:
	case state::init_idle:
		break;
	case state::align:
		// Open loop PHA then the last phase; the commutator outputs are not emulated and
		// the DC motor behind the PWM port gets no drive.
		set_mc(0);
		if (++align_count_ >= 2 * params_.align_samples_per_phase) {
			state_ = state::control;
			flags_ = static_cast<std::uint8_t>(flags_ & ~0x29u);
			cmd_pos_ = actual_;
			last_mode_ = mode::none;
		}
		break;
	case state::control: {
		const mode m = current_mode();
		if (m != last_mode_ && (m == mode::trapezoid || m == mode::integral_velocity)) {
			prof_pos_q8_ = std::int64_t{cmd_pos_} * 256;
			prof_vel_q8_ = 0;
		}
		last_mode_ = m;
		switch (m) {
		case mode::trapezoid:
			profile_step();
			run_filter(wrap24(std::int64_t{cmd_pos_} - actual_));
			break;
		case mode::integral_velocity:
			integral_step();
			run_filter(wrap24(std::int64_t{cmd_pos_} - actual_));
			break;
		case mode::prop_velocity: {
			actual_vel_ = static_cast<std::int16_t>(
			    std::clamp<std::int32_t>(diff, -32768, 32767));
			const std::int64_t cmd = static_cast<std::int16_t>(
			    (regs_[HCTL_REG_CMD_VEL_MSB] << 8) | regs_[HCTL_REG_CMD_VEL_LSB]);
			const std::int64_t k = regs_[HCTL_REG_FILTER_K];
			if (params_.prop_velocity_uses_fraction) {
				set_mc(round_div(k * (cmd - 16 * std::int64_t{actual_vel_}), 64));
			} else {
				const std::int64_t ci = cmd >= 0 ? cmd / 16 : -((-cmd) / 16);
				set_mc(round_div(k * (ci - actual_vel_), 4));
			}
			break;
		}
		case mode::position:
		default:
			run_filter(wrap24(std::int64_t{cmd_pos_} - actual_));
			break;
		}
		break;
	}
	}
}

} // namespace oa::sil::hw
