// Replay of a logged run into the firmware alone.
#include "telemetry/replay.hpp"

extern "C" {
#include "oa/err.h"
}

#include <cstdio>
#include <cstring>
#include <sstream>

namespace oa::telemetry {

namespace {

const char *port_name(int port)
{
	static const char *const names[] = {"A", "B", "C", "control"};
	return port >= 0 && port < 4 ? names[port] : "?";
}

std::string hex(int v)
{
	char b[16];
	std::snprintf(b, sizeof b, "0x%02X", static_cast<unsigned>(v) & 0xFFu);
	return b;
}

std::string describe(const oa::fw_io_record_t &r)
{
	switch (r.op) {
	case oa::fw_io_record_t::OP_PIA_WRITE:
		return std::string("PIA write port ") + port_name(r.port) + " " + hex(r.value);
	case oa::fw_io_record_t::OP_PIA_READ:
		return std::string("PIA read port ") + port_name(r.port);
	case oa::fw_io_record_t::OP_FS_FREEZE:
		return "frame-store freeze";
	case oa::fw_io_record_t::OP_FS_LINE:
		return "frame-store line row " + std::to_string(r.row) + " length " +
		       std::to_string(r.len);
	case oa::fw_io_record_t::OP_FS_RELEASE:
		return "frame-store release";
	case oa::fw_io_record_t::OP_SERIAL_RX:
		return "serial receive";
	case oa::fw_io_record_t::OP_SERIAL_TX:
		return "serial send " + hex(r.value);
	default:
		return "unknown record op " + std::to_string(r.op);
	}
}

template <typename T> std::string first_diff(const char *name, const T *a, const T *b, int n)
{
	for (int i = 0; i < n; ++i) {
		if (a[i] != b[i]) {
			return std::string(name) + "[" + std::to_string(i) + "]: logged " +
			       std::to_string(a[i]) + ", firmware " + std::to_string(b[i]);
		}
	}
	return "";
}

#define OA_CMP(field)                                                                              \
	do {                                                                                       \
		if (logged.field != replayed.field) {                                              \
			std::ostringstream os;                                                     \
			os << #field << ": logged " << +logged.field << ", firmware "              \
			   << +replayed.field;                                                     \
			return os.str();                                                           \
		}                                                                                  \
	} while (0)

} // namespace

std::string compare(const oa::scan_t &logged, const oa::scan_t &replayed)
{
	OA_CMP(utime);
	OA_CMP(scan_count);
	for (auto d : {first_diff("average_grey", logged.average_grey, replayed.average_grey, 256),
		       first_diff("filtered_grey", logged.filtered_grey, replayed.filtered_grey, 256),
		       first_diff("turning", logged.turning, replayed.turning, 256)}) {
		if (!d.empty()) {
			return d;
		}
	}
	OA_CMP(ncodes);
	const std::string d = first_diff("code_cols", logged.code_cols.data(),
					 replayed.code_cols.data(), logged.ncodes);
	if (!d.empty()) {
		return d;
	}
	OA_CMP(leftmost_col);
	OA_CMP(rightmost_col);
	OA_CMP(left);
	OA_CMP(centre);
	OA_CMP(right);
	OA_CMP(detected);
	OA_CMP(poll_positives);
	OA_CMP(poll_scans);
	return "";
}

std::string compare(const oa::avoid_t &logged, const oa::avoid_t &replayed)
{
	OA_CMP(utime);
	if (logged.phase != replayed.phase) {
		return "phase: logged \"" + logged.phase + "\", firmware \"" + replayed.phase + "\"";
	}
	OA_CMP(turnslog_steps);
	OA_CMP(deverror_u);
	OA_CMP(destheta_steps);
	OA_CMP(errtheta_steps);
	OA_CMP(canpass);
	OA_CMP(passedyet);
	OA_CMP(side);
	return "";
}

#undef OA_CMP

replay_hal::replay_hal()
{
	pia_ops_.write = pia_write;
	pia_ops_.read = pia_read;
	fs_ops_.freeze = fs_freeze;
	fs_ops_.read_line = fs_read_line;
	fs_ops_.release = fs_release;
	serial_ops_.getc = serial_getc;
	serial_ops_.putc = serial_putc;
}

oa_pia replay_hal::pia()
{
	return oa_pia{&pia_ops_, this};
}

oa_framestore replay_hal::framestore()
{
	return oa_framestore{&fs_ops_, this};
}

oa_serial replay_hal::serial()
{
	return oa_serial{&serial_ops_, this};
}

void replay_hal::begin(const oa::fw_io_t &step)
{
	step_ = &step;
	next_ = 0;
}

void replay_hal::end()
{
	if (step_ != nullptr && !diff_ && next_ < step_->records.size()) {
		differ("the firmware stopped after " + std::to_string(next_) +
		       " HAL calls; the log has " + std::to_string(step_->records.size()) +
		       ", next " + describe(step_->records[next_]));
	}
	step_ = nullptr;
}

void replay_hal::differ(const std::string &what)
{
	if (diff_) {
		return;
	}
	replay_difference d;
	if (step_ != nullptr) {
		d.step_count = step_->step_count;
		d.utime = step_->utime;
	}
	d.what = what;
	diff_ = d;
}

const oa::fw_io_record_t *replay_hal::expect(int8_t op, const std::string &firmware_did)
{
	if (diff_ || step_ == nullptr) {
		if (step_ == nullptr) {
			differ("the firmware made a HAL call (" + firmware_did + ") outside a step");
		}
		return nullptr;
	}
	if (next_ >= step_->records.size()) {
		differ("HAL call #" + std::to_string(next_ + 1) + " of the step: the log has no more, the firmware made " + firmware_did);
		return nullptr;
	}
	const oa::fw_io_record_t &r = step_->records[next_];
	if (r.op != op) {
		differ("HAL call #" + std::to_string(next_ + 1) + " of the step: logged " + describe(r) +
		       ", firmware made " + firmware_did);
		return nullptr;
	}
	++next_;
	return &r;
}

void replay_hal::pia_write(void *ctx, enum oa_pia_port port, uint8_t value)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const std::string did = std::string("PIA write port ") + port_name(port) + " " + hex(value);
	const auto *r = h->expect(oa::fw_io_record_t::OP_PIA_WRITE, did);
	if (r != nullptr && (r->port != static_cast<int>(port) || r->value != value)) {
		h->differ("HAL call #" + std::to_string(h->next_) + " of the step: logged " +
			  describe(*r) + ", firmware made " + did);
	}
}

