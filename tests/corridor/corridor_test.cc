#include "corridor/corridor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "common/vehicle_params.h"
#include "tests/corridor/test_road.h"

namespace autopath::corridor {
namespace {

using testing_road::CentrelinePath;
using testing_road::DetourPath;
using testing_road::LaneChangePath;
using testing_road::ParkingRoad;
using testing_road::ParkPath;
using testing_road::TwoLaneRoad;

constexpr double kInset = 1.0;

class CorridorTest : public ::testing::Test {
 protected:
  CorridorTest() : map_(TwoLaneRoad()), index_(map_), corridor_(map_, index_, CorridorConfig{}) {}

  // A point query (a zero footprint).
  CorridorStep At(double x, double y) const { return corridor_.Linearize({Pose2{x, y, 0.0}}, {}, kInset).front(); }
  const BoundaryPoint& Point(const HalfPlane& h) const { return corridor_.points()[h.point]; }

  map::RoadMap map_;
  map::MapIndex index_;
  Corridor corridor_;
};

TEST_F(CorridorTest, StraightLaneUsesItsOwnBoundaries) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {}, &message)) << message;
  for (const BoundaryPoint& p : corridor_.points()) {
    ASSERT_EQ(p.source, BoundaryPoint::Source::kLaneBoundary);
    EXPECT_EQ(p.lane, 0);  // lane 1's lines are not limits while following lane 0's centreline
    EXPECT_EQ(p.side, p.position.y() > 1.75 ? Side::kLeft : Side::kRight);
  }
  for (double x : {5.0, 30.0, 70.0}) {
    const CorridorStep step = At(x, 1.75);
    ASSERT_TRUE(step.left.active && step.right.active);
    EXPECT_NEAR(Point(step.left).position.y(), 3.5, 1e-9);
    EXPECT_NEAR(Point(step.right).position.y(), 0.0, 1e-9);
    EXPECT_NEAR(Point(step.left).position.x(), x, 0.25 + 1e-9);   // the nearest of points 0.5 m apart
    // Left: y <= 3.5 - inset; right: -y <= -(0 + inset).
    EXPECT_NEAR(step.left.beta, 1.0, 1e-9);
    EXPECT_NEAR(step.left.gamma, 3.5 - kInset, 1e-9);
    EXPECT_NEAR(step.right.beta, -1.0, 1e-9);
    EXPECT_NEAR(step.right.gamma, -kInset, 1e-9);
    EXPECT_FALSE(step.left.fallback_normal);
    EXPECT_TRUE(corridor_.Tracked(static_cast<int>(x)));
  }
}

TEST_F(CorridorTest, LaneChangeOpensTheAdjacentLane) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(LaneChangePath(0, 80), {}, &message)) << message;
  // Mid-change: the dashed line between the lanes is no limit; the outer road edges are.
  const CorridorStep mid = At(30.0, 3.5);
  EXPECT_NEAR(Point(mid.left).position.y(), 7.0, 1e-9);
  EXPECT_NEAR(Point(mid.right).position.y(), 0.0, 1e-9);
  EXPECT_FALSE(corridor_.Tracked(30));
  // Well before and after the change, each lane is bounded by its own lines again.
  const CorridorStep before = At(5.0, 1.75);
  EXPECT_NEAR(Point(before.left).position.y(), 3.5, 1e-9);
  const CorridorStep after = At(75.0, 5.25);
  EXPECT_NEAR(Point(after.right).position.y(), 3.5, 1e-9);
  EXPECT_NEAR(Point(after.left).position.y(), 7.0, 1e-9);
  EXPECT_EQ(Point(after.right).side, Side::kRight);
}

