// Each injected fault does what sil/README.md says it does, seen from outside the injector:
// the frames the digitiser receives (against a fault-free run of the same scenario, the
// independent reference), the HCTL-1100 counts and the wheels (OA_MOTOR, SIM_TRUTH samples),
// the bytes the firmware's UART receives and its ticks (the board's I/O tap), and the
// summary's fault records. A run with faults repeats exactly.
#include "sim/sim.hpp"

#include "hw/motor_board.hpp"
#include "report/summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

using namespace oa::sil;

namespace
{

constexpr std::int64_t ms = 1000;

// Everything a run shows to an observer.
struct recorder : observer {
	std::map<std::int64_t, frame> frames; // utime -> frame the digitiser got
	std::vector<motor_sample> motors;
	std::vector<truth_sample> truth;
	std::vector<std::pair<std::uint32_t, int>> rx; // (tick us, byte) received
	std::vector<std::uint32_t> ticks;
	std::string tx;
	std::uint32_t now_us = 0;

	void on_frame(std::int64_t utime, const frame &f) override
	{
		frames[utime] = f;
	}
	void on_motor(const motor_sample &m) override
	{
		motors.push_back(m);
	}
	void on_truth(const truth_sample &t) override
	{
		truth.push_back(t);
	}
	void on_fw_io(const oa_board_sil_io &io) override
	{
		if (io.kind == OA_BOARD_SIL_IO_TICK) {
			now_us = io.now_us;
			ticks.push_back(io.now_us);
		} else if (io.kind == OA_BOARD_SIL_IO_SERIAL_RX && io.result >= 0) {
			rx.emplace_back(now_us, io.result);
		} else if (io.kind == OA_BOARD_SIL_IO_SERIAL_TX) {
			tx += static_cast<char>(io.value);
		}
	}
	// actual position of `axis` at the motor sample taken at utime
	std::int32_t pos(int axis, std::int64_t utime) const
	{
		for (const auto &m : motors) {
			if (m.axis == axis && m.utime == utime) {
				return m.actual_pos_counts;
			}
		}
		ADD_FAILURE() << "no motor sample at " << utime;
		return 0;
	}
};

// The host follows the wire at 0.2 m/s, no obstacle. `noisy`: camera noise, so that frames
// differ (the firmware then sees false codes and manoeuvres: only for the frame tests).
scenario with_faults(const std::string &faults, bool noisy = false)
{
	const std::string noise =
	    noisy ? R"("world": {"noise_overrides": {"camera_noise_grey": 6}},)" : "";
	return parse_scenario_text(R"({"name": "inj", "duration_s": 4, "camera": "geometric",
		"host": {"speed_m_s": 0.2}, )" +
				       noise + R"("faults": )" + faults + "}",
				   "inj.json");
}

run_result run(const scenario &sc, recorder &rec)
{
	run_options opt;
	opt.obs = &rec;
	return run_scenario(sc, opt);
}

} // namespace

TEST(FaultInjection, CameraStuckRepeatsTheLastFrameBeforeIt)
{
	recorder ref, rec;
	run(with_faults("[]", true), ref);
	run(with_faults(R"([{"kind": "camera_stuck", "t_s": 1, "duration_s": 0.5}])", true), rec);
	// the last frame before the fault, as the fault-free run rendered it
	auto last = ref.frames.lower_bound(1000 * ms);
	ASSERT_NE(last, ref.frames.begin());
	--last;
	ASSERT_NE(last->second.px, std::prev(last)->second.px) << "camera noise should differ";
	int during = 0;
	for (const auto &[t, f] : rec.frames) {
		if (t >= 1000 * ms && t < 1500 * ms) {
			++during;
			EXPECT_EQ(f.px, last->second.px) << "frame at " << t;
		}
	}
	EXPECT_GE(during, 5);
	const auto after = rec.frames.lower_bound(1500 * ms);
	ASSERT_NE(after, rec.frames.end());
	EXPECT_NE(after->second.px, last->second.px);
}

