// The pictures of the live view go to a separate process, oa-sil-view (sil/view/viewer.cpp),
// which shows them in a window (OpenCV highgui), writes the video (OpenCV videoio) and the
// GIF (giflib). oa-sil itself links none of these (their Qt, FFmpeg and GStreamer libraries
// would load at every start of every oa-sil command), and a viewer that fails (no display,
// window closed) cannot take the run with it.
//
// Protocol, on the viewer's standard input: one line "OAVIEW1 WIDTH HEIGHT\n", then per
// picture one flags byte (bit 0: window and video, bit 1: GIF) and WIDTH x HEIGHT x 3 bytes
// of BGR; end of file ends it. The viewer answers on its standard output with one line,
// "ready" once its outputs are open, or "error: WHY".
#pragma once

#include "view/live_view.hpp"

#include <string>
#include <sys/types.h>

namespace oa::sil
{

struct viewer_args {
	bool window = false;
	std::string title;
	double hold_s = -1.0; // after the run: < 0 until a key or the window is closed
	std::string video;
	double video_fps = 10.0;
	std::string gif;
	int gif_delay_cs = 10; // GIF frame delay, 1/100 s
	double gif_scale = 0.5;
};

// Where oa-sil-view is: $OA_SIL_VIEW, else beside the running oa-sil.
std::string viewer_executable();

class viewer_process final : public frame_sink
{
      public:
	// Starts the viewer and waits for its answer; usage_error with its reason (one line)
	// when it cannot start or open its outputs.
	viewer_process(const viewer_args &a, int width, int height);
	~viewer_process() override;
	viewer_process(const viewer_process &) = delete;
	viewer_process &operator=(const viewer_process &) = delete;

	void push(const cv::Mat &bgr, bool live, bool gif) override;

	// Ends the input and waits for the viewer (with a window, until it is closed or the hold
	// is over). Returns "" when it finished well, else why not.
	std::string close();

      private:
	pid_t pid_ = -1;
	int in_ = -1;  // the viewer's stdin
	int out_ = -1; // the viewer's stdout
	int width_, height_;
	bool broken_ = false;
	std::string why_;
};

} // namespace oa::sil
