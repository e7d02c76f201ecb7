#include "common/traffic_light.h"

#include <cmath>

namespace autopath {

const char* ToString(LightPhase phase) {
  switch (phase) {
    case LightPhase::kRed: return "red";
    case LightPhase::kYellow: return "yellow";
    case LightPhase::kGreen: return "green";
  }
  return "?";
}

LightPhase PhaseAt(const TrafficLight& light, double t_s) {
  const PhasePlan& p = light.plan;
  double u = std::fmod(t_s + light.offset_s, p.cycle_s());
  if (u < 0.0) u += p.cycle_s();
  if (u < p.red_s) return LightPhase::kRed;
  if (u < p.red_s + p.green_s) return LightPhase::kGreen;
  return LightPhase::kYellow;
}

std::optional<double> StopLineCrossing(const StopLine& line, const Vec2& p, const Vec2& q) {
  const Vec2 r = q - p, s = line.b - line.a;
  const double denom = r.x() * s.y() - r.y() * s.x();
  if (std::abs(denom) < 1e-12) return std::nullopt;
  const Vec2 ap = line.a - p;
  const double t = (ap.x() * s.y() - ap.y() * s.x()) / denom;   // along p-q
  const double u = (ap.x() * r.y() - ap.y() * r.x()) / denom;   // along the line
  if (t < 0.0 || t >= 1.0 || u < 0.0 || u > 1.0) return std::nullopt;
  return t;
}

}  // namespace autopath
