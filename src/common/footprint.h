// The Bolt's planar footprint at a rear-axle pose: the length_m x width_m rectangle of VehicleParams,
// rear_axle_to_centre_m() ahead of the rear axle, as the collision model, the corridor MPC and the
// metrics place it. VehicleParams::body_sway_m says how far the MJCF collision body, rolled and
// pitched, can reach beyond it (tests/plant/mujoco_model_test.cc proves it from the compiled model).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "common/geometry.h"
#include "common/vehicle_params.h"

namespace autopath {

// Corners counter-clockwise from the front left, grown by `grow_m` on every side.
inline std::array<Vec2, 4> FootprintCorners(const VehicleParams& v, const Pose2& rear_axle, double grow_m = 0.0) {
  const double front = v.length_m - v.rear_overhang_m() + grow_m, rear = -v.rear_overhang_m() - grow_m;
  const double half_width = 0.5 * v.width_m + grow_m;
  return {rear_axle.Transform(front, half_width), rear_axle.Transform(rear, half_width),
          rear_axle.Transform(rear, -half_width), rear_axle.Transform(front, -half_width)};
}

// The footprint's outline: its corners and points between them at most `max_spacing_m` apart (> 0),
// so a side that cuts across a curved edge is seen where its corners are not.
inline std::vector<Vec2> FootprintOutline(const VehicleParams& v, const Pose2& rear_axle, double max_spacing_m) {
  const std::array<Vec2, 4> c = FootprintCorners(v, rear_axle);
  std::vector<Vec2> out;
  for (int i = 0; i < 4; ++i) {
    const Vec2& a = c[i];
    const Vec2& b = c[(i + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / max_spacing_m)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

}  // namespace autopath
