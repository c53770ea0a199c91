// Converts a harness run's telemetry log into a golden-replay vector (oa_vector.h): every
// OA_FW_IO message of `oa-sil run --log` (the sil board's I/O tap, one message per firmware
// step) becomes a tick record and the step's records, up to max_seconds of simulated time;
// the firmware configuration is rebuilt from the logged scenario by the run's own
// firmware_overrides() (sil/sim/firmware.hpp: boot dialogue off, aisle limit from "aisle",
// overrides.fw in order) and written as the vector's overrides.
//
// Usage: oa_vector_from_log RUN.lcmlog OUT.oav [max_seconds]
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wshadow"
extern "C" {
#include "oa/app.h"
#include "oa_vector.h"
}
#pragma GCC diagnostic pop

#include "scenario/scenario.hpp"
#include "sim/firmware.hpp"
#include "telemetry/observer.hpp"
#include "telemetry/telemetry.hpp"

#include <oa/event_t.hpp>
#include <oa/fw_io_t.hpp>

namespace
{

void put_record(std::vector<uint8_t> &out, const oa_vector_record &r, const uint8_t *line)
{
	uint8_t raw[OA_VECTOR_RECORD_LEN];
	oa_vector_encode(&r, raw);
	out.insert(out.end(), raw, raw + sizeof(raw));
	if (line != nullptr) {
		out.insert(out.end(), line, line + r.len);
	}
}

} // namespace

int main(int argc, char **argv)
{
	if (argc < 3) {
		std::cerr << "usage: oa_vector_from_log RUN.lcmlog OUT.oav [max_seconds]\n";
		return 2;
	}
	const double max_s = argc > 3 ? std::stod(argv[3]) : 1e9;
	try {
		// The configuration, as the run's firmware binding made it.
		std::vector<std::pair<std::string, int32_t>> overrides;
		{
			oa::telemetry::log_reader log(argv[1]);
			while (auto ev = log.next()) {
				oa::event_t e;
				if (ev->channel != oa::telemetry::chan_event ||
				    !oa::telemetry::decode(ev->data, e) ||
				    e.kind != oa::telemetry::event_kind_scenario) {
					continue;
				}
				const auto sc =
				    oa::sil::parse_scenario_text(e.detail, "logged scenario");
				for (const auto &kv : oa::sil::firmware_overrides(sc)) {
					overrides.emplace_back(kv.first,
							       static_cast<int32_t>(kv.second));
				}
				break;
			}
		}
		if (overrides.empty()) {
			std::cerr << argv[1]
				  << ": no logged scenario (OA_EVENT kind \"scenario\")\n";
			return 2;
		}
		if (overrides.size() > OA_VECTOR_MAX_OVERRIDES) {
			std::cerr << "too many overrides\n";
			return 2;
		}
		std::vector<uint8_t> out(OA_VECTOR_MAGIC, OA_VECTOR_MAGIC + OA_VECTOR_MAGIC_LEN);
		uint8_t n[4];
		oa_vector_put_u32(n, static_cast<uint32_t>(overrides.size()));
		out.insert(out.end(), n, n + 4);
		for (const auto &[name, value] : overrides) {
			uint8_t ov[OA_VECTOR_NAME_LEN + 4] = {};
			std::memcpy(ov, name.c_str(),
				    std::min<size_t>(name.size(), OA_VECTOR_NAME_LEN));
			oa_vector_put_u32(ov + OA_VECTOR_NAME_LEN, static_cast<uint32_t>(value));
			out.insert(out.end(), ov, ov + sizeof(ov));
		}

		oa::telemetry::log_reader log(argv[1]);
		long steps = 0, records = 0;
		while (auto ev = log.next()) {
			oa::fw_io_t io;
			if (ev->channel != oa::telemetry::chan_fw_io ||
			    !oa::telemetry::decode(ev->data, io)) {
				continue;
			}
			if (static_cast<double>(io.utime) > max_s * 1e6) {
				break;
			}
			if (io.step_count >= 0) {
				oa_vector_record t{};
				t.kind = OA_VECTOR_TICK;
				t.now_us = static_cast<uint32_t>(io.utime);
				put_record(out, t, nullptr);
				steps++;
			}
			for (const auto &rec : oa::telemetry::decode_fw_io(io).records) {
				oa_vector_record r{};
				r.kind = static_cast<uint8_t>(rec.op);
				r.port = static_cast<uint8_t>(rec.port);
				r.value = static_cast<uint8_t>(rec.value);
				r.row = static_cast<uint16_t>(rec.row);
				r.len = static_cast<uint16_t>(rec.len);
				r.result = rec.result;
				const bool line = rec.op == OA_VECTOR_FS_LINE && rec.result == 0;
				if (line && rec.ndata != rec.len) {
					std::cerr << "step " << io.step_count << ": line of "
						  << rec.ndata << " bytes for " << rec.len
						  << " pixels\n";
					return 2;
				}
				put_record(out, r, line ? rec.data.data() : nullptr);
				records++;
			}
		}
		std::ofstream f(argv[2], std::ios::binary);
		f.write(reinterpret_cast<const char *>(out.data()),
			static_cast<std::streamsize>(out.size()));
		if (!f) {
			std::cerr << argv[2] << ": cannot write\n";
			return 2;
		}
		std::cout << "vector: " << steps << " steps, " << records << " records, "
			  << out.size() << " bytes\n";
	} catch (const std::exception &e) {
		std::cerr << e.what() << "\n";
		return 2;
	}
	return 0;
}
