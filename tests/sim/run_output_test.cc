#include "sim/run_output.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <cmath>
#include <fstream>
#include <limits>

#include "common/input_error.h"
#include "common/text_file.h"

namespace autopath::sim {
namespace {

TEST(RunOutput, WritesMetricsAndTrajectoryWithNoTemporaryLeft) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "autopath_run_output_test";
  std::filesystem::remove_all(dir);
  RunResult r;
  r.metrics.scenario = "s";
  r.metrics.reached_goal = true;
  r.metrics.min_obstacle_distance_m = 1.25;
  r.metrics.max_road_departure_m = 0.2;
  r.metrics.limit_violations = {{"long_jerk_mps3", 20.0, 0.9, 1.0}};
  r.metrics.sim_time_s = 2.0;
  r.metrics.wall_time_s = 0.1;
  TickRecord t;
  t.t_s = 0.5;
  t.measurement.pose = {1.0, 2.0, 0.1};
  t.status = "a, status";
  r.log = {t, t};
  WriteRunOutputs(dir.string(), r);

  const nlohmann::json j = nlohmann::json::parse(ReadTextFile((dir / "metrics.json").string()));
  for (const char* key : {"reached_goal", "collisions", "min_obstacle_distance_m", "max_long_accel_mps2",
                          "max_long_jerk_mps3", "max_lat_accel_mps2", "max_steering_angle_rad",
                          "max_steering_rate_radps", "max_road_departure_m", "limit_violations",
                          "contact_clearance_disagreements", "sim_time_s", "wall_time_s"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["min_obstacle_distance_m"], 1.25);
  EXPECT_EQ(j["max_road_departure_m"], 0.2);
  EXPECT_FALSE(j["success"].get<bool>());
  ASSERT_EQ(j["limit_violations"].size(), 1u);
  EXPECT_EQ(j["limit_violations"][0]["name"], "long_jerk_mps3");
  EXPECT_EQ(j["limit_violations"][0]["max_value"], 20.0);
  EXPECT_EQ(j["limit_violations"][0]["limit"], 0.9);
  EXPECT_EQ(j["limit_violations"][0]["first_time_s"], 1.0);
  EXPECT_DOUBLE_EQ(j["real_time_factor"].get<double>(), 20.0);

  std::ifstream csv(dir / "trajectory.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  EXPECT_EQ(header.substr(0, 12), "t_s,x_m,y_m,");
  EXPECT_NE(header.find(",clearance_m,road_departure_m,"), std::string::npos);
  EXPECT_EQ(row.substr(0, 8), "0.5,1,2,");
  EXPECT_EQ(row.substr(row.size() - 9), "a  status");  // commas in the status cannot break the CSV
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    ++files;
    EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos);
  }
  EXPECT_EQ(files, 3);  // metrics.json, trajectory.csv, timing.csv
  std::filesystem::remove_all(dir);
}

TEST(RunOutput, ReadRunLogGivesBackTheTicks) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "autopath_run_log_test";
  std::filesystem::remove_all(dir);
  RunResult r;
  TickRecord a;
  a.t_s = 0.05;
  a.measurement.pose = {1.5, -2.0, 0.25};
  a.measurement.speed_mps = 3.0;
  a.measurement.yaw_rate_radps = 0.1;
  a.command = {0.05, -1.5, 0.02};
  a.clearance_m = std::numeric_limits<double>::infinity();
  a.stopping = true;
  a.status = "stopping, now";
  TickRecord b = a;
  b.t_s = 0.1;
  b.clearance_m = 0.4;
  b.solve_time_s = 0.0125;
  b.tick_cpu_s = 0.02;
  r.log = {a, b};
  WriteRunOutputs(dir.string(), r);
  const std::vector<TickRecord> log = ReadRunLog(dir.string());
  ASSERT_EQ(log.size(), 2u);
  EXPECT_EQ(log[0].measurement.pose.y_m, -2.0);
  EXPECT_EQ(log[0].measurement.speed_mps, 3.0);
  EXPECT_EQ(log[0].command.accel_mps2, -1.5);
  EXPECT_TRUE(std::isinf(log[0].clearance_m));
  EXPECT_TRUE(log[0].stopping);
  EXPECT_EQ(log[0].status, "stopping  now");
  EXPECT_FALSE(log[0].solve_time_s.has_value());
  ASSERT_TRUE(log[1].solve_time_s.has_value());
  EXPECT_EQ(*log[1].solve_time_s, 0.0125);
  EXPECT_EQ(log[1].tick_cpu_s, 0.02);
  std::ofstream(dir / "trajectory.csv") << "t_s,x_m\n0,1\n";
  EXPECT_THROW(ReadRunLog(dir.string()), InputError);
  std::filesystem::remove_all(dir);
}

TEST(RunOutput, NoObstacleMeansNullDistance) {
  EXPECT_TRUE(MetricsToJson(RunMetrics{})["min_obstacle_distance_m"].is_null());
}

}  // namespace
}  // namespace autopath::sim
