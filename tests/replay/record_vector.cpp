// Records a golden-replay vector (oa_vector.h) from a harness run: the firmware (oa_app) on
// the sil board (fw/boards/sil), whose PIA goes to the harness' motor-board emulator
// (sil/hw: 8255, two HCTL-1100s, DC drives), whose frame store gets a new frame every 25 ms
// and whose serial line gets the operator's keys. The board's I/O tap writes every record.
//
// The scene is synthetic and deterministic (no renderer, no world): the camera sees a bare
// floor until 1.0 s, then an obstacle face carrying the projected code in mid view, until the
// firmware has turned away from it three times; after that the view stays clear. The
// operator skips the learning sequence ('Q' at 100 ms) and starts the unit ('C' at 200 ms).
// The motor board runs its motor models, so every read-back of the HCTL-1100s (status,
// positions) is the emulator's answer to the firmware's own commands.
//
// The run ends 0.5 s after the avoidance is done (or failed), or after max_seconds (12 s by
// default: detection, poll, the turns, the first advances; about 2 MB).
//
// Usage: oa_record_vector OUT.oav [max_seconds]
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <memory>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include "oa/app.h"
#include "oa/err.h"
#include "oa_board_sil.h"
#include "oa_vector.h"
}

#include "sim/rig.hpp"

namespace
{

constexpr uint32_t step_us = 10000;	   // firmware step period (100 Hz main loop)
constexpr uint32_t frame_us = 25000;	   // digitiser frame period
constexpr uint32_t chip_clocks_per_us = 2; // HCTL-1100 clock 2 MHz

struct recorder {
	std::vector<uint8_t> bytes;
	long records = 0;
};

void tap(void *ctx, const oa_board_sil_io *io)
{
	auto *rec = static_cast<recorder *>(ctx);
	oa_vector_record r{};
	r.kind = static_cast<uint8_t>(io->kind);
	r.port = io->port;
	r.value = io->value;
	r.row = io->row;
	r.len = io->len;
	r.result = io->result;
	r.now_us = io->now_us;
	uint8_t raw[OA_VECTOR_RECORD_LEN];
	oa_vector_encode(&r, raw);
	rec->bytes.insert(rec->bytes.end(), raw, raw + sizeof(raw));
	if (io->kind == OA_BOARD_SIL_IO_FS_LINE && io->result == 0 && io->line != nullptr) {
		rec->bytes.insert(rec->bytes.end(), io->line, io->line + io->len);
	}
	rec->records++;
}

// A frame: floor texture, optionally an obstacle face from column 96 to 159 lit by the code
// (period 16 px: two narrow bright bars, a wide gap) on rows 200..255; seeded noise.
void make_frame(std::vector<uint8_t> &px, bool obstacle, uint32_t &seed)
{
	for (unsigned r = 0; r < 256; r++) {
		for (unsigned c = 0; c < 256; c++) {
			int v = 40 + static_cast<int>((c * 30u) / 256u);
			if (obstacle && r >= 200 && c >= 96 && c < 160) {
				unsigned phase = (c - 96u) % 16u;
				v = 60 + ((phase == 0 || phase == 1 || phase == 5 || phase == 6)
					      ? 150
					      : 0);
			}
			seed = seed * 1103515245u + 12345u;
			v += static_cast<int>((seed >> 16) % 13u) - 6;
			px[r * 256u + c] = static_cast<uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
		}
	}
}

} // namespace

