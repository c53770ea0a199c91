// The live view of a run (oa-sil run --view, --video, --gif): an observer that draws, every
// period of simulated time, the top view of the run so far (sil/report/trajectory.hpp, the
// drawing of trajectory.png: aisle, obstacles where they are now, the vehicle, its trail and
// markers) above the camera frame (letterbox rows marked, code columns) and the firmware's
// letterbox signals of the current scan (sil/render/plot.hpp, as oa-sil render draws them),
// and hands each picture to a frame_sink. It only observes: every hook forwards to the next
// observer unchanged, and nothing it does reaches the simulation (same summary.json with and
// without it).
#pragma once

#include "scenario/scenario.hpp"
#include "sim/observer.hpp"
#include "sim/run_result.hpp"

#include <opencv2/core.hpp>

#include <cstdint>
#include <memory>
#include <string>

namespace oa::sil
{

// Where the pictures go. `live`: a frame of the window and the video (every view period);
// `gif`: a frame of the GIF (every GIF period). A frame may be both.
class frame_sink
{
      public:
	virtual ~frame_sink() = default;
	virtual void push(const cv::Mat &bgr, bool live, bool gif) = 0;
};

struct live_view_options {
	std::int64_t live_period_us = 100000; // window and video: 10 frames per simulated second
	std::int64_t gif_period_us = 0;	      // GIF frames; 0: none
	bool live = true;		      // window or video wanted
};

// The composed picture's size: top view 1162 x 440 above the camera frame (512 x 512) and the
// letterbox plot (650 x 512).
constexpr int live_view_width = 1162;
constexpr int live_view_height = 952;

class live_view final : public observer
{
      public:
	// `sc` and `seed`: the run's (the view renders the whole camera frame with a camera of
	// its own, of the scenario's kind, at the true pose; the letterbox rows are the ones the
	// firmware was given). `next`: the observer to forward to (may be null).
	live_view(const scenario &sc, std::uint64_t seed, observer *next, frame_sink &out,
		  const live_view_options &opt);
	~live_view() override;
	live_view(const live_view &) = delete;
	live_view &operator=(const live_view &) = delete;

	// The last picture, with the run's outcome in its title (every output gets it).
	void finish(const run_result &r);

	void on_scan(const scan_sample &s) override;
	void on_avoid(const avoid_sample &s) override;
	void on_motor(const motor_sample &s) override;
	void on_event(const sim_event &e) override;
	void on_truth(const truth_sample &s) override;
	void on_frame(std::int64_t utime, const frame &f) override;
	void on_fw_io(const oa_board_sil_io &io) override;
	void on_trail(const trail_sample &t) override;
	void on_marker(const marker &m) override;

	// The picture at the current state (for tests).
	cv::Mat compose(const run_result *final_result) const;

      private:
	struct state;
	std::unique_ptr<state> s_;
	observer *next_;
	frame_sink &out_;
	live_view_options opt_;
};

} // namespace oa::sil
