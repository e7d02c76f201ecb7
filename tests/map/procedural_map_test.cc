#include <gtest/gtest.h>

#include <cmath>

#include "common/input_error.h"
#include "map/procedural_map.h"

namespace autopath::map {
namespace {

using scenario::RoadSegment;

scenario::RoadSpec TwoLaneStraight(double length_m) {
  scenario::RoadSpec spec;
  spec.num_lanes = 2;
  spec.lane_width_m = 3.5;
  spec.lines = {LineType::kRoadEdge, LineType::kDashed, LineType::kRoadEdge};
  spec.lane_reversed = {false, false};
  spec.speed_limit_mps = 11.0;
  spec.segments = {{RoadSegment::Kind::kStraight, length_m, 0.0}};
  return spec;
}

TEST(ProceduralMap, StraightTwoLaneRoadHasLanesPointsBoundariesAndNeighbours) {
  const RoadMap map = BuildProceduralMap(TwoLaneStraight(100.0));
  ASSERT_EQ(map.lanes.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const Lane& lane = map.lanes[i];
    EXPECT_EQ(lane.num_points, 101);
    EXPECT_NEAR(lane.length_m, 100.0, 1e-9);
    EXPECT_DOUBLE_EQ(lane.speed_limit_mps, 11.0);
    for (int k = 0; k < lane.num_points; ++k) {
      const MapPoint& p = map.point(i, k);
      EXPECT_NEAR(p.pose.x_m, k, 1e-9);
      EXPECT_NEAR(p.pose.y_m, 1.75 + 3.5 * i, 1e-9);
      EXPECT_NEAR(p.pose.yaw_rad, 0.0, 1e-12);
      EXPECT_NEAR(p.s_m, k, 1e-9);
      EXPECT_EQ(p.lane, i);
      EXPECT_EQ(p.index_in_lane, k);
    }
  }
  const Lane& right = map.lanes[0];
  const Lane& left = map.lanes[1];
  EXPECT_EQ(right.right.type, LineType::kRoadEdge);
  EXPECT_EQ(right.left.type, LineType::kDashed);
  EXPECT_EQ(left.right.type, LineType::kDashed);
  EXPECT_EQ(left.left.type, LineType::kRoadEdge);
  EXPECT_NEAR(right.right.points.front().y(), 0.0, 1e-9);
  EXPECT_NEAR(right.left.points.back().y(), 3.5, 1e-9);
  EXPECT_NEAR(left.left.points.back().y(), 7.0, 1e-9);
  EXPECT_NEAR(left.left.points.back().x(), 100.0, 1e-9);
  EXPECT_EQ(right.left_neighbour.lane, 1);
  EXPECT_TRUE(right.left_neighbour.same_direction);
  EXPECT_EQ(right.right_neighbour.lane, -1);
  EXPECT_EQ(left.right_neighbour.lane, 0);
  EXPECT_TRUE(right.left.lane_change_allowed);
  EXPECT_TRUE(left.right.lane_change_allowed);
  EXPECT_FALSE(right.right.lane_change_allowed);
  EXPECT_FALSE(left.left.lane_change_allowed);
}

TEST(ProceduralMap, SolidLineForbidsLaneChange) {
  scenario::RoadSpec spec = TwoLaneStraight(50.0);
  spec.lines[1] = LineType::kSolid;
  const RoadMap map = BuildProceduralMap(spec);
  EXPECT_EQ(map.lanes[0].left_neighbour.lane, 1);
  EXPECT_FALSE(map.lanes[0].left.lane_change_allowed);
  EXPECT_FALSE(map.lanes[1].right.lane_change_allowed);
}

TEST(ProceduralMap, ReversedLaneIsMirroredAndNotAChangeTarget) {
  scenario::RoadSpec spec = TwoLaneStraight(50.0);
  spec.lane_reversed = {false, true};
  const RoadMap map = BuildProceduralMap(spec);
  const Lane& rev = map.lanes[1];
  EXPECT_NEAR(map.point(1, 0).pose.x_m, 50.0, 1e-9);
  EXPECT_NEAR(std::abs(map.point(1, 0).pose.yaw_rad), M_PI, 1e-9);
  EXPECT_NEAR(map.point(1, rev.num_points - 1).pose.x_m, 0.0, 1e-9);
  // Driving west, the lane's left is the dashed centre line (south), its right the road edge (north).
  EXPECT_EQ(rev.left.type, LineType::kDashed);
  EXPECT_NEAR(rev.left.points.front().y(), 3.5, 1e-9);
  EXPECT_NEAR(rev.left.points.front().x(), 50.0, 1e-9);
  EXPECT_EQ(rev.right.type, LineType::kRoadEdge);
  EXPECT_EQ(rev.left_neighbour.lane, 0);
  EXPECT_FALSE(rev.left_neighbour.same_direction);
  EXPECT_FALSE(rev.left.lane_change_allowed);
  EXPECT_FALSE(map.lanes[0].left.lane_change_allowed);
}

TEST(ProceduralMap, ArcLanesHaveTheirOwnRadius) {
  scenario::RoadSpec spec = TwoLaneStraight(10.0);
  const double radius = 50.0;
  spec.segments.push_back({RoadSegment::Kind::kArc, radius * M_PI_2, radius});  // quarter turn left
  const RoadMap map = BuildProceduralMap(spec);
  for (int i = 0; i < 2; ++i) {
    const double r = radius - (0.5 + i) * 3.5;
    const Lane& lane = map.lanes[i];
    EXPECT_NEAR(lane.length_m, 10.0 + r * M_PI_2, 3e-3);  // chords of ~1 m on r > 40 m
    const MapPoint& end = map.point(i, lane.num_points - 1);
    EXPECT_NEAR(end.pose.yaw_rad, M_PI_2, 1e-9);
    // The turn's centre is at (10, 50); after a quarter turn left the lane is r east of it.
    EXPECT_NEAR(end.pose.x_m, 10.0 + r, 1e-9);
    EXPECT_NEAR(end.pose.y_m, radius, 1e-9);
    EXPECT_NEAR(map.point(i, lane.num_points - 2).curvature_1pm, 1.0 / r, 1e-12);
    EXPECT_NEAR(map.point(i, 3).curvature_1pm, 0.0, 1e-12);
    // Spacing stays about one metre.
    for (int k = 1; k < lane.num_points; ++k) {
      const double d = (map.point(i, k).pose.position() - map.point(i, k - 1).pose.position()).norm();
      EXPECT_GT(d, 0.9);
      EXPECT_LT(d, 1.1);
    }
  }
}

// Four slots on the right from s = 40 m, slots 1 and 3 occupied.
scenario::RoadSpec WithParking(double slot_width_m, double slot_length_m) {
  scenario::RoadSpec spec = TwoLaneStraight(100.0);
  scenario::ParkingArea parking;
  parking.side = scenario::ParkingArea::Side::kRight;
  parking.start_s_m = 40.0;
  parking.slot_width_m = slot_width_m;
  parking.slot_length_m = slot_length_m;
  parking.num_slots = 4;
  parking.occupied_slots = {1, 3};
  spec.parking = parking;
  return spec;
}

TEST(ProceduralMap, ParkingSlotsBesideTheRightEdge) {
  const RoadMap map = BuildProceduralMap(WithParking(2.5, 5.0));
  ASSERT_EQ(map.parking_lots.size(), 1u);
  const ParkingLot& lot = map.parking_lots[0];
  ASSERT_EQ(lot.slots.size(), 4u);
  EXPECT_NEAR(lot.slots[0].pose.x_m, 41.25, 1e-9);
  EXPECT_NEAR(lot.slots[0].pose.y_m, -2.5, 1e-9);
  EXPECT_NEAR(lot.slots[0].pose.yaw_rad, -M_PI_2, 1e-9);
  EXPECT_NEAR(lot.slots[3].pose.x_m, 48.75, 1e-9);
  EXPECT_FALSE(lot.slots[0].occupied);
  EXPECT_TRUE(lot.slots[1].occupied);
  EXPECT_TRUE(lot.slots[3].occupied);
  // Outline: counter-clockwise, 10 m x 5 m.
  double area2 = 0.0;
  for (std::size_t i = 0; i < lot.outline.size(); ++i) {
    const Vec2& a = lot.outline[i];
    const Vec2& b = lot.outline[(i + 1) % lot.outline.size()];
    area2 += a.x() * b.y() - a.y() * b.x();
  }
  EXPECT_NEAR(0.5 * area2, 50.0, 1e-9);
}

// Issue 16, item 0: each occupied slot holds a parked car, and a car is parked only inside the lines.
TEST(ProceduralMap, OccupiedSlotsHoldParkedCarsAndParkedInTestsTheLinesAndTheHeading) {
  const RoadMap map = BuildProceduralMap(WithParking(2.7, 5.5));
  const std::vector<Obstacle> cars = ParkedCars(map);
  ASSERT_EQ(cars.size(), 2u);
  const std::vector<ParkingSlot>& slots = map.parking_lots[0].slots;
  for (int i = 0; i < 2; ++i) {
    const int k = i == 0 ? 1 : 3;
    EXPECT_EQ(cars[i].id, "parking_slot_" + std::to_string(k));
    EXPECT_EQ(cars[i].kind, ObstacleKind::kParkedCar);
    EXPECT_NEAR((cars[i].pose.position() - slots[k].pose.position()).norm(), 0.0, 1e-12);
    EXPECT_DOUBLE_EQ(cars[i].pose.yaw_rad, slots[k].pose.yaw_rad);
    EXPECT_DOUBLE_EQ(cars[i].length_m, 4.5);
    EXPECT_DOUBLE_EQ(cars[i].width_m, 1.85);
  }
  EXPECT_TRUE(ParkedCars(BuildProceduralMap(TwoLaneStraight(100.0))).empty());

  const VehicleParams v;
  const ParkingSlot& slot = slots[0];
  const Pose2 centred = ParkedPose(slot, v);
  EXPECT_TRUE(ParkedIn(slot, v, centred));
  // 0.46 m from each side line (2.7 m less 1.77 m, halved): 0.4 m across is in, 0.5 m is over a line.
  EXPECT_TRUE(ParkedIn(slot, v, ParkedPose(slot, v, 0.4)));
  EXPECT_FALSE(ParkedIn(slot, v, ParkedPose(slot, v, -0.5)));
  // 0.7 m short of the slot's middle (it has 0.6 m to spare): the rear sticks out into the road.
  const Vec2 short_of = centred.position() - 0.7 * slot.pose.heading();
  EXPECT_FALSE(ParkedIn(slot, v, {short_of.x(), short_of.y(), slot.pose.yaw_rad}));
  // The heading within 3 degrees, either way.
  EXPECT_TRUE(ParkedIn(slot, v, {centred.x_m, centred.y_m, slot.pose.yaw_rad + 0.9 * kParkedHeadingToleranceRad}));
  EXPECT_FALSE(ParkedIn(slot, v, {centred.x_m, centred.y_m, slot.pose.yaw_rad - 1.1 * kParkedHeadingToleranceRad}));
  EXPECT_FALSE(ParkedIn(slot, v, {centred.x_m, centred.y_m, slot.pose.yaw_rad + M_PI}));   // nose out
}

TEST(ProceduralMap, InconsistentSpecIsAnInputErrorNamingTheKey) {
  scenario::RoadSpec spec = TwoLaneStraight(100.0);
  spec.lines.pop_back();
  try {
    BuildProceduralMap(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "road.lines");
  }
  spec = TwoLaneStraight(100.0);
  spec.segments.push_back({RoadSegment::Kind::kArc, 10.0, 5.0});
  try {
    BuildProceduralMap(spec);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "road.segments[1].radius_m");
  }
  spec = TwoLaneStraight(20.0);
  scenario::ParkingArea parking;
  parking.start_s_m = 15.0;
  parking.num_slots = 3;
  spec.parking = parking;
  EXPECT_THROW(BuildProceduralMap(spec), InputError);
}

}  // namespace
}  // namespace autopath::map
