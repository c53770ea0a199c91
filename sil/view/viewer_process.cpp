#include "view/viewer_process.hpp"

#include "common/error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <climits>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <vector>

extern char **environ;

namespace oa::sil
{

namespace
{

bool write_all(int fd, const void *data, std::size_t n)
{
	const char *p = static_cast<const char *>(data);
	while (n > 0) {
		const ssize_t w = ::write(fd, p, n);
		if (w < 0 && errno == EINTR) {
			continue;
		}
		if (w <= 0) {
			return false;
		}
		p += w;
		n -= static_cast<std::size_t>(w);
	}
	return true;
}

std::string read_line(int fd)
{
	std::string s;
	char c = 0;
	while (true) {
		const ssize_t r = ::read(fd, &c, 1);
		if (r < 0 && errno == EINTR) {
			continue;
		}
		if (r <= 0 || c == '\n') {
			return s;
		}
		s += c;
	}
}

std::string num(double v)
{
	char buf[64];
	std::snprintf(buf, sizeof buf, "%g", v);
	return buf;
}

} // namespace

std::string viewer_executable()
{
	if (const char *e = std::getenv("OA_SIL_VIEW"); e != nullptr && *e != '\0') {
		return e;
	}
	std::error_code ec;
	const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
	if (ec) {
		return "oa-sil-view";
	}
	return (self.parent_path() / "oa-sil-view").string();
}

viewer_process::viewer_process(const viewer_args &a, int width, int height)
    : width_(width), height_(height)
{
	const std::string exe = viewer_executable();
	if (::access(exe.c_str(), X_OK) != 0) {
		throw usage_error("--view/--video/--gif: " + exe +
				  " is missing (it is built where OpenCV's highgui and videoio and "
				  "giflib are installed: tools/setup.sh --view)");
	}
	std::vector<std::string> args = {exe};
	if (a.window) {
		args.insert(args.end(), {"--window", a.title, "--hold", num(a.hold_s)});
	}
	if (!a.video.empty()) {
		args.insert(args.end(), {"--video", a.video, "--fps", num(a.video_fps)});
	}
	if (!a.gif.empty()) {
		args.insert(args.end(),
			    {"--gif", a.gif, "--gif-delay-cs", std::to_string(a.gif_delay_cs),
			     "--gif-scale", num(a.gif_scale)});
	}
	std::vector<char *> argv;
	for (auto &s : args) {
		argv.push_back(s.data());
	}
	argv.push_back(nullptr);

	int to[2], from[2];
	if (::pipe2(to, O_CLOEXEC) != 0 || ::pipe2(from, O_CLOEXEC) != 0) {
		throw usage_error(std::string("--view: cannot make a pipe: ") +
				  std::strerror(errno));
	}
	posix_spawn_file_actions_t fa;
	posix_spawn_file_actions_init(&fa);
	posix_spawn_file_actions_adddup2(&fa, to[0], 0);
	posix_spawn_file_actions_adddup2(&fa, from[1], 1);
	const int rc = posix_spawn(&pid_, exe.c_str(), &fa, nullptr, argv.data(), environ);
	posix_spawn_file_actions_destroy(&fa);
	::close(to[0]);
	::close(from[1]);
	in_ = to[1];
	out_ = from[0];
	if (rc != 0) {
		pid_ = -1;
		throw usage_error("--view: cannot start " + exe + ": " + std::strerror(rc));
	}
	// A viewer that goes away must not kill oa-sil with SIGPIPE: the write fails instead.
	::signal(SIGPIPE, SIG_IGN);
	const std::string head =
	    "OAVIEW1 " + std::to_string(width) + " " + std::to_string(height) + "\n";
	const bool sent = write_all(in_, head.data(), head.size());
	const std::string answer = read_line(out_);
	if (!sent || answer != "ready") {
		const std::string why = answer.rfind("error: ", 0) == 0
					    ? answer.substr(7)
					    : "the viewer " + exe + " did not start";
		(void)close();
		throw usage_error(why);
	}
}

viewer_process::~viewer_process()
{
	(void)close();
}

void viewer_process::push(const cv::Mat &bgr, bool live, bool gif)
{
	if (broken_ || in_ < 0) {
		return;
	}
	CV_Assert(bgr.type() == CV_8UC3 && bgr.cols == width_ && bgr.rows == height_ &&
		  bgr.isContinuous());
	const unsigned char flags = static_cast<unsigned char>((live ? 1 : 0) | (gif ? 2 : 0));
	if (!write_all(in_, &flags, 1) ||
	    !write_all(in_, bgr.data, static_cast<std::size_t>(width_) * height_ * 3)) {
		broken_ = true;
		why_ = "the viewer stopped before the run's end";
	}
}

std::string viewer_process::close()
{
	if (in_ >= 0) {
		::close(in_);
		in_ = -1;
	}
	if (pid_ > 0) {
		int st = 0;
		while (::waitpid(pid_, &st, 0) < 0 && errno == EINTR) {
		}
		pid_ = -1;
		if (!WIFEXITED(st) || WEXITSTATUS(st) != 0) {
			std::string tail = out_ >= 0 ? read_line(out_) : std::string();
			if (tail.rfind("error: ", 0) == 0) {
				why_ = tail.substr(7);
			} else if (why_.empty()) {
				why_ = WIFEXITED(st) ? "the viewer exited with status " +
							   std::to_string(WEXITSTATUS(st))
						     : "the viewer was killed by signal " +
							   std::to_string(WTERMSIG(st));
			}
		}
	}
	if (out_ >= 0) {
		::close(out_);
		out_ = -1;
	}
	return why_;
}

} // namespace oa::sil
