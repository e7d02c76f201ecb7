#include "map/centreline_smoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "map/drivable_area.h"

namespace autopath::map {
namespace {

// `points` offset by `d` to the left, mitred at the vertices.
std::vector<Vec2> Offset(const std::vector<Vec2>& points, double d) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2 in = (points[i] - points[i == 0 ? 0 : i - 1]).normalized();
    const Vec2 on = (points[i + 1 == points.size() ? i : i + 1] - points[i]).normalized();
    const Vec2 t = (i == 0 ? on : i + 1 == points.size() ? in : (in + on).normalized());
    const Vec2 n(-t.y(), t.x());
    out.push_back(points[i] + d / n.dot(Vec2(-(i == 0 ? on : in).y(), (i == 0 ? on : in).x())) * n);
  }
  return out;
}

// A car lane along the polyline `centre`, `width_m` wide, sampled at 1 m.
int Lane(RoadMap& map, const std::vector<Vec2>& centre, double width_m = 3.5) {
  map::Lane lane;
  lane.source_id = "lane " + std::to_string(map.lanes.size());
  lane.left.points = Offset(centre, 0.5 * width_m);
  lane.right.points = Offset(centre, -0.5 * width_m);
  return AddLane(map, lane, centre, 1.0);
}

double MaxCurvature(const RoadMap& map, int lane) {
  double c = 0.0;
  for (int k = 0; k < map.lanes[lane].num_points; ++k) c = std::max(c, std::abs(map.point(lane, k).curvature_1pm));
  return c;
}

Vec2 At(const RoadMap& map, int lane, int k) { return map.point(lane, k).pose.position(); }

// A 20 m straight, a 30 degree kink, 20 m more.
std::vector<Vec2> Kinked(const Vec2& from = Vec2(0.0, 0.0)) {
  const double a = 30.0 * M_PI / 180.0;
  return {from, from + Vec2(20.0, 0.0), from + Vec2(20.0 + 20.0 * std::cos(a), 20.0 * std::sin(a))};
}

TEST(SmoothCentrelines, SpreadsAKinkAndKeepsTheEndsOfALaneThatLeadsNowhere) {
  RoadMap map;
  const int lane = Lane(map, Kinked());
  const double raw = MaxCurvature(map, lane);
  const Vec2 first = At(map, lane, 0), last = At(map, lane, map.lanes[lane].num_points - 1);
  const RoadMap before = map;
  SmoothCentrelines(map, 1.5);
  // The kink's 0.52 rad over the central difference's 2 m is 0.26 1/m; spread over the Gaussian it is
  // at most 0.52 / (sqrt(2 pi) 1.5) = 0.14 1/m.
  EXPECT_NEAR(raw, 0.26, 0.01);
  EXPECT_LT(MaxCurvature(map, lane), 0.15);
  EXPECT_EQ(At(map, lane, 0), first);
  EXPECT_EQ(At(map, lane, map.lanes[lane].num_points - 1), last);
  double shift = 0.0, total_turn = 0.0;
  for (int k = 0; k < map.lanes[lane].num_points; ++k) {
    shift = std::max(shift, (At(map, lane, k) - At(before, lane, k)).norm());
    if (k > 0) {
      EXPECT_NEAR(map.point(lane, k).s_m - map.point(lane, k - 1).s_m, (At(map, lane, k) - At(map, lane, k - 1)).norm(), 1e-12);
    }
  }
  for (int k = 1; k < map.lanes[lane].num_points; ++k) total_turn += WrapAngle(map.point(lane, k).pose.yaw_rad - map.point(lane, k - 1).pose.yaw_rad);
  EXPECT_GT(shift, 0.05);   // it did move the corner
  EXPECT_LT(shift, 0.3);
  EXPECT_NEAR(total_turn, M_PI / 6.0, 0.02);   // still turns the road's 30 degrees
  EXPECT_NEAR(map.lanes[lane].length_m, map.point(lane, map.lanes[lane].num_points - 1).s_m, 1e-12);
}

TEST(SmoothCentrelines, AChainOfLanesMovesAlikeOnBothSidesOfTheJoint) {
  RoadMap map;
  const std::vector<Vec2> k = Kinked();
  const int a = Lane(map, {k[0], k[1]}), b = Lane(map, {k[1], k[2]});
  map.lanes[a].successors = {b};
  LinkPredecessors(map);
  const double yaw_jump = std::abs(WrapAngle(map.point(b, 0).pose.yaw_rad - map.point(a, map.lanes[a].num_points - 1).pose.yaw_rad));
  SmoothCentrelines(map, 1.5);
  const Vec2 joint_a = At(map, a, map.lanes[a].num_points - 1), joint_b = At(map, b, 0);
  EXPECT_EQ(joint_a, joint_b);
  EXPECT_GT((joint_a - k[1]).norm(), 0.05);   // the joint itself moved off the corner
  const double smoothed_jump = std::abs(WrapAngle(map.point(b, 0).pose.yaw_rad - map.point(a, map.lanes[a].num_points - 1).pose.yaw_rad));
  EXPECT_NEAR(yaw_jump, M_PI / 6.0, 1e-9);
  EXPECT_LT(smoothed_jump, 0.35 * yaw_jump);
}

TEST(SmoothCentrelines, ABranchStartsWhereItsSiblingDoes) {
  RoadMap map;
  const std::vector<Vec2> k = Kinked();
  const int a = Lane(map, {k[0], k[1]}), b = Lane(map, {k[1], k[2]}), c = Lane(map, {k[1], k[1] + Vec2(20.0, -8.0)});
  map.lanes[a].successors = {b, c};
  LinkPredecessors(map);
  SmoothCentrelines(map, 1.5);
  EXPECT_EQ(At(map, a, map.lanes[a].num_points - 1), k[1]);
  EXPECT_EQ(At(map, b, 0), k[1]);
  EXPECT_EQ(At(map, c, 0), k[1]);
}

TEST(SmoothCentrelines, NoPointLeavesTheRoad) {
  // A lane 0.3 m wide with a 60 degree kink: the Gaussian mean cuts the corner by more than that.
  RoadMap map;
  const double a = 60.0 * M_PI / 180.0;
  const int lane = Lane(map, {Vec2(0.0, 0.0), Vec2(15.0, 0.0), Vec2(15.0 + 15.0 * std::cos(a), 15.0 * std::sin(a))}, 0.3);
  const DrivableArea area(map);
  // The premise: the corner point's Gaussian mean (sigma 1.5 m, +-4.5 m) lies off this lane.
  const int corner = 15;
  ASSERT_LT((At(map, lane, corner) - Vec2(15.0, 0.0)).norm(), 1e-9);
  Vec2 sum = Vec2::Zero();
  double weight = 0.0;
  for (int k = corner - 4; k <= corner + 4; ++k) {
    const double d = map.point(lane, k).s_m - map.point(lane, corner).s_m, w = std::exp(-0.5 * d * d / 2.25);
    sum += w * At(map, lane, k);
    weight += w;
  }
  EXPECT_GT(area.DistanceOutside(sum / weight), 0.1);
  SmoothCentrelines(map, 1.5);
  for (int k = 0; k < map.lanes[lane].num_points; ++k) EXPECT_EQ(area.DistanceOutside(At(map, lane, k)), 0.0) << "point " << k;
  EXPECT_GT((At(map, lane, corner) - Vec2(15.0, 0.0)).norm(), 0.05);   // moved, as far as the lane allows
  EXPECT_THROW(SmoothCentrelines(map, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace autopath::map
