// What the car's camera reads of the traffic lights (issue 16, item 1): a light's phase, with the stop
// line it governs, only while its pole is inside the sensor cone and no obstacle hides it (Visible,
// perception.h: the same cone and line-of-sight rules as the obstacles). Lights themselves hide
// nothing (a pole and a lamp are thin), and they are not obstacles: the path never avoids them.
// No errors: a light seen is read right (the upstream error model, upstream_errors.h, is for
// detections of obstacles).
#pragma once

#include <string>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "common/traffic_light.h"
#include "scenario/scenario.h"

namespace autopath::perception {

struct LightObservation {
  std::string id;
  LightPhase phase = LightPhase::kRed;
  StopLine stop_line;                // the stop line it governs (a map's, or the scenario's)
  double t_s = 0.0;                  // when it was seen
};

// The lights of `lights` the sensor at `sensor` sees at `t_s` (their phase: PhaseAt), in their order;
// `occluders` are the world's obstacles.
std::vector<LightObservation> PerceiveLights(const Pose2& sensor, const scenario::SensorCone& cone,
                                             const std::vector<Obstacle>& occluders,
                                             const std::vector<TrafficLight>& lights, double t_s);

}  // namespace autopath::perception
