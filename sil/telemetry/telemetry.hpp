// Telemetry of the harness over LCM (see sil/README.md, "Telemetry (LCM)").
//
// One sink interface, three implementations: a live LCM publisher (lcm_sink), a writer of LCM
// log files that needs no network (log_sink), and a fan-out to several (multi_sink). Every
// message is stamped with simulated time: a log of the same scenario and seed is identical at
// any speed-up. Telemetry is one-way: no sink subscribes to anything, so nothing received over
// LCM can change what the firmware does.
#pragma once

#include <lcm/eventlog.h>
#include <lcm/lcm-cpp.hpp>

#include <oa/avoid_t.hpp>
#include <oa/event_t.hpp>
#include <oa/fw_io_record_t.hpp>
#include <oa/fw_io_t.hpp>
#include <oa/scan_t.hpp>
#include <oa/sim_frame_t.hpp>
#include <oa/sim_truth_t.hpp>

#include <climits>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace oa::telemetry
{

// Channel names: DESIGN.md section 5. OA_FW_IO carries the firmware's hardware-boundary
// traffic (inputs for replay); SIM_* is ground truth that the firmware never sees.
inline constexpr const char *chan_scan = "OA_SCAN";
inline constexpr const char *chan_avoid = "OA_AVOID";
inline constexpr const char *chan_motor = "OA_MOTOR";
inline constexpr const char *chan_event = "OA_EVENT";
inline constexpr const char *chan_fw_io = "OA_FW_IO";
inline constexpr const char *chan_truth = "SIM_TRUTH";
inline constexpr const char *chan_frame = "SIM_FRAME";

// Thrown when a sink cannot be opened (bad URL, unwritable file) or a write fails.
struct telemetry_error : std::runtime_error {
	using std::runtime_error::runtime_error;
};

// Where encoded messages go. utime is the message's simulated time in microseconds.
class sink
{
      public:
	virtual ~sink() = default;
	virtual void publish_raw(const std::string &channel, int64_t utime, const void *data,
				 std::size_t len) = 0;

	// Encodes an lcm-gen C++ message and publishes it.
	template <typename Msg> void publish(const std::string &channel, const Msg &msg)
	{
		std::vector<uint8_t> buf(static_cast<std::size_t>(msg.getEncodedSize()));
		if (msg.encode(buf.data(), 0, static_cast<int>(buf.size())) < 0) {
			throw telemetry_error("cannot encode a message for " + channel);
		}
		publish_raw(channel, msg.utime, buf.data(), buf.size());
	}

	// Messages published so far.
	uint64_t count() const
	{
		return count_;
	}

      protected:
	uint64_t count_ = 0;
};

// Publishes live on an LCM URL (memq://, udpm://239.255.76.67:7667?ttl=0, ...).
class lcm_sink final : public sink
{
      public:
	// Opens its own LCM instance on url; throws telemetry_error naming the URL if it fails.
	explicit lcm_sink(const std::string &url);
	// Publishes on an LCM instance the caller owns (a test that also subscribes on memq://).
	explicit lcm_sink(lcm::LCM &shared);
	void publish_raw(const std::string &channel, int64_t utime, const void *data,
			 std::size_t len) override;

      private:
	std::unique_ptr<lcm::LCM> own_;
	lcm::LCM *lcm_;
};

// Writes an LCM event log (the format lcm-logger writes and lcm-logplayer plays). Event
// timestamps are the simulated utime, so logs are reproducible.
class log_sink final : public sink
{
      public:
	// Creates or truncates path; throws telemetry_error naming the file if it cannot.
	explicit log_sink(const std::string &path);
	~log_sink() override;
	log_sink(const log_sink &) = delete;
	log_sink &operator=(const log_sink &) = delete;
	void publish_raw(const std::string &channel, int64_t utime, const void *data,
			 std::size_t len) override;
	// Flushes to the file.
	void flush();

      private:
	lcm_eventlog_t *log_;
	std::string path_;
};

// Sends every message to each of its sinks.
class multi_sink final : public sink
{
      public:
	void add(std::unique_ptr<sink> s)
	{
		sinks_.push_back(std::move(s));
	}
	bool empty() const
	{
		return sinks_.empty();
	}
	void publish_raw(const std::string &channel, int64_t utime, const void *data,
			 std::size_t len) override;

      private:
	std::vector<std::unique_ptr<sink>> sinks_;
};

// Opens the sinks that a run's --lcm URL and --log FILE ask for (either may be empty); returns
// nullptr when neither is set.
std::unique_ptr<sink> open_sinks(const std::string &lcm_url, const std::string &log_path);

// One event read back from a log.
struct log_event {
	int64_t eventnum;
	int64_t utime;
	std::string channel;
	std::vector<uint8_t> data;
};

// A log that is not whole: cut short, overwritten, with records lost, duplicated or out of
// order, or without its end-of-run record. what() reads "<path>: log damaged/incomplete at
// record N: <reason>"; record is N (0-based, in file order; -1: the log as a whole).
struct log_damaged : telemetry_error {
	log_damaged(const std::string &path, int64_t record_index, const std::string &reason)
	    : telemetry_error(path + ": log damaged/incomplete at record " +
			      std::to_string(record_index) + ": " + reason),
	      record(record_index)
	{
	}
	int64_t record;
};

// Reads an LCM event log in order, strictly: every record must start with the event magic
// exactly where the previous one ended, be numbered one more than it (from 0, as lcm-logger
// and log_sink number them), have a channel name of 1..255 bytes and a data length that the
// rest of the file holds; the file must end at a record's end. Anything else throws
// log_damaged naming the record (LCM's own reader skips to the next magic and stops quietly at
// a cut, so a damaged log read as a shorter whole one). Memory is bounded by the file's size.
class log_reader
{
      public:
	// Opens path; throws telemetry_error naming the file if it cannot.
	explicit log_reader(const std::string &path);
	~log_reader();
	log_reader(const log_reader &) = delete;
	log_reader &operator=(const log_reader &) = delete;
	// The next event, or nothing at the end of the log; throws log_damaged (see above).
	std::optional<log_event> next();
	// Records read so far (the index of the next one).
	int64_t records() const
	{
		return records_;
	}
	const std::string &path() const
	{
		return path_;
	}

      private:
	std::FILE *f_ = nullptr;
	std::string path_;
	int64_t records_ = 0;
	uint64_t offset_ = 0;	       // bytes read so far
	std::optional<uint64_t> size_; // the file's size (regular files)
};

// The lengths of the variable-size arrays of a message, checked against the data before it is
// decoded, so that a damaged length allocates nothing (lcm-gen's decoders resize to a length
// before they check it: 2 GB for an nbytes of 0x7FFFFFFF, length_error for a negative one).
// The strings of event_t and avoid_t are checked too: lcm-gen's string decoder reads far
// past the buffer for a length of INT32_MIN (found by fuzz_replay).
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::fw_io_t *);
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::event_t *);
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::avoid_t *);
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::scan_t *);
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::sim_truth_t *);
bool array_lengths_fit(const std::vector<uint8_t> &data, const oa::sim_frame_t *);
template <typename Msg> bool array_lengths_fit(const std::vector<uint8_t> &, const Msg *)
{
	return true;
}

