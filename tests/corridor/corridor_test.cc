#include "corridor/corridor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "tests/corridor/test_road.h"

namespace autopath::corridor {
namespace {

using testing_road::CentrelinePath;
using testing_road::DetourPath;
using testing_road::LaneChangePath;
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
    EXPECT_TRUE(corridor_.OnCentreline(static_cast<int>(x)));
  }
}

TEST_F(CorridorTest, LaneChangeOpensTheAdjacentLane) {
  std::string message;
  ASSERT_TRUE(corridor_.SetPath(LaneChangePath(0, 80), {}, &message)) << message;
  // Mid-change: the dashed line between the lanes is no limit; the outer road edges are.
  const CorridorStep mid = At(30.0, 3.5);
  EXPECT_NEAR(Point(mid.left).position.y(), 7.0, 1e-9);
  EXPECT_NEAR(Point(mid.right).position.y(), 0.0, 1e-9);
  EXPECT_FALSE(corridor_.OnCentreline(30));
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
  EXPECT_FALSE(corridor_.OnCentreline(30));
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

TEST_F(CorridorTest, RejectsShortPathsAndBadConfig) {
  std::string message;
  EXPECT_FALSE(corridor_.SetPath({}, {}, &message));
  EXPECT_EQ(message, "the path has fewer than two points");
  EXPECT_TRUE(corridor_.Linearize({Pose2{}}, {}, 1.0).empty());
  CorridorConfig bad;
  bad.circle_points = 2;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "Invalid configuration. CorridorConfig::circle_points = 2. Violated constraint: >= 3");
  EXPECT_THROW(Corridor(map_, index_, bad), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::corridor