uint8_t replay_hal::pia_read(void *ctx, enum oa_pia_port port)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const std::string did = std::string("PIA read port ") + port_name(port);
	const auto *r = h->expect(oa::fw_io_record_t::OP_PIA_READ, did);
	if (r == nullptr) {
		return 0;
	}
	if (r->port != static_cast<int>(port)) {
		h->differ("HAL call #" + std::to_string(h->next_) + " of the step: logged " +
			  describe(*r) + ", firmware made " + did);
		return 0;
	}
	return static_cast<uint8_t>(r->value);
}

int replay_hal::fs_freeze(void *ctx)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const auto *r = h->expect(oa::fw_io_record_t::OP_FS_FREEZE, "frame-store freeze");
	return r != nullptr ? r->result : -OA_EAGAIN;
}

int replay_hal::fs_read_line(void *ctx, uint16_t row, uint8_t *line, uint16_t len)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const std::string did = "frame-store line row " + std::to_string(row) + " length " +
				std::to_string(len);
	const auto *r = h->expect(oa::fw_io_record_t::OP_FS_LINE, did);
	if (r == nullptr) {
		return -OA_EIO;
	}
	if (r->row != row || r->len != len) {
		h->differ("HAL call #" + std::to_string(h->next_) + " of the step: logged " +
			  describe(*r) + ", firmware made " + did);
		return -OA_EIO;
	}
	if (r->result == 0) {
		if (r->ndata != len || line == nullptr) {
			h->differ("the logged line (row " + std::to_string(row) + ") holds " +
				  std::to_string(r->ndata) + " pixels, not " + std::to_string(len));
			return -OA_EIO;
		}
		std::memcpy(line, r->data.data(), len);
	}
	return r->result;
}

void replay_hal::fs_release(void *ctx)
{
	static_cast<replay_hal *>(ctx)->expect(oa::fw_io_record_t::OP_FS_RELEASE,
					       "frame-store release");
}

int replay_hal::serial_getc(void *ctx)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const auto *r = h->expect(oa::fw_io_record_t::OP_SERIAL_RX, "serial receive");
	return r != nullptr ? r->result : -OA_EAGAIN;
}

int replay_hal::serial_putc(void *ctx, uint8_t c)
{
	auto *h = static_cast<replay_hal *>(ctx);
	const std::string did = "serial send " + hex(c);
	const auto *r = h->expect(oa::fw_io_record_t::OP_SERIAL_TX, did);
	if (r == nullptr) {
		return 0;
	}
	if (r->value != c) {
		h->differ("HAL call #" + std::to_string(h->next_) + " of the step: logged " +
			  describe(*r) + ", firmware made " + did);
	}
	return r->result;
}

