#include "mpc/corridor_mpc.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mpc/corridor_nlp.h"
#include "mpc/reference.h"
#include "tests/mpc/lane_nlp.h"
#include "tests/corridor/test_road.h"
#include "tests/support/obstacles.h"

namespace autopath::mpc {
namespace {

using testing_road::CentrelinePath;
using testing_road::DetourPath;
using testing_road::TwoLaneRoad;

class CorridorMpcTest : public ::testing::Test {
 protected:
  CorridorMpcTest() : map_(TwoLaneRoad()), index_(map_), corridor_(map_, index_, corridor::CorridorConfig{}) {}

  void SetPath(const std::vector<planning::PathPoint>& path, const std::vector<Obstacle>& obstacles = {}) {
    std::string message;
    ASSERT_TRUE(corridor_.SetPath(path, obstacles, &message)) << message;
  }
  std::vector<ReferencePoint> Reference(const MpcState& start, const MpcConfig& config, double cruise = 8.0) const {
    return BuildReference(corridor_, start.pose.position(), SpeedProfile{cruise, 0.7, 1.0}, config);
  }

  map::RoadMap map_;
  map::MapIndex index_;
  corridor::Corridor corridor_;
};

TEST_F(CorridorMpcTest, TracksTheCentrelineOfAStraightLane) {
  SetPath(CentrelinePath(0, 120));
  MpcConfig config;
  CorridorMpc mpc(config);
  const MpcState start{{0.0, 1.75 + 0.4, 0.0}, 8.0, 0.0};  // 0.4 m left of the centreline
  const MpcResult r = mpc.Solve(start, 0.0, Reference(start, config), corridor_);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  ASSERT_EQ(r.trajectory.size(), 41u);
  ASSERT_EQ(static_cast<int>(r.iterations.size()), config.scp_iterations);
  for (const MpcIteration& it : r.iterations) EXPECT_EQ(it.solver_status, "Solve_Succeeded");
  EXPECT_LT(std::abs(r.trajectory.back().pose.y_m - 1.75), 0.05);   // back on the centreline
  EXPECT_LT(std::abs(r.trajectory.back().pose.yaw_rad), 0.02);
  EXPECT_LT(r.steer_command_rad(), 0.0);                               // steering right towards it
  for (std::size_t k = 0; k < r.trajectory.size(); ++k) {
    EXPECT_NEAR(r.trajectory[k].pose.x_m, static_cast<double>(k), 0.01);   // 1 m steps along x
    EXPECT_NEAR(r.trajectory[k].speed_mps, 8.0, 0.05);
  }
}

// Ipopt's CPU-time limit and its iteration limit are told apart (issue 14, item 7): each ends the
// first SCP iteration with its own status.
TEST_F(CorridorMpcTest, ReportsTheCpuTimeLimitAndTheIterationLimitApart) {
  SetPath(CentrelinePath(0, 120));
  const MpcState start{{0.0, 1.75 + 0.4, 0.0}, 8.0, 0.0};
  MpcConfig slow;
  slow.max_solver_time_s = 1e-9;   // out of time at Ipopt's first check
  CorridorMpc out_of_time(slow);
  const MpcResult t = out_of_time.Solve(start, 0.0, Reference(start, slow), corridor_);
  EXPECT_EQ(t.status, MpcStatus::kTimeLimit) << t.message;
  EXPECT_STREQ(ToString(t.status), "time_limit");
  EXPECT_EQ(t.message, "SCP iteration 1 ended in Maximum_CpuTime_Exceeded");
  MpcConfig few;
  few.max_solver_iterations = 1;
  CorridorMpc out_of_iterations(few);
  const MpcResult i = out_of_iterations.Solve(start, 0.0, Reference(start, few), corridor_);
  EXPECT_EQ(i.status, MpcStatus::kMaxIterations) << i.message;
  EXPECT_EQ(i.message, "SCP iteration 1 ended in Maximum_Iterations_Exceeded");
}

// corridor_mpc.cc replaces Ipopt's getrusage timing (Ipopt::CpuTime, Ipopt::SysTime) for every solve
// in a program that links the MPC: Ipopt's own CPU-time statistics then read 0, while its wall-clock
// statistics (not replaced) still count, and the iterations are those of the solve.
TEST(IpoptTiming, TheLibrarysCpuTimeCallsReachTheMpcsReplacement) {
  MpcConfig config;
  config.horizon = 8;
  Ipopt::SmartPtr<CorridorNlp> nlp = testing_nlp::LaneNlp(config, 2.0, 0.0, 5.0, false);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = testing_nlp::QuietIpopt();
  ASSERT_EQ(app->OptimizeTNLP(Ipopt::GetRawPtr(nlp)), Ipopt::Solve_Succeeded);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = app->Statistics();
  ASSERT_TRUE(Ipopt::IsValid(stats));
  EXPECT_GT(stats->IterationCount(), 0);
  EXPECT_EQ(stats->TotalCpuTime(), 0.0);
  EXPECT_EQ(stats->TotalSysTime(), 0.0);
  EXPECT_GT(stats->TotalWallclockTime(), 0.0);
}

// mpc.first_linearization (issue 17, item 4): a warm-started tick of a car 0.4 m off the centreline
// linearises its first SCP iteration about the previous solution shifted (previous_solution, which
// starts where the car is, off the path) or about the planner's path, here the centreline
// (planner_path); the first tick, cold, likewise about the cold guess or the path.
TEST_F(CorridorMpcTest, TheFirstLinearizationIsThePreviousSolutionOrThePlannersPath) {
  SetPath(CentrelinePath(0, 120));
  const MpcState start{{0.0, 1.75 + 0.4, 0.0}, 8.0, 0.0};
  for (const FirstLinearization first : {FirstLinearization::kPreviousSolution, FirstLinearization::kPlannerPath}) {
    MpcConfig config;
    config.first_linearization = first;
    CorridorMpc mpc(config);
    const std::vector<ReferencePoint> ref0 = Reference(start, config);
    const MpcResult r0 = mpc.Solve(start, 0.0, ref0, corridor_);
    ASSERT_TRUE(r0.IsSolutionUsable()) << r0.message;
    MpcState next = r0.trajectory[1];
    next.pose.x_m -= 0.6;   // the car moved 0.4 m of the 1 m step
    next.pose.y_m = r0.trajectory[0].pose.y_m + 0.4 * (r0.trajectory[1].pose.y_m - r0.trajectory[0].pose.y_m);
    const std::vector<ReferencePoint> ref1 = Reference(next, config);
    const MpcResult r1 = mpc.Solve(next, r0.accel_command_mps2(), ref1, corridor_);
    ASSERT_TRUE(r1.IsSolutionUsable()) << r1.message;
    ASSERT_TRUE(r1.warm_started);
    for (const auto& [r, ref] : {std::pair{&r0, &ref0}, std::pair{&r1, &ref1}}) {
      ASSERT_EQ(static_cast<int>(r->first_linearization.size()), config.horizon);
      double worst = 0.0;   // the largest distance of the linearisation point from the planner's path
      for (int k = 0; k < config.horizon; ++k) {
        const Pose2& p = r->first_linearization[k];
        const Pose2& q = (*ref)[k].pose;
        worst = std::max(worst, std::hypot(p.x_m - q.x_m, p.y_m - q.y_m));
        if (first == FirstLinearization::kPlannerPath) {
          EXPECT_EQ(p.x_m, q.x_m) << k;
          EXPECT_EQ(p.y_m, q.y_m) << k;
          EXPECT_EQ(p.yaw_rad, q.yaw_rad) << k;
        }
      }
      if (first == FirstLinearization::kPreviousSolution) {
        EXPECT_GT(worst, 0.2);   // it starts 0.4 m off the centreline
      }
    }
    // The stage the car is at is the shifted previous solution's (previous_solution).
    if (first == FirstLinearization::kPreviousSolution) {
      EXPECT_NEAR(r1.first_linearization[0].x_m, r0.trajectory[1].pose.x_m + 0.4, 0.05);
    }
  }
}

TEST_F(CorridorMpcTest, BarrelInTheLaneStaysOutsideTheBuffer) {
  const Obstacle barrel = testing::MakeBarrel(30.0, 2.2);
  SetPath(DetourPath(0, 120), {barrel});
  MpcConfig config;
  CorridorMpc mpc(config);
  // Start on the detour's way out: the barrel lies within the horizon.
  const MpcState start{{6.0, 1.75, 0.0}, 6.0, 0.0};
  const MpcResult r = mpc.Solve(start, 0.0, Reference(start, config, 6.0), corridor_);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  const corridor::Footprint car{config.half_length_m, config.half_width_m};
  double closest = 1e9;
  for (std::size_t k = 0; k < r.centres.size(); ++k) {
    // The half-planes about the solution hold within the buffer for the whole rectangle...
    EXPECT_LE(corridor::FootprintExcess(r.corridor[k].left, r.centres[k], car), config.buffer_m + 1e-6) << k;
    EXPECT_LE(corridor::FootprintExcess(r.corridor[k].right, r.centres[k], car), config.buffer_m + 1e-6) << k;
    closest = std::min(closest, testing::RectangleToBarrel(r.centres[k], car.half_length_m, car.half_width_m, barrel));
  }
  // ...so the car's rectangle keeps at least the margin from the barrel (less the 6 mm by which its
  // circle bulges between the corridor's 16 points on it), and actually passes it on the left.
  EXPECT_GE(closest, config.margin_m - 0.01);
  EXPECT_EQ(r.iterations.back().violation_m, 0.0);
  bool passed_left = false;
  for (const Pose2& c : r.centres) passed_left |= std::abs(c.x_m - 30.0) < 0.6 && c.y_m > barrel.pose.y_m + 1.0;
  EXPECT_TRUE(passed_left);
}

TEST_F(CorridorMpcTest, EigenLdltAndMumpsGiveTheSamePlan) {
  const Obstacle barrel = testing::MakeBarrel(30.0, 2.2);
  SetPath(DetourPath(0, 120), {barrel});
  MpcConfig eigen;
  eigen.linear_solver = LinearSolver::kEigenLdlt;
  MpcConfig mumps = eigen;
  mumps.linear_solver = LinearSolver::kMumps;
  CorridorMpc a(eigen), b(mumps);
  const MpcState start{{6.0, 1.75, 0.0}, 6.0, 0.0};
  const MpcResult ra = a.Solve(start, 0.0, Reference(start, eigen, 6.0), corridor_);
  const MpcResult rb = b.Solve(start, 0.0, Reference(start, mumps, 6.0), corridor_);
  ASSERT_TRUE(ra.IsSolutionUsable()) << ra.message;
  ASSERT_TRUE(rb.IsSolutionUsable()) << rb.message;
  ASSERT_EQ(ra.trajectory.size(), rb.trajectory.size());
  for (std::size_t k = 0; k < ra.trajectory.size(); ++k) {
    EXPECT_NEAR(ra.trajectory[k].pose.x_m, rb.trajectory[k].pose.x_m, 1e-4) << k;
    EXPECT_NEAR(ra.trajectory[k].pose.y_m, rb.trajectory[k].pose.y_m, 1e-4) << k;
    EXPECT_NEAR(ra.trajectory[k].speed_mps, rb.trajectory[k].speed_mps, 1e-4) << k;
  }
}

TEST_F(CorridorMpcTest, ScpIterationsNeverIncreaseTheViolation) {
  // A cold start whose first linearisation point (the rollout towards the path) cuts too close past
  // the barrel.
  const Obstacle barrel = testing::MakeBarrel(20.0, 2.3);
  SetPath(DetourPath(0, 120), {barrel});
  MpcConfig config;
  config.scp_iterations = 6;
  CorridorMpc mpc(config);
  const MpcState start{{8.0, 1.75, 0.0}, 6.0, 0.05};
  const MpcResult r = mpc.Solve(start, 0.0, Reference(start, config, 6.0), corridor_);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  ASSERT_EQ(r.iterations.size(), 6u);
  EXPECT_GT(r.initial_violation_m, 0.0);  // the case is not trivial
  double previous = r.initial_violation_m;
  for (const MpcIteration& it : r.iterations) {
    EXPECT_LE(it.violation_m, previous + 1e-9);
    previous = it.violation_m;
  }
  EXPECT_LT(r.iterations.back().violation_m, r.initial_violation_m);
}

TEST_F(CorridorMpcTest, StartOutsideTheCorridorIsRecoveredThroughTheSlacks) {
  SetPath(CentrelinePath(0, 120));
  MpcConfig config;
  CorridorMpc mpc(config);
  // The rear axle 0.3 m beyond the right road edge, pointing slightly outwards.
  MpcState start{{0.0, -0.3, -0.05}, 5.0, 0.0};
  MpcResult r = mpc.Solve(start, 0.0, Reference(start, config, 5.0), corridor_);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  EXPECT_GT(r.initial_violation_m, 0.5);
  EXPECT_GT(r.iterations.front().relaxed_sides, 0);
  // Over a few receding-horizon ticks (the car driven along the plan) the plan comes back inside.
  for (int tick = 0; tick < 6 && r.IsSolutionUsable(); ++tick) {
    start = r.trajectory[2];
    r = mpc.Solve(start, r.accel_command_mps2(), Reference(start, config, 5.0), corridor_);
  }
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  EXPECT_EQ(r.iterations.back().violation_m, 0.0);
  EXPECT_GT(r.trajectory.back().pose.y_m, 1.0);
}

TEST_F(CorridorMpcTest, RecedingHorizonWarmStartsAndIsDeterministic) {
  SetPath(DetourPath(0, 150), {testing::MakeBarrel(30.0, 2.2)});
  MpcConfig config;
  config.stop_when_converged = true;
  const auto run = [&]() {
    CorridorMpc mpc(config);
    std::vector<MpcResult> results;
    MpcState start{{2.0, 1.75, 0.0}, 6.0, 0.0};
    double accel = 0.0;
    for (int tick = 0; tick < 8; ++tick) {
      results.push_back(mpc.Solve(start, accel, Reference(start, config, 6.0), corridor_));
      if (!results.back().IsSolutionUsable()) break;
      accel = results.back().accel_command_mps2();
      start = results.back().trajectory[1];   // the car moved one step along the plan
    }
    return results;
  };
  const std::vector<MpcResult> a = run(), b = run();
  ASSERT_EQ(a.size(), 8u);
  ASSERT_EQ(b.size(), 8u);
  EXPECT_FALSE(a[0].warm_started);
  for (std::size_t t = 1; t < a.size(); ++t) {
    EXPECT_TRUE(a[t].warm_started) << t;
    EXPECT_LE(a[t].iterations.size(), static_cast<std::size_t>(config.scp_iterations));
  }
  for (std::size_t t = 0; t < a.size(); ++t) {
    ASSERT_EQ(a[t].trajectory.size(), b[t].trajectory.size());
    for (std::size_t k = 0; k < a[t].trajectory.size(); ++k) {
      EXPECT_EQ(a[t].trajectory[k].pose.x_m, b[t].trajectory[k].pose.x_m);
      EXPECT_EQ(a[t].trajectory[k].pose.y_m, b[t].trajectory[k].pose.y_m);
      EXPECT_EQ(a[t].trajectory[k].steer_rad, b[t].trajectory[k].steer_rad);
    }
    EXPECT_EQ(a[t].iterations.size(), b[t].iterations.size());
  }
}

TEST_F(CorridorMpcTest, HoldsTheLimits) {
  SetPath(DetourPath(0, 120), {testing::MakeBarrel(30.0, 2.2)});
  MpcConfig config;
  CorridorMpc mpc(config);
  const MpcState start{{4.0, 1.75, 0.0}, 10.0, 0.0};
  const MpcResult r = mpc.Solve(start, 0.0, Reference(start, config, 12.0), corridor_);
  ASSERT_TRUE(r.IsSolutionUsable()) << r.message;
  const double tol = 1e-6;
  for (int k = 0; k < config.horizon; ++k) {
    const MpcState& s = r.trajectory[k + 1];
    const double a = r.inputs[k].accel_mps2, a_prev = k == 0 ? 0.0 : r.inputs[k - 1].accel_mps2;
    EXPECT_LE(std::abs(a), config.max_accel_mps2 + tol);
    EXPECT_LE(std::abs(s.steer_rad), config.max_steer_rad + tol);
    EXPECT_LE(std::abs(r.inputs[k].steer_step_rad), config.max_steer_step_rad + tol);
    EXPECT_LE(s.speed_mps * s.speed_mps * std::abs(std::tan(s.steer_rad)) / config.wheelbase_m,
              config.max_lat_accel_mps2 + tol);
    EXPECT_LE(std::abs(r.inputs[k].steer_step_rad) * s.speed_mps, config.max_steer_rate_radps * config.step_m + tol);
    EXPECT_LE(std::abs(a - a_prev) * s.speed_mps, config.max_jerk_mps3 * config.step_m + tol);
    EXPECT_GE(s.speed_mps, config.min_speed_mps - tol);
  }
}

TEST_F(CorridorMpcTest, RefusesBadInputWithAStatus) {
  MpcConfig config;
  CorridorMpc mpc(config);
  const MpcState start{{0.0, 1.75, 0.0}, 5.0, 0.0};
  MpcResult r = mpc.Solve(start, 0.0, {}, corridor_);
  EXPECT_EQ(r.status, MpcStatus::kInvalidInput);
  EXPECT_EQ(r.message, "the corridor has no path");
  EXPECT_FALSE(r.IsSolutionUsable());
  SetPath(CentrelinePath(0, 100));
  r = mpc.Solve(start, 0.0, std::vector<ReferencePoint>(3), corridor_);
  EXPECT_EQ(r.message, "the reference has 3 points, the horizon is 40");
  MpcState nan_start = start;
  nan_start.speed_mps = std::nan("");
  r = mpc.Solve(nan_start, 0.0, Reference(start, config), corridor_);
  EXPECT_EQ(r.status, MpcStatus::kInvalidInput);
  EXPECT_STREQ(ToString(r.status), "invalid_input");

  MpcConfig bad;
  bad.horizon = 1;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. MpcConfig::horizon = 1. Violated constraint: in [2, 200]");
  EXPECT_THROW(CorridorMpc{bad}, std::invalid_argument);
}

// The stop governor's cap (issue 12, item 2): no reference point is faster than the speed from which
// the car stops before the stop point with jerk-limited braking; past it, the MPC's least speed.
TEST_F(CorridorMpcTest, ReferenceNeverExceedsTheSpeedTheCarStopsFromBeforeTheStopPoint) {
  SetPath(testing_road::CentrelinePath(0, 120));
  MpcConfig config;
  const StopPoint stop{40.0, 0.5, {2.5, 0.9}};
  const std::vector<ReferencePoint> capped = BuildReference(corridor_, {5.0, 1.75}, SpeedProfile{}, config, stop);
  const std::vector<ReferencePoint> free = BuildReference(corridor_, {5.0, 1.75}, SpeedProfile{}, config);
  EXPECT_GT(free[5].speed_mps, capped[5].speed_mps);   // s = 11: 29 m from the stop point, with a throttle to release
  for (const ReferencePoint& r : capped) {
    const double s = r.pose.x_m;
    if (s >= 40.0) EXPECT_EQ(r.speed_mps, config.min_speed_mps) << s;
    else {
      const double cap = StoppableSpeed(40.0 - s, 0.5, stop.brake);
      EXPECT_NEAR(std::max(std::min(free[std::lround(s - 6.0)].speed_mps, cap), config.min_speed_mps), r.speed_mps, 1e-9) << s;
    }
  }
}

// The speed reference slows where the steering must swing (a ramp of curvature to full lock) and
// arrives at the goal's speed over the last arrival_distance_m.
TEST_F(CorridorMpcTest, ReferenceSlowsForSteeringSwingsAndArrivesAtTheGoalSpeed) {
  std::vector<planning::PathPoint> path = testing_road::CentrelinePath(0, 120);
  const double full_lock = 1.0 / 4.67;
  for (planning::PathPoint& p : path) p.curvature_1pm = p.pose.x_m < 40.0 ? 0.0 : std::min(1.0, (p.pose.x_m - 40.0) / 2.0) * full_lock;
  SetPath(path);
  MpcConfig config;
  SpeedProfile speed;
  speed.lat_accel_fraction = 1.0;
  speed.arrival_mps = 0.5;
  const std::vector<ReferencePoint> far = BuildReference(corridor_, {10.0, 1.75}, speed, config);
  // 2 m ahead of x = 40 the steering swings by atan(2.675 / 4.67) = 0.52 rad: at most 0.7 * 0.6 * 2 / 0.52.
  const double swing = speed.steer_rate_fraction * config.max_steer_rate_radps * speed.steer_window_m /
                       std::atan(config.wheelbase_m * full_lock);
  EXPECT_NEAR(far[29].speed_mps, swing, 1e-6);   // s = 40: the window holds the whole swing
  EXPECT_GT(far[10].speed_mps, 5.0);             // s = 21: nothing to swing, far from the end
  const std::vector<ReferencePoint> near = BuildReference(corridor_, {100.0, 1.75}, speed, config);
  for (const ReferencePoint& r : near) {
    const double s = r.pose.x_m;
    if (s >= 112.0) EXPECT_LE(r.speed_mps, 0.5 + 1e-9) << s;
    else EXPECT_LE(r.speed_mps, std::sqrt(0.25 + 2.0 * (112.0 - s)) + 1e-9) << s;
  }
  EXPECT_NEAR(near[15].speed_mps, 0.5, 1e-9);   // s = 116
}

// The lateral-room cap (reference.h): a barrel leaving the car's rectangle 0.1 m of room beside the
// centreline (less than narrow_room_m) caps the reference there at narrow_mps, with the cap reached at
// stop_decel_mps2 from the points before it; in the open lane (0.87 m either side) nothing is capped.
TEST_F(CorridorMpcTest, ReferenceSlowsWhereTheLateralRoomIsSmall) {
  MpcConfig config;
  const double edge = 1.75 - config.half_width_m;   // the rectangle's right side on the centreline
  const Obstacle barrel = testing::MakeBarrel(40.0, edge - 0.1 - 0.3);
  SetPath(testing_road::CentrelinePath(0, 120), {barrel});
  const SpeedProfile speed;
  const std::vector<ReferencePoint> ref = BuildReference(corridor_, {5.0, 1.75}, speed, config);
  SetPath(testing_road::CentrelinePath(0, 120));
  const std::vector<ReferencePoint> open = BuildReference(corridor_, {5.0, 1.75}, speed, config);
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double centre_x = ref[k].pose.x_m + config.centre_offset_m;
    EXPECT_EQ(open[k].speed_mps, speed.cruise_mps) << k;
    if (std::abs(centre_x - 40.0) < 0.2) {
      EXPECT_NEAR(ref[k].speed_mps, speed.narrow_mps, 1e-9) << k;
    }
    if (k + 1 < ref.size()) {
      EXPECT_LE(ref[k].speed_mps, std::sqrt(ref[k + 1].speed_mps * ref[k + 1].speed_mps +
                                            2.0 * speed.stop_decel_mps2 * config.step_m) + 1e-9) << k;
    }
  }
  // 33 m before the barrel, already slowing: from cruise to narrow_mps at 1 m/s^2 takes 45.5 m.
  EXPECT_LT(ref[0].speed_mps, speed.cruise_mps - 1.0);
}

}  // namespace
}  // namespace autopath::mpc
