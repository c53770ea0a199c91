// Cycle-level emulator of the HP/Agilent/Avago HCTL-1100 general-purpose motion-control IC,
// written from the shared reference hctl1100-8255.md (never from the firmware driver).
//
// Time advances only in advance_clock(n) (n periods of the chip's clock); every bus access
// happens between clock periods, at no cost in emulated time. The emulator is deterministic:
// the same calls give the same outputs.
//
// What is emulated:
//   - the register file with the data sheet's access rules and latching (R0EH latches the
//     command position, R14H read latches the actual position, R13H write clears it, R17H
//     presets only in Init/Idle, read-only and reserved registers);
//   - the program counter states Reset -> Init/Idle -> Align -> Control, flags F0-F5, the
//     control mode chosen by F0/F3/F5, the status register (bits 2-0, F0, F1, STOP, LIMIT);
//   - one sample every t = 16(T+1) clocks: position, proportional velocity, integral velocity
//     and trapezoidal profile control through D(z) = (K/4)(z - A/256)/(z + B/256);
//   - the 24-bit quadrature counter fed by CHA/CHB levels through the 3-clock state filter, or
//     by counts injected directly; the counter increments when channel B leads channel A;
//   - the 8-bit motor-command port (two's complement + 80h), unipolar mode (F2), and the PWM
//     Pulse/Sign pins with sign-reversal inhibit;
//   - the host bus, as pins (AD0-7, ALE, CS, OE, R/W) or as register-level bus_write/bus_read.
//
// Every behaviour the reference tags [MEM] (recalled, unconfirmed) or [INF] (inferred) is a
// field of hctl1100_params with the reference's best guess as its default; see there. The
// commutator registers are stored but the commutator outputs PHA-PHD are not emulated.
//
// Illegal accesses never crash: they are ignored (or applied, where the reference says so),
// counted, and logged in events() with the clock at which they happened.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace oa::sil::hw
{

// How the filter output is brought back to an integer [INF: the data sheet's word widths and
// rounding are unconfirmed, reference section 5 item 7].
enum class hctl_rounding { toward_zero, floor, nearest };

struct hctl1100_params {
	// Chip clock, Hz (100 kHz .. 2 MHz; the thesis board runs 2 MHz).
	std::uint32_t clock_hz = 2'000'000;

	// [MEM] register values after a reset (reference section 1.4).
	std::uint8_t reset_sample_timer = 0x40;
	std::uint8_t reset_zero_a = 0xE5;
	std::uint8_t reset_pole_b = 0x00;
	std::uint8_t reset_gain_k = 0x40;
	// [MEM] a soft reset (R05H = 00h) also loads the reset values above and clears the flags
	// and status bits 3-0. The actual-position counter is kept unless the next field says so.
	bool soft_reset_loads_defaults = true;
	// [INF] whether a soft reset clears the actual-position counter (open item 3).
	bool soft_reset_clears_position = false;

	// [MEM] R00H reads back the flags F0-F5 in bits 5-0 (NCAR code masks the read with 0Fh).
	// False: R00H reads unreadable_value.
	bool flag_register_readable = true;
	// [INF] R05H reads back the present state (0 reset, 1 init/idle, 2 align, 3 control).
	// False: it reads unreadable_value.
	bool program_counter_readable = true;
	// [INF] value returned by reads of write-only or reserved registers.
	std::uint8_t unreadable_value = 0x00;

	// [INF] what R05H = 02h/03h does outside Init/Idle (open item 10): false = ignored and
	// logged (the reference's advice); true = obeyed.
	bool pc_outside_idle_obeyed = false;
	// [INF] entering Init/Idle sets the motor command to 0 (80h) and the PWM output to 0
	// (NCAR code uses R05H = 01h as "halt motor").
	bool idle_zeroes_output = true;

	// [INF] filter arithmetic (section 1.6): rounding of the 1/1024-scaled result, and whether
	// the stored MC(n-1) is the clamped (-128..127) output or the unclamped value.
	hctl_rounding rounding = hctl_rounding::toward_zero;
	bool store_clamped_mc = true;
	// [INF] proportional velocity: the 4 fraction bits of the 12.4 command enter Y(n), so
	// MC = (K/4) * (cmd_q12_4 - 16 * actual) / 16. False: the fraction is dropped first.
	bool prop_velocity_uses_fraction = true;

	// [DS] integral velocity: two sequential commands may differ by at most 127. True: a
	// larger step is ignored and logged; false: it is accepted and logged.
	bool reject_integral_velocity_step = true;

	// [MEM] PWM: period in clocks (f_clk/100), and the |R09H| giving 100 % duty (64h).
	std::uint32_t pwm_period_clocks = 100;
	std::uint32_t pwm_full_scale = 100;
	// [MEM] sign-reversal inhibit: PWM periods with Pulse held low after a Sign change.
	std::uint32_t sign_inhibit_periods = 1;
	// [MEM] in the control modes the PWM command is the filter output MC (saturating at
	// pwm_full_scale); false: R09H keeps the host's value in every state.
	bool pwm_follows_mc = true;

	// [DS] the encoder state filter: a level must be stable for this many rising clock edges.
	std::uint32_t encoder_filter_clocks = 3;
	// [DS] align mode: sample periods each phase is energised.
	std::uint32_t align_samples_per_phase = 2048;
};

class hctl1100
{
      public:
	enum class state : std::uint8_t { reset = 0, init_idle = 1, align = 2, control = 3 };
	enum class mode : std::uint8_t {
		none,
		position,
		prop_velocity,
		integral_velocity,
		trapezoid
	};

	struct event {
		std::uint64_t clock;
		std::string what;
	};

	// Host-bus pin levels (true = high). CS, OE are active low; R/W low = write.
	struct bus_pins {
		std::uint8_t ad = 0xFF;
		bool ale = true;
		bool cs_n = true;
		bool oe_n = true;
		bool rw = true;
	};

	explicit hctl1100(const hctl1100_params &p = {});

	// The RESET pin pulsed: registers to their reset values, counter cleared, Init/Idle.
	void hard_reset();

	// --- host bus -----------------------------------------------------------------------
	// Register level: one complete write or read cycle (what a bus with its own glue does).
	void bus_write(std::uint8_t addr, std::uint8_t value);
	std::uint8_t bus_read(std::uint8_t addr);
	// Pin level. Address latched on the falling edge of ALE [MEM]; a write is taken on the
	// rising edge of CS with R/W low [MEM]; the register is fetched into the output latch on
	// the rising edge of CS with R/W high, or when OE falls while CS is low and R/W high [INF:
	// the listing pulses CS before OE]; while OE is low the chip drives AD0-7 with that latch.
	void set_bus_pins(const bus_pins &pins);
	// The byte the chip drives on AD0-7, or nothing when OE is high.
	std::optional<std::uint8_t> ad_out() const
	{
		return pins_.oe_n ? std::nullopt : std::optional<std::uint8_t>(out_latch_);
	}
	// The bus pin levels of the last set_bus_pins(). Every pin action is taken on an edge of
	// ALE, CS or OE, with the AD0-7 and R/W levels of that call: set_bus_pins() with the same
	// ALE, CS, OE and R/W levels again changes nothing, whatever AD0-7 carry.
	const bus_pins &bus_pin_levels() const
	{
		return pins_;
	}

	// --- time -----------------------------------------------------------------------------
	void advance_clock(std::uint64_t clocks);
	// Advances to just after the next sample (at least one clock).
	void step_samples(std::uint32_t n);
	std::uint64_t clock() const
	{
		return clock_;
	}
	std::uint32_t sample_period_clocks() const
	{
		return 16u * (sample_timer_ + 1u);
	}
	std::uint64_t samples() const
	{
		return samples_;
	}

	// --- encoder and pins -----------------------------------------------------------------
	void set_encoder(bool cha, bool chb);
	// Adds counts straight to the counter (the harness's edge-count path, no filter).
	void inject_counts(std::int32_t delta);
	// Active-low LIMIT and STOP inputs (true = pin high = not triggered).
	void set_limit_pin(bool level)
	{
		limit_pin_ = level;
	}
	void set_stop_pin(bool level)
	{
		stop_pin_ = level;
	}

	// --- outputs --------------------------------------------------------------------------
	std::uint8_t motor_command_port() const; // MC0-MC7: internal MC + 80h (or unipolar)
	std::int32_t motor_command() const
	{
		return mc_;
	}
	bool pulse_pin() const
	{
		return pulse_;
	}
	bool sign_pin() const
	{
		return sign_;
	} // high = negative command
	bool profile_pin() const
	{
		return f0();
	}
	// Clocks with Pulse high since the last call, signed by Sign (+ when Sign low).
	std::int64_t take_signed_pulse_clocks();

	// --- inspection (tests, telemetry) ------------------------------------------------------
	state current_state() const
	{
		return state_;
	}
	mode current_mode() const;
	std::uint8_t flags() const
	{
		return flags_;
	}
	std::int32_t actual_position() const
	{
		return actual_;
	}
	std::int32_t command_position() const
	{
		return cmd_pos_;
	}
	// Counts moved during the last sample period (kept in every mode, for telemetry); the
	// chip's own R35H:R34H is computed only in proportional-velocity mode.
	std::int32_t sample_velocity() const
	{
		return sample_vel_;
	}
	std::int16_t actual_velocity_register() const
	{
		return actual_vel_;
	}
	std::int32_t filter_x_prev() const
	{
		return x_prev_;
	}
	std::int32_t filter_mc_prev() const
	{
		return mc_prev_;
	}
	const std::vector<event> &events() const
	{
		return events_;
	}
	unsigned illegal_accesses() const
	{
		return illegal_;
	}
	unsigned encoder_errors() const
	{
		return encoder_errors_;
	}
	const hctl1100_params &params() const
	{
		return params_;
	}

      private:
	bool f0() const
	{
		return (flags_ & 0x01u) != 0;
	}
	void log(const std::string &what);
	void illegal(const std::string &what);
	void load_reset_values();
	void enter_init_idle();
	void write_reg(std::uint8_t addr, std::uint8_t value);
	std::uint8_t read_reg(std::uint8_t addr);
	void do_sample();
	void run_filter(std::int32_t x);
	void set_mc(std::int64_t mc);
	void profile_step();
	void integral_step();
	void encoder_accept(bool a, bool b);
	std::int64_t round_div(std::int64_t num, std::int64_t den) const;

	hctl1100_params params_;
	std::uint64_t clock_ = 0;
	std::uint64_t samples_ = 0;
	std::uint32_t sample_clock_ = 0; // clocks since the last sample
	std::uint32_t pwm_clock_ = 0;	 // clocks into the present PWM period

	state state_ = state::init_idle;
	mode last_mode_ = mode::none;
	std::uint8_t flags_ = 0;
	std::uint8_t status_low_ = 0; // writable bits 2-0
	std::uint8_t regs_[64] = {};  // plain storage of the R/W registers
	std::uint8_t sample_timer_ = 0x40;

	std::int32_t cmd_pos_ = 0;
	std::uint8_t cmd_stage_[2] = {0, 0};
	std::int32_t actual_ = 0;
	std::int32_t actual_prev_ = 0;
	std::uint8_t act_latch_[2] = {0, 0}; // MSB, mid latched by an R14H read
	std::uint8_t preset_stage_[2] = {0, 0};
	std::int16_t actual_vel_ = 0;
	std::int32_t sample_vel_ = 0;

	std::int32_t x_prev_ = 0;
	std::int32_t mc_prev_ = 0;
	std::int32_t mc_ = 0;
	std::int32_t pwm_cmd_ = 0; // present R09H value (two's complement)

	// profile generators, position with 8 fraction bits
	std::int64_t prof_pos_q8_ = 0;
	std::int64_t prof_vel_q8_ = 0;
	std::int32_t int_vel_prev_cmd_ = 0;
	std::uint32_t align_count_ = 0;

	// PWM output
	bool pulse_ = false;
	bool sign_ = false;
	std::uint32_t pwm_duty_ = 0; // clocks high in the present period
	std::uint32_t inhibit_left_ = 0;
	std::int64_t signed_pulse_clocks_ = 0;

	// encoder
	bool enc_a_ = false, enc_b_ = false;	   // accepted levels
	bool enc_in_a_ = false, enc_in_b_ = false; // pin levels
	std::uint32_t enc_stable_ = 0;
	bool limit_pin_ = true, stop_pin_ = true;

	// bus
	bus_pins pins_{};
	std::uint8_t addr_latch_ = 0;
	std::uint8_t out_latch_ = 0;

	std::vector<event> events_;
	unsigned illegal_ = 0;
	unsigned encoder_errors_ = 0;
};

} // namespace oa::sil::hw
