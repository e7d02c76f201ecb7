#include "map/drivable_area.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "map/lanelet2_loader.h"
#include "map/procedural_map.h"

namespace autopath::map {
namespace {

// Two 3.5 m lanes along +x from the origin (the right road edge on y = 0, the left on y = 7), 50 m
// straight, then a 30 m arc of radius 20 m to the left.
RoadMap TwoLaneRoad() {
  scenario::RoadSpec spec;
  spec.num_lanes = 2;
  spec.lines = {LineType::kRoadEdge, LineType::kDashed, LineType::kCurb};
  spec.lane_reversed = {false, true};
  spec.segments = {{scenario::RoadSegment::Kind::kStraight, 50.0, 0.0},
                   {scenario::RoadSegment::Kind::kArc, 30.0, 20.0}};
  return BuildProceduralMap(spec);
}

TEST(DrivableArea, ZeroOnTheRoadAndTheDistancePastAnEdgeOrCurb) {
  const RoadMap map = TwoLaneRoad();
  const DrivableArea area(map);
  EXPECT_EQ(area.num_polygons(), 2);
  EXPECT_EQ(area.DistanceOutside(Vec2(10.0, 1.0)), 0.0);
  EXPECT_EQ(area.DistanceOutside(Vec2(10.0, 3.5)), 0.0);   // on the line between the lanes
  EXPECT_EQ(area.DistanceOutside(Vec2(10.0, 6.9)), 0.0);
  EXPECT_NEAR(area.DistanceOutside(Vec2(10.0, -0.3)), 0.3, 1e-9);   // past the right road edge
  EXPECT_NEAR(area.DistanceOutside(Vec2(20.0, 7.45)), 0.45, 1e-9);  // past the left curb
  EXPECT_NEAR(area.DistanceOutside(Vec2(-2.0, 1.0)), 2.0, 1e-9);    // before the road's start
  EXPECT_NEAR(area.DistanceOutside(Vec2(30.0, -40.0)), 40.0, 1e-9); // far off: the nearest polygon
}

TEST(DrivableArea, OutsideTheArcIsTheRadialDistance) {
  const RoadMap map = TwoLaneRoad();
  const DrivableArea area(map);
  // The arc turns left about (50, 20): the right edge has radius 20, the left curb radius 13.
  const Vec2 centre(50.0, 20.0);
  for (double a : {-1.2, -0.9, -0.6}) {
    const Vec2 dir(std::cos(a), std::sin(a));
    // The lines are polylines through the map's samples (about 1 m apart): chords, within 0.02 m of the arc.
    EXPECT_NEAR(area.DistanceOutside(centre + 20.5 * dir), 0.5, 0.02) << a;
    EXPECT_NEAR(area.DistanceOutside(centre + 12.2 * dir), 0.8, 0.02) << a;   // inside the curve, past the curb
    EXPECT_EQ(area.DistanceOutside(centre + 16.0 * dir), 0.0) << a;
  }
}

TEST(DrivableArea, AgreesWithBruteForceOnTheKarlsruheMap) {
  const std::string path = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path;
  std::stringstream text;
  text << in.rdbuf();
  Lanelet2Options options;
  options.origin_lat_deg = 49.0;
  options.origin_lon_deg = 8.4;
  const RoadMap map = LoadLanelet2Map(text.str(), path, options);
  const DrivableArea area(map);
  // Every car lane's centreline points are on the road.
  for (const MapPoint& p : map.points) {
    if (!map.lanes[p.lane].car_allowed) continue;
    EXPECT_EQ(area.DistanceOutside(p.pose.position()), 0.0) << map.lanes[p.lane].source_id;
  }
  // Points near the map: off the road, the distance to the nearest outline of a car lane or parking lot.
  std::mt19937 rng(3);
  const MapPoint& anchor = map.points[map.points.size() / 2];
  std::uniform_real_distribution<double> off(-60.0, 60.0);
  int outside = 0;
  for (int q = 0; q < 300; ++q) {
    const Vec2 p = anchor.pose.position() + Vec2(off(rng), off(rng));
    double brute = std::numeric_limits<double>::infinity();
    std::vector<std::vector<Vec2>> polygons;
    for (const Lane& lane : map.lanes) {
      if (!lane.car_allowed) continue;
      polygons.push_back(lane.left.points);
      polygons.back().insert(polygons.back().end(), lane.right.points.rbegin(), lane.right.points.rend());
    }
    for (const ParkingLot& lot : map.parking_lots) polygons.push_back(lot.outline);
    for (const std::vector<Vec2>& poly : polygons) {
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double t = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
        brute = std::min(brute, (a + t * (b - a) - p).norm());
      }
    }
    const double d = area.DistanceOutside(p);
    if (d > 0.0) {
      ++outside;
      EXPECT_NEAR(d, brute, 1e-9) << p.transpose();
    }
  }
  EXPECT_GT(outside, 50);
}

}  // namespace
}  // namespace autopath::map
