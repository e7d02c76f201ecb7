#include "perception/upstream_errors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "../support/obstacles.h"
#include "perception/perception.h"

namespace autopath::perception {
namespace {

constexpr double kDt = 0.05;
const scenario::SensorCone kCone{40.0, 2.0};

std::vector<Obstacle> TwoBarrels() {
  return {testing::MakeBarrel(20.0, 0.0, 0.3, "a"), testing::MakeBarrel(30.0, 2.0, 0.3, "b")};
}

TEST(UpstreamErrorModel, WithoutErrorsTheStackIsToldTheTruthBitForBit) {
  UpstreamErrorModel model({}, 7, kDt);
  const Pose2 truth{12.25, -0.0, 0.3};
  const Pose2 told = model.Localise(truth);
  EXPECT_EQ(told.x_m, truth.x_m);
  EXPECT_TRUE(std::signbit(told.y_m));
  const std::vector<Obstacle> seen = TwoBarrels();
  const std::vector<Obstacle> out = model.Detect(0.0, seen, {}, kCone);
  ASSERT_EQ(out.size(), 2u);
  for (std::size_t i = 0; i < out.size(); ++i) {
    EXPECT_EQ(out[i].id, seen[i].id);
    EXPECT_EQ(out[i].pose.x_m, seen[i].pose.x_m);
    EXPECT_EQ(out[i].pose.y_m, seen[i].pose.y_m);
  }
  EXPECT_EQ(model.counts().missed_detections, 0);
  EXPECT_EQ(model.counts().false_detections, 0);
}

// The bias is a random walk: after t seconds its std per axis is drift_sigma_m sqrt(t); detections
// carry the same bias as the car.
TEST(UpstreamErrorModel, DriftIsARandomWalkAndDetectionsCarryItsBias) {
  scenario::UpstreamErrors e;
  e.drift_sigma_m = 0.1;
  const int ticks = 400;   // 20 s: std 0.447 m per axis
  double sum_sq = 0.0;
  const int runs = 400;
  for (int seed = 0; seed < runs; ++seed) {
    UpstreamErrorModel model(e, seed, kDt);
    Pose2 told;
    for (int k = 0; k < ticks; ++k) told = model.Localise({0.0, 0.0, 0.0});
    sum_sq += told.x_m * told.x_m + told.y_m * told.y_m;
    const std::vector<Obstacle> out = model.Detect(ticks * kDt, TwoBarrels(), {}, kCone);
    ASSERT_EQ(out.size(), 2u);
    EXPECT_NEAR(out[0].pose.x_m - 20.0, told.x_m, 1e-12);
    EXPECT_NEAR(out[0].pose.y_m, told.y_m, 1e-12);
    EXPECT_GE(model.counts().max_localisation_error_m, std::hypot(told.x_m, told.y_m) - 1e-12);
  }
  const double std_per_axis = std::sqrt(sum_sq / (2.0 * runs));
  EXPECT_NEAR(std_per_axis, 0.1 * std::sqrt(ticks * kDt), 0.05);
}

TEST(UpstreamErrorModel, DetectionNoiseAndMissesHaveTheirStatistics) {
  scenario::UpstreamErrors e;
  e.detection_sigma_m = 0.2;
  e.miss_probability = 0.25;
  UpstreamErrorModel model(e, 3, kDt);
  double sum = 0.0, sum_sq = 0.0;
  int reports = 0;
  const int ticks = 4000;
  for (int k = 0; k < ticks; ++k) {
    for (const Obstacle& o : model.Detect(k * kDt, {testing::MakeBarrel(20.0, 0.0, 0.3, "a")}, {}, kCone)) {
      sum += o.pose.y_m;
      sum_sq += o.pose.y_m * o.pose.y_m;
      ++reports;
    }
  }
  EXPECT_EQ(reports + model.counts().missed_detections, ticks);
  EXPECT_NEAR(static_cast<double>(model.counts().missed_detections) / ticks, 0.25, 0.03);
  EXPECT_NEAR(sum / reports, 0.0, 0.02);
  EXPECT_NEAR(std::sqrt(sum_sq / reports), 0.2, 0.01);
}

TEST(UpstreamErrorModel, DetectionsArriveTheirLatencyLate) {
  scenario::UpstreamErrors e;
  e.detection_latency_s = 0.2;   // four ticks
  UpstreamErrorModel model(e, 1, kDt);
  for (int k = 0; k < 12; ++k) {
    // The barrel moves 1 m a tick, so each report says which tick it is from.
    const std::vector<Obstacle> out = model.Detect(k * kDt, {testing::MakeBarrel(k, 0.0, 0.3, "a")}, {}, kCone);
    if (k < 4) {
      EXPECT_TRUE(out.empty()) << k;
    } else {
      ASSERT_EQ(out.size(), 1u) << k;
      EXPECT_DOUBLE_EQ(out[0].pose.x_m, k - 4);
    }
  }
}

TEST(UpstreamErrorModel, FalseDetectionsStartAtTheirRateInsideTheConeAndLastTheirLifetime) {
  scenario::UpstreamErrors e;
  e.false_rate_hz = 0.5;
  e.false_lifetime_s = 1.0;
  e.false_size_m = 0.8;
  UpstreamErrorModel model(e, 11, kDt);
  const Pose2 sensor{5.0, 1.0, 0.4};
  const int ticks = 20000;   // 1000 s: 500 expected
  std::map<std::string, int> ticks_reported;
  for (int k = 0; k < ticks; ++k) {
    for (const Obstacle& o : model.Detect(k * kDt, {}, sensor, kCone)) {
      ++ticks_reported[o.id];
      EXPECT_TRUE(InCone(sensor, kCone, o.pose.position())) << o.id;
      EXPECT_GE((o.pose.position() - sensor.position()).norm(), 3.0 - 1e-9);
      EXPECT_DOUBLE_EQ(o.radius_m, 0.4);
    }
  }
  EXPECT_EQ(static_cast<int>(ticks_reported.size()), model.counts().false_detections);
  EXPECT_NEAR(model.counts().false_detections, 500, 3 * std::sqrt(500.0));
  int whole = 0;
  for (const auto& [id, n] : ticks_reported) whole += n == 20;   // 1 s at 20 Hz
  EXPECT_GE(whole, static_cast<int>(ticks_reported.size()) - 1);   // the last may be cut by the end
}

TEST(UpstreamErrorModel, AScriptedFalseDetectionIsReportedOverItsIntervalWhileTheConeHoldsIt) {
  scenario::UpstreamErrors e;
  e.scripted_false_detections = {{Vec2(20.0, 0.0), 1.0, 0.5, 0.6}};
  UpstreamErrorModel model(e, 1, kDt);
  std::vector<int> reported;
  for (int k = 0; k < 60; ++k) {
    const Pose2 sensor = k < 25 ? Pose2{0.0, 0.0, 0.0} : Pose2{0.0, 0.0, M_PI};   // turns away at 1.25 s
    if (!model.Detect(k * kDt, {}, sensor, kCone).empty()) reported.push_back(k);
  }
  EXPECT_EQ(reported, (std::vector<int>{20, 21, 22, 23, 24}));
  EXPECT_EQ(model.counts().false_detections, 1);
}

TEST(UpstreamErrorModel, TheSameSeedGivesTheSameErrorsAndAnotherSeedOthers) {
  scenario::UpstreamErrors e;
  e.detection_sigma_m = 0.1;
  e.miss_probability = 0.1;
  e.false_rate_hz = 1.0;
  e.detection_latency_s = 0.1;
  e.drift_sigma_m = 0.05;
  auto run = [&](std::uint64_t seed) {
    UpstreamErrorModel model(e, seed, kDt);
    std::vector<double> out;
    for (int k = 0; k < 400; ++k) {
      const Pose2 told = model.Localise({k * 0.4, 0.0, 0.0});
      out.push_back(told.y_m);
      for (const Obstacle& o : model.Detect(k * kDt, TwoBarrels(), SensorPose(told, {}), kCone)) out.push_back(o.pose.x_m);
    }
    return out;
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

}  // namespace
}  // namespace autopath::perception
