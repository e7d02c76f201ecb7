// The focused sampler's retraction (planning/focused_sampler.h): a Gaussian sample whose look-ahead and
// look-behind probe meets an obstacle is turned to the lane's heading and moved across the lane to a
// free interval, so that a sample beside an obstacle lies along the lane with room ahead and behind.
#include "planning/focused_sampler.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "map/map_index.h"
#include "map/procedural_map.h"
#include "test_maps.h"
#include "../support/obstacles.h"

namespace autopath::planning {
namespace {

using autopath::testing::MakeBarrel;

constexpr int kDraws = 3000;

// A barrel in the middle of the right lane of a straight two-lane road (3.5 m lanes: the car, 1.77 m
// wide, fits beside it only across the lane line), and the lane's map point next to it.
struct BarrelInLane {
  BarrelInLane() : map(map::BuildProceduralMap(testing::TwoLanes(100.0))), index(map), rules(index, vehicle),
                   checker(vehicle, {}) {
    checker.SetObstacles({MakeBarrel(50.0, 1.75)});
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < static_cast<int>(map.points.size()); ++i) {
      const double d = (map.points[i].pose.position() - Vec2(50.0, 1.75)).norm();
      if (d < best) best = d, frame_point = i;
    }
  }

  std::vector<Pose2> Probe(const Pose2& p, double probe_m) const {
    return {{p.x_m - probe_m * std::cos(p.yaw_rad), p.y_m - probe_m * std::sin(p.yaw_rad), p.yaw_rad},
            {p.x_m + probe_m * std::cos(p.yaw_rad), p.y_m + probe_m * std::sin(p.yaw_rad), p.yaw_rad}};
  }

  VehicleParams vehicle;
  map::RoadMap map;
  map::MapIndex index;
  MapRules rules;
  collision::CollisionChecker checker;
  int frame_point = -1;
};

TEST(FocusedSampler, RetractedSamplesLieAlongTheLaneWithAFreeProbe) {
  const BarrelInLane w;
  const FocusedSamplerConfig config;
  const FocusedSampler sampler(w.rules, w.checker, config);
  const Pose2 centre = w.map.points[w.frame_point].pose;
  std::mt19937_64 rng(1);
  int kept = 0, retracted = 0, beside = 0;
  for (int i = 0; i < kDraws; ++i) {
    const std::optional<Sample> s = sampler.DrawGaussian(centre, w.frame_point, rng);
    if (!s) continue;
    ++kept;
    EXPECT_FALSE(s->uniform);
    EXPECT_TRUE(w.checker.IsPoseFree(s->pose)) << "draw " << i;
    EXPECT_TRUE(w.rules.IsPoseLegal(s->pose)) << "draw " << i;
    // Retracted or not, a kept sample's probe is free: a blocked one is what retraction is for.
    EXPECT_TRUE(w.checker.IsPathFree(w.Probe(s->pose, config.probe_m))) << "draw " << i;
    if (!s->retracted) continue;
    ++retracted;
    EXPECT_EQ(s->pose.yaw_rad, centre.yaw_rad) << "draw " << i;  // the lane's heading
    if (std::abs(s->pose.x_m - 50.0) < 1.0) ++beside;
  }
  EXPECT_GT(kept, kDraws / 10);
  EXPECT_GT(retracted, kept / 10);  // the barrel's probe shadow is a large share of the Gaussian
  EXPECT_GT(beside, 0);             // and some of them pass right beside the barrel
}

TEST(FocusedSampler, WithoutRetractionBlockedProbesAreKeptAsDrawn) {
  const BarrelInLane w;
  FocusedSamplerConfig config;
  config.retract = false;
  const FocusedSampler sampler(w.rules, w.checker, config);
  const Pose2 centre = w.map.points[w.frame_point].pose;
  std::mt19937_64 rng(1);
  int blocked_probe = 0;
  for (int i = 0; i < kDraws; ++i) {
    const std::optional<Sample> s = sampler.DrawGaussian(centre, w.frame_point, rng);
    if (!s) continue;
    EXPECT_FALSE(s->retracted);
    EXPECT_TRUE(w.checker.IsPoseFree(s->pose)) << "draw " << i;
    if (!w.checker.IsPathFree(w.Probe(s->pose, config.probe_m))) ++blocked_probe;
  }
  EXPECT_GT(blocked_probe, 0);  // the samples the retracting sampler moves (the test above: none kept)
}

TEST(FocusedSampler, UniformSamplesAreNeverRetracted) {
  const BarrelInLane w;
  const FocusedSampler sampler(w.rules, w.checker, FocusedSamplerConfig{});
  std::mt19937_64 rng(2);
  int kept = 0;
  for (int i = 0; i < kDraws; ++i) {
    const std::optional<Sample> s = sampler.DrawUniform(rng);
    if (!s) continue;
    ++kept;
    EXPECT_TRUE(s->uniform);
    EXPECT_FALSE(s->retracted);
    EXPECT_TRUE(w.checker.IsPoseFree(s->pose)) << "draw " << i;
  }
  EXPECT_GT(kept, kDraws / 2);
}

}  // namespace
}  // namespace autopath::planning
