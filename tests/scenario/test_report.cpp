// summary.json, the expect check and trajectory.png, from a hand-made run_result (no
// simulation needed): the summary has every DESIGN.md field in order, nulls where unset, and
// the expectation messages name what failed.
#include "report/summary.hpp"
#include "report/trajectory.hpp"

#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

using namespace oa::sil;

namespace
{

run_result fake_run()
{
	run_result r;
	r.scenario = "fake";
	r.seed = 3;
	r.outcome = run_outcome::rejoined;
	r.host_reacquired = true;
	r.first_detection_s = 12.3456789;
	r.detection_response_s = 0.1;
	r.avoidance_response_s = 0.9;
	r.final_deviation_m = -0.0123;
	r.max_deviation_m = -0.61;
	r.rejoin_time_s = 80.0;
	r.turns = 14;
	r.advances = 31;
	r.scans = 400;
	r.sim_time_s = 100.0;
	r.wall_time_s = 0.25;
	r.realtime_factor = 400.0;
	r.events.push_back({12.3456789, "drives_taken", "obstacle from centre"});
	// a trail round a box at x = 3: host, stop, avoid to the right, recover, host
	for (int i = 0; i <= 5000; ++i) {
		const double t = i * 0.02;
		trail_sample s;
		s.t_s = t;
		s.x_m = 0.1 * t;
		const double x = s.x_m;
		s.y_m = x < 1.5	  ? 0.0
			: x < 3.0 ? -0.6 * (x - 1.5) / 1.5
			: x < 4.0 ? -0.6
			: x < 7.0 ? -0.6 * (7.0 - x) / 3.0
				  : -0.0123;
		s.phase = x < 1.5   ? drive_phase::host
			  : x < 1.6 ? drive_phase::polling
			  : x < 4.0 ? drive_phase::avoiding
			  : x < 7.0 ? drive_phase::recovering
				    : drive_phase::host;
		r.trail.push_back(s);
	}
	r.markers.push_back({marker_kind::first_seen, 10.0, 1.3, 0.0});
	r.markers.push_back({marker_kind::drives_taken, 15.0, 1.5, 0.0});
	r.markers.push_back({marker_kind::drives_given, 70.0, 7.0, 0.0});
	r.markers.push_back({marker_kind::host_reacquired, 70.5, 7.05, -0.01});
	return r;
}

} // namespace

TEST(Summary, HasEveryDesignFieldInOrderWithWallFieldsLast)
{
	const auto j = summary_json(fake_run());
	std::vector<std::string> keys;
	for (const auto &kv : j.items()) {
		keys.push_back(kv.key());
	}
	const std::vector<std::string> want = {"scenario",
					       "seed",
					       "outcome",
					       "collision",
					       "host_reacquired",
					       "first_detection_s",
					       "detection_response_s",
					       "avoidance_response_s",
					       "final_deviation_m",
					       "max_deviation_m",
					       "rejoin_time_s",
					       "turns",
					       "advances",
					       "scans",
					       "false_detections",
					       "sim_time_s",
					       "events",
					       "wall_time_s",
					       "realtime_factor"};
	EXPECT_EQ(keys, want);
	EXPECT_EQ(j["outcome"], "rejoined");
	EXPECT_DOUBLE_EQ(j["first_detection_s"].get<double>(), 12.345679); // rounded to 1 us
	EXPECT_EQ(j["events"][0]["kind"], "drives_taken");
	EXPECT_DOUBLE_EQ(j["events"][0]["t_s"].get<double>(), 12.345679);
}

TEST(Summary, UnsetFieldsAreNullNotZero)
{
	run_result r;
	r.scenario = "none";
	const auto j = summary_json(r);
	for (const char *k : {"first_detection_s", "detection_response_s", "avoidance_response_s",
			      "final_deviation_m", "max_deviation_m", "rejoin_time_s"}) {
		EXPECT_TRUE(j[k].is_null()) << k;
	}
	EXPECT_EQ(j["outcome"], "no_obstacle");
	EXPECT_TRUE(j["events"].is_array());
}

TEST(Summary, LineNamesOutcomeDeviationAndCounts)
{
	EXPECT_EQ(summary_line(fake_run()),
		  "fake: rejoined, final deviation -12.3 mm, 14 turns, 31 advances, sim 100.0 s, "
		  "400x real time");
}

TEST(Expect, AllMetGivesNoMessage)
{
	expectation e;
	e.outcome = "rejoined";
	e.collision = false;
	e.host_reacquired = true;
	e.detected = true;
	e.max_final_deviation_m = 0.02;
	e.max_abs_deviation_m = 0.7;
	e.avoid_side = "right";
	e.max_false_detections = 0;
	e.max_rejoin_time_s = 100.0;
	EXPECT_TRUE(check_expect(e, fake_run()).empty());
}

TEST(Expect, EachFailureIsNamed)
{
	expectation e;
	e.outcome = "halted_cannot_pass";
	e.collision = true;
	e.max_final_deviation_m = 0.01;
	e.avoid_side = "left";
	e.detected = false;
	const auto bad = check_expect(e, fake_run());
	ASSERT_EQ(bad.size(), 5u);
	EXPECT_EQ(bad[0], "outcome: expected halted_cannot_pass, got rejoined");
	EXPECT_EQ(bad[1], "collision: expected true, got false");
	EXPECT_EQ(bad[2], "detected: expected no detection, got one at 12.346 s");
	EXPECT_EQ(bad[3],
		  "max_final_deviation_m: expected |final_deviation_m| <= 0.0100 m, got -0.0123 m");
	EXPECT_EQ(bad[4], "avoid_side: expected left, got right (max_deviation_m -0.6100 m)");
}

