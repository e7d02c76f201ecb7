#include "suite/run_charts.h"

#include <cmath>
#include <filesystem>
#include <mutex>

#include "common/vehicle_params.h"
#include "plot/chart.h"

namespace autopath::suite {
namespace {

std::mutex plot_mutex;  // PLplot's global state (plot/chart.h)

const plot::Rgb kMeasured{31, 119, 180}, kCommanded{255, 127, 14};

std::vector<plot::LimitLine> Limits(double l) { return {{l, "Table II limit"}, {-l, "Table II limit"}}; }

void Write(const plot::TimeSeriesChart& chart, const std::string& path, const plot::ImageSize& size, const char* key) {
  const std::lock_guard<std::mutex> lock(plot_mutex);
  plot::WritePng(chart, path, size, key);
}

}  // namespace

CommandSeries SeriesOf(const std::vector<sim::TickRecord>& log, double dt) {
  CommandSeries s;
  for (std::size_t i = 0; i < log.size(); ++i) {
    const sim::TickDynamics d =
        sim::DynamicsAt(log[i], i >= 1 ? &log[i - 1] : nullptr, i >= 2 ? &log[i - 2] : nullptr, dt);
    s.t_s.push_back(log[i].t_s);
    s.long_accel.push_back(d.long_accel_mps2);
    s.cmd_accel.push_back(log[i].command.accel_mps2);
    s.long_jerk.push_back(d.long_jerk_mps3);
    s.lat_accel.push_back(d.lat_accel_mps2);
    s.steer.push_back(d.steering_angle_rad);
    s.cmd_steer.push_back(log[i].command.steer_rad);
    s.steer_rate.push_back(d.steering_rate_radps);
  }
  return s;
}

void WriteCommandChart(const CommandSeries& s, const std::string& title, const std::string& path, const char* key) {
  const VehicleParams v;
  plot::TimeSeriesChart chart;
  chart.title = title;
  chart.x_label = "time [s]";
  chart.panels = {
      {"long. accel. [m/s#u2#d]", {{"measured", kMeasured, s.t_s, s.long_accel}, {"commanded", kCommanded, s.t_s, s.cmd_accel}},
       Limits(v.max_long_accel_mps2)},
      {"long. jerk [m/s#u3#d]", {{"commanded", kCommanded, s.t_s, s.long_jerk}}, Limits(v.max_long_jerk_mps3)},
      {"lat. accel. [m/s#u2#d]", {{"measured", kMeasured, s.t_s, s.lat_accel}}, Limits(v.max_lat_accel_mps2)},
      {"steering angle [rad]", {{"measured", kMeasured, s.t_s, s.steer}, {"commanded", kCommanded, s.t_s, s.cmd_steer}},
       Limits(v.max_steer_rad)},
      {"steering rate [rad/s]", {{"measured", kMeasured, s.t_s, s.steer_rate}}, Limits(v.max_steer_rate_radps)}};
  Write(chart, path, {1100, 1300}, key);
}

std::vector<std::string> WriteRunCharts(const std::vector<sim::TickRecord>& log, double dt, const std::string& title,
                                        const std::string& dir) {
  const std::filesystem::path d(dir);
  std::vector<std::string> written;
  if (log.empty()) return written;
  WriteCommandChart(SeriesOf(log, dt), title, (d / "commands.png").string(), "--out");
  written.push_back("commands.png");

  plot::Line speed{"measured", kMeasured, {}, {}}, clearance{"footprint clearance", kMeasured, {}, {}},
      solve{"corridor MPC solve", kMeasured, {}, {}};
  for (const sim::TickRecord& r : log) {
    speed.x.push_back(r.t_s);
    speed.y.push_back(r.measurement.speed_mps);
    if (std::isfinite(r.clearance_m)) {
      clearance.x.push_back(r.t_s);
      clearance.y.push_back(r.clearance_m);
    }
    if (r.solve_time_s) {
      solve.x.push_back(r.t_s);
      solve.y.push_back(*r.solve_time_s * 1e3);
    }
  }
  const plot::ImageSize size{1000, 450};
  Write({title, "time [s]", {{"speed [m/s]", {speed}, {}}}}, (d / "speed.png").string(), size, "--out");
  written.push_back("speed.png");
  if (!clearance.x.empty()) {
    Write({title, "time [s]", {{"clearance [m]", {clearance}, {{0.0, "contact", {200, 0, 0}}}}}},
          (d / "clearance.png").string(), size, "--out");
    written.push_back("clearance.png");
  }
  if (!solve.x.empty()) {
    Write({title, "time [s]", {{"solve time [ms]", {solve}, {}}}}, (d / "solve_time.png").string(), size, "--out");
    written.push_back("solve_time.png");
  }
  return written;
}

}  // namespace autopath::suite
