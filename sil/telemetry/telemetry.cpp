// Telemetry sinks: live LCM, LCM event log, fan-out; and the log reader used by replay.
#include "telemetry/telemetry.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

#include <sys/stat.h>

namespace oa::telemetry
{

lcm_sink::lcm_sink(const std::string &url) : own_(std::make_unique<lcm::LCM>(url))
{
	if (!own_->good()) {
		throw telemetry_error("cannot open LCM URL '" + url +
				      "' (udpm needs a multicast route: see sil/README.md)");
	}
	lcm_ = own_.get();
}

lcm_sink::lcm_sink(lcm::LCM &shared) : lcm_(&shared)
{
	if (!lcm_->good()) {
		throw telemetry_error("the LCM instance given to lcm_sink is not usable");
	}
}

void lcm_sink::publish_raw(const std::string &channel, int64_t /*utime*/, const void *data,
			   std::size_t len)
{
	if (lcm_->publish(channel, data, static_cast<unsigned int>(len)) != 0) {
		throw telemetry_error("LCM publish failed on " + channel);
	}
	++count_;
}

log_sink::log_sink(const std::string &path) : path_(path)
{
	log_ = lcm_eventlog_create(path.c_str(), "w");
	if (log_ == nullptr) {
		throw telemetry_error("cannot write log file '" + path +
				      "': " + std::strerror(errno));
	}
}

log_sink::~log_sink()
{
	lcm_eventlog_destroy(log_);
}

void log_sink::publish_raw(const std::string &channel, int64_t utime, const void *data,
			   std::size_t len)
{
	std::vector<char> chan(channel.begin(), channel.end());
	chan.push_back('\0');
	lcm_eventlog_event_t ev{};
	ev.eventnum = 0; /* lcm_eventlog_write_event numbers the events itself */
	ev.timestamp = utime;
	ev.channellen = static_cast<int32_t>(channel.size());
	ev.datalen = static_cast<int32_t>(len);
	ev.channel = chan.data();
	ev.data = const_cast<void *>(data);
	if (lcm_eventlog_write_event(log_, &ev) != 0) {
		throw telemetry_error("cannot write to log file '" + path_ + "'");
	}
	++count_;
}

void log_sink::flush()
{
	std::fflush(log_->f);
}

void multi_sink::publish_raw(const std::string &channel, int64_t utime, const void *data,
			     std::size_t len)
{
	for (auto &s : sinks_) {
		s->publish_raw(channel, utime, data, len);
	}
	++count_;
}

std::unique_ptr<sink> open_sinks(const std::string &lcm_url, const std::string &log_path)
{
	if (lcm_url.empty() && log_path.empty()) {
		return nullptr;
	}
	auto all = std::make_unique<multi_sink>();
	if (!lcm_url.empty()) {
		all->add(std::make_unique<lcm_sink>(lcm_url));
	}
	if (!log_path.empty()) {
		all->add(std::make_unique<log_sink>(log_path));
	}
	return all;
}

namespace
{

constexpr uint32_t lcm_event_magic = 0xEDA1DA01u;
constexpr std::size_t lcm_event_header_bytes = 4 + 8 + 8 + 4 + 4;
constexpr int32_t max_channel_bytes = 255;
// For a file whose size is not known (a pipe, a device): the largest record accepted.
constexpr int64_t max_record_bytes_unsized = 64 << 20;

uint64_t be(const uint8_t *p, int n)
{
	uint64_t v = 0;
	for (int i = 0; i < n; ++i) {
		v = (v << 8) | p[i];
	}
	return v;
}

} // namespace

log_reader::log_reader(const std::string &path) : path_(path)
{
	f_ = std::fopen(path.c_str(), "rb");
	if (f_ == nullptr) {
		throw telemetry_error("cannot read log file '" + path +
				      "': " + std::strerror(errno));
	}
	struct stat st {
	};
	if (fstat(fileno(f_), &st) == 0 && S_ISREG(st.st_mode)) {
		size_ = static_cast<uint64_t>(st.st_size);
	} else if (fstat(fileno(f_), &st) == 0 && S_ISDIR(st.st_mode)) {
		std::fclose(f_);
		f_ = nullptr;
		throw telemetry_error("cannot read log file '" + path + "': a directory");
	}
}

log_reader::~log_reader()
{
	if (f_ != nullptr) {
		std::fclose(f_);
	}
}

std::optional<log_event> log_reader::next()
{
	uint8_t h[lcm_event_header_bytes];
	const std::size_t got = std::fread(h, 1, sizeof h, f_);
	if (got == 0 && std::feof(f_)) {
		return std::nullopt;
	}
	const std::string at = " (byte " + std::to_string(offset_) + ")";
	if (got < sizeof h) {
		throw log_damaged(path_, records_,
				  "cut short in its header" + at + ": " + std::to_string(got) +
				      " of " + std::to_string(sizeof h) + " bytes");
	}
	if (be(h, 4) != lcm_event_magic) {
		throw log_damaged(path_, records_,
				  "no LCM event starts where it should" + at +
				      " (overwritten, or not an LCM log)");
	}
	const auto eventnum = static_cast<int64_t>(be(h + 4, 8));
	const auto channellen = static_cast<int32_t>(be(h + 20, 4));
	const auto datalen = static_cast<int32_t>(be(h + 24, 4));
	if (eventnum != records_) {
		throw log_damaged(path_, records_,
				  "numbered " + std::to_string(eventnum) + at +
				      " (records lost, duplicated or out of order)");
	}
	if (channellen <= 0 || channellen > max_channel_bytes) {
		throw log_damaged(path_, records_,
				  "channel name length " + std::to_string(channellen) + at +
				      " outside 1.." + std::to_string(max_channel_bytes));
	}
	const uint64_t body =
	    static_cast<uint64_t>(channellen) + static_cast<uint64_t>(datalen < 0 ? 0 : datalen);
	const uint64_t pos = offset_ + sizeof h;
	const uint64_t left = size_ ? (*size_ > pos ? *size_ - pos : 0)
				    : static_cast<uint64_t>(max_record_bytes_unsized);
	if (datalen < 0) {
		throw log_damaged(path_, records_,
				  "negative data length " + std::to_string(datalen) + at);
	}
	if (body > left) {
		throw log_damaged(path_, records_,
				  "cut short" + at + ": it needs " + std::to_string(body) +
				      " bytes after its header, the file holds " +
				      std::to_string(left));
	}
	log_event out;
	out.eventnum = eventnum;
	out.utime = static_cast<int64_t>(be(h + 12, 8));
	out.channel.resize(static_cast<std::size_t>(channellen));
	out.data.resize(static_cast<std::size_t>(datalen));
	if (std::fread(&out.channel[0], 1, out.channel.size(), f_) != out.channel.size() ||
	    (datalen > 0 &&
	     std::fread(out.data.data(), 1, out.data.size(), f_) != out.data.size())) {
		throw log_damaged(path_, records_, "cut short" + at + " in its channel or data");
	}
	offset_ = pos + body;
	++records_;
	return out;
}

namespace
{

// The int16/int32 length at `at` of a message (big-endian), or nothing when the data is
// shorter than that.
std::optional<int64_t> length_at(const std::vector<uint8_t> &d, std::size_t at, int bytes)
{
	if (d.size() < at + static_cast<std::size_t>(bytes)) {
		return std::nullopt;
	}
	const uint64_t v = be(d.data() + at, bytes);
	return bytes == 2 ? static_cast<int64_t>(static_cast<int16_t>(v))
			  : static_cast<int64_t>(static_cast<int32_t>(v));
}

// The array length at `at` is >= 0 and its elements fit in what follows the length field.
bool fits(const std::vector<uint8_t> &d, std::size_t at, int bytes, int64_t element_bytes)
{
	const auto n = length_at(d, at, bytes);
	if (!n) {
		return true; /* too short: the decoder fails on its own, allocating nothing */
	}
	const auto rest = static_cast<int64_t>(d.size() - at - static_cast<std::size_t>(bytes));
	return *n >= 0 && *n * element_bytes <= rest;
}

constexpr std::size_t hash_bytes = 8;

// `count` LCM strings follow one another from `at`: each an int32 length that counts the
// NUL, 1 .. what is left. lcm-gen's decoder checks only "length <= what is left" and then
// takes length - 1 bytes, which for 0 or a negative length throws length_error and for
// INT32_MIN overflows to INT32_MAX and reads far past the buffer.
bool strings_fit(const std::vector<uint8_t> &d, std::size_t at, int count)
{
	for (int i = 0; i < count; ++i) {
		const auto n = length_at(d, at, 4);
		if (!n) {
			return true; /* too short: the decoder fails on its own */
		}
		const auto rest = static_cast<int64_t>(d.size() - at - 4);
		if (*n < 1 || *n > rest) {
			return false;
		}
		at += 4 + static_cast<std::size_t>(*n);
	}
	return true;
}

} // namespace

// Field offsets after the 8-byte fingerprint, from sil/lcmtypes/*.lcm.
bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::fw_io_t *)
{
	return fits(d, hash_bytes + 8 + 4 + 4, 4, 1); /* utime step_count nrecords | nbytes */
}

bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::scan_t *)
{
	return fits(d, hash_bytes + 8 + 4 + 3 * 256, 2, 2); /* ... turning[256] | ncodes */
}

bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::sim_truth_t *)
{
	return fits(d, hash_bytes + 5 * 8 + 2 * 8 + 8 + 2, 2, 3 * 8); /* ... contact in_light | n */
}

bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::event_t *)
{
	return strings_fit(d, hash_bytes + 8, 2); /* utime | kind detail */
}

bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::avoid_t *)
{
	return strings_fit(d, hash_bytes + 8, 1); /* utime | phase */
}

bool array_lengths_fit(const std::vector<uint8_t> &d, const oa::sim_frame_t *)
{
	return fits(d, hash_bytes + 8 + 4 + 2 + 2, 4, 1); /* ... height_px | npixels */
}

namespace
{

void put16(std::vector<uint8_t> &b, int v)
{
	const int c = std::clamp(v, -32768, 65535);
	b.push_back(static_cast<uint8_t>((c >> 8) & 0xFF));
	b.push_back(static_cast<uint8_t>(c & 0xFF));
}

int16_t sat16(int32_t v)
{
	return static_cast<int16_t>(std::clamp<int32_t>(v, -32768, 32767));
}

} // namespace

oa::fw_io_t encode_fw_io(const fw_io_step &step)
{
	oa::fw_io_t m{};
	m.utime = step.utime;
	m.step_count = step.step_count;
	m.nrecords = static_cast<int32_t>(step.records.size());
	auto &b = m.io;
	for (const auto &r : step.records) {
		b.push_back(static_cast<uint8_t>(((r.op & 0x0F) << 4) | (r.port & 0x03)));
		switch (r.op) {
		case oa::fw_io_record_t::OP_PIA_WRITE:
		case oa::fw_io_record_t::OP_PIA_READ:
			b.push_back(static_cast<uint8_t>(r.value));
			break;
		case oa::fw_io_record_t::OP_FS_FREEZE:
			put16(b, sat16(r.result));
			break;
		case oa::fw_io_record_t::OP_FS_LINE:
			put16(b, static_cast<uint16_t>(r.row));
			put16(b, static_cast<uint16_t>(r.len));
			put16(b, sat16(r.result));
			if (r.result == 0) {
				std::vector<uint8_t> px(r.data);
				px.resize(static_cast<std::size_t>(std::max<int>(r.len, 0)));
				b.insert(b.end(), px.begin(), px.end());
			}
			break;
		case oa::fw_io_record_t::OP_SERIAL_RX:
		case oa::fw_io_record_t::OP_SERIAL_TX:
		case oa::fw_io_record_t::OP_GUIDANCE:
			b.push_back(static_cast<uint8_t>(r.value));
			put16(b, sat16(r.result));
			break;
		default:
			break;
		}
	}
	m.nbytes = static_cast<int32_t>(b.size());
	return m;
}

