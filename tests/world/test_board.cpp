// The sil board: frame store freeze / drop / release, serial queues, and the I/O tap.
extern "C" {
#include "oa/err.h"
#include "oa_board_sil.h"
}

#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace
{

struct fake_bus {
	std::vector<std::pair<int, int>> writes;
	uint8_t next_read = 0x5a;
};

void bus_write(void *ctx, enum oa_pia_port port, uint8_t v)
{
	static_cast<fake_bus *>(ctx)->writes.push_back({port, v});
}
uint8_t bus_read(void *ctx, enum oa_pia_port)
{
	return static_cast<fake_bus *>(ctx)->next_read;
}

struct recorder {
	std::vector<oa_board_sil_io> log;
};
void tap(void *ctx, const oa_board_sil_io *io)
{
	static_cast<recorder *>(ctx)->log.push_back(*io);
}

struct fixture : ::testing::Test {
	fake_bus bus;
	recorder rec;
	std::unique_ptr<oa_board_sil> b = std::make_unique<oa_board_sil>();
	std::vector<uint8_t> img = std::vector<uint8_t>(256 * 256);
	void SetUp() override
	{
		static const oa_pia_ops ops = {bus_write, bus_read};
		const oa_pia downstream = {&ops, &bus};
		ASSERT_EQ(oa_board_sil_init(b.get(), &downstream, tap, &rec), 0);
		for (size_t i = 0; i < img.size(); ++i) {
			img[i] = static_cast<uint8_t>(i / 256); // each row holds its row number
		}
	}
};

} // namespace

TEST_F(fixture, FreezeWithoutANewFrameSaysTryAgain)
{
	const oa_framestore fs = oa_board_sil_framestore(b.get());
	EXPECT_EQ(fs.ops->freeze(fs.ctx), -OA_EAGAIN);
	oa_vision_result r{};
	EXPECT_EQ(fs.ops->read_letterbox(fs.ctx, 0, 0, &r), -OA_EIO);
}

TEST_F(fixture, FrozenFrameStaysWhileHeldAndNewFramesAreDropped)
{
	const oa_framestore fs = oa_board_sil_framestore(b.get());
	ASSERT_EQ(oa_board_sil_capture(b.get(), img.data()), 0);
	ASSERT_EQ(fs.ops->freeze(fs.ctx), 0);
	EXPECT_TRUE(oa_board_sil_is_frozen(b.get()));
	std::vector<uint8_t> other(256 * 256, 9);
	EXPECT_EQ(oa_board_sil_capture(b.get(), other.data()), -OA_EBUSY);
	oa_vision_result r{};
	ASSERT_EQ(fs.ops->read_letterbox(fs.ctx, 250, 0, &r), 0);
	EXPECT_EQ(r.average[0], 250);
	EXPECT_EQ(r.average[255], 250);
	fs.ops->release(fs.ctx);
	// released: the same frame is not given twice
	EXPECT_EQ(fs.ops->freeze(fs.ctx), -OA_EAGAIN);
	ASSERT_EQ(oa_board_sil_capture(b.get(), other.data()), 0);
	ASSERT_EQ(fs.ops->freeze(fs.ctx), 0);
	ASSERT_EQ(fs.ops->read_letterbox(fs.ctx, 250, 0, &r), 0);
	EXPECT_EQ(r.average[0], 9);
	EXPECT_EQ(fs.ops->read_letterbox(fs.ctx, 255, 1, &r), -OA_EINVAL); // rows 255 and 256
	EXPECT_EQ(b->frames_dropped, 1u);
}