TEST_F(CorridorTest, ObstacleOnTheLeftIsTheNearerLeftBoundary) {
  Obstacle barrel;
  barrel.kind = ObstacleKind::kBarrel;
  barrel.pose = {30.0, 2.9, 0.0};
  barrel.radius_m = 0.3;
  Obstacle box;  // a parked car on the road edge, far right, behind the barrel
  box.kind = ObstacleKind::kParkedCar;
  box.pose = {60.0, 0.3, 0.0};
  box.length_m = 4.0;
  box.width_m = 1.8;
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {barrel, box}, &message)) << message;
  for (const BoundaryPoint& p : corridor_.points()) {
    if (p.source != BoundaryPoint::Source::kObstacle) continue;
    EXPECT_EQ(p.side, p.obstacle == 0 ? Side::kLeft : Side::kRight);
  }
  const CorridorStep step = At(30.0, 1.75);
  ASSERT_EQ(Point(step.left).source, BoundaryPoint::Source::kObstacle);
  EXPECT_EQ(Point(step.left).obstacle, 0);
  EXPECT_NEAR(Point(step.left).position.y(), 2.6, 1e-9);   // the barrel's lowest circle point
  EXPECT_NEAR(step.left.gamma, 2.6 - kInset, 1e-9);
  EXPECT_EQ(Point(step.right).source, BoundaryPoint::Source::kLaneBoundary);
  // Beside the parked car its side (y = 1.2) is the right boundary, between its corners too.
  const CorridorStep beside = At(60.0, 1.75);
  ASSERT_EQ(Point(beside.right).source, BoundaryPoint::Source::kObstacle);
  EXPECT_NEAR(Point(beside.right).position.y(), 1.2, 1e-9);
  EXPECT_NEAR(Point(beside.right).position.x(), 60.0, 0.25 + 1e-9);
  // Far from both, the lane's lines again.
  EXPECT_EQ(Point(At(10.0, 1.75).left).source, BoundaryPoint::Source::kLaneBoundary);
}

TEST_F(CorridorTest, FreeSpaceDetourUsesTheNearestMapPointsLanes) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(DetourPath(0, 80), {}, &message)) << message;
  // At the detour's widest point (lane -1, 3 m off lane 0's centre, nearest map point in lane 1) the
  // corridor spans both lanes.
  const CorridorStep step = At(30.0, 4.75);
  EXPECT_NEAR(Point(step.left).position.y(), 7.0, 1e-9);
  EXPECT_NEAR(Point(step.right).position.y(), 0.0, 1e-9);
  EXPECT_FALSE(corridor_.Tracked(30));
}

TEST_F(CorridorTest, OutsideTheCorridorFallsBackToTheSideNormal) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {}, &message)) << message;
  // A query point beyond the left line: the direction to the nearest left point would point right.
  const CorridorStep step = At(30.0, 3.8);
  ASSERT_TRUE(step.left.active);
  EXPECT_TRUE(step.left.fallback_normal);
  EXPECT_NEAR(step.left.alpha, 0.0, 1e-9);
  EXPECT_NEAR(step.left.beta, 1.0, 1e-9);
  EXPECT_GT(step.left.Excess(Vec2(30.0, 3.8)), 0.0);
  EXPECT_LE(step.right.Excess(Vec2(30.0, 3.8)), 0.0);
}

TEST_F(CorridorTest, FootprintPicksThePointNearestItsCorner) {
  // A barrel ahead-left of the car: 3.0 m ahead of the centre, 1.45 m left of the centreline. From
  // the centre the left lane line (1.75 m away) is nearer than the barrel's circle (~3.0 m), but from
  // a 4.3 m x 1.8 m rectangle the barrel's circle points are ~0.72 m from the front-left corner while
  // the line is 0.85 m from the left side.
  Obstacle barrel;
  barrel.kind = ObstacleKind::kBarrel;
  barrel.pose = {33.0, 1.75 + 1.45, 0.0};
  barrel.radius_m = 0.3;
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(CentrelinePath(0, 80), {barrel}, &message)) << message;
  const Pose2 centre{30.0, 1.75, 0.0};
  const Footprint car{2.15, 0.9};
  const CorridorStep point = corridor_.Linearize({centre}, {}, kInset).front();
  EXPECT_EQ(Point(point.left).source, BoundaryPoint::Source::kLaneBoundary);
  const CorridorStep rect = corridor_.Linearize({centre}, car, kInset).front();
  ASSERT_EQ(Point(rect.left).source, BoundaryPoint::Source::kObstacle);
  // The normal separates the corner from that point: it points ahead and to the left.
  EXPECT_GT(rect.left.alpha, 0.1);
  EXPECT_GT(rect.left.beta, 0.1);
  EXPECT_NEAR(std::hypot(rect.left.alpha, rect.left.beta), 1.0, 1e-12);
  EXPECT_FALSE(rect.left.fallback_normal);
  // The corner is inside the plane by the separation minus the inset.
  const Vec2 corner = centre.Transform(car.half_length_m, car.half_width_m);
  const double separation = (Point(rect.left).position - corner).norm();
  EXPECT_NEAR(FootprintExcess(rect.left, centre, car), kInset - separation, 1e-9);
}

