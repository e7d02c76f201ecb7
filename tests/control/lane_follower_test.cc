#include "control/lane_follower.h"

#include <gtest/gtest.h>

#include "map/procedural_map.h"

namespace autopath::control {
namespace {

scenario::RoadSpec TwoLaneRoad() {
  scenario::RoadSpec r;
  r.num_lanes = 2;
  r.lane_width_m = 3.5;
  r.lines = {scenario::LineType::kRoadEdge, scenario::LineType::kDashed, scenario::LineType::kRoadEdge};
  r.lane_reversed = {false, true};
  r.speed_limit_mps = 10.0;
  r.segments = {{scenario::RoadSegment::Kind::kStraight, 50.0, 0.0}, {scenario::RoadSegment::Kind::kArc, 30.0, 40.0}};
  return r;
}

TEST(LaneRoute, FollowsTheStartLaneToThePointNearestTheGoal) {
  const map::RoadMap map = map::BuildProceduralMap(TwoLaneRoad());
  const std::vector<int> route = LaneRoute(map, {5.0, 1.75, 0.0}, {45.0, 1.75}, 3.0);
  ASSERT_GE(route.size(), 30u);
  EXPECT_NEAR(map.points[route.front()].pose.x_m, 5.0, 1.0);
  EXPECT_NEAR(map.points[route.back()].pose.x_m, 45.0, 1.0);
  for (std::size_t i = 1; i < route.size(); ++i) {
    EXPECT_GT(map.points[route[i]].pose.x_m, map.points[route[i - 1]].pose.x_m);  // forwards only
  }
}

TEST(LaneRoute, NeedsALaneRunningTheCarsWay) {
  const map::RoadMap map = map::BuildProceduralMap(TwoLaneRoad());
  // In the left lane, heading with the reference line: that lane runs the other way.
  EXPECT_TRUE(LaneRoute(map, {5.0, 5.25, 0.0}, {45.0, 5.25}, 1.0).empty());
  // Far off the road.
  EXPECT_TRUE(LaneRoute(map, {5.0, 30.0, 0.0}, {45.0, 1.75}, 3.0).empty());
  // Heading the left lane's way, it is found.
  EXPECT_FALSE(LaneRoute(map, {45.0, 5.25, M_PI}, {5.0, 5.25}, 1.0).empty());
}

TEST(LaneFollower, FailsWithAReasonWhenThereIsNoRoute) {
  const map::RoadMap map = map::BuildProceduralMap(TwoLaneRoad());
  scenario::Scenario sc;
  sc.start = {5.0, 30.0, 0.0};
  sc.goal.pose = {45.0, 1.75, 0.0};
  LaneFollower follower(LaneFollowerConfig{}, 0.05);
  follower.Reset({&sc, &map, VehicleParams{}, {}, false});
  const TickOutput out = follower.Tick({});
  EXPECT_FALSE(out.status.ok());
  EXPECT_EQ(out.status.message, "no lane route from the start to the goal");
}

}  // namespace
}  // namespace autopath::control