TEST(FaultInjection, CameraOffDeliversNoFrameAndSlowEveryFactorth)
{
	recorder rec;
	run(with_faults(R"([{"kind": "camera_off", "t_s": 1, "duration_s": 0.5},
		{"kind": "camera_slow", "t_s": 2, "duration_s": 1, "factor": 4}])"),
	    rec);
	int off = 0, slow = 0, before = 0;
	for (const auto &[t, f] : rec.frames) {
		(void)f;
		before += t < 1000 * ms;
		off += t >= 1000 * ms && t < 1500 * ms;
		if (t >= 2000 * ms && t < 3000 * ms) {
			++slow;
			EXPECT_EQ((t - 2000 * ms) % (100 * ms), 0) << "frame at " << t;
		}
	}
	EXPECT_GT(before, 10);
	EXPECT_EQ(off, 0);
	EXPECT_GE(slow, 5);
	EXPECT_LE(slow, 10);
}

TEST(FaultInjection, CameraGarbageDarkAndSaturatedTransformTheFrame)
{
	recorder ref, garbage, dark, sat;
	run(with_faults("[]", true), ref);
	run(with_faults(R"([{"kind": "camera_garbage", "t_s": 1, "duration_s": 0.2}])", true),
	    garbage);
	run(with_faults(R"([{"kind": "camera_dark", "t_s": 1, "duration_s": 0.2, "gain": 0.05}])",
			true),
	    dark);
	run(with_faults(R"([{"kind": "camera_saturated", "t_s": 1, "duration_s": 0.2}])", true),
	    sat);
	const frame &orig = ref.frames.at(1000 * ms);
	const frame &g = garbage.frames.at(1000 * ms);
	const frame &d = dark.frames.at(1000 * ms);
	const frame &s = sat.frames.at(1000 * ms);
	double mean = 0.0;
	int same = 0;
	for (std::size_t i = 0; i < orig.px.size(); ++i) {
		mean += g.px[i];
		same += g.px[i] == orig.px[i];
		EXPECT_EQ(d.px[i], std::lround(0.05 * orig.px[i])) << i;
		EXPECT_EQ(s.px[i], std::max<int>(orig.px[i], 252)) << i;
		if (HasFailure()) {
			break;
		}
	}
	mean /= static_cast<double>(orig.px.size());
	EXPECT_NEAR(mean, 127.5, 3.0);
	EXPECT_LT(same, static_cast<int>(orig.px.size() / 100)); // noise: about 1 in 256
	EXPECT_NE(garbage.frames.at(1025 * ms).px, g.px);	 // a fresh noise frame each time
}

TEST(FaultInjection, EncoderStopFreezesOneWheelsCountsAndTheyResumeFromThere)
{
	recorder rec;
	// left wheel: HCTL-1100 B, OA_MOTOR axis 1
	run(with_faults(R"([{"kind": "encoder_stop", "t_s": 2, "duration_s": 1}])"), rec);
	const std::int32_t frozen = rec.pos(1, 2010 * ms);
	for (std::int64_t t = 2010 * ms; t < 3000 * ms; t += 10 * ms) {
		EXPECT_EQ(rec.pos(1, t), frozen) << t;
	}
	EXPECT_GT(rec.pos(0, 2990 * ms) - rec.pos(0, 2010 * ms), 1000); // the other still counts
	// the wheel turned all along (the host drives it), and counting resumes from the freeze
	double turned_m = 0.0; // SIM_TRUTH every 20 ms
	for (const auto &ts : rec.truth) {
		if (ts.utime > 2000 * ms && ts.utime <= 3000 * ms) {
			turned_m += std::fabs(ts.wheel_speed_m_s[0]) * 0.02;
		}
	}
	EXPECT_GT(turned_m, 0.1);
	EXPECT_LT(std::abs(rec.pos(1, 3010 * ms) - frozen), 400);
}

