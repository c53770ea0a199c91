// libFuzzer target: the firmware's terminal key handling (fw/app: the boot dialogue, the
// learning sequence, the key switch in every state) on the sil board with the motor-board
// emulator behind the PIA, as the harness's rig (sil/sim/rig.hpp) wires it. Each input byte arrives
// on the serial line and the firmware steps 1 ms (a frame every 25 ms: bare floor, or with
// the obstacle code in mid view when the byte's top bit is set). Nothing may crash or trip
// the sanitizers, and the drive-power relay must follow the latch: open in FAULT / HALTED once
// the stop reads back, closed while the host drives (SCAN).
extern "C" {
#include "oa/app.h"
#include "oa_board_sil.h"
}

#include "hw/motor_board.hpp"
#include "hw/pia_adapter.hpp"

#include <cstdint>
#include <vector>

namespace
{

const std::vector<uint8_t> &frame(bool obstacle)
{
	static std::vector<uint8_t> bare, code;
	if (bare.empty()) {
		bare.resize(256u * 256u);
		code.resize(256u * 256u);
		for (unsigned r = 0; r < 256; r++) {
			for (unsigned c = 0; c < 256; c++) {
				const auto v = static_cast<uint8_t>(40 + (c * 30u) / 256u);
				bare[r * 256u + c] = v;
				const unsigned ph = (c - 96u) % 16u;
				code[r * 256u + c] =
				    r >= 200 && c >= 96 && c < 160
					? static_cast<uint8_t>(
					      60 + ((ph == 0 || ph == 1 || ph == 5 || ph == 6) ? 150
											       : 0))
					: v;
			}
		}
	}
	return obstacle ? code : bare;
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
	if (size > 256) {
		return 0; /* keep each run short: the dialogue needs a few dozen keys */
	}
	oa::sil::hw::motor_board mb;
	static oa_board_sil sb;
	const oa_pia downstream = oa::sil::hw::make_pia(mb);
	if (oa_board_sil_init(&sb, &downstream, nullptr, nullptr) != 0) {
		__builtin_trap();
	}
	static oa_app_cfg cfg;
	oa_app_cfg_default(&cfg); /* boot dialogue on: the learning-sequence offer at reset */
	oa_app_board board{oa_board_sil_pia(&sb), oa_board_sil_framestore(&sb),
			   oa_board_sil_serial(&sb)};
	static oa_app app;
	if (oa_app_init(&app, &cfg, &board) != 0) {
		__builtin_trap();
	}
	const oa_output relay = oa_board_sil_drive_relay(&sb);
	(void)oa_app_use_drive_relay(&app, &relay);
	uint32_t now = 0;
	for (std::size_t i = 0; i < size; ++i) {
		if (now % 25000u == 0) {
			(void)oa_board_sil_capture(&sb, frame((data[i] & 0x80u) != 0).data());
		}
		(void)oa_board_sil_serial_feed(&sb, data[i]);
		oa_board_sil_tick(&sb, now);
		(void)oa_app_step(&app, now);
		while (oa_board_sil_serial_take(&sb) >= 0) {
		}
		mb.advance_clock(2000); /* 1 ms at 2 MHz */
		now += 1000u;
		const oa_app_state st = oa_app_get_state(&app);
		if ((st == OA_APP_STATE_FAULT || st == OA_APP_STATE_HALTED) &&
		    oa_app_stop_verified(&app) && sb.drive_power) {
			__builtin_trap(); /* latched and still: the drives must have no power */
		}
		if (st == OA_APP_STATE_SCAN && !sb.drive_power) {
			__builtin_trap(); /* the host drives: with power */
		}
	}
	return 0;
}
