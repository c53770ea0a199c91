#include "imageio/image_file.hpp"

#include <png.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <memory>
#include <vector>

namespace oa::sil
{

namespace
{

std::string extension_of(const std::string &path)
{
	const auto dot = path.find_last_of('.');
	const auto slash = path.find_last_of('/');
	if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
		return "";
	}
	std::string e = path.substr(dot + 1);
	std::transform(e.begin(), e.end(), e.begin(),
		       [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
	return e;
}

struct file_closer {
	void operator()(std::FILE *f) const
	{
		std::fclose(f);
	}
};
using file_ptr = std::unique_ptr<std::FILE, file_closer>;

// One row in the file's channel order (RGB / RGBA from OpenCV's BGR / BGRA).
void file_row(const cv::Mat &img, int y, std::vector<unsigned char> &row)
{
	const int ch = img.channels();
	const unsigned char *p = img.ptr<unsigned char>(y);
	row.assign(p, p + static_cast<size_t>(img.cols) * static_cast<size_t>(ch));
	if (ch >= 3) {
		for (size_t x = 0; x < row.size(); x += static_cast<size_t>(ch)) {
			std::swap(row[x], row[x + 2]);
		}
	}
}

bool write_png(std::FILE *f, const cv::Mat &img)
{
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
	if (png == nullptr) {
		return false;
	}
	png_infop info = png_create_info_struct(png);
	if (info == nullptr) {
		png_destroy_write_struct(&png, nullptr);
		return false;
	}
	std::vector<unsigned char> row;
	// libpng reports errors by longjmp; nothing with a destructor is created after this point
	// apart from row, which lives outside.
	if (setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		return false;
	}
	png_init_io(png, f);
	const int ch = img.channels();
	const int type = ch == 1   ? PNG_COLOR_TYPE_GRAY
			 : ch == 3 ? PNG_COLOR_TYPE_RGB
				   : PNG_COLOR_TYPE_RGB_ALPHA;
	png_set_IHDR(png, info, static_cast<png_uint_32>(img.cols),
		     static_cast<png_uint_32>(img.rows), 8, type, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	// One filter (Up) and zlib level 2: libpng's default (an adaptive choice among the five
	// filters per row, level 6) took 10 % of the CPU of `oa-sil run default.json`, for its
	// trajectory picture (1588 x 982: 59 ms, 76 KB; now 13 ms, 96 KB).
	png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
	png_set_compression_level(png, 2);
	png_write_info(png, info);
	for (int y = 0; y < img.rows; ++y) {
		file_row(img, y, row);
		png_write_row(png, row.data());
	}
	png_write_end(png, nullptr);
	png_destroy_write_struct(&png, &info);
	return true;
}

bool write_pnm(std::FILE *f, const cv::Mat &img)
{
	const int ch = img.channels();
	if (std::fprintf(f, "P%d\n%d %d\n255\n", ch == 1 ? 5 : 6, img.cols, img.rows) < 0) {
		return false;
	}
	std::vector<unsigned char> row;
	for (int y = 0; y < img.rows; ++y) {
		file_row(img, y, row);
		if (std::fwrite(row.data(), 1, row.size(), f) != row.size()) {
			return false;
		}
	}
	return true;
}

} // namespace

bool write_image_file(const std::string &path, const cv::Mat &img)
{
	if (img.empty() || img.depth() != CV_8U ||
	    (img.channels() != 1 && img.channels() != 3 && img.channels() != 4)) {
		return false;
	}
	const std::string ext = extension_of(path);
	const bool png = ext == "png";
	const bool pnm =
	    (ext == "pgm" && img.channels() == 1) || (ext == "ppm" && img.channels() == 3);
	if (!png && !pnm) {
		return false;
	}
	file_ptr f(std::fopen(path.c_str(), "wb"));
	if (!f) {
		return false;
	}
	const bool ok = png ? write_png(f.get(), img) : write_pnm(f.get(), img);
	return std::fclose(f.release()) == 0 && ok;
}

} // namespace oa::sil
