#include "sim/run_output.h"

#include <cmath>
#include <filesystem>
#include <sstream>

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
          {"emergency_stops", m.emergency_stops},
          {"stop_margin_m", m.stop_margin_m ? nlohmann::json(*m.stop_margin_m) : nlohmann::json(nullptr)},
          {"contact_clearance_disagreements", m.contact_clearance_disagreements},
          {"max_road_departure_m", m.max_road_departure_m},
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
  }
  WriteWholeFile(std::filesystem::path(dir) / "trajectory.csv", csv.str(), "--out");
  WriteWholeFile(std::filesystem::path(dir) / "metrics.json", MetricsToJson(result.metrics).dump(2) + "\n", "--out");
}

}  // namespace autopath::sim
