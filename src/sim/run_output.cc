#include "sim/run_output.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "common/input_error.h"
#include "common/output_file.h"

namespace autopath::sim {

nlohmann::json MetricsToJson(const RunMetrics& m) {
  // JSON has no infinity: a run that never saw an obstacle has no minimum distance.
  const nlohmann::json min_distance =
      std::isfinite(m.min_obstacle_distance_m) ? nlohmann::json(m.min_obstacle_distance_m) : nlohmann::json(nullptr);
  nlohmann::json violations = nlohmann::json::array();
  for (const LimitViolation& v : m.limit_violations) {
    violations.push_back({{"name", v.name}, {"max_value", v.max_value}, {"limit", v.limit}, {"first_time_s", v.first_time_s}});
  }
  return {{"scenario", m.scenario},
          {"controller", m.controller},
          {"plant", m.plant},
          {"seed", m.seed},
          {"planning_problem", m.planning_problem.empty() ? nlohmann::json(nullptr) : nlohmann::json(m.planning_problem)},
          {"ignored_dynamic_obstacles", m.ignored_dynamic_obstacles},
          {"notes", m.notes},
          {"success", m.success()},
          {"reached_goal", m.reached_goal},
          {"end_reason", m.end_reason},
          {"collisions", m.collisions},
          {"min_obstacle_distance_m", min_distance},
          {"min_moving_clearance_m", std::isfinite(m.min_moving_clearance_m) ? nlohmann::json(m.min_moving_clearance_m)
                                                                             : nlohmann::json(nullptr)},
          {"emergency_stops", m.emergency_stops},
          {"stop_margin_m", m.stop_margin_m ? nlohmann::json(*m.stop_margin_m) : nlohmann::json(nullptr)},
          {"contact_clearance_disagreements", m.contact_clearance_disagreements},
          {"max_road_departure_m", m.max_road_departure_m},
          {"red_light_violations", m.red_light_violations},
          {"missed_detections", m.missed_detections},
          {"false_detections", m.false_detections},
          {"max_localisation_error_m", m.max_localisation_error_m},
          {"limit_violations", violations},
          {"max_long_accel_mps2", m.max_long_accel_mps2},
          {"max_long_jerk_mps3", m.max_long_jerk_mps3},
          {"max_measured_long_jerk_mps3", m.max_measured_long_jerk_mps3},
          {"max_lat_accel_mps2", m.max_lat_accel_mps2},
          {"max_steering_angle_rad", m.max_steering_angle_rad},
          {"max_steering_rate_radps", m.max_steering_rate_radps},
          {"distance_travelled_m", m.distance_travelled_m},
          {"final_goal_distance_m", m.final_goal_distance_m},
          {"sim_time_s", m.sim_time_s},
          {"wall_time_s", m.wall_time_s},
          {"real_time_factor", m.wall_time_s > 0.0 ? m.sim_time_s / m.wall_time_s : 0.0},
          {"ticks", m.ticks},
          {"max_command_latency_s", m.max_command_latency_s},
          {"max_plan_latency_s", m.max_plan_latency_s},
          {"plans_taken", m.plans_taken},
          {"tick_cpu_s", {{"median", m.tick_cpu_median_s}, {"p99", m.tick_cpu_p99_s}, {"max", m.tick_cpu_max_s}}}};
}

void WriteRunOutputs(const std::string& dir, const RunResult& result) {
  std::filesystem::create_directories(dir);
  std::ostringstream csv;
  csv.precision(9);
  csv << "t_s,x_m,y_m,yaw_rad,speed_mps,lateral_speed_mps,yaw_rate_radps,steer_rad,long_accel_mps2,"
         "lat_accel_mps2,cmd_accel_mps2,cmd_steer_rad,clearance_m,road_departure_m,perceived,stopping,status\n";
  std::ostringstream timing;
  timing.precision(9);
  timing << "t_s,solve_time_s,tick_cpu_s\n";
  for (const TickRecord& r : result.log) {
    const plant::Measurement& m = r.measurement;
    std::string status = r.status;
    for (char& c : status) {
      if (c == ',' || c == '"' || c == '\n') c = ' ';
    }
    csv << r.t_s << ',' << m.pose.x_m << ',' << m.pose.y_m << ',' << m.pose.yaw_rad << ',' << m.speed_mps << ','
        << m.lateral_speed_mps << ',' << m.yaw_rate_radps << ',' << m.steer_rad << ',' << m.long_accel_mps2 << ','
        << m.lat_accel_mps2 << ',' << r.command.accel_mps2 << ',' << r.command.steer_rad << ',' << r.clearance_m << ','
        << r.road_departure_m << ',' << r.perceived.size() << ',' << (r.stopping ? 1 : 0) << ',' << status << '\n';
    timing << r.t_s << ',';
    if (r.solve_time_s) timing << *r.solve_time_s;
    timing << ',' << r.tick_cpu_s << '\n';
  }
  WriteWholeFile(std::filesystem::path(dir) / "trajectory.csv", csv.str(), "--out");
  WriteWholeFile(std::filesystem::path(dir) / "timing.csv", timing.str(), "--out");
  WriteWholeFile(std::filesystem::path(dir) / "metrics.json", MetricsToJson(result.metrics).dump(2) + "\n", "--out");
}

namespace {

// The rows of a CSV file as cells by column name; the last column takes the rest of its line (the
// status, free text). Throws InputError naming the file, the row and the column.
class CsvRows {
 public:
  CsvRows(const std::string& path, const std::vector<std::string>& needed) : path_(path), in_(path) {
    if (!in_) throw InputError(path, 0, "", "cannot open file");
    std::string line;
    std::getline(in_, line);
    std::stringstream ss(line);
    for (std::string name; std::getline(ss, name, ',');) column_.emplace(name, column_.size());
    for (const std::string& n : needed) {
      if (!column_.count(n)) throw InputError(path, 1, n, "missing column");
    }
  }
  bool Next() {
    std::string line;
    if (!std::getline(in_, line)) return false;
    ++row_;
    cells_.clear();
    std::stringstream ss(line);
    for (std::string cell; cells_.size() + 1 < column_.size() && std::getline(ss, cell, ',');) cells_.push_back(cell);
    std::string rest;
    std::getline(ss, rest);
    cells_.push_back(rest);
    if (cells_.size() != column_.size()) {
      throw InputError(path_, row_, "", "expected " + std::to_string(column_.size()) + " cells");
    }
    return true;
  }
  const std::string& Text(const std::string& name) const { return cells_[column_.at(name)]; }
  double Number(const std::string& name) const {
    try {
      return std::stod(Text(name));
    } catch (const std::exception&) {
      throw InputError(path_, row_, name, "not a number: '" + Text(name) + "'");
    }
  }
  int row() const { return row_; }

