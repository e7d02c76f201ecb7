#include "perception/perception.h"

#include <gtest/gtest.h>

#include "../support/obstacles.h"
#include "common/polygon.h"

namespace autopath::perception {
namespace {

Obstacle Barrel(const std::string& id, double x, double y) { return testing::MakeBarrel(x, y, 0.3, id); }

Obstacle Box(const std::string& id, double x, double y, double yaw, double length, double width) {
  return testing::MakeBox(x, y, yaw, length, width, ObstacleKind::kParkedCar, id);
}

std::vector<std::string> Ids(const std::vector<Obstacle>& v) {
  std::vector<std::string> out;
  for (const Obstacle& o : v) out.push_back(o.id);
  return out;
}

const scenario::SensorCone kCone{40.0, M_PI / 2};  // 90 degrees full opening

TEST(Perceive, RangeAndFieldOfView) {
  const std::vector<Obstacle> world = {Barrel("ahead", 20, 0), Barrel("far", 45, 0), Barrel("behind", -10, 0),
                                       Barrel("edge_in", 10, 9.5), Barrel("edge_out", 10, 11.0)};
  // 45 degrees half-angle: at x = 10 the cone's edge is y = 10; a barrel whose near tangent point is
  // inside counts.
  EXPECT_EQ(Ids(Perceive({0, 0, 0}, kCone, world)), (std::vector<std::string>{"ahead", "edge_in"}));
}

TEST(Perceive, PartlyInRangeCounts) {
  // Centre at 40.2 m, near surface at 39.9 m.
  EXPECT_EQ(Perceive({0, 0, 0}, kCone, {Barrel("b", 40.2, 0)}).size(), 1u);
  EXPECT_EQ(Perceive({0, 0, 0}, kCone, {Barrel("b", 40.4, 0)}).size(), 0u);
}

TEST(Perceive, HiddenBehindAnotherObstacle) {
  const std::vector<Obstacle> world = {Box("wall", 10, 0, 0.0, 1.0, 6.0), Barrel("hidden", 20, 0),
                                       Barrel("beside", 20, 8)};
  EXPECT_EQ(Ids(Perceive({0, 0, 0}, kCone, world)), (std::vector<std::string>{"wall", "beside"}));
}

TEST(Perceive, PartlyHiddenIsSeen) {
  // The wall covers y in [-1, 1] at x = 10; the barrel at y = 2.2 at x = 20 shows its near tangent edge.
  const std::vector<Obstacle> world = {Box("wall", 10, 0, 0.0, 0.5, 2.0), Barrel("peeking", 20, 2.2)};
  EXPECT_EQ(Perceive({0, 0, 0}, kCone, world).size(), 2u);
}

TEST(Perceive, FollowsTheSensorHeading) {
  const std::vector<Obstacle> world = {Barrel("north", 0, 20)};
  EXPECT_TRUE(Perceive({0, 0, 0}, kCone, world).empty());
  EXPECT_EQ(Perceive({0, 0, M_PI / 2}, kCone, world).size(), 1u);
}

TEST(SegmentHits, RotatedBox) {
  const Obstacle box = Box("b", 0, 0, M_PI / 4, 2.0, 0.2);
  EXPECT_TRUE(SegmentHits(box, {-1, 1}, {1, -1}));   // across the thin box
  EXPECT_FALSE(SegmentHits(box, {1, -0.2}, {2, -2}));  // beside it
}

TEST(SensorPose, IsAheadOfTheRearAxle) {
  const Pose2 s = SensorPose({1, 1, M_PI / 2}, SensorMount{2.0});
  EXPECT_NEAR(s.x_m, 1.0, 1e-12);
  EXPECT_NEAR(s.y_m, 3.0, 1e-12);
}


// Polygon items (issue 13, item 4): an L-shaped wall hides what lies behind its arm but not what its
// notch leaves open, and a wall far longer than the cone is seen by the points along its edges.
TEST(Perceive, PolygonWallsHideAndAreSeenAlongTheirEdges) {
  // The L: an arm from x 10 to 12 across y -10..10, and a foot along y -10..-8 out to x 30.
  const Obstacle wall = MakePolygonObstacle("L", {{10, -10}, {30, -10}, {30, -8}, {12, -8}, {12, 10}, {10, 10}}, 1.0);
  const std::vector<Obstacle> world = {wall, Barrel("behind_arm", 20, 0), Barrel("beyond", 45, 30)};
  EXPECT_EQ(Ids(Perceive({0, 0, 0}, kCone, world)), (std::vector<std::string>{"L"}));
  EXPECT_FALSE(LineOfSight({0, 0}, {20, 0}, world, 1));
  EXPECT_TRUE(SegmentHits(wall, {0, 0}, {20, 0}));
  EXPECT_FALSE(SegmentHits(wall, {0, 12}, {20, 12}));   // above the arm
  EXPECT_FALSE(SegmentHits(wall, {20, -7}, {25, -7}));  // in the notch, above the foot
  EXPECT_TRUE(SegmentHits(wall, {11, -20}, {11, 20}));  // through the arm lengthwise
  // A wall 400 m long beside the road: its corners lie far outside the 40 m cone, its side does not.
  const Obstacle side = MakePolygonObstacle("side", {{-200, 5}, {200, 5}, {200, 6}, {-200, 6}}, 1.0);
  EXPECT_EQ(Ids(Perceive({0, 0, 0}, kCone, {side})), (std::vector<std::string>{"side"}));
  // The outline points lie just inside the item, at reflex and at acute corners too.
  const Obstacle spike = MakePolygonObstacle("spike", {{0, 0}, {10, 0.5}, {0, 1}}, 1.0);
  for (const Obstacle& o : {wall, side, spike}) {
    const std::vector<Vec2> ring = ToWorld(o, o.outline);
    for (const Vec2& p : OutlinePoints(o, {0, 0})) {
      EXPECT_TRUE(InPolygon(ring, p)) << o.id << " " << p.transpose();
      EXPECT_GT(OutlineDistance(ring, p), 0.0) << o.id;
    }
  }
}

}  // namespace
}  // namespace autopath::perception
