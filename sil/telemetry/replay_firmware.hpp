// The firmware as a run binds it (sil/sim/firmware.hpp), configured from a scenario, as the
// target of a replay (replay.hpp): `oa-sil replay` and the replay fuzz target use this one.
// Each step reads the status, as the run loop does after every step; scans and avoidance
// records without a time of their own are stamped with the step's, as lcm_observer does.
#pragma once

#include "scenario/scenario.hpp"
#include "sim/firmware.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/replay.hpp"

#include <cstdint>
#include <memory>
#include <optional>

namespace oa::telemetry
{

class replay_firmware final : public replay_target
{
      public:
	explicit replay_firmware(const oa::sil::scenario &sc) : sc_(sc)
	{
	}
	void init(oa_board_sil *board) override
	{
		fw_ = oa::sil::make_firmware(board, sc_);
	}
	void step(uint32_t now_us) override
	{
		now_us_ = now_us;
		fw_->step(now_us);
		(void)fw_->status();
	}
	std::optional<oa::scan_t> take_scan() override
	{
		oa::sil::scan_sample s;
		if (!fw_->take_scan(s)) {
			return std::nullopt;
		}
		oa::scan_t m = to_msg(s, scans_++);
		if (m.utime == 0) {
			m.utime = now_us_;
		}
		return m;
	}
	std::optional<oa::avoid_t> take_avoid() override
	{
		oa::sil::avoid_sample a;
		if (!fw_->take_avoid(a)) {
			return std::nullopt;
		}
		oa::avoid_t m = to_msg(a);
		if (m.utime == 0) {
			m.utime = now_us_;
		}
		return m;
	}

      private:
	const oa::sil::scenario &sc_;
	std::unique_ptr<oa::sil::firmware> fw_;
	int32_t scans_ = 0;
	uint32_t now_us_ = 0;
};

} // namespace oa::telemetry
