// The road as the video draws it (render/road_overlay.h): the parking lots' asphalt and slot lines
// (issue 16, item 0).
#include "render/road_overlay.h"

#include <gtest/gtest.h>

#include "map/procedural_map.h"

namespace autopath::render {
namespace {

map::RoadMap RoadWithLot() {
  scenario::RoadSpec spec;
  spec.num_lanes = 2;
  spec.lane_width_m = 3.5;
  spec.lines = {map::LineType::kRoadEdge, map::LineType::kDashed, map::LineType::kRoadEdge};
  spec.lane_reversed = {false, false};
  spec.speed_limit_mps = 8.0;
  spec.segments = {{scenario::RoadSegment::Kind::kStraight, 60.0, 0.0}};
  scenario::ParkingArea parking;
  parking.start_s_m = 20.0;
  parking.num_slots = 3;
  parking.occupied_slots = {0, 2};
  spec.parking = parking;
  return map::BuildProceduralMap(spec);
}

TEST(RoadOverlay, EverySlotHasItsLinesOpenTowardsTheRoad) {
  const map::RoadMap map = RoadWithLot();
  const std::vector<Polyline> lines = SlotLines(map);
  const std::vector<map::ParkingSlot>& slots = map.parking_lots.at(0).slots;
  ASSERT_EQ(lines.size(), slots.size());
  for (std::size_t k = 0; k < slots.size(); ++k) {
    const map::ParkingSlot& slot = slots[k];
    ASSERT_EQ(lines[k].points_m.size(), 4u);
    EXPECT_FALSE(lines[k].closed);
    EXPECT_EQ(lines[k].style, LineStyle::kSolid);
    // Entrance corner, far corner, far corner, entrance corner: the slot's two sides and its far end.
    const double l = 0.5 * slot.length_m, w = 0.5 * slot.width_m;
    const Vec2 expected[4] = {slot.pose.Transform(-l, w), slot.pose.Transform(l, w), slot.pose.Transform(l, -w),
                              slot.pose.Transform(-l, -w)};
    for (int i = 0; i < 4; ++i) EXPECT_NEAR((lines[k].points_m[i] - expected[i]).norm(), 0.0, 1e-9) << k << " " << i;
    // The entrance corners lie on the road's right edge (y = 0), the far ones 5.5 m beyond.
    EXPECT_NEAR(lines[k].points_m[0].y(), 0.0, 1e-9);
    EXPECT_NEAR(lines[k].points_m[1].y(), -slot.length_m, 1e-9);
  }
  // The lot is paved: one region more than the two lanes, its outline.
  const std::vector<Region> surface = RoadSurface(map);
  ASSERT_EQ(surface.size(), 3u);
  EXPECT_EQ(surface.back().vertices_m, map.parking_lots[0].outline);
}

}  // namespace
}  // namespace autopath::render