fw_io_step decode_fw_io(const oa::fw_io_t &msg)
{
	fw_io_step s;
	s.utime = msg.utime;
	s.step_count = msg.step_count;
	const auto &b = msg.io;
	std::size_t at = 0;
	auto need = [&](std::size_t n) {
		if (b.size() - at < n) {
			throw telemetry_error("malformed OA_FW_IO message (step " +
					      std::to_string(msg.step_count) +
					      "): record cut short");
		}
	};
	auto u8 = [&]() { return b[at++]; };
	auto s16 = [&]() {
		const auto v =
		    static_cast<int16_t>(static_cast<uint16_t>((b[at] << 8) | b[at + 1]));
		at += 2;
		return v;
	};
	auto u16 = [&]() {
		const auto v = static_cast<uint16_t>((b[at] << 8) | b[at + 1]);
		at += 2;
		return v;
	};
	while (at < b.size()) {
		oa::fw_io_record_t r{};
		const uint8_t h = u8();
		r.op = static_cast<int8_t>(h >> 4);
		r.port = static_cast<int8_t>(h & 0x03);
		switch (r.op) {
		case oa::fw_io_record_t::OP_PIA_WRITE:
		case oa::fw_io_record_t::OP_PIA_READ:
			need(1);
			r.value = u8();
			break;
		case oa::fw_io_record_t::OP_FS_FREEZE:
			need(2);
			r.result = s16();
			break;
		case oa::fw_io_record_t::OP_FS_LINE: {
			need(6);
			const uint16_t row = u16();
			const uint16_t len = u16();
			if (row > 0x7FFF || len > 0x7FFF) {
				/* fw_io_record_t holds them as int16: 0x8000.. would be negative */
				throw telemetry_error(
				    "malformed OA_FW_IO message (step " +
				    std::to_string(msg.step_count) + "): record #" +
				    std::to_string(s.records.size() + 1) +
				    ", a frame-store line of row " + std::to_string(row) +
				    " length " + std::to_string(len) + ": outside 0..32767");
			}
			r.row = static_cast<int16_t>(row);
			r.len = static_cast<int16_t>(len);
			r.result = s16();
			if (r.result == 0) {
				need(static_cast<std::size_t>(static_cast<uint16_t>(r.len)));
				r.data.assign(b.begin() + static_cast<std::ptrdiff_t>(at),
					      b.begin() + static_cast<std::ptrdiff_t>(at) +
						  static_cast<uint16_t>(r.len));
				at += static_cast<uint16_t>(r.len);
				r.ndata = r.len;
			}
			break;
		}
		case oa::fw_io_record_t::OP_FS_RELEASE:
			break;
		case oa::fw_io_record_t::OP_SERIAL_RX:
		case oa::fw_io_record_t::OP_SERIAL_TX:
		case oa::fw_io_record_t::OP_GUIDANCE:
			need(3);
			r.value = u8();
			r.result = s16();
			break;
		default:
			throw telemetry_error("malformed OA_FW_IO message (step " +
					      std::to_string(msg.step_count) +
					      "): unknown record op " + std::to_string(r.op));
		}
		s.records.push_back(std::move(r));
	}
	if (static_cast<int32_t>(s.records.size()) != msg.nrecords) {
		throw telemetry_error("malformed OA_FW_IO message (step " +
				      std::to_string(msg.step_count) +
				      "): " + std::to_string(s.records.size()) +
				      " records, header says " + std::to_string(msg.nrecords));
	}
	return s;
}

} // namespace oa::telemetry
