// Ackermann steering geometry: the bicycle-equivalent road-wheel angle delta (the one whose turning
// radius at the rear-axle centre is L / tan(delta)) and the two front wheels' angles that share that
// centre of turn; and the inverse map (MujocoPlant::road_wheel_steer_rad() of the wheels as they stand).
#pragma once

#include <cmath>

namespace autopath::plant {

struct FrontWheelAngles {
  double left_rad = 0.0;
  double right_rad = 0.0;
};

// tan(delta_left) = L tan(delta) / (L - t/2 tan(delta)), tan(delta_right) = L tan(delta) / (L + t/2 tan(delta)).
inline FrontWheelAngles AckermannAngles(double delta_rad, double wheelbase_m, double track_m) {
  const double t = std::tan(delta_rad), h = 0.5 * track_m;
  return {std::atan2(wheelbase_m * t, wheelbase_m - h * t), std::atan2(wheelbase_m * t, wheelbase_m + h * t)};
}

// The bicycle-equivalent angle of two wheel angles: the mean of what each wheel alone implies
// (they agree when the geometry is exact).
inline double EquivalentSteerAngle(const FrontWheelAngles& w, double wheelbase_m, double track_m) {
  const double h = 0.5 * track_m, tl = std::tan(w.left_rad), tr = std::tan(w.right_rad);
  const double from_left = std::atan2(wheelbase_m * tl, wheelbase_m + h * tl);
  const double from_right = std::atan2(wheelbase_m * tr, wheelbase_m - h * tr);
  return 0.5 * (from_left + from_right);
}

}  // namespace autopath::plant
