#include "pgm/pgm.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace oa::sil
{
namespace
{

constexpr std::size_t pixel_count = static_cast<std::size_t>(frame_width_px) * frame_height_px;

bool is_space(std::uint8_t c)
{
	return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f';
}

// Cursor over the header: skips whitespace and comments, reads unsigned decimals.
class header_reader
{
      public:
	header_reader(const std::uint8_t *data, std::size_t size) : data_(data), size_(size)
	{
	}

	std::size_t pos() const
	{
		return pos_;
	}

	void skip_space_and_comments()
	{
		while (pos_ < size_) {
			if (data_[pos_] == '#') {
				while (pos_ < size_ && data_[pos_] != '\n' && data_[pos_] != '\r') {
					pos_++;
				}
			} else if (is_space(data_[pos_])) {
				pos_++;
			} else {
				return;
			}
		}
	}

	// A decimal field of the header, preceded by whitespace or comments.
	unsigned long number(const char *what)
	{
		skip_space_and_comments();
		if (pos_ >= size_) {
			throw pgm_error(std::string("truncated header: no ") + what);
		}
		if (data_[pos_] < '0' || data_[pos_] > '9') {
			throw pgm_error(std::string("bad header: ") + what + " is not a number");
		}
		unsigned long v = 0;
		int digits = 0;
		while (pos_ < size_ && data_[pos_] >= '0' && data_[pos_] <= '9') {
			if (++digits > 9) {
				throw pgm_error(std::string("bad header: ") + what +
						" is too large");
			}
			v = v * 10u + static_cast<unsigned long>(data_[pos_] - '0');
			pos_++;
		}
		return v;
	}

	// The single whitespace byte that ends the header.
	void end_of_header()
	{
		if (pos_ >= size_) {
			throw pgm_error("truncated header: no pixel data after maxval");
		}
		if (!is_space(data_[pos_])) {
			throw pgm_error("bad header: maxval is not followed by whitespace");
		}
		pos_++;
	}

      private:
	const std::uint8_t *data_;
	std::size_t size_;
	std::size_t pos_ = 0;
};

} // namespace

frame parse_pgm(const std::uint8_t *data, std::size_t size)
{
	if (size < 2 || data[0] != 'P') {
		throw pgm_error("not a PGM file (no P5 magic number)");
	}
	if (data[1] != '5') {
		if (data[1] == '2') {
			throw pgm_error("not a binary PGM: P2 (ASCII) is not supported, use P5");
		}
		throw pgm_error("not a binary PGM (magic number is not P5)");
	}
	header_reader h(data + 2, size - 2);
	if (size > 2 && !is_space(data[2]) && data[2] != '#') {
		throw pgm_error("bad header: no whitespace after P5");
	}
	const unsigned long width = h.number("width");
	const unsigned long height = h.number("height");
	const unsigned long maxval = h.number("maxval");
	h.end_of_header();
	if (width != static_cast<unsigned long>(frame_width_px) ||
	    height != static_cast<unsigned long>(frame_height_px)) {
		throw pgm_error("wrong frame size " + std::to_string(width) + "x" +
				std::to_string(height) + ", the camera frame is 256x256");
	}
	if (maxval != 255u) {
		throw pgm_error("maxval " + std::to_string(maxval) +
				" is not supported, the camera frame is 8-bit (maxval 255)");
	}
	const std::size_t start = 2 + h.pos();
	const std::size_t have = size - start;
	if (have < pixel_count) {
		throw pgm_error("truncated pixel data: " + std::to_string(have) + " of " +
				std::to_string(pixel_count) + " bytes");
	}
	if (have > pixel_count) {
		throw pgm_error("trailing data: " + std::to_string(have - pixel_count) +
				" bytes after the 256x256 pixels");
	}
	frame f;
	std::copy(data + start, data + start + pixel_count, f.px.begin());
	return f;
}

frame read_pgm(const std::string &path)
{
	std::error_code ec;
	if (std::filesystem::is_directory(path, ec)) {
		throw pgm_error(path + ": is a directory, not a PGM file");
	}
	std::ifstream in(path, std::ios::binary);
	if (!in) {
		throw pgm_error(path + ": cannot open (" + std::strerror(errno) + ")");
	}
	std::vector<std::uint8_t> bytes;
	try {
		bytes.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
	} catch (const std::exception &) {
		throw pgm_error(path + ": read error");
	}
	if (in.bad()) {
		throw pgm_error(path + ": read error");
	}
	try {
		return parse_pgm(bytes.data(), bytes.size());
	} catch (const pgm_error &e) {
		throw pgm_error(path + ": " + e.what());
	}
}

std::vector<std::uint8_t> encode_pgm(const frame &f)
{
	static const char header[] = "P5\n256 256\n255\n";
	constexpr std::size_t header_len = sizeof(header) - 1;
	// Sized once and filled in place (growing by insert trips a GCC 12 -O3 array-bounds
	// false positive).
	std::vector<std::uint8_t> out(header_len + f.px.size());
	std::copy(header, header + header_len, out.begin());
	std::copy(f.px.begin(), f.px.end(), out.begin() + static_cast<std::ptrdiff_t>(header_len));
	return out;
}

void write_pgm(const std::string &path, const frame &f)
{
	const auto bytes = encode_pgm(f);
	std::ofstream out(path, std::ios::binary);
	out.write(reinterpret_cast<const char *>(bytes.data()),
		  static_cast<std::streamsize>(bytes.size()));
	if (!out) {
		throw pgm_error(path + ": cannot write");
	}
}

} // namespace oa::sil