TEST_F(fixture, CaptureOfSomeRowsWritesThoseRowsOnly)
{
	const oa_framestore fs = oa_board_sil_framestore(b.get());
	ASSERT_EQ(oa_board_sil_capture(b.get(), img.data()), 0);
	std::vector<uint8_t> other(256 * 256, 9);
	// rows 246..253 (the letterbox) of `other`, the rest of the store stays `img`
	ASSERT_EQ(oa_board_sil_capture_rows(b.get(), other.data(), 246, 8), 0);
	EXPECT_EQ(b->frames_captured, 2u);
	ASSERT_EQ(fs.ops->freeze(fs.ctx), 0);
	uint8_t line[256];
	for (uint16_t row : {0, 245, 246, 253, 254, 255}) {
		ASSERT_EQ(oa_board_sil_read_line(b.get(), row, line, 256), 0);
		const int want = row >= 246 && row <= 253 ? 9 : row;
		EXPECT_EQ(line[0], want) << row;
		EXPECT_EQ(line[255], want) << row;
	}
	// frozen: dropped like a whole frame
	EXPECT_EQ(oa_board_sil_capture_rows(b.get(), img.data(), 246, 8), -OA_EBUSY);
	EXPECT_EQ(b->frames_dropped, 1u);
	fs.ops->release(fs.ctx);
	// the rows must lie inside the frame
	EXPECT_EQ(oa_board_sil_capture_rows(b.get(), img.data(), 250, 7), -OA_EINVAL);
	EXPECT_EQ(oa_board_sil_capture_rows(b.get(), nullptr, 0, 1), -OA_EINVAL);
	ASSERT_EQ(oa_board_sil_capture_rows(b.get(), img.data(), 255, 1), 0);
	EXPECT_EQ(b->frames_captured, 3u);
}

TEST_F(fixture, PiaCyclesGoToTheBusAndTheTapInOrder)
{
	const oa_pia pia = oa_board_sil_pia(b.get());
	pia.ops->write(pia.ctx, OA_PIA_CONTROL, 0x90);
	pia.ops->write(pia.ctx, OA_PIA_PORT_B, 0x12);
	EXPECT_EQ(pia.ops->read(pia.ctx, OA_PIA_PORT_A), 0x5a);
	oa_board_sil_tick(b.get(), 1234);
	ASSERT_EQ(bus.writes.size(), 2u);
	EXPECT_EQ(bus.writes[0], (std::pair<int, int>{OA_PIA_CONTROL, 0x90}));
	ASSERT_EQ(rec.log.size(), 4u);
	EXPECT_EQ(rec.log[0].kind, OA_BOARD_SIL_IO_PIA_WRITE);
	EXPECT_EQ(rec.log[1].value, 0x12);
	EXPECT_EQ(rec.log[2].kind, OA_BOARD_SIL_IO_PIA_READ);
	EXPECT_EQ(rec.log[2].value, 0x5a);
	EXPECT_EQ(rec.log[3].kind, OA_BOARD_SIL_IO_TICK);
	EXPECT_EQ(rec.log[3].now_us, 1234u);
}

TEST_F(fixture, SerialBytesQueueInOrderBothWays)
{
	const oa_serial s = oa_board_sil_serial(b.get());
	EXPECT_EQ(s.ops->getc(s.ctx), -OA_EAGAIN);
	ASSERT_EQ(oa_board_sil_serial_feed(b.get(), 'L'), 0);
	ASSERT_EQ(oa_board_sil_serial_feed(b.get(), '\r'), 0);
	EXPECT_EQ(s.ops->getc(s.ctx), 'L');
	EXPECT_EQ(s.ops->getc(s.ctx), '\r');
	EXPECT_EQ(s.ops->putc(s.ctx, 'o'), 0);
	EXPECT_EQ(s.ops->putc(s.ctx, 'k'), 0);
	EXPECT_EQ(oa_board_sil_serial_take(b.get()), 'o');
	EXPECT_EQ(oa_board_sil_serial_take(b.get()), 'k');
	EXPECT_EQ(oa_board_sil_serial_take(b.get()), -OA_EAGAIN);
	int full = 0;
	for (int i = 0; i < 300; ++i) {
		full += oa_board_sil_serial_feed(b.get(), 'x') == -OA_EAGAIN;
	}
	EXPECT_EQ(full, 300 - 256);
}
