// Polygon items in the collision model (issue 13, item 4): a box written as a polygon reads exactly as
// the box; a non-convex wall's distance, apart, is the exact distance to its outline (an independent
// reference: every edge against the footprint); overlapping, it is negative; the blocker named is the
// polygon item's index, not a piece's.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>

#include "../support/obstacles.h"
#include "bolt_checker.h"
#include "collision/planar_shapes.h"
#include "common/polygon.h"

namespace autopath::collision {
namespace {

using testing::Checker;
using testing::MakeBarrel;
using testing::MakeBox;

std::array<Vec2, 4> Corners(const Rectangle& r) {
  const Vec2 u = r.half_length_m * r.axis, v = r.half_width_m * Vec2(-r.axis.y(), r.axis.x());
  return {r.centre + u + v, r.centre - u + v, r.centre - u - v, r.centre + u - v};
}

// Reference distance of a point to a rectangle (0 inside).
double PointToRectangle(const Rectangle& r, const Vec2& p) {
  const Vec2 d = p - r.centre;
  const double qx = std::max(0.0, std::abs(d.dot(r.axis)) - r.half_length_m);
  const double qy = std::max(0.0, std::abs(d.dot(Vec2(-r.axis.y(), r.axis.x()))) - r.half_width_m);
  return std::hypot(qx, qy);
}

// Reference distance of the segment a-b to a rectangle: 0 when they meet, else the nearest of the
// segment's ends to the rectangle and the rectangle's corners to the segment.
double SegmentToRectangle(const Rectangle& r, const Vec2& a, const Vec2& b) {
  const std::array<Vec2, 4> c = Corners(r);
  if (PointToRectangle(r, a) == 0.0 || PointToRectangle(r, b) == 0.0) return 0.0;
  for (int k = 0; k < 4; ++k) {
    if (SegmentsMeet(a, b, c[k], c[(k + 1) % 4])) return 0.0;
  }
  double d = std::min(PointToRectangle(r, a), PointToRectangle(r, b));
  for (const Vec2& p : c) d = std::min(d, SegmentDistance(p, a, b));
  return d;
}

Rectangle FootprintAt(const Pose2& rear_axle) {
  const VehicleParams v;
  const Vec2 c = rear_axle.Transform(v.rear_axle_to_centre_m(), 0.0);
  return Rectangle::At({c.x(), c.y(), rear_axle.yaw_rad}, v.length_m, v.width_m);
}

TEST(PolygonCollision, ABoxWrittenAsAPolygonReadsAsTheBox) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 5000; ++k) {
    const Pose2 box{3.0 * u(rng), 3.0 * u(rng), M_PI * u(rng)};
    const double l = 2.0 + u(rng), w = 1.0 + 0.5 * u(rng);
    const Rectangle r = Rectangle::At(box, l, w);
    const std::array<Vec2, 4> c = Corners(r);
    const ConvexPolygon poly{{c[0], c[1], c[2], c[3]}};
    const Rectangle car = Rectangle::At({2.0 * u(rng), 2.0 * u(rng), M_PI * u(rng)}, 4.3, 1.77);
    EXPECT_NEAR(SignedDistance(car, poly), SignedDistance(car, r), 1e-9);
    EXPECT_NEAR(Separation(car, poly), Separation(car, r), 1e-9);
  }
}

TEST(PolygonCollision, AnLShapedWallIsItsOutlineAwayAndNegativeInside) {
  const Obstacle wall = MakePolygonObstacle("wall", {{10, -3}, {50, -3}, {50, -4}, {20, -4}, {20, -8}, {10, -8}}, 1.0);
  const CollisionChecker checker = Checker({MakeBarrel(-50.0, 0.0), wall}, 0.0);
  const std::vector<Vec2> ring = ToWorld(wall, wall.outline);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> ux(0.0, 60.0), uy(-12.0, 2.0), uyaw(-M_PI, M_PI);
  int apart = 0, overlapping = 0;
  for (int k = 0; k < 20000; ++k) {
    const Pose2 pose{ux(rng), uy(rng), uyaw(rng)};
    const Rectangle car = FootprintAt(pose);
    double reference = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < ring.size(); ++i) reference = std::min(reference, SegmentToRectangle(car, ring[i], ring[(i + 1) % ring.size()]));
    const bool inside = InPolygon(ring, car.centre);
    const ObstacleDistance d = checker.Distance(pose);
    if (reference > 1e-9 && !inside) {
      ++apart;
      ASSERT_NEAR(d.distance_m, reference, 1e-9) << pose.x_m << " " << pose.y_m << " " << pose.yaw_rad;
      EXPECT_EQ(d.obstacle, 1);
      EXPECT_EQ(checker.PoseBlocker(pose), -1);
    } else {
      ++overlapping;
      ASSERT_LE(d.distance_m, 1e-12) << pose.x_m << " " << pose.y_m << " " << pose.yaw_rad;
      EXPECT_EQ(checker.PoseBlocker(pose), 1);   // the wall's index, whichever piece it met
    }
  }
  EXPECT_GT(apart, 1000);
  EXPECT_GT(overlapping, 1000);
}

TEST(PolygonCollision, TheFootprintInTheNotchIsClear) {
  // Rear axle at (24, -6), heading +x: the footprint spans x 23.2-27.5, y -6.9 to -5.1, inside the notch
  // (x > 20, y < -4) of the L, 1.1 m below its arm and 3.2 m right of its leg.
  const Obstacle wall = MakePolygonObstacle("wall", {{10, -3}, {50, -3}, {50, -4}, {20, -4}, {20, -8}, {10, -8}}, 1.0);
  const CollisionChecker checker = Checker({wall}, 0.1);
  EXPECT_TRUE(checker.IsPoseFree({24.0, -6.0, 0.0}));
  EXPECT_NEAR(checker.Distance({24.0, -6.0, 0.0}).distance_m, -4.0 - (-6.0 + 0.885), 1e-12);
  EXPECT_FALSE(checker.IsPoseFree({24.0, -4.95, 0.0}));   // 0.065 m from the arm, inside the 0.1 m margin
}

}  // namespace
}  // namespace autopath::collision
