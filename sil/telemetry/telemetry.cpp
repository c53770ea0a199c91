// Telemetry sinks: live LCM, LCM event log, fan-out; and the log reader used by replay.
#include "telemetry/telemetry.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace oa::telemetry {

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
		throw telemetry_error("cannot write log file '" + path + "': " +
				      std::strerror(errno));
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

log_reader::log_reader(const std::string &path)
{
	log_ = lcm_eventlog_create(path.c_str(), "r");
	if (log_ == nullptr) {
		throw telemetry_error("cannot read log file '" + path + "': " +
				      std::strerror(errno));
	}
}

log_reader::~log_reader()
{
	lcm_eventlog_destroy(log_);
}

std::optional<log_event> log_reader::next()
{
	lcm_eventlog_event_t *ev = lcm_eventlog_read_next_event(log_);
	if (ev == nullptr) {
		return std::nullopt;
	}
	log_event out;
	out.eventnum = ev->eventnum;
	out.utime = ev->timestamp;
	out.channel.assign(ev->channel, static_cast<std::size_t>(ev->channellen));
	const auto *bytes = static_cast<const uint8_t *>(ev->data);
	out.data.assign(bytes, bytes + ev->datalen);
	lcm_eventlog_free_event(ev);
	return out;
}

namespace {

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
					      std::to_string(msg.step_count) + "): record cut short");
		}
	};
	auto u8 = [&]() { return b[at++]; };
	auto s16 = [&]() {
		const auto v = static_cast<int16_t>(static_cast<uint16_t>((b[at] << 8) | b[at + 1]));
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
		case oa::fw_io_record_t::OP_FS_LINE:
			need(6);
			r.row = static_cast<int16_t>(u16());
			r.len = static_cast<int16_t>(u16());
			r.result = s16();
			if (r.result == 0) {
				need(static_cast<std::size_t>(static_cast<uint16_t>(r.len)));
				r.data.assign(b.begin() + static_cast<std::ptrdiff_t>(at),
					      b.begin() + static_cast<std::ptrdiff_t>(at) + static_cast<uint16_t>(r.len));
				at += static_cast<uint16_t>(r.len);
				r.ndata = r.len;
			}
			break;
		case oa::fw_io_record_t::OP_FS_RELEASE:
			break;
		case oa::fw_io_record_t::OP_SERIAL_RX:
		case oa::fw_io_record_t::OP_SERIAL_TX:
			need(3);
			r.value = u8();
			r.result = s16();
			break;
		default:
			throw telemetry_error("malformed OA_FW_IO message (step " +
					      std::to_string(msg.step_count) + "): unknown record op " +
					      std::to_string(r.op));
		}
		s.records.push_back(std::move(r));
	}
	if (static_cast<int32_t>(s.records.size()) != msg.nrecords) {
		throw telemetry_error("malformed OA_FW_IO message (step " +
				      std::to_string(msg.step_count) + "): " +
				      std::to_string(s.records.size()) + " records, header says " +
				      std::to_string(msg.nrecords));
	}
	return s;
}

} // namespace oa::telemetry
