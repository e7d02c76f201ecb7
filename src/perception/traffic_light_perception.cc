#include "perception/traffic_light_perception.h"

#include "perception/perception.h"

namespace autopath::perception {

std::vector<LightObservation> PerceiveLights(const Pose2& sensor, const scenario::SensorCone& cone,
                                             const std::vector<Obstacle>& occluders,
                                             const std::vector<TrafficLight>& lights, double t_s) {
  std::vector<LightObservation> seen;
  for (const TrafficLight& l : lights) {
    if (!Visible(sensor, cone, occluders, l.position)) continue;
    seen.push_back({l.id, PhaseAt(l, t_s), l.stop_line, t_s});
  }
  return seen;
}

}  // namespace autopath::perception