// Decodes an lcm-gen C++ message; false when the data is not a Msg (wrong fingerprint, short,
// an array or string length that the data cannot hold).
template <typename Msg> bool decode(const std::vector<uint8_t> &data, Msg &msg)
{
	if (data.size() > static_cast<std::size_t>(INT32_MAX) ||
	    !array_lengths_fit(data, static_cast<const Msg *>(nullptr))) {
		return false;
	}
	try {
		return msg.decode(data.data(), 0, static_cast<int>(data.size())) >= 0;
	} catch (const std::exception &) {
		return false; /* a negative string or array length: length_error, bad_alloc */
	}
}

// One firmware step's HAL records, unpacked (OA_FW_IO carries them packed: fw_io_t.lcm).
struct fw_io_step {
	int64_t utime = 0;	// now_us of the step
	int32_t step_count = 0; // -1: initialisation
	std::vector<oa::fw_io_record_t> records;
};

// Packs a step into its OA_FW_IO message. Results outside int16 are saturated (the board's
// return codes are 0, small negative codes and serial bytes).
oa::fw_io_t encode_fw_io(const fw_io_step &step);
// Unpacks an OA_FW_IO message; throws telemetry_error for a malformed one.
fw_io_step decode_fw_io(const oa::fw_io_t &msg);

} // namespace oa::telemetry
