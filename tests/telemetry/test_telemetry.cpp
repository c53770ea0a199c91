// Telemetry sinks, the log reader and the sample -> message conversions.
#include "common/units.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/serial_pty.hpp"
#include "telemetry/telemetry.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <fcntl.h>
#include <unistd.h>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace
{

using namespace oa::telemetry;

std::string temp_path(const std::string &name)
{
	return ::testing::TempDir() + "oa_telemetry_" + name;
}

std::vector<uint8_t> slurp(const std::string &path)
{
	std::ifstream in(path, std::ios::binary);
	return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

uint64_t be(const std::vector<uint8_t> &b, std::size_t at, int n)
{
	uint64_t v = 0;
	for (int i = 0; i < n; ++i) {
		v = (v << 8) | b.at(at + static_cast<std::size_t>(i));
	}
	return v;
}

TEST(TelemetryLog, WritesTheDocumentedEventLogLayoutWithSimulatedTime)
{
	const std::string path = temp_path("layout.lcmlog");
	{
		log_sink log(path);
		const uint8_t payload[3] = {0xAA, 0x01, 0xFF};
		log.publish_raw("AB", 1234567, payload, sizeof payload);
		log.publish_raw("OA_EVENT", -5, payload, 1);
		EXPECT_EQ(log.count(), 2u);
	}
	// LCM log format, by hand: sync 0xEDA1DA01, eventnum i64, timestamp i64, channel length
	// i32, data length i32, channel, data; all big-endian.
	const auto b = slurp(path);
	ASSERT_EQ(b.size(), 2 * 28u + 2 + 3 + 8 + 1);
	EXPECT_EQ(be(b, 0, 4), 0xEDA1DA01u);
	EXPECT_EQ(be(b, 4, 8), 0u);
	EXPECT_EQ(be(b, 12, 8), 1234567u);
	EXPECT_EQ(be(b, 20, 4), 2u);
	EXPECT_EQ(be(b, 24, 4), 3u);
	EXPECT_EQ(std::string(b.begin() + 28, b.begin() + 30), "AB");
	EXPECT_EQ(b[30], 0xAA);
	EXPECT_EQ(b[32], 0xFF);
	EXPECT_EQ(be(b, 33, 4), 0xEDA1DA01u);
	EXPECT_EQ(be(b, 37, 8), 1u);
	EXPECT_EQ(be(b, 45, 8), static_cast<uint64_t>(int64_t{-5}));
	std::remove(path.c_str());
}

TEST(TelemetryLog, ReaderReturnsEveryMessageDecodableInOrder)
{
	const std::string path = temp_path("roundtrip.lcmlog");
	{
		log_sink log(path);
		for (int i = 0; i < 5; ++i) {
			oa::event_t e{};
			e.utime = 1000 * i;
			e.kind = "k" + std::to_string(i);
			e.detail = "detail";
			log.publish(chan_event, e);
		}
	}
	log_reader r(path);
	int n = 0;
	while (auto ev = r.next()) {
		ASSERT_EQ(ev->channel, chan_event);
		EXPECT_EQ(ev->eventnum, n);
		EXPECT_EQ(ev->utime, 1000 * n);
		oa::event_t e;
		ASSERT_TRUE(decode(ev->data, e));
		EXPECT_EQ(e.kind, "k" + std::to_string(n));
		oa::scan_t wrong;
		EXPECT_FALSE(decode(ev->data, wrong));
		++n;
	}
	EXPECT_EQ(n, 5);
	std::remove(path.c_str());
}

// A cut log is damaged, not a shorter whole one (LCM's reader stopped there quietly, so a log
// cut by a byte replayed as "identical"): issue 14.
TEST(TelemetryLog, ReaderReportsATruncatedLastEventAsDamage)
{
	const std::string path = temp_path("truncated.lcmlog");
	{
		log_sink log(path);
		const uint8_t payload[100] = {};
		log.publish_raw("A", 1, payload, sizeof payload);
		log.publish_raw("A", 2, payload, sizeof payload);
	}
	auto b = slurp(path);
	b.resize(b.size() - 40);
	{
		std::ofstream out(path, std::ios::binary | std::ios::trunc);
		out.write(reinterpret_cast<const char *>(b.data()),
			  static_cast<std::streamsize>(b.size()));
	}
	log_reader r(path);
	EXPECT_TRUE(r.next().has_value());
	try {
		(void)r.next();
		FAIL() << "a cut record read as the end of the log";
	} catch (const log_damaged &e) {
		EXPECT_EQ(e.record, 1);
		EXPECT_NE(
		    std::string(e.what()).find("log damaged/incomplete at record 1: cut short"),
		    std::string::npos)
		    << e.what();
	}
	std::remove(path.c_str());
}

TEST(TelemetrySinks, UnwritableLogFileIsAnErrorNamingTheFile)
{
	try {
		open_sinks("", "/nonexistent-dir/x.lcmlog");
		FAIL() << "no error";
	} catch (const telemetry_error &e) {
		EXPECT_NE(std::string(e.what()).find("/nonexistent-dir/x.lcmlog"),
			  std::string::npos);
	}
	EXPECT_THROW(log_reader("/nonexistent-dir/x.lcmlog"), telemetry_error);
}

TEST(TelemetrySinks, BadUrlIsAnErrorNamingTheUrl)
{
	try {
		lcm_sink s("nosuchprovider://x");
		FAIL() << "no error";
	} catch (const telemetry_error &e) {
		EXPECT_NE(std::string(e.what()).find("nosuchprovider://x"), std::string::npos);
	}
}

TEST(TelemetrySinks, NoUrlAndNoLogOpensNothing)
{
	EXPECT_EQ(open_sinks("", ""), nullptr);
}

// Subscribed through the C API: the C++ member-function subscription of LCM 1.3.1's headers
// trips UBSan's vptr check (and then crashes) in the sanitizer build.
void catch_scan(const lcm_recv_buf_t *rbuf, const char *, void *user)
{
	oa::scan_t m;
	if (m.decode(rbuf->data, 0, static_cast<int>(rbuf->data_size)) >= 0) {
		static_cast<std::vector<oa::scan_t> *>(user)->push_back(m);
	}
}

TEST(TelemetrySinks, MemqPublisherDeliversDecodedScans)
{
	lcm::LCM bus("memq://");
	ASSERT_TRUE(bus.good());
	std::vector<oa::scan_t> got;
	lcm_subscribe(bus.getUnderlyingLCM(), chan_scan, catch_scan, &got);
	lcm_sink s(bus);
	lcm_observer obs(s);
	oa::sil::scan_sample sample;
	sample.utime = 25000;
	sample.average[3] = 200;
	sample.codes = {170, 40};
	sample.left = true;
	obs.on_scan(sample);
	obs.on_scan(sample);
	while (bus.handleTimeout(0) > 0) {
	}
	ASSERT_EQ(got.size(), 2u);
	EXPECT_EQ(got[0].utime, 25000);
	EXPECT_EQ(got[0].average_grey[3], 200);
	EXPECT_EQ(got[0].scan_count, 0);
	EXPECT_EQ(got[1].scan_count, 1);
	EXPECT_TRUE(got[0].left);
	EXPECT_FALSE(got[0].right);
}

TEST(TelemetryConvert, ScanCodesAreSortedWithLeftmostAndRightmost)
{
	oa::sil::scan_sample s;
	s.codes = {200, 17, 96};
	auto m = to_msg(s, 7);
	ASSERT_EQ(m.ncodes, 3);
	EXPECT_EQ(m.code_cols, (std::vector<int16_t>{17, 96, 200}));
	EXPECT_EQ(m.leftmost_col, 17);
	EXPECT_EQ(m.rightmost_col, 200);
	s.codes.clear();
	m = to_msg(s, 8);
	EXPECT_EQ(m.ncodes, 0);
	EXPECT_EQ(m.leftmost_col, -1);
	EXPECT_EQ(m.rightmost_col, -1);
}

TEST(TelemetryConvert, TruthHeadingsAreDegreesAnticlockwise)
{
	oa::sil::truth_sample s;
	s.pose = {1.5, -0.25, oa::sil::units::pi / 2};
	s.yaw_rate_rad_s = -oa::sil::units::pi;
	s.obstacle_poses = {{3.0, 0.05, oa::sil::units::pi / 4}};
	const auto m = to_msg(s);
	EXPECT_DOUBLE_EQ(m.x_m, 1.5);
	EXPECT_DOUBLE_EQ(m.y_m, -0.25);
	EXPECT_NEAR(m.heading_deg, 90.0, 1e-12);
	EXPECT_NEAR(m.yaw_rate_deg_s, -180.0, 1e-12);
	ASSERT_EQ(m.nobstacles, 1);
	EXPECT_NEAR(m.obstacle_heading_deg[0], 45.0, 1e-12);
}

TEST(TelemetryConvert, MotorKeepsSignedCountsAndCommand)
{
	oa::sil::motor_sample s;
	s.axis = 1;
	s.command_pos_counts = -0x800;
	s.actual_pos_counts = 0x7FFFFF;
	s.motor_command = -128;
	s.host_master = false;
	const auto m = to_msg(s);
	EXPECT_EQ(m.chip, +oa::motor_t::CHIP_B);
	EXPECT_EQ(m.command_pos_counts, -0x800);
	EXPECT_EQ(m.actual_pos_counts, 0x7FFFFF);
	EXPECT_EQ(m.motor_command, -128);
	EXPECT_FALSE(m.host_master);
}

struct counting_sink final : sink {
	std::vector<std::string> channels;
	void publish_raw(const std::string &c, int64_t, const void *, std::size_t) override
	{
		channels.push_back(c);
		++count_;
	}
};

TEST(TelemetryObserver, FramesArePublishedOnlyWhenAskedFor)
{
	oa::sil::frame f;
	counting_sink off;
	lcm_observer a(off);
	a.on_frame(0, f);
	EXPECT_EQ(off.count(), 0u);
	counting_sink on;
	lcm_observer b(on, observer_options{true});
	b.on_frame(0, f);
	ASSERT_EQ(on.channels.size(), 1u);
	EXPECT_EQ(on.channels[0], chan_frame);
}

struct fw_io_sink final : sink {
	std::vector<fw_io_step> got;
	void publish_raw(const std::string &c, int64_t, const void *d, std::size_t n) override
	{
		ASSERT_EQ(c, chan_fw_io);
		oa::fw_io_t m;
		ASSERT_GE(m.decode(d, 0, static_cast<int>(n)), 0);
		got.push_back(decode_fw_io(m));
		++count_;
	}
};

TEST(TelemetryObserver, TapRecordsAreGatheredPerStepWithInitBeforeTheFirstTick)
{
	fw_io_sink s;
	{
		lcm_observer obs(s);
		oa_board_sil_io io{};
		io.kind = OA_BOARD_SIL_IO_PIA_WRITE; /* initialisation: a mode word */
		io.port = 3;
		io.value = 0x82;
		obs.on_fw_io(io);
		io = {};
		io.kind = OA_BOARD_SIL_IO_TICK;
		io.now_us = 264;
		obs.on_fw_io(io);
		uint8_t line[4] = {9, 8, 7, 6};
		io = {};
		io.kind = OA_BOARD_SIL_IO_FS_LINE;
		io.row = 246;
		io.len = 4;
		io.line = line;
		obs.on_fw_io(io);
		io = {};
		io.kind = OA_BOARD_SIL_IO_SERIAL_RX;
		io.result = -11;
		obs.on_fw_io(io);
		io = {};
		io.kind = OA_BOARD_SIL_IO_TICK;
		io.now_us = 528;
		obs.on_fw_io(io); /* an empty step, published by the destructor */
		EXPECT_EQ(s.got.size(), 2u);
	}
	ASSERT_EQ(s.got.size(), 3u);
	EXPECT_EQ(s.got[0].step_count, -1);
	ASSERT_EQ(s.got[0].records.size(), 1u);
	EXPECT_EQ(s.got[0].records[0].op, +oa::fw_io_record_t::OP_PIA_WRITE);
	EXPECT_EQ(s.got[0].records[0].port, 3);
	EXPECT_EQ(s.got[0].records[0].value, 0x82);
	EXPECT_EQ(s.got[1].step_count, 0);
	EXPECT_EQ(s.got[1].utime, 264);
	ASSERT_EQ(s.got[1].records.size(), 2u);
	EXPECT_EQ(s.got[1].records[0].op, +oa::fw_io_record_t::OP_FS_LINE);
	EXPECT_EQ(s.got[1].records[0].row, 246);
	EXPECT_EQ(s.got[1].records[0].data, (std::vector<uint8_t>{9, 8, 7, 6}));
	EXPECT_EQ(s.got[1].records[1].op, +oa::fw_io_record_t::OP_SERIAL_RX);
	EXPECT_EQ(s.got[1].records[1].result, -11);
	EXPECT_EQ(s.got[2].step_count, 1);
	EXPECT_EQ(s.got[2].utime, 528);
	EXPECT_EQ(s.got[2].records.size(), 0u);
}

oa::fw_io_record_t rec_of(int8_t op, int port, int value, int result)
{
	oa::fw_io_record_t r{};
	r.op = op;
	r.port = static_cast<int8_t>(port);
	r.value = static_cast<int16_t>(value);
	r.result = result;
	return r;
}

TEST(TelemetryFwIo, PackedLayoutIsTheDocumentedOne)
{
	using R = oa::fw_io_record_t;
	fw_io_step st;
	st.utime = 5;
	st.step_count = 2;
	st.records.push_back(rec_of(R::OP_PIA_WRITE, 2, 0xFC, 0));
	st.records.push_back(rec_of(R::OP_FS_FREEZE, 0, 0, -11));
	oa::fw_io_record_t line = rec_of(R::OP_FS_LINE, 0, 0, 0);
	line.row = 246;
	line.len = 2;
	line.ndata = 2;
	line.data = {7, 9};
	st.records.push_back(line);
	oa::fw_io_record_t bad = rec_of(R::OP_FS_LINE, 0, 0, -5);
	bad.row = 300;
	bad.len = 256;
	st.records.push_back(bad);
	st.records.push_back(rec_of(R::OP_FS_RELEASE, 0, 0, 0));
	st.records.push_back(rec_of(R::OP_SERIAL_RX, 0, 'Q', 'Q'));
	st.records.push_back(rec_of(R::OP_SERIAL_TX, 0, 0x0D, -11));
	const oa::fw_io_t m = encode_fw_io(st);
	/* by hand from fw_io_t.lcm: header op << 4 | port, then the big-endian fields */
	const std::vector<uint8_t> want = {0x02, 0xFC,	     /* PIA write C FC */
					   0x20, 0xFF, 0xF5, /* freeze -11 */
					   0x30, 0x00, 0xF6, 0x00, 0x02, 0x00, 0x00,
					   7,	 9,				     /* line */
					   0x30, 0x01, 0x2C, 0x01, 0x00, 0xFF, 0xFB, /* line -5 */
					   0x40,				     /* release */
					   0x50, 'Q',  0x00, 'Q',		     /* rx */
					   0x60, 0x0D, 0xFF, 0xF5};		     /* tx -11 */
	EXPECT_EQ(m.io, want);
	EXPECT_EQ(m.nbytes, static_cast<int32_t>(want.size()));
	EXPECT_EQ(m.nrecords, 7);
	const fw_io_step back = decode_fw_io(m);
	EXPECT_EQ(back.utime, 5);
	EXPECT_EQ(back.step_count, 2);
	ASSERT_EQ(back.records.size(), 7u);
	for (std::size_t i = 0; i < 7; ++i) {
		EXPECT_EQ(back.records[i].op, st.records[i].op) << i;
		EXPECT_EQ(back.records[i].port, st.records[i].port) << i;
		EXPECT_EQ(back.records[i].value, st.records[i].value) << i;
		EXPECT_EQ(back.records[i].row, st.records[i].row) << i;
		EXPECT_EQ(back.records[i].len, st.records[i].len) << i;
		EXPECT_EQ(back.records[i].result, st.records[i].result) << i;
		EXPECT_EQ(back.records[i].data, st.records[i].data) << i;
	}
}

TEST(TelemetryFwIo, MalformedPackingIsAnError)
{
	oa::fw_io_t m{};
	m.io = {0x30, 0x00, 0xF6, 0x00, 0x08, 0x00, 0x00, 1, 2}; /* a line of 8 with 2 pixels */
	m.nbytes = static_cast<int32_t>(m.io.size());
	m.nrecords = 1;
	EXPECT_THROW(decode_fw_io(m), telemetry_error);
	m.io = {0x70};
	m.nbytes = 1;
	EXPECT_THROW(decode_fw_io(m), telemetry_error);
	m.io = {0x40, 0x40};
	m.nbytes = 2;
	EXPECT_THROW(decode_fw_io(m), telemetry_error); /* 2 records, header says 1 */
}

TEST(TelemetryObserver, TapOpCodesAreTheBoardKinds)
{
	EXPECT_EQ(+oa::fw_io_record_t::OP_PIA_WRITE, OA_BOARD_SIL_IO_PIA_WRITE);
	EXPECT_EQ(+oa::fw_io_record_t::OP_PIA_READ, OA_BOARD_SIL_IO_PIA_READ);
	EXPECT_EQ(+oa::fw_io_record_t::OP_FS_FREEZE, OA_BOARD_SIL_IO_FS_FREEZE);
	EXPECT_EQ(+oa::fw_io_record_t::OP_FS_LINE, OA_BOARD_SIL_IO_FS_LINE);
	EXPECT_EQ(+oa::fw_io_record_t::OP_FS_RELEASE, OA_BOARD_SIL_IO_FS_RELEASE);
	EXPECT_EQ(+oa::fw_io_record_t::OP_SERIAL_RX, OA_BOARD_SIL_IO_SERIAL_RX);
	EXPECT_EQ(+oa::fw_io_record_t::OP_SERIAL_TX, OA_BOARD_SIL_IO_SERIAL_TX);
}

TEST(TelemetrySerialPty, BytesCrossThePtyBothWaysUntranslated)
{
	pty_serial_link link;
	ASSERT_EQ(link.path().rfind("/dev/pts/", 0), 0u) << link.path();
	EXPECT_EQ(link.receive(), -1); /* nothing typed yet: no wait, no byte */
	const int term = ::open(link.path().c_str(), O_RDWR | O_NOCTTY);
	ASSERT_GE(term, 0);
	const unsigned char typed[3] = {'Q', '\r', 0xFF};
	ASSERT_EQ(::write(term, typed, 3), 3);
	std::vector<int> got;
	for (int i = 0; i < 1000 && got.size() < 3; ++i) {
		const int c = link.receive();
		if (c >= 0) {
			got.push_back(c);
		} else {
			::usleep(1000);
		}
	}
	EXPECT_EQ(got,
		  (std::vector<int>{'Q', '\r', 0xFF})); /* raw: no CR -> LF, no 8th-bit strip */
	link.send('\n');
	link.send('C');
	unsigned char back[2] = {};
	std::size_t n = 0;
	for (int i = 0; i < 1000 && n < 2; ++i) {
		const ssize_t r = ::read(term, back + n, 2 - n);
		if (r > 0) {
			n += static_cast<std::size_t>(r);
		}
	}
	ASSERT_EQ(n, 2u);
	EXPECT_EQ(back[0], '\n'); /* raw: no LF -> CR LF */
	EXPECT_EQ(back[1], 'C');
	EXPECT_EQ(link.dropped(), 0u);
	::close(term);
}

} // namespace