TEST(Expect, NullMetricFailsABound)
{
	expectation e;
	e.max_final_deviation_m = 0.02;
	e.max_rejoin_time_s = 50.0;
	run_result r;
	const auto bad = check_expect(e, r);
	ASSERT_EQ(bad.size(), 2u);
	EXPECT_EQ(bad[0],
		  "max_final_deviation_m: expected |final_deviation_m| <= 0.0200 m, got null");
	EXPECT_EQ(bad[1], "max_rejoin_time_s: expected a rejoin within 50.0 s, got none");
}

TEST(Trajectory, WritesAReadablePictureWithTheTrailDrawn)
{
	const char *dir = std::getenv("OA_TEST_OUT");
	const std::string path = std::string(dir ? dir : ".") + "/fake_trajectory.png";
	scenario sc;
	sc.name = "fake";
	sc.camera = "geometric";
	obstacle o;
	o.shape = shape_kind::box;
	o.x_m = 3.5;
	o.y_m = 0.0;
	o.length_m = 0.3;
	o.width_m = 0.4;
	o.height_m = 0.5;
	o.material = "cardboard";
	sc.obstacles.push_back(o);
	write_trajectory_png(sc, fake_run(), path);
	const cv::Mat img = cv::imread(path, cv::IMREAD_COLOR);
	ASSERT_FALSE(img.empty());
	EXPECT_GE(img.cols, 760);
	// the avoiding stretch of the trail (red, BGR 50,50,220) is drawn somewhere
	int red = 0;
	for (int y = 0; y < img.rows; ++y) {
		for (int x = 0; x < img.cols; ++x) {
			const auto p = img.at<cv::Vec3b>(y, x);
			red += (p[2] > 200 && p[1] < 80 && p[0] < 80) ? 1 : 0;
		}
	}
	EXPECT_GT(red, 200);
}

TEST(Trajectory, UnwritablePathIsAUsageError)
{
	scenario sc;
	sc.name = "x";
	EXPECT_THROW(write_trajectory_png(sc, run_result{}, "no/such/dir/t.png"), usage_error);
	EXPECT_THROW(write_summary(run_result{}, "no/such/dir/summary.json"), usage_error);
}

// The live view's use of the drawing (sil/view): a fixed window gives a picture of exactly the
// size asked, whatever the run; an obstacle outside the window is clipped to the plot area (its
// material colour only inside the frame); remembered footprints are drawn when given.
namespace
{
int count_colour(const cv::Mat &img, cv::Rect where, cv::Vec3b bgr, int tol)
{
	int n = 0;
	for (int y = where.y; y < where.y + where.height; ++y) {
		for (int x = where.x; x < where.x + where.width; ++x) {
			const auto p = img.at<cv::Vec3b>(y, x);
			n += std::abs(p[0] - bgr[0]) <= tol && std::abs(p[1] - bgr[1]) <= tol &&
				     std::abs(p[2] - bgr[2]) <= tol
				 ? 1
				 : 0;
		}
	}
	return n;
}
} // namespace

TEST(TopView, FixedWindowHasItsSizeAndClipsToThePlot)
{
	scenario sc;
	sc.name = "window";
	sc.camera = "geometric";
	obstacle o;
	o.shape = shape_kind::box;
	o.x_m = 4.0; // straddles the window's right edge at x = 4 m
	o.y_m = 0.0;
	o.length_m = 1.0;
	o.width_m = 0.6;
	o.height_m = 0.5;
	o.material = "cardboard";
	sc.obstacles.push_back(o);
	top_view_options opt;
	opt.now_s = 1.0;
	opt.window = top_view_window{-1.0, 4.0, -2.0, 2.0, 900, 500};
	const cv::Mat img = draw_top_view(sc, fake_run(), opt);
	ASSERT_EQ(img.cols, 900);
	ASSERT_EQ(img.rows, 500);
	// cardboard is BGR 100,160,205; the plot ends at x = 4 m, left + 5 m * scale
	const double scale = std::min((900 - 64 - 24) / 5.0, (500 - 86 - 118) / 4.0);
	const int plot_right = 64 + static_cast<int>(std::floor(5.0 * scale));
	const cv::Vec3b cardboard(100, 160, 205);
	EXPECT_GT(count_colour(img, cv::Rect(64, 86, plot_right - 64, 296), cardboard, 3), 200);
	EXPECT_EQ(
	    count_colour(img, cv::Rect(plot_right + 2, 0, 900 - plot_right - 2, 500), cardboard, 3),
	    0);
}

TEST(TopView, RememberedFootprintsAreDrawn)
{
	scenario sc;
	sc.name = "memory";
	sc.camera = "geometric";
	top_view_options opt;
	const cv::Mat without = draw_top_view(sc, fake_run(), opt);
	opt.remembered.push_back({{2.0, -0.3}, {2.4, -0.3}, {2.4, 0.1}, {2.0, 0.1}});
	const cv::Mat with = draw_top_view(sc, fake_run(), opt);
	const cv::Vec3b hatch(150, 60, 150);
	const cv::Rect all(0, 0, with.cols, with.rows);
	EXPECT_EQ(count_colour(without, cv::Rect(0, 0, without.cols, without.rows), hatch, 10), 0);
	EXPECT_GT(count_colour(with, all, hatch, 10), 100);
}
