// Upstream errors in closed loop (issue 16, item 3; perception/upstream_errors.h): the aUToPath stack
// (controllers/autopath.yaml) on the dynamic bicycle model, told the world through the error model and
// judged on the truth.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "../support/closed_loop.h"
#include "../support/straight_road.h"
#include "config/scenario_loader.h"
#include "sim/runner.h"

namespace autopath::sim {
namespace {

// A straight two-lane road, 160 m, no obstacle; `errors` is the upstream_errors mapping's YAML.
scenario::Scenario StraightRoad(const std::string& errors, std::uint64_t seed) {
  return config::LoadScenarioFromString(
      testing::StraightRoadYaml(160.0, 140.0, 45.0, seed) + (errors.empty() ? "" : "upstream_errors: " + errors + "\n"),
      "straight_road.yaml");
}

RunResult Drive(const scenario::Scenario& sc) { return testing::RunOnBicycle(sc, "autopath"); }

double MaxLateralOffset(const RunResult& r) {
  double worst = 0.0;
  for (const TickRecord& rec : r.log) worst = std::max(worst, std::abs(rec.measurement.pose.y_m - 1.75));
  return worst;
}

double MinSpeedBetween(const RunResult& r, double from_s, double to_s) {
  double least = 1e9;
  for (const TickRecord& rec : r.log) {
    if (rec.t_s >= from_s && rec.t_s <= to_s) least = std::min(least, rec.measurement.speed_mps);
  }
  return least;
}

// A barrel-sized false detection in the car's lane 40 m ahead for 1 s: the stack slows or swerves for
// it, forgets it once it is gone from where the sensor looks, and drives on to the goal.
TEST(UpstreamErrorsClosedLoop, AFalseDetectionInTheLaneMakesTheCarSlowOrSwerveThenResume) {
  const RunResult clean = Drive(StraightRoad("", 1));
  ASSERT_TRUE(clean.metrics.success()) << clean.metrics.end_reason;
  const RunResult ghost = Drive(StraightRoad("{scripted_false_detections: [{x_m: 50.0, y_m: 1.75, t_s: 3.0, lifetime_s: 1.0}]}", 1));
  const RunMetrics& m = ghost.metrics;
  EXPECT_TRUE(m.success()) << m.end_reason;
  EXPECT_EQ(m.collisions, 0);
  EXPECT_EQ(m.false_detections, 1);
  const double swerve_m = MaxLateralOffset(ghost) - MaxLateralOffset(clean);
  const double slowed_mps = MinSpeedBetween(clean, 3.0, 12.0) - MinSpeedBetween(ghost, 3.0, 12.0);
  std::printf("false detection: swerve %.2f m, slowed by %.2f m/s, goal after %.1f s (clean %.1f s)\n", swerve_m, slowed_mps,
              m.sim_time_s, clean.metrics.sim_time_s);
  EXPECT_TRUE(swerve_m > 0.5 || slowed_mps > 0.5) << swerve_m << " " << slowed_mps;
  const bool forgotten = std::any_of(ghost.log.begin(), ghost.log.end(), [](const TickRecord& rec) {
    return rec.status.find("false_scripted_0 no longer seen") != std::string::npos;
  });
  EXPECT_TRUE(forgotten);
}

// Localisation drift of half a metre and more: the stack keeps the car where it believes the lane is,
// the true body stays on the road, and the goal (judged on the true pose) is reached.
TEST(UpstreamErrorsClosedLoop, DriftOfHalfAMetreDoesNotPutTheTrueBodyOffAStraightRoad) {
  const RunResult r = Drive(StraightRoad("{drift_sigma_m: 0.1}", 2));
  const RunMetrics& m = r.metrics;
  std::printf("drift: max localisation error %.2f m, max road departure %.3f m, %s\n", m.max_localisation_error_m,
              m.max_road_departure_m, m.end_reason.c_str());
  EXPECT_GE(m.max_localisation_error_m, 0.5);
  EXPECT_EQ(m.max_road_departure_m, 0.0);
  EXPECT_EQ(m.collisions, 0);
  EXPECT_TRUE(m.success()) << m.end_reason;
}

// Every error model on: the same seed gives the same bits, another seed another run.
TEST(UpstreamErrorsClosedLoop, TheSameSeedGivesTheSameBitsWithEveryErrorModelOn) {
  const std::string all =
      "{detection_sigma_m: 0.1, miss_probability: 0.1, false_detections: {rate_hz: 0.3, size_m: 0.6, lifetime_s: 1.0}, "
      "detection_latency_s: 0.1, drift_sigma_m: 0.05}";
  const RunResult a = Drive(StraightRoad(all, 3)), b = Drive(StraightRoad(all, 3)), c = Drive(StraightRoad(all, 4));
  ASSERT_EQ(a.log.size(), b.log.size());
  for (std::size_t i = 0; i < a.log.size(); ++i) {
    ASSERT_EQ(a.log[i].measurement.pose.x_m, b.log[i].measurement.pose.x_m) << i;
    ASSERT_EQ(a.log[i].measurement.pose.y_m, b.log[i].measurement.pose.y_m) << i;
    ASSERT_EQ(a.log[i].command.steer_rad, b.log[i].command.steer_rad) << i;
  }
  EXPECT_GT(a.metrics.false_detections + a.metrics.missed_detections, 0);
  const bool differs = a.log.size() != c.log.size() ||
                       std::mismatch(a.log.begin(), a.log.end(), c.log.begin(), [](const TickRecord& x, const TickRecord& y) {
                         return x.measurement.pose.y_m == y.measurement.pose.y_m;
                       }).first != a.log.end();
  EXPECT_TRUE(differs);
  EXPECT_EQ(a.metrics.collisions, 0);
}

}  // namespace
}  // namespace autopath::sim
