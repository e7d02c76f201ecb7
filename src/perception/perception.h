// What the car's sensors see: the obstacles inside the sensor cone (range and field of view about the
// heading, from the sensor's mount on the roof) that no other obstacle hides. An obstacle counts as
// seen when any of its outline points is inside the cone with a clear line of sight (paper Fig. 8: the
// cyan cone). Pure geometry in the plane; no noise, no false detections.
#pragma once

#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "scenario/scenario.h"

namespace autopath::perception {

struct SensorMount {
  double forward_m = 1.5;              // ahead of the rear axle
};

// The sensor's pose for a car at `rear_axle`.
Pose2 SensorPose(const Pose2& rear_axle, const SensorMount& mount);

// The obstacles of `world` the sensor at `sensor` sees, in `world`'s order.
std::vector<Obstacle> Perceive(const Pose2& sensor, const scenario::SensorCone& cone, const std::vector<Obstacle>& world);

// Whether the segment from `a` to `b` passes through `o`'s footprint.
bool SegmentHits(const Obstacle& o, const Vec2& a, const Vec2& b);

// Outline points of `o` as the sensor at `from` would test them: for a cylinder its centre, its point nearest
// `from` and the two tangent points seen from `from`, pulled in by a millimetre; for a box its corners and edge midpoints.
std::vector<Vec2> OutlinePoints(const Obstacle& o, const Vec2& from);

}  // namespace autopath::perception
