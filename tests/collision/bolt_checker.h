// For the collision tests: the Bolt's footprint figures and a checker over given obstacles.
#pragma once

#include <vector>

#include "collision/collision_checker.h"

namespace autopath::testing {

// The Bolt: length 4.306, width 1.770, front overhang 0.86, wheelbase 2.675, so the rear overhang is
// 0.771 and, with the rear axle at the origin heading +x, the footprint spans x in [-0.771, 3.535] and
// y in [-0.885, 0.885].
constexpr double kFront = 3.535;
constexpr double kRear = -0.771;
constexpr double kSide = 0.885;
constexpr double kCentre = 0.5 * (kFront + kRear);   // of the footprint, on the x axis

inline collision::CollisionChecker Checker(const std::vector<Obstacle>& obstacles, double margin_m = 0.1) {
  collision::CollisionConfig config;
  config.safety_margin_m = margin_m;
  collision::CollisionChecker checker(VehicleParams{}, config);
  checker.SetObstacles(obstacles);
  return checker;
}

}  // namespace autopath::testing
