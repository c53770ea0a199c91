// The rig: the real firmware (fw/app) on the sil board (fw/boards/sil), the board's PIA wired
// to the motor-board emulator (sil/hw: 8255, HOST/8031 mux, two HCTL-1100s, two DC drives),
// its digitiser fed by a camera, its serial port a pair of byte queues. Built here and only
// here: the lock-step loop (sim.cpp), oa-sil calibrate and the tools use it. The replay engine
// (sil/telemetry/replay.hpp) puts the same firmware (make_firmware) on a board whose PIA
// serves the log instead of the motor board.
//
// The rig holds no clock: its owner steps it on the one simulated clock, in the order
// firmware (step_firmware) then motors (motors().advance_clock).
#pragma once

#include "camera/camera.hpp"
#include "hw/motor_board.hpp"
#include "sim/firmware.hpp"

extern "C" {
#include "oa_board_sil.h"
}

#include <cstdint>
#include <memory>
#include <string>

namespace oa::sil
{

// The motor board of a vehicle of the scenario's kind: motors stepped once per PWM period
// (the duty then averages exactly over each step), the gear ratio and encoder of `vp`.
struct vehicle_params;
hw::motor_board_params rig_motor_board_params(const vehicle_params &vp);

class rig
{
      public:
	// The firmware, configured by `cfg` (firmware_config(); errors name `cfg.source`), on a
	// sil board wired to a motor board built from `mbp`. `tap` (may be null) receives every
	// record of the board's I/O tap, with `tap_ctx`.
	rig(const hw::motor_board_params &mbp, const firmware_config &cfg,
	    oa_board_sil_tap_fn tap = nullptr, void *tap_ctx = nullptr);
	rig(const rig &) = delete;
	rig &operator=(const rig &) = delete;

	// The digitiser: offers a camera frame to the frame store (dropped while frozen).
	// Returns true when the store took it.
	bool offer_frame(const frame &fr);
	// The same for 256 x 256 pixels, row-major, row 0 at the top.
	bool offer_frame(const std::uint8_t *px);
	// The same when only rows row0 .. row0 + rows - 1 of `fr` can differ from the frame the
	// store holds (oa_board_sil_capture_rows(): the other rows are not copied).
	bool offer_frame_rows(const frame &fr, int row0, int rows);
	// The firmware holds the frame store (a frame offered now would be dropped).
	bool frozen() const;
	// One firmware step at now_us: the TICK record on the tap, then oa_app_step().
	void step_firmware(std::uint32_t now_us);
	// Serial port: queue a byte for the firmware (false: the receive queue is full); take the
	// oldest byte it sent (-1: none).
	bool serial_feed(std::uint8_t byte);
	// The guidance sensor's reading the board gives the firmware (the host's pick-up): the
	// wire within range, and the pick-up's offset from it, mm, + when left of it.
	void set_guidance(bool detected, int offset_mm);
	int serial_take();

	// Injected faults (sil/sim/faults.hpp). The bumper's contact; the unit's power: off, the
	// firmware is not stepped (step_firmware does nothing) and the 8255 is held in reset;
	// on again, the firmware restarts on the same board (after clobber_ram() for a
	// brown-out). corrupt_nv flips seeded bits of the flash page.
	void set_bumper(bool contact);
	void power_off();
	void power_on(bool clobber_ram, std::uint64_t seed);
	bool powered() const
	{
		return powered_;
	}
	void corrupt_nv(std::uint64_t seed);

	hw::motor_board &motors()
	{
		return *mb_;
	}
	const hw::motor_board &motors() const
	{
		return *mb_;
	}
	firmware &fw()
	{
		return *fw_;
	}
	const firmware &fw() const
	{
		return *fw_;
	}

      private:
	std::unique_ptr<hw::motor_board> mb_;
	std::unique_ptr<oa_board_sil> board_; // 66 KB, mostly the frame store
	std::unique_ptr<firmware> fw_;
	bool powered_ = true;
};

} // namespace oa::sil
