// The replay engine against a hand-written log and a small stand-in firmware.
#include "telemetry/observer.hpp"
#include "telemetry/replay.hpp"

#include <oa/event_t.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <functional>

namespace
{

using namespace oa::telemetry;
using rec = oa::fw_io_record_t;

// Stand-in firmware on the sil board's ops: init writes mode word 0x82 to the control port; each
// step reads port A, writes A + 1 to port B, takes a frame if there is one (line 246, 4 pixels) and
// reports it as a scan, and echoes one received serial byte.
class toy_fw final : public replay_target
{
      public:
	int extra_writes = 0;
	void init(oa_board_sil *board) override
	{
		pia_ = oa_board_sil_pia(board);
		fs_ = oa_board_sil_framestore(board);
		ser_ = oa_board_sil_serial(board);
		pia_.ops->write(pia_.ctx, OA_PIA_CONTROL, 0x82);
	}
	void step(uint32_t now_us) override
	{
		const uint8_t a = pia_.ops->read(pia_.ctx, OA_PIA_PORT_A);
		pia_.ops->write(pia_.ctx, OA_PIA_PORT_B, static_cast<uint8_t>(a + 1));
		for (int i = 0; i < extra_writes; ++i) {
			pia_.ops->write(pia_.ctx, OA_PIA_PORT_C, 0);
		}
		if (fs_.ops->freeze(fs_.ctx) == 0) {
			uint8_t line[4];
			if (oa_board_sil_read_line(static_cast<oa_board_sil *>(fs_.ctx), 246, line,
						   4) == 0) {
				oa::scan_t s{};
				s.utime = now_us;
				s.scan_count = scans_++;
				for (int i = 0; i < 4; ++i) {
					s.average_grey[i] = line[i];
				}
				s.leftmost_col = s.rightmost_col = -1;
				scan_ = s;
			}
			fs_.ops->release(fs_.ctx);
		}
		const int c = ser_.ops->getc(ser_.ctx);
		if (c >= 0) {
			ser_.ops->putc(ser_.ctx, static_cast<uint8_t>(c));
		}
	}
	std::optional<oa::scan_t> take_scan() override
	{
		auto s = scan_;
		scan_.reset();
		return s;
	}

