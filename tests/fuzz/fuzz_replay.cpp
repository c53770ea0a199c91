// libFuzzer target: the LCM log reader, the message decoders and `oa-sil replay` (verify_log
// and replay_log into the real firmware on the sil board, bound as a run binds it). Any input
// must replay or end in telemetry_error (log_damaged for a log that is not whole) with a
// one-line message; nothing may crash, and memory stays bounded by the input's size (the run
// uses -rss_limit_mb and -malloc_limit_mb).
#include "scenario/scenario.hpp"
#include "sim/firmware.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/replay.hpp"
#include "telemetry/replay_firmware.hpp"

#include <oa/avoid_t.hpp>
#include <oa/event_t.hpp>
#include <oa/motor_t.hpp>

#include <sys/mman.h>
#include <unistd.h>

#include <cstring>
#include <memory>
#include <string>

namespace
{

void one_line(const char *msg)
{
	if (msg[0] == '\0' || std::strchr(msg, '\n') != nullptr) {
		__builtin_trap();
	}
}

template <typename Msg> void try_decode(const std::vector<uint8_t> &d)
{
	Msg m;
	(void)oa::telemetry::decode(d, m);
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
	static const oa::sil::scenario sc =
	    oa::sil::parse_scenario_text(R"({"name": "fuzz", "camera": "geometric"})", "fuzz");
	static int fd = memfd_create("fuzz_replay", 0);
	static const std::string path = "/proc/self/fd/" + std::to_string(fd);
	if (fd < 0 || ftruncate(fd, 0) != 0 || lseek(fd, 0, SEEK_SET) != 0 ||
	    (size > 0 && write(fd, data, size) != static_cast<ssize_t>(size))) {
		__builtin_trap();
	}
	// every decoder on every record
	try {
		oa::telemetry::log_reader r(path);
		while (auto ev = r.next()) {
			try_decode<oa::fw_io_t>(ev->data);
			try_decode<oa::scan_t>(ev->data);
			try_decode<oa::avoid_t>(ev->data);
			try_decode<oa::event_t>(ev->data);
			try_decode<oa::motor_t>(ev->data);
			try_decode<oa::sim_truth_t>(ev->data);
			try_decode<oa::sim_frame_t>(ev->data);
			oa::fw_io_t io;
			if (oa::telemetry::decode(ev->data, io)) {
				try {
					(void)oa::telemetry::decode_fw_io(io);
				} catch (const oa::telemetry::telemetry_error &e) {
					one_line(e.what());
				}
			}
		}
	} catch (const oa::telemetry::telemetry_error &e) {
		one_line(e.what());
	}
	// the replay, strict and lenient
	for (bool lenient : {false, true}) {
		oa::telemetry::replay_firmware fw(sc);
		oa::telemetry::replay_options opt;
		opt.allow_incomplete = lenient;
		try {
			(void)oa::telemetry::replay_log(path, fw, opt);
		} catch (const oa::telemetry::telemetry_error &e) {
			one_line(e.what());
		}
	}
	return 0;
}
