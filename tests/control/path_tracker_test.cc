#include "control/path_tracker.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../support/kinematic_plant.h"

namespace autopath::control {
namespace {

TrackedPath Straight(double length, double y, double speed_limit) {
  TrackedPath p;
  for (double x = 0.0; x <= length + 1e-9; x += 1.0) {
    p.poses.push_back({x, y, 0.0});
    p.speed_limit_mps.push_back(speed_limit);
  }
  return p;
}

TrackedPath Circle(double radius, double arc_length, double speed_limit) {
  TrackedPath p;
  for (double s = 0.0; s <= arc_length + 1e-9; s += 1.0) {
    const double a = s / radius;
    p.poses.push_back({radius * std::sin(a), radius * (1.0 - std::cos(a)), a});
    p.speed_limit_mps.push_back(speed_limit);
  }
  return p;
}

struct Trace {
  double max_abs_cross_track_after_settle = 0.0;
  double max_speed = 0.0;
  double max_jerk = 0.0;
  double max_steer_rate = 0.0;
  double max_abs_accel = 0.0;
  plant::Measurement last;
};

Trace Drive(PathTracker& tracker, testing::KinematicPlant& plant, double seconds, double period, double settle_s) {
  Trace tr;
  plant::Command prev{};
  for (double t = 0.0; t < seconds; t += period) {
    const plant::Measurement m = plant.Measure();
    const plant::Command c = tracker.Track(m);
    if (t > settle_s) tr.max_abs_cross_track_after_settle = std::max(tr.max_abs_cross_track_after_settle, std::abs(tracker.cross_track_m()));
    tr.max_speed = std::max(tr.max_speed, m.speed_mps);
    tr.max_jerk = std::max(tr.max_jerk, std::abs(c.accel_mps2 - prev.accel_mps2) / period);
    tr.max_steer_rate = std::max(tr.max_steer_rate, std::abs(c.steer_rad - prev.steer_rad) / period);
    tr.max_abs_accel = std::max(tr.max_abs_accel, std::abs(c.accel_mps2));
    prev = c;
    plant.Apply(c);
    plant.AdvanceTo(t + period);
    tr.last = plant.Measure();
  }
  return tr;
}

TEST(PathTracker, ConvergesOntoAStraightPathAndStopsAtItsEnd) {
  const VehicleParams v;
  const double period = 0.05;
  PathTracker tracker(PathTrackerConfig{}, v, period);
  tracker.SetPath(Straight(80.0, 1.0, 8.0));
  testing::KinematicPlant plant(v);
  plant.Reset({{0.0, 0.0, 0.0}, 0.0, 0.0});  // a metre to the right of the path
  const Trace tr = Drive(tracker, plant, 40.0, period, 10.0);
  EXPECT_LT(tr.max_abs_cross_track_after_settle, 0.05);
  EXPECT_LE(tr.max_speed, 8.0 + 0.3);              // the speed limit, with the loop's overshoot
  EXPECT_GT(tr.max_speed, 7.0);
  EXPECT_NEAR(tr.last.pose.x_m, 80.0 - PathTrackerConfig{}.stop_offset_m, 0.6);
  EXPECT_LT(tr.last.speed_mps, 0.05);
  EXPECT_LE(tr.max_jerk, v.max_long_jerk_mps3 + 1e-9);
  EXPECT_LE(tr.max_steer_rate, v.max_steer_rate_radps + 1e-9);
  EXPECT_LE(tr.max_abs_accel, 2.5 + 1e-9);
}

TEST(PathTracker, SlowsForCurvatureAndHoldsTheCircle) {
  const VehicleParams v;
  const double period = 0.05;
  PathTrackerConfig config;
  config.max_lat_accel_mps2 = 2.0;
  PathTracker tracker(config, v, period);
  tracker.SetPath(Circle(20.0, 120.0, 15.0));
  testing::KinematicPlant plant(v);
  plant.Reset({{0.0, 0.0, 0.0}, 0.0, 0.0});
  const Trace tr = Drive(tracker, plant, 25.0, period, 8.0);
  EXPECT_LE(tr.max_speed, std::sqrt(2.0 * 20.0) + 0.3);  // v <= sqrt(a_lat R)
  EXPECT_LT(tr.max_abs_cross_track_after_settle, 0.3);
}

TEST(PathTracker, RefusesAPathWithoutSpeedLimits) {
  PathTracker tracker(PathTrackerConfig{}, VehicleParams{}, 0.05);
  TrackedPath p = Straight(10.0, 0.0, 5.0);
  p.speed_limit_mps.pop_back();
  EXPECT_THROW(tracker.SetPath(p), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::control
