#include "config/mpc_config_loader.h"

#include <gtest/gtest.h>

#include <string>

namespace autopath::config {
namespace {

const char* kMpc = R"(mpc:
  horizon: 30
  step_m: 1.5
  scp_iterations: 3
  stop_when_converged: true
  converged_tol_m: 0.002
  buffer_m: 0.25
  margin_m: 0.05
  min_speed_mps: 0.2
  max_speed_mps: 12.0
  max_steer_rad: 0.5
  max_accel_mps2: 2.0
  max_steer_step_rad: 0.08
  max_steer_rate_radps: 0.5
  max_jerk_mps3: 0.8
  max_lat_accel_mps2: 2.5
  max_solver_iterations: 80
  max_warm_solver_iterations: 20
  max_solver_time_s: 0.3
  linear_solver: mumps
  weights: {speed: 1, steer: 2, accel: 3, steer_step: 400, tracking: 0.5, slack_left: 60, slack_right: 70}
corridor:
  search_radius_m: 10
  lane_window_m: 8
  off_centre_m: 0.25
  crossed_line_distance_m: 0.4
  boundary_spacing_m: 0.5
  circle_points: 12
  box_edge_spacing_m: 0.4
)";

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  return text.replace(text.find(from), from.size(), to);
}

TEST(MpcConfigLoader, ReadsEveryField) {
  YamlMap root = YamlMap::LoadString(kMpc, "stack.yaml");
  const mpc::MpcConfig c = ReadMpcConfig(root.Child("mpc"), VehicleParams{});
  const corridor::CorridorConfig k = ReadCorridorConfig(root.Child("corridor"));
  root.Finish();
  EXPECT_EQ(c.horizon, 30);
  EXPECT_EQ(c.step_m, 1.5);
  EXPECT_EQ(c.scp_iterations, 3);
  EXPECT_TRUE(c.stop_when_converged);
  EXPECT_EQ(c.buffer_m, 0.25);
  EXPECT_EQ(c.max_jerk_mps3, 0.8);
  EXPECT_EQ(c.weights.slack_right, 70.0);
  EXPECT_EQ(c.wheelbase_m, VehicleParams{}.wheelbase_m);
  EXPECT_EQ(c.margin_m, 0.05);
  EXPECT_EQ(c.half_width_m, 0.5 * VehicleParams{}.width_m);
  EXPECT_EQ(c.linear_solver, mpc::LinearSolver::kMumps);
  EXPECT_EQ(c.max_warm_solver_iterations, 20);
  EXPECT_EQ(k.circle_points, 12);
  EXPECT_EQ(k.box_edge_spacing_m, 0.4);
  EXPECT_TRUE(c.IsValid(nullptr));
}

void ExpectError(const std::string& text, const std::string& expected) {
  try {
    YamlMap root = YamlMap::LoadString(text, "stack.yaml");
    ReadMpcConfig(root.Child("mpc"), VehicleParams{});
    ReadCorridorConfig(root.Child("corridor"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
  }
}

TEST(MpcConfigLoader, RefusesLimitsLooserThanTableII) {
  ExpectError(Replace(kMpc, "max_jerk_mps3: 0.8", "max_jerk_mps3: 1.5"), "mpc.max_jerk_mps3");
  ExpectError(Replace(kMpc, "max_steer_rad: 0.5", "max_steer_rad: 0.6"), "mpc.max_steer_rad");
}

TEST(MpcConfigLoader, RefusesMissingUnknownAndOutOfRangeKeys) {
  ExpectError(Replace(kMpc, "  horizon: 30\n", ""), "mpc.horizon");
  ExpectError(Replace(kMpc, "linear_solver: mumps", "linear_solver: ma27"), "mpc.linear_solver");
  ExpectError(Replace(kMpc, "  buffer_m: 0.25\n", "  buffer_m: 0.25\n  bufer_m: 1\n"), "mpc.bufer_m");
  ExpectError(Replace(kMpc, "steer_step: 400", "steer_step: 0"), "mpc.weights.steer_step");
  ExpectError(Replace(kMpc, "max_speed_mps: 12.0", "max_speed_mps: 0.1"), "mpc.max_speed_mps: Invalid configuration. MpcConfig::max_speed_mps = 0.1. Violated constraint: > min_speed_mps");
  ExpectError(Replace(kMpc, "circle_points: 12", "circle_points: 2"), "corridor.circle_points");
}

// mpc.first_linearization (issue 17, item 4): optional, previous_solution when absent; planner_path
// read; anything else an error naming the key.
TEST(MpcConfigLoader, ReadsTheFirstLinearization) {
  const auto read = [](const std::string& text) {
    YamlMap root = YamlMap::LoadString(text, "stack.yaml");
    return ReadMpcConfig(root.Child("mpc"), VehicleParams{}).first_linearization;
  };
  EXPECT_EQ(read(kMpc), mpc::FirstLinearization::kPreviousSolution);
  EXPECT_EQ(read(Replace(kMpc, "  linear_solver: mumps\n", "  linear_solver: mumps\n  first_linearization: planner_path\n")),
            mpc::FirstLinearization::kPlannerPath);
  EXPECT_EQ(
      read(Replace(kMpc, "  linear_solver: mumps\n", "  linear_solver: mumps\n  first_linearization: previous_solution\n")),
      mpc::FirstLinearization::kPreviousSolution);
  ExpectError(Replace(kMpc, "  linear_solver: mumps\n", "  linear_solver: mumps\n  first_linearization: path\n"),
              "stack.yaml:21: mpc.first_linearization: must be one of");
}

}  // namespace
}  // namespace autopath::config
