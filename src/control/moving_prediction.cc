#include "control/moving_prediction.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace autopath::control {

std::vector<Obstacle> SweptPrediction(const std::vector<Obstacle>& moving) {
  std::vector<Obstacle> out;
  for (const Obstacle& m : moving) {
    // The body's smallest extent: consecutive bodies must overlap.
    const double extent = ShapeOf(m.kind) == ObstacleShape::kCylinder ? 2.0 * m.radius_m : std::min(m.length_m, m.width_m);
    const double speed = m.velocity.norm();
    const double step_s = speed > 0.0 ? std::min(kSweepStep_s, 0.5 * extent / speed) : kPredictionHorizon_s;
    const int steps = static_cast<int>(std::ceil(kPredictionHorizon_s / step_s - 1e-9));
    for (int k = 0; k <= steps; ++k) {
      Obstacle o = PredictedAt(m, std::min(k * step_s, kPredictionHorizon_s));
      o.id = m.id + "@" + std::to_string(k);
      out.push_back(std::move(o));
    }
  }
  return out;
}

}  // namespace autopath::control