TEST(FaultInjection, EncoderJumpStepsTheCountOnce)
{
	recorder ref, rec;
	run(with_faults("[]"), ref);
	run(with_faults(R"([{"kind": "encoder_jump", "t_s": 2, "wheel": "right",
		"counts": 4096}])"),
	    rec);
	EXPECT_EQ(rec.pos(0, 1990 * ms), ref.pos(0, 1990 * ms));
	EXPECT_NEAR(rec.pos(0, 2010 * ms) - ref.pos(0, 2010 * ms), 4096, 200);
	EXPECT_EQ(rec.pos(1, 2010 * ms), ref.pos(1, 2010 * ms));
}

TEST(FaultInjection, EncoderNoiseStaysWithinItsAmplitudeAndEnds)
{
	recorder ref, rec;
	run(with_faults("[]"), ref);
	run(with_faults(R"([{"kind": "encoder_noisy", "t_s": 2, "duration_s": 0.05,
		"amplitude_counts": 50, "wheel": "right"}])"),
	    rec);
	int differ = 0;
	for (std::int64_t t = 2010 * ms; t < 2050 * ms; t += 10 * ms) {
		const int d = rec.pos(0, t) - ref.pos(0, t);
		differ += d != 0;
		EXPECT_LE(std::abs(d), 60) << t; // the offset plus the loop's reaction
	}
	EXPECT_GE(differ, 2);
}

TEST(FaultInjection, HctlResetLosesThePositionAndWheelBlockedStopsTheWheel)
{
	recorder rec;
	run(with_faults(R"([{"kind": "hctl_reset", "t_s": 2},
		{"kind": "wheel_blocked", "t_s": 3, "duration_s": 0.5, "wheel": "right"}])"),
	    rec);
	EXPECT_GT(std::abs(rec.pos(1, 1990 * ms)), 10000); // 0.4 m of travel
	EXPECT_LT(std::abs(rec.pos(1, 2010 * ms)), 200);
	int blocked = 0;
	for (const auto &ts : rec.truth) {
		if (ts.utime > 3000 * ms && ts.utime < 3500 * ms) {
			++blocked;
			EXPECT_EQ(ts.wheel_speed_m_s[1], 0.0) << ts.utime;
		}
	}
	EXPECT_GE(blocked, 20);
}

TEST(FaultInjection, HctlBusFaultsOnTheMotorBoard)
{
	hw::motor_board mb;
	ASSERT_TRUE(mb.host_owns_bus());
	ASSERT_TRUE(mb.host_write(0, 0x0C, 0x5A)); // R0CH: command position LSB (plain storage)
	const std::uint8_t v = mb.host_read(0, 0x0C).value();
	mb.set_chip_bus_fault(0, false, 0x10);
	EXPECT_EQ(mb.host_read(0, 0x0C).value(), v ^ 0x10);
	EXPECT_EQ(mb.host_read(1, 0x0C).value(), mb.chip(1).bus_read(0x0C));
	mb.set_chip_bus_fault(0, true, 0);
	EXPECT_EQ(mb.host_read(0, 0x0C).value(), 0xFF);
	mb.host_write(0, 0x0C, 0x33);
	mb.set_chip_bus_fault(0, false, 0);
	EXPECT_EQ(mb.host_read(0, 0x0C).value(), v); // the write was lost
}

