#include "render/road_overlay.h"

#include <algorithm>

namespace autopath::render {
namespace {

constexpr Rgba kAsphalt{0.16f, 0.16f, 0.17f, 1.0f};
constexpr Rgba kCurbGrey{0.62f, 0.62f, 0.60f, 1.0f};
constexpr double kAsphaltZ_m = 0.005;  // under the paint (0.015 m), over the ground plane

}  // namespace

std::vector<Region> RoadSurface(const map::RoadMap& map) {
  std::vector<Region> regions;
  for (const map::Lane& lane : map.lanes) {
    if (!lane.car_allowed || lane.left.points.size() < 2 || lane.right.points.size() < 2) continue;
    Region region = Band(lane.left.points, lane.right.points);
    region.fill = kAsphalt;
    region.z_m = kAsphaltZ_m;
    regions.push_back(std::move(region));
  }
  for (const map::ParkingLot& lot : map.parking_lots) {
    if (lot.outline.size() < 3) continue;
    Region region;
    region.vertices_m = lot.outline;
    region.fill = kAsphalt;
    region.z_m = kAsphaltZ_m;
    regions.push_back(std::move(region));
  }
  return regions;
}

std::vector<Polyline> SlotLines(const map::RoadMap& map) {
  std::vector<Polyline> lines;
  for (const map::ParkingLot& lot : map.parking_lots) {
    for (const map::ParkingSlot& slot : lot.slots) {
      const double l = 0.5 * slot.length_m, w = 0.5 * slot.width_m;
      lines.push_back(LaneLine({slot.pose.Transform(-l, w), slot.pose.Transform(l, w), slot.pose.Transform(l, -w),
                                slot.pose.Transform(-l, -w)},
                               LineStyle::kSolid, palette::kLaneWhite));
    }
  }
  return lines;
}

std::vector<Polyline> LaneMarkings(const map::RoadMap& map) {
  std::vector<Polyline> lines;
  auto add = [&lines](const map::Boundary& b, bool opposing) {
    if (b.type == map::LineType::kVirtual || b.points.size() < 2) return;
    const LineStyle style = b.type == map::LineType::kDashed ? LineStyle::kDashed : LineStyle::kSolid;
    const Rgba colour = b.type == map::LineType::kCurb ? kCurbGrey : opposing ? palette::kLaneYellow : palette::kLaneWhite;
    lines.push_back(LaneLine(b.points, style, colour));
  };
  for (size_t i = 0; i < map.lanes.size(); ++i) {
    const map::Lane& lane = map.lanes[i];
    const int right = lane.right_neighbour.lane, left = lane.left_neighbour.lane;
    // A boundary shared with a same-direction neighbour is that neighbour's left or right one too;
    // one shared with an opposing lane is the left boundary of both. Draw each once: the right
    // boundary unless an opposing lane with a lower index owns it, the left one only if nobody
    // draws it as a right boundary and no lower-indexed opposing lane has.
    const bool right_opposing = right >= 0 && !lane.right_neighbour.same_direction;
    const bool left_opposing = left >= 0 && !lane.left_neighbour.same_direction;
    if (!(right_opposing && right < static_cast<int>(i))) add(lane.right, right_opposing);
    const bool left_drawn_as_right = left >= 0 && lane.left_neighbour.same_direction;
    if (!left_drawn_as_right && !(left_opposing && left < static_cast<int>(i))) add(lane.left, left_opposing);
  }
  return lines;
}

WorldRect MapBounds(const map::RoadMap& map) {
  bool any = false;
  Vec2 lo(0.0, 0.0), hi(0.0, 0.0);
  auto take = [&](const std::vector<Vec2>& points) {
    for (const Vec2& p : points) {
      lo = any ? lo.cwiseMin(p) : p;
      hi = any ? hi.cwiseMax(p) : p;
      any = true;
    }
  };
  for (const map::Lane& lane : map.lanes) {
    take(lane.left.points);
    take(lane.right.points);
  }
  for (const map::ParkingLot& lot : map.parking_lots) take(lot.outline);
  for (const map::Area& area : map.areas) take(area.outline);
  if (!any) return {{-10.0, -10.0}, {10.0, 10.0}};
  return {lo, hi};
}

}  // namespace autopath::render
