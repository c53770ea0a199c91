// The host navigation computer of a wire-guided AGV, as the harness simulates it: a pick-up
// that measures the lateral offset of the guide wire (the line y = 0) within +/- range_m and
// loses it beyond, and a line follower that drives both HCTL-1100s through the host's side of
// the bus multiplexer in proportional velocity mode at the scenario's speed, steering by the
// difference of the two wheel velocities.
//
// While the obstacle-avoidance unit holds the drives (the HOST/8031 line selects the 8031),
// the host's side of the bus is cut off and the host waits. When the unit hands the drives
// back, the host looks for the wire: within range it re-initialises both controllers and
// follows again (host_reacquired); otherwise it stops both motors and stays stopped, as a
// stranded AGV does.
//
// Steering: the pick-up sits pickup_x_m ahead of the drive axle; the yaw rate demanded is
// -gain * offset with gain = 1.96 v / pickup_x_m^2 (damping ratio 0.7 of the linearised
// offset dynamics e'' + L k e' + v k e = 0). Each wheel's velocity is held by an outer
// integral loop on the actual positions the host reads back every cycle, since the HCTL-1100's
// proportional velocity mode alone leaves a speed error that depends on the load.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

namespace oa::sil
{

// The host's side of the motor-controller bus: register-level access to chip 0 (HCTL-1100
// "A", the right wheel) and chip 1 ("B", the left wheel).
class hctl_bus
{
      public:
	virtual ~hctl_bus() = default;
	virtual void write(int chip, std::uint8_t addr, std::uint8_t value) = 0;
	virtual std::uint8_t read(int chip, std::uint8_t addr) = 0;
};

// What changed in a host cycle; to_string() gives the name summary.json's events use.
enum class host_event {
	none,	     // nothing changed
	started,     // first cycle: the host initialised the controllers and follows the wire
	handed_over, // the unit took the drives; the host waits
	reacquired,  // the drives came back with the wire in range: following again
	stranded,    // the drives came back (or the first cycle came) with the wire out of range
	lost_wire,   // the wire left the pick-up's range while following
};

// "host_started", "host_handed_over", "host_reacquired", "host_stranded", "host_lost_wire";
// "" for none.
inline const char *to_string(host_event e)
{
	switch (e) {
	case host_event::none:
		return "";
	case host_event::started:
		return "host_started";
	case host_event::handed_over:
		return "host_handed_over";
	case host_event::reacquired:
		return "host_reacquired";
	case host_event::stranded:
		return "host_stranded";
	case host_event::lost_wire:
		return "host_lost_wire";
	}
	return "";
}

struct host_params {
	double speed_m_s = 0.1;	 // along the wire
	double range_m = 0.1;	 // the pick-up sees the wire within +/- this
	double pickup_x_m = 0.3; // pick-up ahead of the drive axle
	double max_yaw_rate_rad_s = 0.5;
	std::int64_t cycle_us = 20000;		     // host control period
	double counts_per_m = 10000.0 / 0.244140625; // quadrature counts per metre of wheel travel
	double track_m = 0.367;
	std::int64_t sample_period_ns = 264000; // HCTL-1100 sample time (T = 20h at 2 MHz)
	// Chip of the left and of the right wheel: the listing's motor A (chip 0) is the right
	// wheel, motor B (chip 1) the left.
	std::array<int, 2> chip_of_wheel{{1, 0}};
	double speed_loop_gain = 15.0; // outer loop: command correction per velocity error, 1/s
	// Filter written when the host (re)initialises the controllers: the thesis values.
	std::uint8_t gain_k = 0x05;
	std::uint8_t pole_b = 0x40;
	std::uint8_t zero_a = 0xE5;
	std::uint8_t sample_timer = 0x20;
};

class host_follower
{
      public:
	enum class state { idle, following, handed_over, stranded };

	explicit host_follower(const host_params &p);

	// The pick-up: the offset of the wire from the pick-up's lateral axis, + when the vehicle
	// is left of the wire, or nothing when the wire is out of range. pickup_y_m is the
	// pick-up's true lateral coordinate (world y; the wire is y = 0).
	std::optional<double> measure(double pickup_y_m) const;

	// One host cycle at simulated time now_us (call every cycle_us). host_has_bus: the
	// HOST/8031 line gives the host the controllers. Returns what changed (host_event::none
	// when nothing did).
	host_event step(std::int64_t now_us, bool host_has_bus, double pickup_y_m, hctl_bus &bus);

	state current_state() const
	{
		return state_;
	}
	std::int64_t reacquired_us() const
	{
		return reacquired_us_;
	}
	const host_params &params() const
	{
		return p_;
	}
	// Velocity command last written to each chip (index: chip), 12.4 counts per sample.
	std::array<int, 2> command_q4() const
	{
		return cmd_q4_;
	}

      private:
	void init_chips(hctl_bus &bus);
	void write_velocity(hctl_bus &bus, int chip, int q4);
	std::int32_t read_position(hctl_bus &bus, int chip);
	void stop(hctl_bus &bus);

	host_params p_;
	state state_ = state::idle;
	std::int64_t reacquired_us_ = -1;
	std::int64_t last_us_ = -1;
	std::array<std::int32_t, 2> last_pos_{};
	std::array<double, 2> trim_{}; // outer-loop correction, counts per sample
	std::array<int, 2> cmd_q4_{};
};

} // namespace oa::sil
