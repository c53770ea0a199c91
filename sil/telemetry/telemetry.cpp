// Telemetry sinks: live LCM, LCM event log, fan-out; and the log reader used by replay.
#include "telemetry/telemetry.hpp"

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

} // namespace oa::telemetry
