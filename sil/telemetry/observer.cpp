// Sample -> LCM message conversions and the telemetry observer.
#include "telemetry/observer.hpp"
#include "common/units.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <sstream>
#include <cmath>

namespace oa::telemetry
{

namespace
{

constexpr double rad_to_deg = 180.0 / oa::sil::units::pi;

int16_t to_i16(int v)
{
	return static_cast<int16_t>(std::clamp(v, -32768, 32767));
}

int8_t to_i8(int v)
{
	return static_cast<int8_t>(std::clamp(v, -128, 127));
}

} // namespace

oa::scan_t to_msg(const oa::sil::scan_sample &s, int32_t scan_count)
{
	oa::scan_t m{};
	m.utime = s.utime;
	m.scan_count = scan_count;
	std::copy(s.average.begin(), s.average.end(), m.average_grey);
	std::copy(s.filtered.begin(), s.filtered.end(), m.filtered_grey);
	std::copy(s.turning.begin(), s.turning.end(), m.turning);
	m.code_cols.clear();
	for (int c : s.codes) {
		m.code_cols.push_back(to_i16(c));
	}
	std::sort(m.code_cols.begin(), m.code_cols.end());
	m.ncodes = to_i16(static_cast<int>(m.code_cols.size()));
	m.code_cols.resize(static_cast<std::size_t>(m.ncodes));
	m.leftmost_col = m.code_cols.empty() ? int16_t{-1} : m.code_cols.front();
	m.rightmost_col = m.code_cols.empty() ? int16_t{-1} : m.code_cols.back();
	m.left = s.left;
	m.centre = s.centre;
	m.right = s.right;
	m.detected = s.detected;
	m.poll_positives = to_i8(s.poll_positive);
	m.poll_scans = to_i8(s.poll_total);
	return m;
}

oa::avoid_t to_msg(const oa::sil::avoid_sample &s)
{
	oa::avoid_t m{};
	m.utime = s.utime;
	m.phase = s.phase;
	m.turnslog_steps = to_i16(s.turnslog_steps);
	m.deverror_u = s.deverror_u;
	m.destheta_steps = to_i16(s.destheta_steps);
	m.errtheta_steps = to_i16(s.errtheta_steps);
	m.canpass = s.canpass;
	m.passedyet = s.passedyet;
	m.side = to_i8(s.side);
	return m;
}

oa::motor_t to_msg(const oa::sil::motor_sample &s)
{
	oa::motor_t m{};
	m.utime = s.utime;
	m.chip = to_i8(s.axis); /* the sample's axis is the chip index */
	m.mode = s.mode;
	m.flags = s.flags;
	m.command_pos_counts = s.command_pos_counts;
	m.actual_pos_counts = s.actual_pos_counts;
	m.actual_vel_q12_4 = s.velocity_counts_per_sample_q4;
	m.motor_command = to_i16(s.motor_command);
	m.host_master = s.host_master;
	return m;
}

oa::event_t to_msg(const oa::sil::sim_event &e)
{
	oa::event_t m{};
	m.utime = e.utime;
	m.kind = e.kind;
	m.detail = e.detail;
	return m;
}

oa::sim_truth_t to_msg(const oa::sil::truth_sample &s)
{
	oa::sim_truth_t m{};
	m.utime = s.utime;
	m.x_m = s.pose.x_m;
	m.y_m = s.pose.y_m;
	m.heading_deg = s.pose.heading_rad * rad_to_deg;
	m.speed_m_s = s.speed_m_s;
	m.yaw_rate_deg_s = s.yaw_rate_rad_s * rad_to_deg;
	m.wheel_speed_m_s[0] = s.wheel_speed_m_s[0];
	m.wheel_speed_m_s[1] = s.wheel_speed_m_s[1];
	m.contact = s.contact;
	m.obstacle_in_light = s.obstacle_in_light;
	const std::size_t n = std::min<std::size_t>(s.obstacle_poses.size(), 32767);
	m.nobstacles = static_cast<int16_t>(n);
	for (std::size_t i = 0; i < n; ++i) {
		m.obstacle_x_m.push_back(s.obstacle_poses[i].x_m);
		m.obstacle_y_m.push_back(s.obstacle_poses[i].y_m);
		m.obstacle_heading_deg.push_back(s.obstacle_poses[i].heading_rad * rad_to_deg);
	}
	return m;
}

oa::sim_frame_t to_msg(int64_t utime, const oa::sil::frame &f, int32_t frame_count)
{
	oa::sim_frame_t m{};
	m.utime = utime;
	m.frame_count = frame_count;
	m.width_px = oa::sil::frame_width_px;
	m.height_px = oa::sil::frame_height_px;
	m.npixels = static_cast<int32_t>(f.px.size());
	m.pixels_grey.assign(f.px.begin(), f.px.end());
	return m;
}

void lcm_observer::on_scan(const oa::sil::scan_sample &s)
{
	oa::scan_t m = to_msg(s, scans_++);
	if (m.utime == 0 && io_open_ && io_.step_count >= 0) {
		m.utime = io_.utime; /* a sample without a time: the step it came from */
	}
	send(chan_scan, m);
}

void lcm_observer::on_avoid(const oa::sil::avoid_sample &s)
{
	oa::avoid_t m = to_msg(s);
	if (m.utime == 0 && io_open_ && io_.step_count >= 0) {
		m.utime = io_.utime;
	}
	send(chan_avoid, m);
}

void lcm_observer::on_motor(const oa::sil::motor_sample &s)
{
	send(chan_motor, to_msg(s));
}

void lcm_observer::on_event(const oa::sil::sim_event &e)
{
	send(chan_event, to_msg(e));
}

void lcm_observer::on_truth(const oa::sil::truth_sample &s)
{
	send(chan_truth, to_msg(s));
}

void lcm_observer::on_frame(std::int64_t utime, const oa::sil::frame &f)
{
	if (opt_.frames) {
		send(chan_frame, to_msg(utime, f, frames_++));
	}
}

oa::fw_io_record_t to_msg(const oa_board_sil_io &io)
{
	oa::fw_io_record_t r{};
	r.op = static_cast<int8_t>(io.kind);
	r.port = static_cast<int8_t>(io.port);
	r.value = io.value;
	r.row = static_cast<int16_t>(io.row);
	r.len = static_cast<int16_t>(io.len);
	r.result = io.result;
	if (io.kind == OA_BOARD_SIL_IO_FS_LINE && io.line != nullptr) {
		r.data.assign(io.line, io.line + io.len);
	}
	r.ndata = static_cast<int16_t>(r.data.size());
	return r;
}

void lcm_observer::on_fw_io(const oa_board_sil_io &io)
{
	if (io.kind == OA_BOARD_SIL_IO_TICK) {
		finish();
		io_ = fw_io_step{};
		io_.utime = static_cast<int64_t>(io.now_us);
		io_.step_count = next_step_++;
		io_open_ = true;
		return;
	}
	if (!io_open_) {
		/* before the first tick: the firmware's initialisation */
		io_ = fw_io_step{};
		io_.step_count = -1;
		io_open_ = true;
	}
	io_.records.push_back(to_msg(io));
}

void lcm_observer::publish_scenario(const std::string &path, std::optional<uint64_t> seed)
{
	std::ifstream in(path);
	std::stringstream text;
	text << in.rdbuf();
	if (!in) {
		throw telemetry_error("cannot read scenario '" + path + "' for the log");
	}
	nlohmann::ordered_json doc = nlohmann::ordered_json::parse(text.str(), nullptr, false);
	if (doc.is_discarded() || !doc.is_object()) {
		throw telemetry_error("scenario '" + path + "' is not a JSON object");
	}
	if (seed) {
		doc["seed"] = *seed;
	}
	oa::event_t e{};
	e.utime = 0;
	e.kind = event_kind_scenario;
	e.detail = doc.dump();
	send(chan_event, e);
}

void lcm_observer::publish_fw_io(const fw_io_step &io)
{
	send(chan_fw_io, encode_fw_io(io));
}

void lcm_observer::finish()
{
	if (io_open_) {
		send(chan_fw_io, encode_fw_io(io_));
		io_open_ = false;
		io_ = fw_io_step{};
	}
}

void lcm_observer::publish_end_of_run()
{
	finish();
	out_.publish(chan_event, end_of_run_event(last_utime_, sent_, counts_));
}

oa::event_t end_of_run_event(int64_t utime, uint64_t records,
			     const std::map<std::string, uint64_t> &channels)
{
	nlohmann::ordered_json d;
	d["records"] = records;
	d["channels"] = nlohmann::ordered_json::object();
	for (const auto &kv : channels) {
		d["channels"][kv.first] = kv.second;
	}
	oa::event_t e{};
	e.utime = utime;
	e.kind = event_kind_end_of_run;
	e.detail = d.dump();
	return e;
}

lcm_observer::~lcm_observer()
{
	try {
		finish();
	} catch (...) {
		/* a destructor must not throw; the run already reported its sink errors */
	}
}

} // namespace oa::telemetry
