#include "render/plot.hpp"
#include "imageio/image_file.hpp"

#include <opencv2/imgproc.hpp>

#include <stdexcept>

namespace oa::sil
{

namespace
{

const cv::Scalar black(0, 0, 0);
const cv::Scalar grey(150, 150, 150);
const cv::Scalar light(225, 225, 225);
const cv::Scalar red(40, 40, 220);
const cv::Scalar blue(200, 80, 20);
const cv::Scalar green(40, 170, 40);

constexpr int panel_w = 800;
constexpr int panel_h = 210;
constexpr int margin_l = 48;
constexpr int margin_r = 16;
constexpr int margin_t = 26;
constexpr int margin_b = 24;

int col_x(double c)
{
	return margin_l + static_cast<int>(c * (panel_w - margin_l - margin_r) / 255.0 + 0.5);
}

int grey_y(double g)
{
	return margin_t +
	       static_cast<int>((255.0 - g) * (panel_h - margin_t - margin_b) / 255.0 + 0.5);
}

void axes(cv::Mat &p, const std::string &label)
{
	cv::rectangle(p, cv::Point(col_x(0), grey_y(255)), cv::Point(col_x(255), grey_y(0)), grey);
	for (int c = 0; c <= 256; c += 32) {
		const int x = col_x(std::min(c, 255));
		cv::line(p, cv::Point(x, grey_y(0)), cv::Point(x, grey_y(0) + 4), black);
		cv::putText(p, std::to_string(std::min(c, 255)), cv::Point(x - 10, panel_h - 6),
			    cv::FONT_HERSHEY_PLAIN, 0.9, black);
	}
	for (int g : {0, 128, 255}) {
		cv::line(p, cv::Point(col_x(0), grey_y(g)), cv::Point(col_x(255), grey_y(g)),
			 light);
		cv::putText(p, std::to_string(g), cv::Point(8, grey_y(g) + 4),
			    cv::FONT_HERSHEY_PLAIN, 0.9, black);
	}
	cv::putText(p, label, cv::Point(margin_l, 18), cv::FONT_HERSHEY_SIMPLEX, 0.5, black, 1,
		    cv::LINE_AA);
}

void polyline(cv::Mat &p, const std::array<std::uint8_t, frame_width_px> &v, cv::Scalar colour)
{
	std::vector<cv::Point> pts;
	for (int c = 0; c < frame_width_px; ++c) {
		pts.emplace_back(col_x(c), grey_y(v[static_cast<std::size_t>(c)]));
	}
	cv::polylines(p, pts, false, colour, 1, cv::LINE_AA);
}

} // namespace

cv::Mat draw_marked_frame(const frame &f, int row0, int rows, const std::vector<int> &codes,
			  const std::string &caption)
{
	const cv::Mat grey8(frame_height_px, frame_width_px, CV_8U,
			    const_cast<std::uint8_t *>(f.px.data()));
	cv::Mat big;
	cv::resize(grey8, big, cv::Size(), 2.0, 2.0, cv::INTER_NEAREST);
	cv::Mat out;
	cv::cvtColor(big, out, cv::COLOR_GRAY2BGR);
	const int y0 = 2 * row0 - 1;
	const int y1 = 2 * (row0 + rows);
	cv::line(out, cv::Point(0, y0), cv::Point(out.cols - 1, y0), red);
	cv::line(out, cv::Point(0, y1), cv::Point(out.cols - 1, y1), red);
	for (int c : codes) {
		const int x = 2 * c + 1;
		cv::line(out, cv::Point(x, std::max(0, y0 - 8)), cv::Point(x, y0 - 1), green, 2);
	}
	cv::putText(out, caption, cv::Point(6, 16), cv::FONT_HERSHEY_SIMPLEX, 0.45,
		    cv::Scalar(0, 220, 255), 1, cv::LINE_AA);
	return out;
}

cv::Mat draw_letterbox_plot(const scan_signals &s, const std::string &title)
{
	cv::Mat a(panel_h, panel_w, CV_8UC3, cv::Scalar(255, 255, 255));
	cv::Mat b = a.clone();
	cv::Mat c = a.clone();
	axes(a, title + ": letterbox average of 8 rows (thesis fig. 5.2.1)");
	polyline(a, s.average, black);
	axes(b, "recursive low-pass y[n] = (x[n] + 3 y[n-1]) >> 2 (fig. 5.2.7)");
	polyline(b, s.filtered, black);
	std::string flags = std::string("turning points (fig. 5.3.4): red max, blue min, green "
					"codes") +
			    (s.detected ? " - DETECTED" : " - no code") + (s.left ? " L" : "") +
			    (s.centre ? " C" : "") + (s.right ? " R" : "");
	axes(c, flags);
	polyline(c, s.filtered, grey);
	for (int col : s.codes) {
		cv::line(c, cv::Point(col_x(col), grey_y(255)), cv::Point(col_x(col), grey_y(0)),
			 green, 2);
	}
	for (int col = 0; col < frame_width_px; ++col) {
		const auto t = s.turning[static_cast<std::size_t>(col)];
		const int x = col_x(col);
		const int y = grey_y(s.filtered[static_cast<std::size_t>(col)]);
		if (t == 2) {
			cv::line(c, cv::Point(x, y), cv::Point(x, y - 14), red, 2);
		} else if (t == 1) {
			cv::line(c, cv::Point(x, y), cv::Point(x, y + 14), blue, 2);
		}
	}
	cv::Mat out;
	cv::vconcat(std::vector<cv::Mat>{a, b, c}, out);
	return out;
}

void write_image(const std::string &path, const cv::Mat &img)
{
	bool ok = false;
	try {
		ok = write_image_file(path, img);
	} catch (const cv::Exception &) {
		ok = false;
	}
	if (!ok) {
		throw std::runtime_error("cannot write image '" + path + "'");
	}
}

} // namespace oa::sil
