// Planar geometry value types shared by every module. SI units, radians, world frame x east, y north,
// yaw counter-clockwise from +x.
#pragma once

#include <Eigen/Core>
#include <cmath>

namespace autopath {

using Vec2 = Eigen::Vector2d;

struct Pose2 {
  double x_m = 0.0;
  double y_m = 0.0;
  double yaw_rad = 0.0;

  Vec2 position() const { return {x_m, y_m}; }
  // Unit vector along the heading.
  Vec2 heading() const { return {std::cos(yaw_rad), std::sin(yaw_rad)}; }
  // The point `forward_m` ahead and `left_m` to the left of this pose, in the world frame.
  Vec2 Transform(double forward_m, double left_m) const {
    const double c = std::cos(yaw_rad), s = std::sin(yaw_rad);
    return {x_m + c * forward_m - s * left_m, y_m + s * forward_m + c * left_m};
  }
};

// Wraps an angle to (-pi, pi].
inline double WrapAngle(double a_rad) {
  a_rad = std::remainder(a_rad, 2.0 * M_PI);
  return a_rad <= -M_PI ? a_rad + 2.0 * M_PI : a_rad;
}

}  // namespace autopath