int main(int argc, char **argv)
{
	if (argc < 2) {
		std::cerr << "usage: oa_record_vector OUT.oav [max_seconds]\n";
		return 2;
	}
	const double max_s = argc > 2 ? std::stod(argv[2]) : 12.0;
	const std::vector<std::pair<std::string, int32_t>> overrides = {{"enough_advances", 4}};

	recorder rec;
	rec.bytes.insert(rec.bytes.end(), OA_VECTOR_MAGIC, OA_VECTOR_MAGIC + OA_VECTOR_MAGIC_LEN);
	uint8_t n[4];
	oa_vector_put_u32(n, static_cast<uint32_t>(overrides.size()));
	rec.bytes.insert(rec.bytes.end(), n, n + 4);

	oa::sil::firmware_config cfg{"oa_record_vector", {}};
	for (const auto &[name, value] : overrides) {
		cfg.fields.emplace_back(name, value);
		uint8_t ov[OA_VECTOR_NAME_LEN + 4] = {};
		std::memcpy(ov, name.c_str(), name.size());
		oa_vector_put_u32(ov + OA_VECTOR_NAME_LEN, static_cast<uint32_t>(value));
		rec.bytes.insert(rec.bytes.end(), ov, ov + sizeof(ov));
	}

	// The firmware on the sil board over the motor-board emulator (the harness's rig).
	std::unique_ptr<oa::sil::rig> rig;
	try {
		rig = std::make_unique<oa::sil::rig>(oa::sil::hw::motor_board_params{}, cfg, tap,
						     &rec);
	} catch (const std::exception &e) {
		std::cerr << e.what() << "\n";
		return 2;
	}
	const oa_app &app = rig->fw().app();

	std::vector<uint8_t> px(256u * 256u);
	uint32_t seed = 1992;
	uint32_t turns_at_detection = 0;
	bool detected = false, cleared = false;
	uint32_t done_at_us = 0;
	std::string tx;
	const auto max_us = static_cast<uint32_t>(max_s * 1e6);
	uint32_t now = 0;
	uint32_t next_frame_us = 0;
	for (; now <= max_us; now += step_us) {
		if (now >= next_frame_us) {
			next_frame_us += frame_us;
			if (!detected && oa_app_get_counts(&app)->detections > 0) {
				detected = true;
				turns_at_detection = oa_app_get_counts(&app)->turns;
			}
			if (detected && oa_app_get_counts(&app)->turns >= turns_at_detection + 3) {
				cleared = true;
			}
			const bool obstacle = now >= 1000000u && !cleared;
			make_frame(px, obstacle, seed);
			(void)rig->offer_frame(px.data());
		}
		if (now == 100000u) {
			(void)rig->serial_feed('Q');
		}
		if (now == 200000u) {
			(void)rig->serial_feed('C');
		}
		rig->step_firmware(now);
		for (int c; (c = rig->serial_take()) >= 0;) {
			tx.push_back(static_cast<char>(c));
		}
		rig->motors().advance_clock(static_cast<uint64_t>(step_us) * chip_clocks_per_us);
		const auto st = oa_app_get_state(&app);
		if (done_at_us == 0 && (oa_app_last_event(&app, nullptr) == OA_APP_EVENT_DONE ||
					st == OA_APP_STATE_HALTED || st == OA_APP_STATE_FAULT)) {
			done_at_us = now;
		}
		if (done_at_us != 0 && now >= done_at_us + 500000u) {
			break;
		}
	}
	std::ofstream out(argv[1], std::ios::binary);
	out.write(reinterpret_cast<const char *>(rec.bytes.data()),
		  static_cast<std::streamsize>(rec.bytes.size()));
	if (!out) {
		std::cerr << argv[1] << ": cannot write\n";
		return 2;
	}
	const auto *c = oa_app_get_counts(&app);
	std::cout << "recorded " << rec.records << " records, " << rec.bytes.size() << " bytes, "
		  << now / 1000u << " ms; scans " << c->scans << " detections " << c->detections
		  << " turns " << c->turns << " advances " << c->advances << " faults " << c->faults
		  << "; final state " << oa_app_state_name(oa_app_get_state(&app))
		  << ", last event: " << oa_app_event_text(oa_app_last_event(&app, nullptr))
		  << "\n";
	// The vector is useful when it reaches the avoidance: detection, poll, turns, advances.
	return c->detections > 0 && c->turns > 0 && c->advances > 0 ? 0 : 1;
}
