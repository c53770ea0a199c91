// Logs that used to crash `oa-sil replay` or replay as "identical" (issue 14): the strict log
// reader, the bounded decoders, the OA_FW_IO codec's line lengths, and verify_log's checks that
// a log is whole (numbering, step and scan counters, the end-of-run record and its counts).
// The logs are written here byte by byte from the LCM event-log format, not with the code
// under test, where the damage is in the framing.
#include "telemetry/observer.hpp"
#include "telemetry/replay.hpp"

#include <oa/avoid_t.hpp>
#include <oa/event_t.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

namespace
{

using namespace oa::telemetry;
using bytes = std::vector<uint8_t>;

void put_be(bytes &b, uint64_t v, int n)
{
	for (int i = n - 1; i >= 0; --i) {
		b.push_back(static_cast<uint8_t>(v >> (8 * i)));
	}
}

// One LCM event record: magic, event number, timestamp, channel length, data length, channel, data.
bytes record(int64_t num, const std::string &chan, const bytes &data, int64_t datalen = -1)
{
	bytes b;
	put_be(b, 0xEDA1DA01u, 4);
	put_be(b, static_cast<uint64_t>(num), 8);
	put_be(b, 1000, 8);
	put_be(b, chan.size(), 4);
	put_be(b, static_cast<uint64_t>(datalen < 0 ? static_cast<int64_t>(data.size()) : datalen),
	       4);
	b.insert(b.end(), chan.begin(), chan.end());
	b.insert(b.end(), data.begin(), data.end());
	return b;
}

std::string write_file(const std::string &name, const bytes &b)
{
	const std::string path = ::testing::TempDir() + "oa_damage_" + name + ".lcmlog";
	std::ofstream f(path, std::ios::binary | std::ios::trunc);
	f.write(reinterpret_cast<const char *>(b.data()), static_cast<std::streamsize>(b.size()));
	return path;
}

// noinline: GCC 12 inlines lcm-gen's encoder into the tests and warns (-Wstringop-overflow)
// about a region it has mis-sized.
template <typename Msg> __attribute__((noinline)) bytes encoded(const Msg &m)
{
	bytes b(static_cast<std::size_t>(m.getEncodedSize()));
	m.encode(b.data(), 0, static_cast<int>(b.size()));
	return b;
}

// The message of the log_damaged that reading the whole file throws ("" when it reads).
std::string read_error(const std::string &path, int64_t *record = nullptr)
{
	try {
		log_reader r(path);
		while (r.next()) {
		}
	} catch (const log_damaged &e) {
		if (record != nullptr) {
			*record = e.record;
		}
		return e.what();
	}
	return "";
}

oa::fw_io_t step_msg(int32_t step)
{
	fw_io_step s;
	s.utime = 1000 * (step + 1);
	s.step_count = step;
	oa::fw_io_record_t w{};
	w.op = oa::fw_io_record_t::OP_PIA_WRITE;
	w.port = 1;
	w.value = 0x11;
	s.records.push_back(w);
	return encode_fw_io(s);
}

// A whole log of n steps on OA_FW_IO and its end-of-run record, as lcm_observer writes one.
bytes whole_log(int steps, bool with_end = true)
{
	bytes b;
	int64_t n = 0;
	for (int i = 0; i < steps; ++i) {
		const auto r = record(n++, chan_fw_io, encoded(step_msg(i)));
		b.insert(b.end(), r.begin(), r.end());
	}
	if (with_end) {
		const auto r =
		    record(n, chan_event,
			   encoded(end_of_run_event(1000 * steps, static_cast<uint64_t>(n),
						    {{chan_fw_io, static_cast<uint64_t>(steps)}})));
		b.insert(b.end(), r.begin(), r.end());
	}
	return b;
}

std::string verify_error(const bytes &log, const std::string &name, bool lenient = false)
{
	replay_options o;
	o.allow_incomplete = lenient;
	try {
		const auto c = verify_log(write_file(name, log), o);
		return c.warning.empty() ? "" : "warning: " + c.warning;
	} catch (const log_damaged &e) {
		return e.what();
	}
}

bool has(const std::string &s, const std::string &part)
{
	return s.find(part) != std::string::npos;
}

} // namespace

