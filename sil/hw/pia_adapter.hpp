// The seam between the firmware and the motor-board emulator: an oa_pia_ops table whose
// write/read are the 8031's bus cycles on motor_board's PIA. Header-only; include it from code
// that links oa_fw (for oa/pia.h). The firmware cannot tell this from the real board.
#pragma once

extern "C" {
#include "oa/pia.h"
}

#include "hw/motor_board.hpp"

namespace oa::sil::hw
{

inline void pia_adapter_write(void *ctx, enum oa_pia_port port, std::uint8_t value)
{
	static_cast<motor_board *>(ctx)->cpu_write(static_cast<unsigned>(port), value);
}

inline std::uint8_t pia_adapter_read(void *ctx, enum oa_pia_port port)
{
	return static_cast<motor_board *>(ctx)->cpu_read(static_cast<unsigned>(port));
}

inline constexpr oa_pia_ops pia_adapter_ops{pia_adapter_write, pia_adapter_read};

// An oa_pia for the firmware, bound to @p board (which must outlive it).
inline oa_pia make_pia(motor_board &board)
{
	return oa_pia{&pia_adapter_ops, &board};
}

} // namespace oa::sil::hw
