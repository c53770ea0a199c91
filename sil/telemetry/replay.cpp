// Replay of a logged run into the firmware alone.
#include "telemetry/replay.hpp"

#include "telemetry/observer.hpp"

extern "C" {
#include "oa/err.h"
}

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <sstream>

namespace oa::telemetry
{

namespace
{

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

} // namespace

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
	case oa::fw_io_record_t::OP_GUIDANCE:
		return "guidance read";
	default:
		return "unknown record op " + std::to_string(r.op);
	}
}

namespace
{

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
	for (auto d :
	     {first_diff("average_grey", logged.average_grey, replayed.average_grey, 256),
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
		return "phase: logged \"" + logged.phase + "\", firmware \"" + replayed.phase +
		       "\"";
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

namespace
{

// Serves a logged step to the board and compares every record the board's tap reports with
// the logged one at the same position. Behind the board's PIA stands the log: a read returns
// the logged byte, a write goes nowhere (the tap checks both).
class board_replayer
{
      public:
	board_replayer() : board_(std::make_unique<oa_board_sil>())
	{
		const oa_pia logged_bus{&logged_bus_ops, this};
		oa_board_sil_init(board_.get(), &logged_bus, tap, this);
	}
	oa_board_sil *board()
	{
		return board_.get();
	}

	// Loads the board with the step's inputs: frame-store lines, freeze state, serial bytes.
	void begin(const fw_io_step &step)
	{
		step_ = &step;
		next_ = 0;
		oa_board_sil *b = board_.get();
		bool freeze_seen = false;
		for (const auto &r : step.records) {
			if (r.op == oa::fw_io_record_t::OP_FS_LINE && r.result == 0 && r.row >= 0 &&
			    r.row < static_cast<int>(OA_BOARD_SIL_FRAME_PX) && r.len >= 0 &&
			    r.ndata == r.len && r.data.size() == static_cast<std::size_t>(r.len) &&
			    r.len <= static_cast<int>(OA_BOARD_SIL_FRAME_PX)) {
				std::memcpy(&b->store[static_cast<std::size_t>(r.row) *
						      OA_BOARD_SIL_FRAME_PX],
					    r.data.data(), r.data.size());
			} else if (r.op == oa::fw_io_record_t::OP_FS_FREEZE && !freeze_seen) {
				freeze_seen = true;
				if (!b->frozen) {
					b->fresh = r.result == 0;
					b->has_frame = b->has_frame || r.result == 0;
				}
			} else if (r.op == oa::fw_io_record_t::OP_SERIAL_RX && r.result >= 0) {
				oa_board_sil_serial_feed(b, static_cast<uint8_t>(r.result));
			} else if (r.op == oa::fw_io_record_t::OP_GUIDANCE) {
				oa_board_sil_set_guidance(b, r.value != 0,
							  static_cast<int16_t>(r.result));
			}
		}
	}

	// Ends the step: drains what the firmware sent; logged records it did not make differ.
	void end()
	{
		while (oa_board_sil_serial_take(board_.get()) >= 0) {
		}
		if (!diff_ && next_ < step_->records.size()) {
			differ("the firmware stopped after " + std::to_string(next_) +
			       " HAL calls; the log has " + std::to_string(step_->records.size()) +
			       ", next " + describe(step_->records[next_]));
		}
		step_ = nullptr;
	}
	const std::optional<replay_difference> &difference() const
	{
		return diff_;
	}

      private:
	const oa::fw_io_record_t *logged_next() const
	{
		return step_ != nullptr && next_ < step_->records.size() ? &step_->records[next_]
									 : nullptr;
	}

	static void logged_write(void *, enum oa_pia_port, uint8_t)
	{
		/* nothing behind the PIA in a replay: the write is checked at the tap */
	}

	static uint8_t logged_read(void *ctx, enum oa_pia_port port)
	{
		const auto *r = static_cast<board_replayer *>(ctx)->logged_next();
		if (r != nullptr && r->op == oa::fw_io_record_t::OP_PIA_READ &&
		    r->port == static_cast<int>(port)) {
			return static_cast<uint8_t>(r->value);
		}
		return 0; /* a read the log does not have: the tap reports the difference */
	}
	static constexpr oa_pia_ops logged_bus_ops{logged_write, logged_read};

	static void tap(void *ctx, const oa_board_sil_io *io)
	{
		auto *self = static_cast<board_replayer *>(ctx);
		if (io->kind != OA_BOARD_SIL_IO_TICK) {
			self->check(to_msg(*io));
		}
	}

	void check(const oa::fw_io_record_t &made)
	{
		if (diff_) {
			return;
		}
		if (step_ == nullptr) {
			differ("the firmware made a HAL call (" + describe(made) +
			       ") outside a step");
			return;
		}
		const auto *r = logged_next();
		const std::string n = "HAL call #" + std::to_string(next_ + 1) + " of the step: ";
		if (r == nullptr) {
			differ(n + "the log has no more, the firmware made " + describe(made));
			return;
		}
		++next_;
		if (r->op != made.op || r->port != made.port || r->value != made.value ||
		    r->row != made.row || r->len != made.len) {
			differ(n + "logged " + describe(*r) + ", firmware made " + describe(made));
		} else if (r->result != made.result) {
			differ(n + describe(*r) + " returned " + std::to_string(made.result) +
			       " in the replay, " + std::to_string(r->result) + " in the log");
		} else if (r->data != made.data) {
			differ(n + describe(*r) + ": the pixels differ from the log");
		}
	}

	void differ(const std::string &what)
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

	std::unique_ptr<oa_board_sil> board_;
	const fw_io_step *step_ = nullptr;
	std::size_t next_ = 0;
	std::optional<replay_difference> diff_;
};

} // namespace

namespace
{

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

log_check verify_log(const std::string &path, const replay_options &opt)
{
	log_reader log(path);
	log_check chk;
	std::map<std::string, uint64_t> counts;
	std::optional<int32_t> last_step;
	int32_t next_scan = 0;
	std::optional<int64_t> end_at;
	std::string end_detail;
	auto damaged = [&](int64_t at, const std::string &why) {
		return log_damaged(path, at, why);
	};
	try {
		while (auto ev = log.next()) {
			const int64_t n = log.records() - 1;
			if (end_at) {
				throw damaged(n, "a record on " + ev->channel +
						     " after the end-of-run record (record " +
						     std::to_string(*end_at) + ")");
			}
			if (ev->channel == chan_fw_io) {
				oa::fw_io_t msg;
				if (!decode(ev->data, msg)) {
					throw damaged(n, "OA_FW_IO data is not an oa.fw_io_t");
				}
				try {
					(void)decode_fw_io(msg);
				} catch (const telemetry_error &e) {
					throw damaged(n, e.what());
				}
				const int32_t want = last_step		  ? *last_step + 1
						     : msg.step_count < 0 ? -1
									  : 0;
				if (msg.step_count != want) {
					throw damaged(
					    n, "OA_FW_IO step " + std::to_string(msg.step_count) +
						   ", expected step " + std::to_string(want) +
						   (msg.step_count < want ? " (a step repeated)"
									  : " (steps missing)"));
				}
				last_step = msg.step_count;
			} else if (ev->channel == chan_scan) {
				oa::scan_t m;
				if (!decode(ev->data, m)) {
					throw damaged(n, "OA_SCAN data is not an oa.scan_t");
				}
				if (m.scan_count != next_scan) {
					throw damaged(
					    n, "OA_SCAN scan_count " +
						   std::to_string(m.scan_count) + ", expected " +
						   std::to_string(next_scan) +
						   (m.scan_count < next_scan ? " (a scan repeated)"
									     : " (scans missing)"));
				}
				++next_scan;
			} else if (ev->channel == chan_avoid) {
				oa::avoid_t m;
				if (!decode(ev->data, m)) {
					throw damaged(n, "OA_AVOID data is not an oa.avoid_t");
				}
			} else if (ev->channel == chan_event) {
				oa::event_t m;
				if (!decode(ev->data, m)) {
					throw damaged(n, "OA_EVENT data is not an oa.event_t");
				}
				if (m.kind == event_kind_end_of_run) {
					end_at = n;
					end_detail = m.detail;
					continue; /* not counted: it counts what came before it */
				}
			}
			++counts[ev->channel];
		}
	} catch (const log_damaged &e) {
		/* a log cut at its end (a killed run): accepted with a warning when asked to */
		const bool at_end = std::string(e.what()).find("cut short") != std::string::npos;
		if (!opt.allow_incomplete || !at_end || end_at) {
			throw;
		}
		chk.warning = e.what();
	}
	chk.records = log.records();
	if (!end_at) {
		const std::string why =
		    "no end-of-run record after the last one (the run was killed, or failed, or "
		    "the log was cut or written before end-of-run records existed)";
		if (!opt.allow_incomplete) {
			throw damaged(log.records(), why);
		}
		if (chk.warning.empty()) {
			chk.warning = path + ": log damaged/incomplete at record " +
				      std::to_string(log.records()) + ": " + why;
		}
		return chk;
	}
	chk.end_of_run = true;
	/* the counts the run published against the log's */
	const auto d = nlohmann::json::parse(end_detail, nullptr, false);
	if (!d.is_object() || !d.contains("records") || !d["records"].is_number_unsigned() ||
	    !d.contains("channels") || !d["channels"].is_object()) {
		throw damaged(*end_at, "the end-of-run record's detail is not {\"records\": N, "
				       "\"channels\": {...}}");
	}
	for (const auto &kv : d["channels"].items()) {
		const uint64_t want =
		    kv.value().is_number_unsigned() ? kv.value().get<uint64_t>() : 0;
		const uint64_t have = counts.count(kv.key()) ? counts[kv.key()] : 0;
		if (want != have) {
			throw damaged(*end_at, "the run published " + std::to_string(want) + " " +
						   kv.key() + " messages, the log holds " +
						   std::to_string(have) + " (messages lost)");
		}
	}
	/* channels the run did not publish (other traffic in a live capture) are not counted;
	 * "records" is the run's total, for people: the log may hold more */
	return chk;
}

replay_result replay_log(const std::string &path, replay_target &fw, const replay_options &opt)
{
	replay_result res;
	res.log = verify_log(path, opt);
	log_reader log(path);
	board_replayer hal;
	bool inited = false;
	bool any_io = false;
	std::deque<oa::scan_t> logged_scans, fw_scans;
	std::deque<oa::avoid_t> logged_avoids, fw_avoids;
	const fw_io_step no_init{0, -1, {}};

	auto finish = [&](std::optional<replay_difference> d) {
		res.first_difference = d;
		return res;
	};

	while (true) {
		std::optional<log_event> ev;
		if (log.records() < res.log.records) {
			ev = log.next();
		}
		if (!ev) {
			break;
		}
		if (ev->channel == chan_fw_io) {
			oa::fw_io_t msg;
			if (!decode(ev->data, msg)) {
				throw telemetry_error("event " + std::to_string(ev->eventnum) +
						      " of '" + path +
						      "' on OA_FW_IO is not an oa.fw_io_t");
			}
			const fw_io_step io = decode_fw_io(msg);
			any_io = true;
			res.records += io.records.size();
			if (io.step_count < 0) {
				if (inited) {
					throw telemetry_error("'" + path +
							      "' holds two initialisations");
				}
				hal.begin(io);
				fw.init(hal.board());
				hal.end();
				inited = true;
			} else {
				if (!inited) {
					hal.begin(no_init);
					fw.init(hal.board());
					hal.end();
					inited = true;
				}
				hal.begin(io);
				oa_board_sil_tick(hal.board(), static_cast<uint32_t>(io.utime));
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
		throw telemetry_error(
		    "'" + path +
		    "' holds no OA_FW_IO channel: record the run with oa-sil run --log");
	}
	auto leftover = [&](std::size_t n_log, std::size_t n_fw, const char *ch, int64_t utime) {
		replay_difference d;
		d.step_count = -2;
		d.utime = utime;
		d.what = n_log > 0 ? "the log holds " + std::to_string(n_log) + " more " + ch +
					 " messages than the firmware produced"
				   : "the firmware produced " + std::to_string(n_fw) + " more " +
					 ch + " messages than the log holds";
		return d;
	};
	if (!logged_scans.empty() || !fw_scans.empty()) {
		const int64_t t =
		    !logged_scans.empty() ? logged_scans.front().utime : fw_scans.front().utime;
		return finish(leftover(logged_scans.size(), fw_scans.size(), chan_scan, t));
	}
	if (!logged_avoids.empty() || !fw_avoids.empty()) {
		const int64_t t =
		    !logged_avoids.empty() ? logged_avoids.front().utime : fw_avoids.front().utime;
		return finish(leftover(logged_avoids.size(), fw_avoids.size(), chan_avoid, t));
	}
	return finish(std::nullopt);
}

} // namespace oa::telemetry
