// The rig (sil/sim/rig.hpp): the firmware on the sil board over the motor-board emulator.
#include "sim/rig.hpp"

#include <algorithm>

#include "hw/pia_adapter.hpp"
#include "world/vehicle.hpp"

#include <stdexcept>

namespace oa::sil
{

namespace
{
constexpr std::uint32_t motor_chunk_clocks = 100; // one PWM period of the HCTL-1100
} // namespace

hw::motor_board_params rig_motor_board_params(const vehicle_params &vp)
{
	hw::motor_board_params mbp;
	mbp.chunk_clocks = motor_chunk_clocks;
	mbp.motor.gear_ratio = vp.gear_ratio;
	mbp.motor.encoder_lines = static_cast<int>(vp.encoder_counts_per_rev / 4.0 + 0.5);
	return mbp;
}

rig::rig(const hw::motor_board_params &mbp, const firmware_config &cfg, oa_board_sil_tap_fn tap,
	 void *tap_ctx)
    : mb_(std::make_unique<hw::motor_board>(mbp)), board_(std::make_unique<oa_board_sil>())
{
	const oa_pia downstream = hw::make_pia(*mb_);
	if (oa_board_sil_init(board_.get(), &downstream, tap, tap_ctx) != 0) {
		throw std::logic_error("rig: the sil board did not initialise");
	}
	fw_ = make_firmware(board_.get(), cfg);
	// the drive-power relay is open until the firmware closes it (its first step)
	mb_->set_drive_power(board_->drive_power);
}

bool rig::offer_frame(const frame &fr)
{
	return offer_frame(fr.px.data());
}

bool rig::offer_frame(const std::uint8_t *px)
{
	return oa_board_sil_capture(board_.get(), px) == 0;
}

bool rig::offer_frame_rows(const frame &fr, int row0, int rows)
{
	return oa_board_sil_capture_rows(board_.get(), fr.px.data(),
					 static_cast<std::uint16_t>(row0),
					 static_cast<std::uint16_t>(rows)) == 0;
}

bool rig::frozen() const
{
	return oa_board_sil_is_frozen(board_.get());
}

void rig::set_bumper(bool contact)
{
	oa_board_sil_set_bumper(board_.get(), contact);
}

void rig::power_off()
{
	powered_ = false;
	mb_->reset_pia();
	// the relay's coil loses the unit's power: the drives' supply opens (fail safe)
	board_->drive_power = false;
	mb_->set_drive_power(false);
}

void rig::power_on(bool clobber_ram, std::uint64_t seed)
{
	if (clobber_ram) {
		fw_->clobber_ram(seed);
	}
	// the 8255 leaves reset with the CPU; the firmware's init writes its mode word
	mb_->reset_pia();
	fw_->restart();
	powered_ = true;
}

void rig::corrupt_nv(std::uint64_t seed)
{
	for (std::size_t i = 0; i < sizeof board_->nv; ++i) {
		seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
		if ((seed >> 60) == 0) { // about one byte in 16
			board_->nv[i] ^= static_cast<std::uint8_t>(1u << ((seed >> 40) & 7u));
		}
	}
	board_->nv[0] ^= 0x01; // at least one bit, whatever the draws
}

void rig::step_firmware(std::uint32_t now_us)
{
	if (!powered_) {
		return;
	}
	oa_board_sil_tick(board_.get(), now_us);
	fw_->step(now_us);
	mb_->set_drive_power(board_->drive_power);
}

void rig::set_guidance(bool detected, int offset_mm)
{
	oa_board_sil_set_guidance(board_.get(), detected,
				  static_cast<std::int16_t>(std::clamp(offset_mm, -32768, 32767)));
}

bool rig::serial_feed(std::uint8_t byte)
{
	return oa_board_sil_serial_feed(board_.get(), byte) == 0;
}

int rig::serial_take()
{
	const int c = oa_board_sil_serial_take(board_.get());
	return c >= 0 ? c : -1;
}

} // namespace oa::sil