TEST(FootprintExcessTest, IsTheRectanglesSupport) {
  // The line y <= 3 against a 4.3 m x 1.8 m car yawed 5 deg: the front-left corner reaches
  // 0.9 cos(5 deg) + 2.15 sin(5 deg) above the centre.
  HalfPlane line;
  line.active = true;
  line.alpha = 0.0;
  line.beta = 1.0;
  line.gamma = 3.0;
  const double yaw = 5.0 * M_PI / 180.0;
  const Pose2 centre{10.0, 1.75, yaw};
  const Footprint car{2.15, 0.9};
  EXPECT_NEAR(FootprintExcess(line, centre, car), 1.75 + 0.9 * std::cos(yaw) + 2.15 * std::sin(yaw) - 3.0, 1e-12);
  EXPECT_NEAR(FootprintExcess(line, centre, {}), line.Excess(centre.position()), 1e-12);
  EXPECT_EQ(FootprintExcess(HalfPlane{}, centre, car), -std::numeric_limits<double>::infinity());
}

// Parking into slot 3 of a lot on the right (slots 2.7 m wide from x = 60, y from 0 to -5.5; slot 3
// spans x in [68.1, 70.8]) from lane 1, the corridor measuring crossings with the Bolt's rectangle.
class ParkingCorridorTest : public ::testing::Test {
 protected:
  ParkingCorridorTest()
      : map_(ParkingRoad()),
        index_(map_),
        corridor_(map_, index_, CorridorConfig{},
                  CarShape{{0.5 * vehicle_.length_m, 0.5 * vehicle_.width_m}, vehicle_.rear_axle_to_centre_m()}),
        path_(ParkPath(map_, 3)) {}

  Pose2 Centre(const Pose2& rear_axle) const {
    return {rear_axle.x_m + vehicle_.rear_axle_to_centre_m() * std::cos(rear_axle.yaw_rad),
            rear_axle.y_m + vehicle_.rear_axle_to_centre_m() * std::sin(rear_axle.yaw_rad), rear_axle.yaw_rad};
  }
  Footprint Car() const { return {0.5 * vehicle_.length_m, 0.5 * vehicle_.width_m}; }

  VehicleParams vehicle_;
  map::RoadMap map_;
  map::MapIndex index_;
  Corridor corridor_;
  std::vector<planning::PathPoint> path_;
};

TEST_F(ParkingCorridorTest, ParkManoeuvrePointsAreMarkedAndTracked) {
  ASSERT_FALSE(path_.empty());
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(path_, {}, &message)) << message;
  int park_points = 0, in_slot = 0;
  for (int i = 0; i < static_cast<int>(path_.size()); ++i) {
    const planning::PathPoint& p = path_[i];
    if (p.parking_slot < 0) {
      EXPECT_LT(p.pose.x_m, 70.0);   // the lane-1 approach, on its centreline
      EXPECT_TRUE(corridor_.Tracked(i)) << i;
      continue;
    }
    ++park_points;
    EXPECT_EQ(p.parking_lot, 0);
    EXPECT_EQ(p.parking_slot, 3);
    in_slot += p.lane < 0;
    // On the turn and in the slot the point is off every centreline, and still tracked.
    EXPECT_TRUE(corridor_.Tracked(i)) << i;
  }
  EXPECT_GE(park_points, 8);
  EXPECT_GE(in_slot, 1);   // the last straight, inside the slot: lane -1
  EXPECT_NEAR(path_.back().pose.y_m, -2.75 + vehicle_.rear_axle_to_centre_m(), 1e-9);
}

