// The processor-time model (sil/sim/timing.hpp).
#include "sim/timing.hpp"

#include <algorithm>

namespace oa::sil
{

namespace
{
// The listing's wait25ms: 50 x 255 DJNZ (2 machine cycles each) and the outer loop's
// MOV + DJNZ (3 machine cycles) 50 times.
constexpr std::int64_t wait25ms_cycles = 50 * 255 * 2 + 50 * 3;
constexpr std::int64_t clocks_per_machine_cycle = 12;
constexpr std::int64_t bits_per_byte = 10; // 8N1: start, 8 data, stop
} // namespace

timing_params scenario_timing(const scenario &sc)
{
	timing_params p;
	if (sc.timing == "modern") {
		return p;
	}
	if (sc.timing != "8031") {
		throw scenario_error(sc.source + ": timing: unknown timing model '" + sc.timing +
				     "' (modern, 8031)");
	}
	const auto cycles_ns = [&](std::int64_t cycles) {
		return cycles * clocks_per_machine_cycle * 1000000000 / sc.timing_clock_hz;
	};
	p.processor = true;
	p.scan_ns = cycles_ns(sc.timing_scan_cycles);
	p.wait_ns = cycles_ns(wait25ms_cycles);
	p.byte_ns = bits_per_byte * 1000000000 / sc.timing_baud;
	p.report_bytes = sc.timing_report_bytes;
	p.triplescan = sc.timing_triplescan != 0;
	return p;
}

bool processor_time::may_capture(std::int64_t t_us, bool fw_scanning) const
{
	return p_.processor && fw_scanning && !held_ && t_us * 1000 >= busy_until_ns_;
}

void processor_time::captured(std::int64_t t_us, bool completes_poll, bool past_listing)
{
	held_ = true;
	offered_ = false;
	free_ = p_.triplescan && past_listing;
	release_ns_ = t_us * 1000 + (free_ ? 0 : p_.scan_ns) +
		      (completes_poll ? p_.report_bytes * p_.byte_ns : 0);
}

bool processor_time::release_due(std::int64_t t_us) const
{
	return held_ && !offered_ && t_us * 1000 >= release_ns_;
}

void processor_time::offered(int scans)
{
	offered_ = true;
	scans_at_offer_ = scans;
}

void processor_time::after_step(std::int64_t t_us, int scans, int serial_bytes)
{
	if (!p_.processor) {
		return;
	}
	const std::int64_t now_ns = t_us * 1000;
	if (held_ && offered_) {
		// the step after the offer scanned it (or left the scanning states: the frame
		// stays in the store, and the next capture waits for the processor as usual)
		held_ = false;
		if (scans != scans_at_offer_ && !free_) {
			busy_until_ns_ = std::max(busy_until_ns_, now_ns) + p_.wait_ns;
		}
	}
	if (serial_bytes > 0) {
		busy_until_ns_ = std::max(busy_until_ns_, now_ns) + serial_bytes * p_.byte_ns;
	}
}

} // namespace oa::sil
