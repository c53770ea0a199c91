// Pictures of one scan, drawn with OpenCV: the frame with its letterbox rows marked, and the
// letterbox signals as thesis figures 5.2.1 (average), 5.2.7 (filtered line) and 5.3.4
// (filtered line with its turning points), plus the columns the firmware marked as codes.
#pragma once

#include "camera/camera.hpp"

#include <opencv2/core.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace oa::sil
{

// The firmware's view of one frame (filled from struct oa_vision_result by the caller).
struct scan_signals {
	std::array<std::uint8_t, frame_width_px> average{};
	std::array<std::uint8_t, frame_width_px> filtered{};
	std::array<std::uint8_t, frame_width_px> turning{}; // 0 none, 1 minimum, 2 maximum
	std::vector<int> codes;				    // columns
	bool left = false, centre = false, right = false, detected = false;
};

// The frame, scaled 2x, in colour: the letterbox rows (row0 .. row0 + rows - 1) between two
// red lines, the code columns as green marks under them, `caption` in the top-left corner.
cv::Mat draw_marked_frame(const frame &f, int row0, int rows, const std::vector<int> &codes,
			  const std::string &caption);

// Three stacked panels: the letterbox average, the filtered line, and the filtered line with
// maxima (red, up) and minima (blue, down) and the code columns (green).
cv::Mat draw_letterbox_plot(const scan_signals &s, const std::string &title);

// Writes an image; throws std::runtime_error naming the path if it cannot.
void write_image(const std::string &path, const cv::Mat &img);

} // namespace oa::sil
