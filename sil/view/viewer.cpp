// oa-sil-view: the window, the video and the GIF of oa-sil run --view / --video / --gif.
// Started by oa-sil (sil/view/viewer_process.hpp for the protocol on stdin/stdout); not a
// command for people.
//
//   oa-sil-view [--window TITLE [--hold S]] [--video FILE [--fps F]]
//               [--gif FILE [--gif-delay-cs N] [--gif-scale S]]
//
// Video: FILE.mp4 / .mkv / .mov as H.264 (fourcc avc1, FFmpeg's libx264 in Debian 12's
// OpenCV), falling back to MPEG-4 part 2 (mp4v) where H.264 cannot be opened; FILE.avi as
// Motion JPEG (MJPG). GIF: giflib, each frame quantised to its own 256-colour table
// (GifQuantizeBuffer), looping.
#include <fcntl.h>
#include <gif_lib.h>

#include <opencv2/core.hpp>
#include <opencv2/highgui.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <unistd.h>
#include <vector>

namespace
{

struct options {
	std::string window;
	double hold_s = -1.0;
	std::string video;
	double fps = 10.0;
	std::string gif;
	int gif_delay_cs = 10;
	double gif_scale = 0.5;
};

std::string extension(const std::string &path)
{
	const auto dot = path.find_last_of('.');
	const auto slash = path.find_last_of('/');
	if (dot == std::string::npos || (slash != std::string::npos && dot < slash)) {
		return "";
	}
	std::string e = path.substr(dot + 1);
	for (auto &c : e) {
		c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
	}
	return e;
}

[[noreturn]] void fail(const std::string &why)
{
	std::cout << "error: " << why << std::endl;
	std::exit(2);
}

// A looping GIF written frame by frame.
class gif_writer
{
      public:
	gif_writer(const std::string &path, int w, int h, int delay_cs)
	    : path_(path), w_(w), h_(h), delay_cs_(delay_cs)
	{
		int err = 0;
		const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
		gif_ = fd < 0 ? nullptr : EGifOpenFileHandle(fd, &err);
		if (fd < 0) {
			fail("--gif " + path + ": cannot write (" + std::strerror(errno) + ")");
		}
		if (gif_ == nullptr) {
			fail("--gif " + path + ": cannot write (" + GifErrorString(err) + ")");
		}
		EGifSetGifVersion(gif_, true);
		if (EGifPutScreenDesc(gif_, w, h, 8, 0, nullptr) == GIF_ERROR) {
			fail("--gif " + path + ": " + GifErrorString(gif_->Error));
		}
		// NETSCAPE2.0 application extension: loop for ever
		const unsigned char app[] = {'N', 'E', 'T', 'S', 'C', 'A', 'P', 'E', '2', '.', '0'};
		const unsigned char loop[] = {1, 0, 0};
		if (EGifPutExtensionLeader(gif_, APPLICATION_EXT_FUNC_CODE) == GIF_ERROR ||
		    EGifPutExtensionBlock(gif_, 11, app) == GIF_ERROR ||
		    EGifPutExtensionBlock(gif_, 3, loop) == GIF_ERROR ||
		    EGifPutExtensionTrailer(gif_) == GIF_ERROR) {
			fail("--gif " + path + ": " + GifErrorString(gif_->Error));
		}
	}
	~gif_writer()
	{
		(void)close();
	}

	// Returns false on a write error.
	bool add(const cv::Mat &bgr)
	{
		const std::size_t n = static_cast<std::size_t>(w_) * static_cast<std::size_t>(h_);
		std::vector<GifByteType> r(n), g(n), b(n), idx(n);
		for (int y = 0; y < h_; ++y) {
			const auto *p = bgr.ptr<cv::Vec3b>(y);
			for (int x = 0; x < w_; ++x) {
				const std::size_t i = static_cast<std::size_t>(y) * w_ + x;
				b[i] = p[x][0];
				g[i] = p[x][1];
				r[i] = p[x][2];
			}
		}
		int colours = 256;
		std::vector<GifColorType> map(256);
		if (GifQuantizeBuffer(static_cast<unsigned>(w_), static_cast<unsigned>(h_),
				      &colours, r.data(), g.data(), b.data(), idx.data(),
				      map.data()) == GIF_ERROR) {
			return false;
		}
		ColorMapObject *cm = GifMakeMapObject(256, map.data());
		GraphicsControlBlock gcb{};
		gcb.DisposalMode = DISPOSAL_UNSPECIFIED;
		gcb.DelayTime = delay_cs_;
		gcb.TransparentColor = NO_TRANSPARENT_COLOR;
		GifByteType ext[4];
		const std::size_t len = EGifGCBToExtension(&gcb, ext);
		bool ok = cm != nullptr &&
			  EGifPutExtension(gif_, GRAPHICS_EXT_FUNC_CODE, static_cast<int>(len),
					   ext) != GIF_ERROR &&
			  EGifPutImageDesc(gif_, 0, 0, w_, h_, false, cm) != GIF_ERROR;
		for (int y = 0; ok && y < h_; ++y) {
			ok = EGifPutLine(gif_, idx.data() + static_cast<std::size_t>(y) * w_, w_) !=
			     GIF_ERROR;
		}
		GifFreeMapObject(cm);
		frames_ += ok ? 1 : 0;
		return ok;
	}

	bool close()
	{
		if (gif_ == nullptr) {
			return true;
		}
		int err = 0;
		const bool ok = EGifCloseFile(gif_, &err) != GIF_ERROR;
		gif_ = nullptr;
		return ok;
	}
	int frames() const
	{
		return frames_;
	}

