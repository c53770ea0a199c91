// Writing the harness's pictures (trajectory.png, rendered frames, plots, masks) without
// OpenCV's imgcodecs: that one library loads about 120 more shared libraries (every codec
// OpenCV knows, GDAL, ...) and made most of a short `oa-sil run` dynamic loading. PNG goes
// through libpng, PGM/PPM are written directly.
#pragma once

#include <opencv2/core.hpp>

#include <string>

namespace oa::sil
{

// Writes @p img (8-bit, 1 channel grey, 3 channels BGR or 4 channels BGRA, as cv::imwrite
// takes them) to @p path, the format chosen by the extension: .png, .pgm (grey), .ppm (BGR).
// Returns false when the file cannot be written, the extension is none of these, or the
// image is not 8-bit with 1, 3 or 4 channels (cv::imwrite reports these by false or by an
// exception; the callers turn both into one error).
bool write_image_file(const std::string &path, const cv::Mat &img);

} // namespace oa::sil