TEST_F(ParkingCorridorTest, SlotLinesBoundTheParkedCar) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(path_, {}, &message)) << message;
  // Slot lines: the target's and its neighbours' (slots 2 to 4), each line once: x = 65.4, 68.1,
  // 70.8 and 73.5; and the park band, 0.2 m beside the parked footprint (0.15 m towards slot 2 from
  // the slot's centre line x = 69.45): x = 68.215 and 70.385.
  std::set<long> line_x;
  int slot_points = 0;
  for (const BoundaryPoint& p : corridor_.points()) {
    if (p.source != BoundaryPoint::Source::kSlotLine) continue;
    ++slot_points;
    EXPECT_EQ(p.parking_lot, 0);
    EXPECT_GE(p.parking_slot, 2);
    EXPECT_LE(p.parking_slot, 4);
    EXPECT_LE(p.position.y(), 1e-9);
    EXPECT_GE(p.position.y(), -5.5 - 1e-9);
    line_x.insert(std::lround(p.position.x() * 10.0));
    EXPECT_EQ(p.side, p.position.x() > 69.45 ? Side::kLeft : Side::kRight);   // heading -y: +x is left
  }
  EXPECT_EQ(line_x, (std::set<long>{654, 681, 682, 704, 708, 735}));
  EXPECT_LE(slot_points, 6 * 12);
  // Parked: the half-planes pass through the band's lines on both sides, park_band_m from the car.
  const Pose2 parked = Centre(path_.back().pose);
  const CorridorStep step = corridor_.Linearize({parked}, Car(), 0.35).front();
  ASSERT_TRUE(step.left.active && step.right.active);
  const BoundaryPoint& left = corridor_.points()[step.left.point];
  const BoundaryPoint& right = corridor_.points()[step.right.point];
  EXPECT_EQ(left.source, BoundaryPoint::Source::kSlotLine);
  EXPECT_EQ(right.source, BoundaryPoint::Source::kSlotLine);
  const double band = CorridorConfig{}.park_band_m;
  EXPECT_NEAR(left.position.x(), parked.x_m + 0.5 * vehicle_.width_m + band, 1e-9);
  EXPECT_NEAR(right.position.x(), parked.x_m - 0.5 * vehicle_.width_m - band, 1e-9);
  EXPECT_NEAR(step.left.alpha, 1.0, 1e-9);
  EXPECT_NEAR(FootprintExcess(step.left, parked, Car()), 0.35 - band, 1e-9);
  EXPECT_NEAR(FootprintExcess(step.right, parked, Car()), 0.35 - band, 1e-9);
  // Without the band, slot 3's own lines bound it: 0.465 m less and more the 0.15 m offset.
  CorridorConfig no_band;
  no_band.park_band_m = 0.0;
  Corridor lines_only(map_, index_, no_band, CarShape{Car(), vehicle_.rear_axle_to_centre_m()});
  ASSERT_TRUE(lines_only.SetPath(path_, {}, &message)) << message;
  const CorridorStep by_lines = lines_only.Linearize({parked}, Car(), 0.35).front();
  EXPECT_NEAR(lines_only.points()[by_lines.left.point].position.x(), 70.8, 1e-9);
  EXPECT_NEAR(lines_only.points()[by_lines.right.point].position.x(), 68.1, 1e-9);
  EXPECT_NEAR(FootprintExcess(by_lines.right, parked, Car()), 0.35 - (1.35 - 0.5 * vehicle_.width_m - 0.15), 1e-9);
  // A car 0.5 m to the left in the slot is outside the left line's half-plane.
  const Pose2 shifted{parked.x_m + 0.5, parked.y_m, parked.yaw_rad};
  EXPECT_GT(FootprintExcess(corridor_.Linearize({shifted}, Car(), 0.35).front().left, shifted, Car()), 0.0);
}