      private:
	std::string path_;
	int w_, h_, delay_cs_;
	GifFileType *gif_ = nullptr;
	int frames_ = 0;
};

cv::VideoWriter open_video(const std::string &path, double fps, cv::Size size)
{
	const std::string e = extension(path);
	std::vector<const char *> codecs;
	if (e == "mp4" || e == "mkv" || e == "mov") {
		codecs = {"avc1", "mp4v"};
	} else if (e == "avi") {
		codecs = {"MJPG"};
	} else {
		fail("--video " + path +
		     ": use a .mp4, .mkv, .mov (H.264) or .avi (Motion JPEG) file");
	}
	for (const char *c : codecs) {
		cv::VideoWriter w(path, cv::CAP_FFMPEG,
				  cv::VideoWriter::fourcc(c[0], c[1], c[2], c[3]), fps, size);
		if (w.isOpened()) {
			return w;
		}
	}
	fail("--video " + path + ": cannot open it for writing (directory missing, or no codec)");
}

bool window_open(const std::string &name)
{
	try {
		return cv::getWindowProperty(name, cv::WND_PROP_VISIBLE) >= 1.0;
	} catch (const cv::Exception &) {
		return false;
	}
}

} // namespace

int main(int argc, char **argv)
{
	options o;
	for (int i = 1; i < argc; ++i) {
		const std::string a = argv[i];
		if (i + 1 >= argc) {
			fail("oa-sil-view: " + a + " needs a value");
		}
		const std::string v = argv[++i];
		if (a == "--window") {
			o.window = v;
		} else if (a == "--hold") {
			o.hold_s = std::atof(v.c_str());
		} else if (a == "--video") {
			o.video = v;
		} else if (a == "--fps") {
			o.fps = std::atof(v.c_str());
		} else if (a == "--gif") {
			o.gif = v;
		} else if (a == "--gif-delay-cs") {
			o.gif_delay_cs = std::atoi(v.c_str());
		} else if (a == "--gif-scale") {
			o.gif_scale = std::atof(v.c_str());
		} else {
			fail("oa-sil-view: unknown option " + a);
		}
	}
	// Ctrl-C stops oa-sil's run, which then ends this input: the video is finished, not cut.
	std::signal(SIGINT, SIG_IGN);

	int w = 0, h = 0;
	if (std::scanf("OAVIEW1 %d %d", &w, &h) != 2 || std::getchar() != '\n' || w <= 0 ||
	    h <= 0 || w > 8192 || h > 8192) {
		fail("oa-sil-view: no OAVIEW1 header on its input");
	}
	cv::VideoWriter video;
	if (!o.video.empty()) {
		video = open_video(o.video, o.fps, cv::Size(w, h));
	}
	const cv::Size gif_size(std::max(1, static_cast<int>(w * o.gif_scale)),
				std::max(1, static_cast<int>(h * o.gif_scale)));
	std::unique_ptr<gif_writer> gif;
	if (!o.gif.empty()) {
		gif = std::make_unique<gif_writer>(o.gif, gif_size.width, gif_size.height,
						   o.gif_delay_cs);
	}
	bool shown = false;
	if (!o.window.empty()) {
		if (std::getenv("DISPLAY") == nullptr &&
		    std::getenv("WAYLAND_DISPLAY") == nullptr) {
			fail("--view: no display ($DISPLAY is not set; under ssh use -X, or "
			     "xvfb-run for a virtual one)");
		}
		cv::namedWindow(o.window,
				cv::WINDOW_NORMAL | cv::WINDOW_KEEPRATIO | cv::WINDOW_GUI_NORMAL);
		cv::resizeWindow(o.window, w, h);
		shown = true;
	}
	std::cout << "ready" << std::endl;

	cv::Mat img(h, w, CV_8UC3);
	const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * 3;
	std::string error;
	int live_frames = 0;
	while (true) {
		const int flags = std::getchar();
		if (flags == EOF) {
			break;
		}
		if (std::fread(img.data, 1, n, stdin) != n) {
			error = "the picture stream ended inside a picture";
			break;
		}
		if ((flags & 1) != 0) {
			++live_frames;
			if (video.isOpened()) {
				video.write(img);
			}
			if (shown) {
				cv::imshow(o.window, img);
				(void)cv::waitKey(1);
				shown = window_open(o.window); // closed by hand: the run goes on
			}
		}
		if ((flags & 2) != 0 && gif) {
			cv::Mat small;
			cv::resize(img, small, gif_size, 0, 0, cv::INTER_AREA);
			if (!gif->add(small) && error.empty()) {
				error = "--gif " + o.gif + ": write error";
			}
		}
	}
	video.release();
	if (gif && !gif->close() && error.empty()) {
		error = "--gif " + o.gif + ": write error";
	}
	if (shown) {
		std::signal(SIGINT, SIG_DFL);
		if (o.hold_s < 0) {
			std::cerr
			    << "oa-sil: the run has ended: press a key in the window or close it"
			    << std::endl;
		}
		const double until = o.hold_s < 0 ? 1e300 : o.hold_s * 1000.0;
		for (double waited = 0; waited < until && window_open(o.window); waited += 50) {
			if (cv::waitKey(50) >= 0) {
				break;
			}
		}
		cv::destroyAllWindows();
	}
	if (!error.empty()) {
		fail(error);
	}
	(void)live_frames;
	return 0;
}
