#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "map/map_index.h"
#include "map/procedural_map.h"

namespace autopath::map {
namespace {

RoadMap CurvedRoad() {
  scenario::RoadSpec spec;
  spec.num_lanes = 3;
  spec.lines = {LineType::kRoadEdge, LineType::kDashed, LineType::kDashed, LineType::kRoadEdge};
  spec.lane_reversed = {false, false, true};
  spec.segments = {{scenario::RoadSegment::Kind::kStraight, 40.0, 0.0},
                   {scenario::RoadSegment::Kind::kArc, 60.0, 40.0},
                   {scenario::RoadSegment::Kind::kArc, 50.0, -30.0}};
  return BuildProceduralMap(spec);
}

TEST(MapIndex, NearestPointOnAStraight) {
  const RoadMap map = CurvedRoad();
  const MapIndex index(map);
  const std::vector<int> hit = index.Nearest(Vec2(10.2, 1.9), 1);
  ASSERT_EQ(hit.size(), 1u);
  EXPECT_EQ(map.points[hit[0]].lane, 0);
  EXPECT_EQ(map.points[hit[0]].index_in_lane, 10);
}

TEST(MapIndex, AgreesWithBruteForce) {
  const RoadMap map = CurvedRoad();
  const MapIndex index(map);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> ux(-10.0, 90.0), uy(-10.0, 90.0);
  for (int q = 0; q < 200; ++q) {
    const Vec2 p(ux(rng), uy(rng));
    std::vector<std::pair<double, int>> all;
    for (int i = 0; i < static_cast<int>(map.points.size()); ++i) {
      all.emplace_back((map.points[i].pose.position() - p).norm(), i);
    }
    std::sort(all.begin(), all.end());
    const std::vector<int> near = index.Nearest(p, 5);
    ASSERT_EQ(near.size(), 5u);
    for (int k = 0; k < 5; ++k) EXPECT_NEAR((map.points[near[k]].pose.position() - p).norm(), all[k].first, 1e-12);
    const double r = 4.0;
    const std::vector<int> in = index.InRadius(p, r);
    const auto expected = std::count_if(all.begin(), all.end(), [&](const auto& e) { return e.first <= r; });
    EXPECT_EQ(static_cast<long>(in.size()), static_cast<long>(expected));
    for (std::size_t k = 1; k < in.size(); ++k) {
      EXPECT_LE((map.points[in[k - 1]].pose.position() - p).norm(), (map.points[in[k]].pose.position() - p).norm());
    }
  }
}

}  // namespace
}  // namespace autopath::map
