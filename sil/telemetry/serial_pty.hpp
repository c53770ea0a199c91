// The firmware's serial port as a pseudo-terminal (oa-sil run --serial-pty): the host
// terminal of the thesis (appendix 2) becomes tools/oa-term, screen or picocom on the pty's
// slave side. Raw 8-bit line, no echo, no CR/LF translation. The harness keeps the slave open
// itself, so a terminal can attach, leave and attach again; what the firmware sent while no
// terminal was attached waits in the pty's buffer (about 4 KiB, then bytes are dropped).
// Input from the pty goes only to the firmware's serial port, as a terminal's would.
#pragma once

#include "sim/sim.hpp"

#include <cstdint>
#include <string>

namespace oa::telemetry
{

class pty_serial_link final : public oa::sil::serial_link
{
      public:
	// Opens a new pty; throws telemetry_error (telemetry.hpp) when the system has none left.
	pty_serial_link();
	~pty_serial_link() override;
	pty_serial_link(const pty_serial_link &) = delete;
	pty_serial_link &operator=(const pty_serial_link &) = delete;

	// The path a terminal opens (/dev/pts/N).
	const std::string &path() const
	{
		return path_;
	}
	// The next byte a terminal typed, or -1 when none is waiting. Never blocks.
	int receive() override;
	// Passes a byte the firmware sent to the terminal; dropped if the pty buffer is full.
	void send(std::uint8_t byte) override;
	// Bytes dropped because no terminal read them in time.
	std::uint64_t dropped() const
	{
		return dropped_;
	}

      private:
	int master_ = -1;
	int slave_ = -1; // held open so the master never sees a hang-up
	std::string path_;
	std::uint64_t dropped_ = 0;
};

} // namespace oa::telemetry