 private:
  std::string path_;
  std::ifstream in_;
  std::map<std::string, std::size_t> column_;
  std::vector<std::string> cells_;
  int row_ = 1;
};

}  // namespace

std::vector<TickRecord> ReadRunLog(const std::string& dir) {
  const std::string trajectory = (std::filesystem::path(dir) / "trajectory.csv").string();
  CsvRows t(trajectory, {"t_s", "x_m", "y_m", "yaw_rad", "speed_mps", "lateral_speed_mps", "yaw_rate_radps",
                         "steer_rad", "long_accel_mps2", "lat_accel_mps2", "cmd_accel_mps2", "cmd_steer_rad",
                         "clearance_m", "road_departure_m", "stopping", "status"});
  std::vector<TickRecord> log;
  while (t.Next()) {
    TickRecord r;
    r.t_s = t.Number("t_s");
    r.measurement.stamp_s = r.t_s;
    r.measurement.pose = {t.Number("x_m"), t.Number("y_m"), t.Number("yaw_rad")};
    r.measurement.speed_mps = t.Number("speed_mps");
    r.measurement.lateral_speed_mps = t.Number("lateral_speed_mps");
    r.measurement.yaw_rate_radps = t.Number("yaw_rate_radps");
    r.measurement.steer_rad = t.Number("steer_rad");
    r.measurement.long_accel_mps2 = t.Number("long_accel_mps2");
    r.measurement.lat_accel_mps2 = t.Number("lat_accel_mps2");
    r.command = {r.t_s, t.Number("cmd_accel_mps2"), t.Number("cmd_steer_rad")};
    r.clearance_m = t.Number("clearance_m");
    r.road_departure_m = t.Number("road_departure_m");
    r.stopping = t.Number("stopping") != 0.0;
    r.status = t.Text("status");
    log.push_back(std::move(r));
  }
  const std::string timing = (std::filesystem::path(dir) / "timing.csv").string();
  if (!std::filesystem::is_regular_file(timing)) return log;
  CsvRows m(timing, {"t_s", "solve_time_s", "tick_cpu_s"});
  for (TickRecord& r : log) {
    if (!m.Next()) throw InputError(timing, m.row(), "", "fewer rows than trajectory.csv");
    if (m.Number("t_s") != r.t_s) throw InputError(timing, m.row(), "t_s", "not the time of trajectory.csv's row");
    if (!m.Text("solve_time_s").empty()) r.solve_time_s = m.Number("solve_time_s");
    r.tick_cpu_s = m.Number("tick_cpu_s");
  }
  return log;
}

}  // namespace autopath::sim
