#include "host/host.hpp"

#include <algorithm>
#include <cmath>

namespace oa::sil
{

namespace
{
// HCTL-1100 registers (shared reference hctl1100-8255.md, section 1.2)
constexpr std::uint8_t reg_flags = 0x00;
constexpr std::uint8_t reg_pc = 0x05;
constexpr std::uint8_t reg_sample_timer = 0x0F;
constexpr std::uint8_t reg_actual_msb = 0x12;
constexpr std::uint8_t reg_actual_mid = 0x13;
constexpr std::uint8_t reg_actual_lsb = 0x14;
constexpr std::uint8_t reg_zero_a = 0x20;
constexpr std::uint8_t reg_pole_b = 0x21;
constexpr std::uint8_t reg_gain_k = 0x22;
constexpr std::uint8_t reg_vel_lsb = 0x23;
constexpr std::uint8_t reg_vel_msb = 0x24;
constexpr std::uint8_t pc_init_idle = 0x01;
constexpr std::uint8_t pc_control = 0x03;
constexpr std::uint8_t flag_set = 0x08;
} // namespace

host_follower::host_follower(const host_params &p) : p_(p)
{
}

std::optional<double> host_follower::measure(double pickup_y_m) const
{
	if (std::fabs(pickup_y_m) > p_.range_m) {
		return std::nullopt;
	}
	return pickup_y_m;
}

void host_follower::init_chips(hctl_bus &bus)
{
	for (int c = 0; c < 2; ++c) {
		bus.write(c, reg_pc, pc_init_idle);
		bus.write(c, reg_sample_timer, p_.sample_timer);
		bus.write(c, reg_zero_a, p_.zero_a);
		bus.write(c, reg_pole_b, p_.pole_b);
		bus.write(c, reg_gain_k, p_.gain_k);
		for (std::uint8_t f : {0, 2, 3, 4, 5}) {
			bus.write(c, reg_flags, f); // clear F0, F2, F3, F4, F5
		}
		bus.write(c, reg_flags, flag_set | 3u); // F3: proportional velocity
		write_velocity(bus, c, 0);
		bus.write(c, reg_pc, pc_control);
		last_pos_[static_cast<size_t>(c)] = read_position(bus, c);
		trim_[static_cast<size_t>(c)] = 0.0;
	}
}

void host_follower::write_velocity(hctl_bus &bus, int chip, int q4)
{
	q4 = std::max(-32768, std::min(32767, q4));
	const auto u = static_cast<std::uint16_t>(static_cast<std::int16_t>(q4));
	bus.write(chip, reg_vel_lsb, static_cast<std::uint8_t>(u & 0xFFu));
	bus.write(chip, reg_vel_msb, static_cast<std::uint8_t>(u >> 8));
	cmd_q4_[static_cast<size_t>(chip)] = q4;
}

std::int32_t host_follower::read_position(hctl_bus &bus, int chip)
{
	const std::uint32_t lsb = bus.read(chip, reg_actual_lsb); // latches all three
	const std::uint32_t mid = bus.read(chip, reg_actual_mid);
	const std::uint32_t msb = bus.read(chip, reg_actual_msb);
	std::uint32_t v = (msb << 16) | (mid << 8) | lsb;
	if (v & 0x800000u) {
		v |= 0xFF000000u;
	}
	return static_cast<std::int32_t>(v);
}

void host_follower::stop(hctl_bus &bus)
{
	for (int c = 0; c < 2; ++c) {
		write_velocity(bus, c, 0);
		bus.write(c, reg_pc, pc_init_idle); // halt: motor command 0
	}
}

host_event host_follower::step(std::int64_t now_us, bool host_has_bus, double pickup_y_m,
			       hctl_bus &bus)
{
	const std::optional<double> offset = measure(pickup_y_m);
	const host_event ev = host_event::none;
	switch (state_) {
	case state::idle:
		if (!host_has_bus) {
			// the unit took the drives before the host's first cycle
			state_ = state::handed_over;
			return host_event::handed_over;
		}
		if (!offset) {
			state_ = state::stranded;
			stop(bus);
			return host_event::stranded;
		}
		init_chips(bus);
		state_ = state::following;
		last_us_ = now_us;
		return host_event::started;
	case state::handed_over:
		if (!host_has_bus) {
			return ev;
		}
		if (!offset) {
			state_ = state::stranded;
			stop(bus);
			return host_event::stranded;
		}
		init_chips(bus);
		state_ = state::following;
		reacquired_us_ = now_us;
		last_us_ = now_us;
		return host_event::reacquired;
	case state::stranded:
		return ev;
	case state::following:
		break;
	}
	if (!host_has_bus) {
		state_ = state::handed_over;
		return host_event::handed_over;
	}
	if (!offset) {
		state_ = state::stranded;
		stop(bus);
		return host_event::lost_wire;
	}
	// steering
	const double v = p_.speed_m_s;
	const double k = 1.96 * v / (p_.pickup_x_m * p_.pickup_x_m);
	double w = -k * *offset;
	w = std::max(-p_.max_yaw_rate_rad_s, std::min(p_.max_yaw_rate_rad_s, w));
	const double target_m_s[2] = {v - 0.5 * w * p_.track_m, v + 0.5 * w * p_.track_m};
	const double sample_s = static_cast<double>(p_.sample_period_ns) * 1e-9;
	const double dt_s = static_cast<double>(now_us - last_us_) * 1e-6;
	last_us_ = now_us;
	for (int wheel = 0; wheel < 2; ++wheel) {
		const int c = p_.chip_of_wheel[static_cast<size_t>(wheel)];
		const auto i = static_cast<size_t>(c);
		const std::int32_t pos = read_position(bus, c);
		const double target =
		    target_m_s[wheel] * p_.counts_per_m * sample_s; // counts/sample
		if (dt_s > 0.0) {
			const double measured =
			    static_cast<double>(pos - last_pos_[i]) / (dt_s / sample_s);
			trim_[i] += p_.speed_loop_gain * dt_s * (target - measured);
			trim_[i] = std::max(-8.0, std::min(8.0, trim_[i]));
		}
		last_pos_[i] = pos;
		write_velocity(bus, c, static_cast<int>(std::lround(16.0 * (target + trim_[i]))));
	}
	return ev;
}

} // namespace oa::sil
