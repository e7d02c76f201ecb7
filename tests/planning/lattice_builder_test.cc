#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "map/lanelet2_loader.h"
#include "planning/lattice_builder.h"
#include "test_maps.h"

namespace autopath::planning {
namespace {

using map::LineType;
using testing::Road;
using testing::TwoLanes;

int Count(const LatticeGraph& g, EdgeKind kind) {
  int n = 0;
  for (int e = 0; e < g.num_edges(); ++e) n += g.edge(e).kind == kind;
  return n;
}

TEST(LatticeBuilder, TwoLaneRoadEdgesCountsAndCurvature) {
  const map::RoadMap map = map::BuildProceduralMap(TwoLanes(100.0));
  const VehicleParams vehicle;
  const LatticeConfig config;
  const LatticeGraph g = BuildLattice(map, vehicle, config);
  EXPECT_EQ(g.num_nodes(), 202);
  EXPECT_EQ(Count(g, EdgeKind::kFollow), 200);
  // 12 m changes are too tight for the Bolt (6 * 3.5 / 12^2 = 0.146 1/m > 1 / 7.00 m); 20 m changes
  // leave points 0..80, 30 m changes points 0..70; both ways.
  EXPECT_EQ(Count(g, EdgeKind::kLaneChange), 2 * (81 + 71));
  const double limit = 1.0 / MinTurnRadius(vehicle, config);
  EXPECT_NEAR(MinTurnRadius(vehicle, config), 1.5 * 2.675 / std::tan(0.52), 1e-12);
  for (int e = 0; e < g.num_edges(); ++e) {
    const LatticeEdge& edge = g.edge(e);
    for (double k : edge.curvature_1pm) EXPECT_LE(std::abs(k), limit + 1e-12);
    EXPECT_EQ(edge.poses.size(), edge.lanes.size());
    EXPECT_EQ(edge.poses.size(), edge.curvature_1pm.size());
    if (edge.kind == EdgeKind::kLaneChange) {
      EXPECT_NE(g.node(edge.from).lane, g.node(edge.to).lane);
      EXPECT_NEAR(edge.cost, edge.length_m + config.lane_change_penalty_m, 1e-12);
      EXPECT_GT(g.node(edge.to).pose.x_m, g.node(edge.from).pose.x_m + 19.0);
    } else {
      EXPECT_EQ(g.node(edge.from).lane, g.node(edge.to).lane);
      EXPECT_NEAR(g.node(edge.to).pose.x_m - g.node(edge.from).pose.x_m, 1.0, 1e-9);
      EXPECT_DOUBLE_EQ(edge.cost, edge.length_m);
    }
  }
  LatticeConfig loose = config;
  loose.turn_radius_margin = 1.0;
  EXPECT_EQ(Count(BuildLattice(map, vehicle, loose), EdgeKind::kLaneChange), 2 * (89 + 81 + 71));
}

TEST(LatticeBuilder, NoLaneChangeAcrossASolidLineOrAgainstTheDirection) {
  const VehicleParams vehicle;
  const map::RoadMap solid = map::BuildProceduralMap(Road(2, 80.0, {LineType::kRoadEdge, LineType::kSolid, LineType::kRoadEdge}));
  EXPECT_EQ(Count(BuildLattice(solid, vehicle, {}), EdgeKind::kLaneChange), 0);

  const map::RoadMap two_way = map::BuildProceduralMap(
      Road(2, 80.0, {LineType::kRoadEdge, LineType::kDashed, LineType::kRoadEdge}, {false, true}));
  const LatticeGraph g = BuildLattice(two_way, vehicle, {});
  EXPECT_EQ(Count(g, EdgeKind::kLaneChange), 0);
  for (int e = 0; e < g.num_edges(); ++e) {
    const LatticeEdge& edge = g.edge(e);
    // Every edge runs along its lane's driving direction.
    const Vec2 d = g.node(edge.to).pose.position() - g.node(edge.from).pose.position();
    EXPECT_GT(d.dot(g.node(edge.from).pose.heading()), 0.0);
  }

  // Three lanes: dashed between 0 and 1, solid between 1 and 2.
  const map::RoadMap three = map::BuildProceduralMap(
      Road(3, 80.0, {LineType::kRoadEdge, LineType::kDashed, LineType::kSolid, LineType::kRoadEdge}));
  const LatticeGraph g3 = BuildLattice(three, vehicle, {});
  EXPECT_GT(Count(g3, EdgeKind::kLaneChange), 0);
  for (int e = 0; e < g3.num_edges(); ++e) {
    const LatticeEdge& edge = g3.edge(e);
    if (edge.kind != EdgeKind::kLaneChange) continue;
    const int a = g3.node(edge.from).lane, b = g3.node(edge.to).lane;
    EXPECT_TRUE((a == 0 && b == 1) || (a == 1 && b == 0)) << a << " -> " << b;
  }
}

TEST(LatticeBuilder, InvalidConfigIsRefused) {
  LatticeConfig config;
  config.lane_change_lengths_m = {20.0, -1.0};
  std::string error;
  EXPECT_FALSE(config.IsValid(&error));
  EXPECT_NE(error.find("lane_change_lengths_m"), std::string::npos);
  EXPECT_THROW(BuildLattice(map::BuildProceduralMap(TwoLanes(50.0)), VehicleParams{}, config), std::invalid_argument);
}

std::string ReadFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(LatticeBuilder, KarlsruheLatticeIsLegal) {
  const std::string path = std::string(AUTOPATH_SHARED_DIR) + "/maps/lanelet2_mapping_example.osm";
  const map::RoadMap map = map::LoadLanelet2Map(ReadFile(path), path, {49.0, 8.4, 1.0});
  const VehicleParams vehicle;
  const LatticeConfig config;
  const LatticeGraph g = BuildLattice(map, vehicle, config);
  EXPECT_EQ(g.num_nodes(), static_cast<int>(map.points.size()));
  EXPECT_GT(Count(g, EdgeKind::kJunction), 300);
  EXPECT_GT(Count(g, EdgeKind::kLaneChange), 100);
  const double limit = 1.0 / MinTurnRadius(vehicle, config);
  for (int e = 0; e < g.num_edges(); ++e) {
    const LatticeEdge& edge = g.edge(e);
    const int a = g.node(edge.from).lane, b = g.node(edge.to).lane;
    ASSERT_TRUE(map.lanes[a].car_allowed);
    ASSERT_TRUE(map.lanes[b].car_allowed);
    switch (edge.kind) {
      case EdgeKind::kFollow:
        EXPECT_EQ(a, b);
        EXPECT_EQ(g.node(edge.to).map_point, g.node(edge.from).map_point + 1);
        break;
      case EdgeKind::kJunction: {
        const auto& succ = map.lanes[a].successors;
        EXPECT_NE(std::find(succ.begin(), succ.end(), b), succ.end());
        break;
      }
      case EdgeKind::kLaneChange: {
        // Into the neighbour on a side whose line allows it, or that neighbour's only successors.
        const map::Lane& la = map.lanes[a];
        bool legal = false;
        for (const bool left : {true, false}) {
          const map::Neighbour& nb = left ? la.left_neighbour : la.right_neighbour;
          if (!(left ? la.left : la.right).lane_change_allowed || !nb.same_direction) continue;
          for (int l = nb.lane, hops = 0; l >= 0 && hops < 16; ++hops) {
            if (l == b) legal = true;
            l = map.lanes[l].successors.size() == 1 ? map.lanes[l].successors[0] : -1;
          }
        }
        EXPECT_TRUE(legal) << map.lanes[a].source_id << " -> " << map.lanes[b].source_id;
        for (double k : edge.curvature_1pm) EXPECT_LE(std::abs(k), limit + 1e-12);
        break;
      }
      case EdgeKind::kSample:
        ADD_FAILURE() << "no sample edges in a lattice";
        break;
      case EdgeKind::kPark:
        ADD_FAILURE() << "no park edges: the Lanelet2 map's parking lots have no slots";
    }
  }
}

}  // namespace
}  // namespace autopath::planning