TEST_F(ParkingCorridorTest, TheManoeuvreCrossesTheLotSideRoadEdgeAndItsSlotsEntrance) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(path_, {}, &message)) << message;
  bool far_edge_before_lot = false, edge_at_slot3 = false, deep_left_line = false, left_line_entrance = false;
  for (const BoundaryPoint& p : corridor_.points()) {
    const Vec2& q = p.position;
    if (p.source == BoundaryPoint::Source::kLaneBoundary && std::abs(q.y()) < 1e-9) {
      far_edge_before_lot |= q.x() < 58.0;
      edge_at_slot3 |= q.x() > 68.1 && q.x() < 70.8;
    }
    if (p.source == BoundaryPoint::Source::kSlotLine && std::abs(q.x() - 70.8) < 1e-9) {
      deep_left_line |= q.y() < -4.0;
      left_line_entrance |= q.y() > -0.25;
    }
  }
  EXPECT_TRUE(far_edge_before_lot);   // the road edge is still a limit before the lot
  EXPECT_FALSE(edge_at_slot3);        // ... but not across the slot's entrance
  EXPECT_TRUE(deep_left_line);        // the slot's line holds deep in the slot
  EXPECT_FALSE(left_line_entrance);   // ... but the outer front corner sweeps over its entrance end
  // The plan itself satisfies every half-plane at the MPC's hard margin (mpc.margin_m, 0.05 m): the
  // corridor does not shut the manoeuvre it was built about. (Its soft buffer, 0.3 m more, it enters
  // on purpose: the swing takes the body to 0.27 m from the far road edge, and the park band is 0.2 m.)
  std::vector<Pose2> centres;
  for (const planning::PathPoint& p : path_) centres.push_back(Centre(p.pose));
  const std::vector<CorridorStep> steps = corridor_.Linearize(centres, Car(), 0.05);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    EXPECT_LE(FootprintExcess(steps[k].left, centres[k], Car()), 0.0) << k;
    EXPECT_LE(FootprintExcess(steps[k].right, centres[k], Car()), 0.0) << k;
  }
}

TEST_F(ParkingCorridorTest, APointCarCrossesOnlyWhereItsPathDoes) {
  // Without the car's shape the lines are crossed at the rear axle only: the slot line's entrance
  // end stays.
  Corridor point_car(map_, index_, CorridorConfig{});
  std::string message;
  ASSERT_TRUE(point_car.SetPath(path_, {}, &message)) << message;
  EXPECT_TRUE(std::any_of(point_car.points().begin(), point_car.points().end(), [](const BoundaryPoint& p) {
    return p.source == BoundaryPoint::Source::kSlotLine && std::abs(p.position.x() - 70.8) < 1e-9 &&
           p.position.y() > -0.25;
  }));
  std::vector<planning::PathPoint> bad = path_;
  bad.back().parking_slot = 6;
  EXPECT_FALSE(point_car.SetPath(bad, {}, &message));
  EXPECT_EQ(message, "a path point names a parking slot the map does not have");
}

TEST_F(CorridorTest, RejectsShortPathsAndBadConfig) {
  std::string message;
  EXPECT_FALSE(corridor_.SetPath({}, {}, &message));
  EXPECT_EQ(message, "the path has fewer than two points");
  EXPECT_TRUE(corridor_.Linearize({Pose2{}}, {}, 1.0).empty());
  CorridorConfig bad;
  bad.circle_points = 2;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. CorridorConfig::circle_points = 2. Violated constraint: in [3, 256]");
  EXPECT_THROW(Corridor(map_, index_, bad), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::corridor
