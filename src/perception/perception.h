// What the car's sensors see: the obstacles inside the sensor cone (range and field of view about the
// heading, from the sensor's mount on the roof) that no other obstacle hides. An obstacle counts as
// seen when any of its outline points is inside the cone with a clear line of sight (paper Fig. 8: the
// cyan cone). Pure geometry in the plane; no noise, no false detections.
#pragma once

#include <cstddef>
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

// Whether point `p` lies inside the sensor cone at `sensor` (range and field of view, edges included).
bool InCone(const Pose2& sensor, const scenario::SensorCone& cone, const Vec2& p);

// Whether the segment from `from` to `to` misses every one of `occluders` but the one at index `skip`.
bool LineOfSight(const Vec2& from, const Vec2& to, const std::vector<Obstacle>& occluders,
                 std::size_t skip = static_cast<std::size_t>(-1));

// Whether the sensor at `sensor` sees the ground point `p`: inside the cone and hidden by none of
// `occluders` (issue 12, item 2: a path point the sensor does not see is unknown, not free).
bool Visible(const Pose2& sensor, const scenario::SensorCone& cone, const std::vector<Obstacle>& occluders, const Vec2& p);

// Whether the segment from `a` to `b` passes through `o`'s footprint.
bool SegmentHits(const Obstacle& o, const Vec2& a, const Vec2& b);

// Outline points of `o` as the sensor at `from` would test them: for a cylinder its centre, its point nearest
// `from` and the two tangent points seen from `from`, pulled in by a millimetre; for a box its corners and edge
// midpoints; for a polygon item its corners and points at most 1 m apart along its edges, pulled in by a millimetre.
std::vector<Vec2> OutlinePoints(const Obstacle& o, const Vec2& from);

}  // namespace autopath::perception