TEST(LogReader, EveryFramingDamageNamesTheRecord)
{
	const bytes a = record(0, "A", bytes(10, 1));
	const bytes b = record(1, "A", bytes(10, 2));
	bytes good = a;
	good.insert(good.end(), b.begin(), b.end());
	EXPECT_EQ(read_error(write_file("good", good)), "");

	int64_t at = -2;
	bytes cut(good.begin(), good.end() - 1);
	EXPECT_TRUE(has(read_error(write_file("cut", cut), &at), "at record 1: cut short"));
	EXPECT_EQ(at, 1);
	bytes cut_header(good.begin(), good.begin() + static_cast<long>(a.size()) + 10);
	EXPECT_TRUE(has(read_error(write_file("cuthdr", cut_header)),
			"at record 1: cut short in its header"));

	bytes zeroed = good;
	std::fill(zeroed.begin() + static_cast<long>(a.size()), zeroed.end(), 0);
	EXPECT_TRUE(
	    has(read_error(write_file("zero", zeroed)), "at record 1: no LCM event starts"));

	bytes gap = a;
	const bytes c = record(2, "A", bytes(10, 3));
	gap.insert(gap.end(), c.begin(), c.end());
	EXPECT_TRUE(has(read_error(write_file("gap", gap)), "at record 1: numbered 2"));
	bytes dup = a;
	dup.insert(dup.end(), a.begin(), a.end());
	EXPECT_TRUE(has(read_error(write_file("dup", dup)), "at record 1: numbered 0"));

	// lengths the file cannot hold: rejected before anything is allocated
	EXPECT_TRUE(has(read_error(write_file("huge", record(0, "A", bytes(4), 0x7FFFFFFF))),
			"at record 0: cut short"));
	EXPECT_TRUE(has(read_error(write_file("neg", record(0, "A", bytes(4), 0x80000000))),
			"at record 0: negative data length"));
	EXPECT_TRUE(has(read_error(write_file("chan", record(0, std::string(300, 'c'), bytes(4)))),
			"at record 0: channel name length 300"));
	EXPECT_TRUE(has(read_error("/dev/zero"), "at record 0: no LCM event starts"));
}

TEST(LogDecode, NegativeOrHugeArrayLengthsAreRejectedWithoutAllocating)
{
	bytes io = encoded(step_msg(0));
	oa::fw_io_t m;
	ASSERT_TRUE(decode(io, m));
	EXPECT_EQ(m.nbytes, 2);
	for (uint32_t nbytes : {0x7FFFFFFFu, 0x80000000u, 0xFFFFFFFFu, 3u}) {
		bytes bad = io;
		for (int i = 0; i < 4; ++i) {
			bad[24 + static_cast<std::size_t>(i)] =
			    static_cast<uint8_t>(nbytes >> (24 - 8 * i));
		}
		EXPECT_FALSE(decode(bad, m)) << std::hex << nbytes;
	}
	oa::scan_t s{};
	s.ncodes = 2;
	s.code_cols = {100, 120};
	bytes sb = encoded(s);
	ASSERT_TRUE(decode(sb, s));
	sb[8 + 8 + 4 + 768] = 0xFF; /* ncodes -1 */
	sb[8 + 8 + 4 + 768 + 1] = 0xFF;
	EXPECT_FALSE(decode(sb, s));
	oa::event_t e{};
	e.kind = "scenario";
	e.detail = "{}";
	bytes eb = encoded(e);
	ASSERT_TRUE(decode(eb, e));
	/* a negative kind length, 0 (not even the NUL), and INT32_MIN, whose "length - 1" in
	 * lcm-gen's decoder overflows to INT32_MAX and reads 2 GB past the buffer (found by
	 * fuzz_replay); then the same for the detail string after a good kind */
	for (uint32_t len : {0xFBFBFBFBu, 0u, 0x80000000u}) {
		for (std::size_t at : {std::size_t{16}, std::size_t{16 + 4 + 9}}) {
			bytes bad = eb;
			for (std::size_t i = 0; i < 4; ++i) {
				bad[at + i] = static_cast<uint8_t>(len >> (24 - 8 * i));
			}
			EXPECT_FALSE(decode(bad, e)) << std::hex << len << " at " << at;
		}
	}
	oa::avoid_t a{};
	a.phase = "turn";
	bytes ab = encoded(a);
	ASSERT_TRUE(decode(ab, a));
	ab[16] = 0x80;
	ab[17] = ab[18] = ab[19] = 0;
	EXPECT_FALSE(decode(ab, a));
}

TEST(LogDecode, AFrameStoreLineLongerThanInt16IsMalformed)
{
	for (uint16_t len : {0x8000, 0xFFFF}) {
		oa::fw_io_t m{};
		m.step_count = 7;
		m.nrecords = 1;
		m.io = {0x30, 0x00, 0xF6, static_cast<uint8_t>(len >> 8), static_cast<uint8_t>(len),
			0,    0};
		m.io.resize(7 + len, 0x55);
		m.nbytes = static_cast<int32_t>(m.io.size());
		try {
			(void)decode_fw_io(m);
			FAIL() << "a line of length " << len << " decoded";
		} catch (const telemetry_error &e) {
			EXPECT_TRUE(has(
			    e.what(), "step 7): record #1, a frame-store line of row 246 length " +
					  std::to_string(len)))
			    << e.what();
		}
	}
}