      private:
	oa_pia pia_{};
	oa_framestore fs_{};
	oa_serial ser_{};
	std::optional<oa::scan_t> scan_;
	int32_t scans_ = 0;
};

rec r(int8_t op, int port = 0, int value = 0, int result = 0)
{
	rec x{};
	x.op = op;
	x.port = static_cast<int8_t>(port);
	x.value = static_cast<int16_t>(value);
	x.result = result;
	return x;
}

rec line(int row, std::vector<uint8_t> px)
{
	rec x = r(rec::OP_FS_LINE);
	x.row = static_cast<int16_t>(row);
	x.len = static_cast<int16_t>(px.size());
	x.ndata = x.len;
	x.data = std::move(px);
	return x;
}

fw_io_step step(int32_t n, int64_t utime, std::vector<rec> rs)
{
	fw_io_step io;
	io.utime = utime;
	io.step_count = n;
	io.records = std::move(rs);
	return io;
}

struct toy_log {
	fw_io_step init = step(-1, 0, {r(rec::OP_PIA_WRITE, 3, 0x82)});
	// step 0: port A reads 0x10 -> B 0x11; no frame yet; 'Q' arrives and is echoed
	fw_io_step s0 = step(0, 264,
			     {r(rec::OP_PIA_READ, 0, 0x10), r(rec::OP_PIA_WRITE, 1, 0x11),
			      r(rec::OP_FS_FREEZE, 0, 0, -11), r(rec::OP_SERIAL_RX, 0, 'Q', 'Q'),
			      r(rec::OP_SERIAL_TX, 0, 'Q', 0)});
	// step 1: port A 0xFF -> B 0x00; a frame: line 246 = 9 8 7 6; no serial byte
	fw_io_step s1 =
	    step(1, 528,
		 {r(rec::OP_PIA_READ, 0, 0xFF), r(rec::OP_PIA_WRITE, 1, 0x00), r(rec::OP_FS_FREEZE),
		  line(246, {9, 8, 7, 6}), r(rec::OP_FS_RELEASE), r(rec::OP_SERIAL_RX, 0, 0, -11)});
	oa::scan_t scan{};
	toy_log()
	{
		scan.utime = 528;
		scan.average_grey[0] = 9;
		scan.average_grey[1] = 8;
		scan.average_grey[2] = 7;
		scan.average_grey[3] = 6;
		scan.leftmost_col = scan.rightmost_col = -1;
	}
	std::string write(const std::string &name) const
	{
		const std::string path = ::testing::TempDir() + "oa_replay_" + name + ".lcmlog";
		log_sink log(path);
		log.publish(chan_fw_io, encode_fw_io(init));
		log.publish(chan_scan, scan); /* published during step 1, before its OA_FW_IO */
		log.publish(chan_fw_io, encode_fw_io(s0));
		log.publish(chan_fw_io, encode_fw_io(s1));
		/* a complete log ends with its end-of-run record (verify_log checks it) */
		log.publish(chan_event,
			    end_of_run_event(528, 4, {{chan_fw_io, 3}, {chan_scan, 1}}));
		return path;
	}
};

TEST(Replay, IdenticalFirmwareReproducesEveryOutput)
{
	toy_log t;
	toy_fw fw;
	const auto res = replay_log(t.write("same"), fw);
	EXPECT_FALSE(res.first_difference) << res.first_difference->what;
	EXPECT_EQ(res.steps, 2u);
	EXPECT_EQ(res.records, 12u);
	EXPECT_EQ(res.scans, 1u);
}

TEST(Replay, ADifferentPiaWriteIsTheFirstDifference)
{
	toy_log t;
	t.s1.records[1].value = 0x01; /* the log says B 0x01; the firmware writes 0x00 */
	toy_fw fw;
	const auto res = replay_log(t.write("pia"), fw);
	ASSERT_TRUE(res.first_difference);
	EXPECT_EQ(res.first_difference->step_count, 1);
	EXPECT_EQ(res.first_difference->utime, 528);
	EXPECT_EQ(res.first_difference->what, "HAL call #2 of the step: logged PIA write port B "
					      "0x01, firmware made PIA write port B 0x00");
}

TEST(Replay, AnExtraHalCallIsADifference)
{
	toy_log t;
	toy_fw fw;
	fw.extra_writes = 1;
	const auto res = replay_log(t.write("extra"), fw);
	ASSERT_TRUE(res.first_difference);
	EXPECT_EQ(res.first_difference->step_count, 0);
	EXPECT_EQ(res.first_difference->what, "HAL call #3 of the step: logged frame-store freeze, "
					      "firmware made PIA write port C 0x00");
}

TEST(Replay, AMissingHalCallIsADifference)
{
	toy_log t;
	t.s0.records.push_back(r(rec::OP_SERIAL_RX, 0, 0, -11));
	toy_fw fw;
	const auto res = replay_log(t.write("missing"), fw);
	ASSERT_TRUE(res.first_difference);
	EXPECT_EQ(res.first_difference->step_count, 0);
	EXPECT_NE(res.first_difference->what.find("stopped after 5 HAL calls"), std::string::npos)
	    << res.first_difference->what;
}

TEST(Replay, ADifferentScanNamesTheField)
{
	toy_log t;
	t.scan.average_grey[3] = 5;
	toy_fw fw;
	const auto res = replay_log(t.write("scan"), fw);
	ASSERT_TRUE(res.first_difference);
	EXPECT_EQ(res.first_difference->what,
		  "OA_SCAN message #1: average_grey[3]: logged 5, firmware 6");
}

TEST(Replay, ALoggedScanTheFirmwareNeverMadeIsADifference)
{
	toy_log t;
	t.s1.records[2].result = -11; /* no frame in step 1: the firmware makes no scan */
	t.s1.records.erase(t.s1.records.begin() + 3, t.s1.records.begin() + 5);
	toy_fw fw;
	const auto res = replay_log(t.write("noscan"), fw);
	ASSERT_TRUE(res.first_difference);
	EXPECT_EQ(res.first_difference->what,
		  "the log holds 1 more OA_SCAN messages than the firmware produced");
}

TEST(Replay, ALogWithoutTheTapIsRejected)
{
	const std::string path = ::testing::TempDir() + "oa_replay_notap.lcmlog";
	{
		log_sink log(path);
		oa::event_t e{};
		log.publish(chan_event, e);
	}
	toy_fw fw;
	EXPECT_THROW(replay_log(path, fw), telemetry_error);
	EXPECT_THROW(replay_log(path + ".missing", fw), telemetry_error);
}

} // namespace
