// Binary PGM (netpbm P5) frames: the camera's 256 x 256 8-bit image on disk.
//
// Reads only what the camera produces: magic "P5", width 256, height 256, maxval 255, one
// image. Header comments (# to end of line) are allowed. Anything else is rejected with a
// pgm_error whose one-line message names the problem (not a P5 file, wrong size, maxval,
// truncated or trailing data). Parsing is on a byte buffer, so the fuzzer drives the same code.
#pragma once

#include "camera/camera.hpp"

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace oa::sil
{

// Bad PGM input; what() is one line without a trailing newline.
struct pgm_error : std::runtime_error {
	using std::runtime_error::runtime_error;
};

// Parses a whole P5 file held in memory. Throws pgm_error.
frame parse_pgm(const std::uint8_t *data, std::size_t size);

// Reads and parses a P5 file. Throws pgm_error (naming the path) when it cannot be opened or
// read, or is not a valid camera frame.
frame read_pgm(const std::string &path);

// The P5 encoding of a frame ("P5\n256 256\n255\n" + 65536 bytes).
std::vector<std::uint8_t> encode_pgm(const frame &f);

// Writes a frame as P5. Throws pgm_error when the file cannot be written.
void write_pgm(const std::string &path, const frame &f);

} // namespace oa::sil
