// The firmware's serial port as a pseudo-terminal.
#include "telemetry/serial_pty.hpp"

#include "telemetry/telemetry.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <termios.h>
#include <unistd.h>

namespace oa::telemetry
{

pty_serial_link::pty_serial_link()
{
	master_ = ::posix_openpt(O_RDWR | O_NOCTTY);
	if (master_ < 0 || ::grantpt(master_) != 0 || ::unlockpt(master_) != 0) {
		const std::string why = std::strerror(errno);
		if (master_ >= 0) {
			::close(master_);
		}
		throw telemetry_error("cannot open a pseudo-terminal for --serial-pty: " + why);
	}
	char name[128] = {};
	if (::ptsname_r(master_, name, sizeof name) != 0) {
		::close(master_);
		throw telemetry_error("cannot name the pseudo-terminal for --serial-pty");
	}
	path_ = name;
	slave_ = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK);
	if (slave_ < 0) {
		const std::string why = std::strerror(errno);
		::close(master_);
		throw telemetry_error("cannot open " + path_ + ": " + why);
	}
	termios t{};
	if (::tcgetattr(slave_, &t) == 0) {
		::cfmakeraw(&t);
		::cfsetispeed(&t, B4800); /* the thesis' line: 4800 baud, 8N1 (cosmetic on a pty) */
		::cfsetospeed(&t, B4800);
		::tcsetattr(slave_, TCSANOW, &t);
	}
	::fcntl(master_, F_SETFL, ::fcntl(master_, F_GETFL) | O_NONBLOCK);
}

pty_serial_link::~pty_serial_link()
{
	if (slave_ >= 0) {
		::close(slave_);
	}
	if (master_ >= 0) {
		::close(master_);
	}
}

int pty_serial_link::receive()
{
	unsigned char c = 0;
	const ssize_t n = ::read(master_, &c, 1);
	return n == 1 ? static_cast<int>(c) : -1;
}

void pty_serial_link::send(std::uint8_t byte)
{
	if (::write(master_, &byte, 1) != 1) {
		++dropped_;
	}
}

} // namespace oa::telemetry