TEST(FaultInjection, SerialFaultsDeliverTheirBytes)
{
	recorder rec;
	run(with_faults(R"([{"kind": "serial_burst", "t_s": 1, "bytes": 100},
		{"kind": "serial_break", "t_s": 2, "duration_s": 0.2},
		{"kind": "serial_garbage", "t_s": 3, "duration_s": 0.5, "rate_bytes_s": 200}])"),
	    rec);
	int burst = 0, brk = 0, nul = 0, garbage = 0;
	for (const auto &[t, c] : rec.rx) {
		if (t >= 1000 * ms && t < 1200 * ms) {
			++burst;
		} else if (t >= 2000 * ms && t < 2250 * ms) {
			++brk;
			nul += c == 0;
		} else if (t >= 3000 * ms && t < 3550 * ms) {
			++garbage;
		} else {
			ADD_FAILURE() << "byte " << c << " at " << t;
		}
	}
	EXPECT_EQ(burst, 100);
	EXPECT_EQ(brk, 200);
	EXPECT_EQ(nul, 200);
	EXPECT_GE(garbage, 70); // Bernoulli 0.2 per ms over 500 ms: 100 +/- 9
	EXPECT_LE(garbage, 130);
}

TEST(FaultInjection, PowerFaultsStopTheFirmwareAndRestartIt)
{
	recorder rec;
	run(with_faults(R"([{"kind": "power_reset", "t_s": 1, "duration_s": 0.3},
		{"kind": "brown_out", "t_s": 2, "duration_s": 0.1, "corrupt_nv": true}])"),
	    rec);
	int off = 0, on_after = 0;
	for (const std::uint32_t t : rec.ticks) {
		off += (t >= 1000 * ms && t < 1300 * ms) || (t >= 2000 * ms && t < 2100 * ms);
		on_after += t >= 2100 * ms;
	}
	EXPECT_EQ(off, 0);
	EXPECT_GT(on_after, 1000);
	// two starts after the first: "System is Now Running" three times, and the flash page
	// the brown-out corrupted is refused
	std::size_t n = 0;
	for (std::size_t p = 0; (p = rec.tx.find("Running", p)) != std::string::npos; ++p) {
		++n;
	}
	EXPECT_EQ(n, 3u) << rec.tx;
	EXPECT_NE(rec.tx.find("Settings page invalid"), std::string::npos) << rec.tx;
}

TEST(FaultInjection, BumperIsDetectedInOneStepAndTheSummaryRecordsIt)
{
	recorder rec;
	const run_result r =
	    run(with_faults(R"([{"kind": "bumper", "t_s": 1.5, "duration_s": 0.5}])"), rec);
	ASSERT_EQ(r.faults.size(), 1u);
	const fault_record &f = r.faults[0];
	EXPECT_DOUBLE_EQ(*f.start_s, 1.5);
	EXPECT_DOUBLE_EQ(*f.end_s, 2.0);
	ASSERT_TRUE(f.detection_s.has_value());
	EXPECT_LE(*f.detection_s, 0.002);
	EXPECT_EQ(*f.cause, "fault: bumper");
	EXPECT_TRUE(f.stopped_s.has_value());
	EXPECT_FALSE(f.restarted);
	const auto j = summary_json(r);
	ASSERT_TRUE(j.contains("faults"));
	EXPECT_EQ(j["faults"][0]["kind"], "bumper");
	int starts = 0, ends = 0;
	for (const auto &e : r.events) {
		starts += e.kind == "fault_start";
		ends += e.kind == "fault_end";
	}
	EXPECT_EQ(starts, 1);
	EXPECT_EQ(ends, 1);
	EXPECT_FALSE(summary_json(run_scenario(with_faults("[]"), {})).contains("faults"));
}

TEST(FaultInjection, ARunWithFaultsRepeatsExactly)
{
	const scenario sc = with_faults(R"([{"kind": "camera_garbage", "t_s": 0.5,
		"duration_s": 0.3}, {"kind": "encoder_noisy", "t_s": 1, "duration_s": 0.5},
		{"kind": "serial_garbage", "t_s": 1, "duration_s": 1}, {"kind": "brown_out",
		"t_s": 2.5, "duration_s": 0.1}])");
	auto a = summary_json(run_scenario(sc, {}));
	auto b = summary_json(run_scenario(sc, {}));
	for (const auto &k : summary_wall_keys()) {
		a.erase(k);
		b.erase(k);
	}
	EXPECT_EQ(a.dump(), b.dump());
}