TEST(VerifyLog, AWholeLogPassesAndEveryIncompletenessIsNamed)
{
	EXPECT_EQ(verify_error(whole_log(5), "whole"), "");
	// without its end-of-run record (a killed run, an old log)
	EXPECT_TRUE(
	    has(verify_error(whole_log(5, false), "noend"), "at record 5: no end-of-run record"));
	EXPECT_TRUE(has(verify_error(whole_log(5, false), "noend_ok", true), "warning: "));
	// a step lost or repeated, numbering contiguous (only the step counter shows it)
	bytes lost, again;
	int64_t n = 0;
	for (int step : {0, 1, 3}) {
		const auto r = record(n++, chan_fw_io, encoded(step_msg(step)));
		lost.insert(lost.end(), r.begin(), r.end());
	}
	EXPECT_TRUE(
	    has(verify_error(lost, "lost"), "at record 2: OA_FW_IO step 3, expected step 2"));
	n = 0;
	for (int step : {0, 1, 1}) {
		const auto r = record(n++, chan_fw_io, encoded(step_msg(step)));
		again.insert(again.end(), r.begin(), r.end());
	}
	EXPECT_TRUE(
	    has(verify_error(again, "again"), "at record 2: OA_FW_IO step 1, expected step 2"));
	// a message lost from a channel the end-of-run record counts (UDP loss in a capture)
	bytes short_count;
	n = 0;
	for (int step : {0, 1}) {
		const auto r = record(n++, chan_fw_io, encoded(step_msg(step)));
		short_count.insert(short_count.end(), r.begin(), r.end());
	}
	const auto end = record(n, chan_event,
				encoded(end_of_run_event(0, 2, {{chan_fw_io, 2}, {chan_scan, 1}})));
	short_count.insert(short_count.end(), end.begin(), end.end());
	EXPECT_TRUE(has(verify_error(short_count, "count"),
			"at record 2: the run published 1 OA_SCAN messages, the log holds 0"));
	// a record after the end-of-run record
	bytes after = whole_log(2);
	const auto extra = record(3, chan_fw_io, encoded(step_msg(2)));
	after.insert(after.end(), extra.begin(), extra.end());
	EXPECT_TRUE(has(verify_error(after, "after"),
			"at record 3: a record on OA_FW_IO after the end-of-run"));
	// cut at its end: lenient replays what is there with a warning; damage inside never
	bytes cut = whole_log(5);
	cut.pop_back();
	EXPECT_TRUE(has(verify_error(cut, "cut"), "at record 5: cut short"));
	EXPECT_TRUE(has(verify_error(cut, "cut_ok", true), "warning: "));
	bytes zeroed = whole_log(5);
	std::fill(zeroed.begin() + 40, zeroed.begin() + 200, 0);
	EXPECT_TRUE(has(verify_error(zeroed, "zero_ok", true), "log damaged/incomplete at record"));
}

namespace
{

// A firmware that reads one frame-store line of 4 pixels a step (as the toy of test_replay).
class line_reader final : public replay_target
{
      public:
	void init(oa_board_sil *board) override
	{
		fs_ = oa_board_sil_framestore(board);
	}
	void step(uint32_t) override
	{
		uint8_t line[4];
		(void)oa_board_sil_read_line(static_cast<oa_board_sil *>(fs_.ctx), 246, line, 4);
	}

      private:
	oa_framestore fs_{};
};

} // namespace

// A line record of length 0xFFFF (-1 as int16) corrupted the heap in the replay's board.
TEST(VerifyLog, ANegativeLineLengthIsDamageNotACrash)
{
	oa::fw_io_t m{};
	m.utime = 1000;
	m.step_count = 0;
	m.nrecords = 1;
	m.io = {0x30, 0x00, 0xF6, 0xFF, 0xFF, 0, 0};
	m.io.resize(7 + 0xFFFF, 0x55);
	m.nbytes = static_cast<int32_t>(m.io.size());
	bytes log = record(0, chan_fw_io, encoded(m));
	const auto end =
	    record(1, chan_event, encoded(end_of_run_event(1000, 1, {{chan_fw_io, 1}})));
	log.insert(log.end(), end.begin(), end.end());
	line_reader fw;
	try {
		(void)replay_log(write_file("neg_line", log), fw);
		FAIL() << "replayed";
	} catch (const log_damaged &e) {
		EXPECT_EQ(e.record, 0);
		EXPECT_TRUE(has(e.what(), "length 65535: outside 0..32767")) << e.what();
	}
}
