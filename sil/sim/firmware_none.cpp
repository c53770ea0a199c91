// Placeholder binding until fw/app exists: no firmware; the host drives alone.
#include "sim/firmware.hpp"

namespace oa::sil {

namespace {
class no_firmware : public firmware {
public:
	void step(std::uint32_t) override {}
	fw_status status() const override { return {}; }
	bool take_scan(scan_sample &) override { return false; }
	bool take_avoid(avoid_sample &) override { return false; }
};
} // namespace

std::unique_ptr<firmware> make_firmware(oa_board_sil *, const scenario &sc)
{
	if (!sc.overrides_fw.empty()) {
		throw scenario_error("overrides.fw." + sc.overrides_fw.front().first +
				     ": no firmware configuration table in this build");
	}
	return std::make_unique<no_firmware>();
}

} // namespace oa::sil