namespace {

template <typename Msg>
std::optional<replay_difference> match(std::deque<Msg> &logged, std::deque<Msg> &replayed,
				       const char *channel, uint64_t &matched)
{
	while (!logged.empty() && !replayed.empty()) {
		const std::string d = compare(logged.front(), replayed.front());
		if (!d.empty()) {
			replay_difference r;
			r.step_count = -2;
			r.utime = logged.front().utime;
			r.what = std::string(channel) + " message #" + std::to_string(matched + 1) +
				 ": " + d;
			return r;
		}
		logged.pop_front();
		replayed.pop_front();
		++matched;
	}
	return std::nullopt;
}

} // namespace

replay_result replay_log(const std::string &path, replay_target &fw)
{
	log_reader log(path);
	replay_result res;
	replay_hal hal;
	const oa_pia pia = hal.pia();
	const oa_framestore fs = hal.framestore();
	const oa_serial serial = hal.serial();
	bool inited = false;
	bool any_io = false;
	std::deque<oa::scan_t> logged_scans, fw_scans;
	std::deque<oa::avoid_t> logged_avoids, fw_avoids;
	const oa::fw_io_t no_init{0, -1, 0, {}};

	auto finish = [&](std::optional<replay_difference> d) {
		res.first_difference = d;
		return res;
	};

	while (auto ev = log.next()) {
		if (ev->channel == chan_fw_io) {
			oa::fw_io_t io;
			if (!decode(ev->data, io)) {
				throw telemetry_error("event " + std::to_string(ev->eventnum) + " of '" +
						      path + "' on OA_FW_IO is not an oa.fw_io_t");
			}
			any_io = true;
			res.records += io.records.size();
			if (io.step_count < 0) {
				if (inited) {
					throw telemetry_error("'" + path + "' holds two initialisations");
				}
				hal.begin(io);
				fw.init(pia, fs, serial);
				hal.end();
				inited = true;
			} else {
				if (!inited) {
					hal.begin(no_init);
					fw.init(pia, fs, serial);
					hal.end();
					inited = true;
				}
				hal.begin(io);
				fw.step(static_cast<uint32_t>(io.utime));
				hal.end();
				++res.steps;
				if (auto s = fw.take_scan()) {
					fw_scans.push_back(*s);
				}
				if (auto a = fw.take_avoid()) {
					fw_avoids.push_back(*a);
				}
			}
			if (hal.difference()) {
				return finish(hal.difference());
			}
		} else if (ev->channel == chan_scan) {
			oa::scan_t s;
			if (decode(ev->data, s)) {
				logged_scans.push_back(s);
			}
		} else if (ev->channel == chan_avoid) {
			oa::avoid_t a;
			if (decode(ev->data, a)) {
				logged_avoids.push_back(a);
			}
		} else {
			continue;
		}
		if (auto d = match(logged_scans, fw_scans, chan_scan, res.scans)) {
			return finish(d);
		}
		if (auto d = match(logged_avoids, fw_avoids, chan_avoid, res.avoids)) {
			return finish(d);
		}
	}
	if (!any_io) {
		throw telemetry_error("'" + path +
				      "' holds no OA_FW_IO channel: record the run with oa-sil run --log");
	}
	auto leftover = [&](std::size_t n_log, std::size_t n_fw, const char *ch, int64_t utime) {
		replay_difference d;
		d.step_count = -2;
		d.utime = utime;
		d.what = n_log > 0 ? "the log holds " + std::to_string(n_log) + " more " + ch +
					     " messages than the firmware produced"
				   : "the firmware produced " + std::to_string(n_fw) + " more " + ch +
					     " messages than the log holds";
		return d;
	};
	if (!logged_scans.empty() || !fw_scans.empty()) {
		const int64_t t = !logged_scans.empty() ? logged_scans.front().utime
							 : fw_scans.front().utime;
		return finish(leftover(logged_scans.size(), fw_scans.size(), chan_scan, t));
	}
	if (!logged_avoids.empty() || !fw_avoids.empty()) {
		const int64_t t = !logged_avoids.empty() ? logged_avoids.front().utime
							  : fw_avoids.front().utime;
		return finish(leftover(logged_avoids.size(), fw_avoids.size(), chan_avoid, t));
	}
	return finish(std::nullopt);
}

} // namespace oa::telemetry
