// libFuzzer target: the PGM reader of oa-sil detect, then the vision pipeline on whatever it
// accepts. A rejected input must throw pgm_error with a one-line message; an accepted one
// must round-trip through encode_pgm.
#include "pgm/pgm.hpp"

extern "C" {
#include "oa/vision.h"
}

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
	oa::sil::frame f;
	try {
		f = oa::sil::parse_pgm(data, size);
	} catch (const oa::sil::pgm_error &e) {
		const char *msg = e.what();
		if (msg[0] == '\0' || std::strchr(msg, '\n') != nullptr) {
			__builtin_trap();
		}
		return 0;
	}
	const auto bytes = oa::sil::encode_pgm(f);
	const oa::sil::frame g = oa::sil::parse_pgm(bytes.data(), bytes.size());
	if (g.px != f.px) {
		__builtin_trap();
	}
	oa_vision_cfg cfg;
	oa_vision_cfg_default(&cfg);
	oa_vision_result r{};
	if (oa_vision_process_lines(&cfg, &cfg.tmpl, f.row(cfg.row0), &r) != 0) {
		__builtin_trap();
	}
	return 0;
}
