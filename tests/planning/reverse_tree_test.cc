#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "planning/drivable_curve.h"
#include "planning/lattice_builder.h"
#include "planning/reverse_tree.h"
#include "test_maps.h"

namespace autopath::planning {
namespace {

using map::LineType;

constexpr double kInf = std::numeric_limits<double>::infinity();

// Textbook O(V^2) Dijkstra over the reversed enabled edges, written independently of ReverseTree.
std::vector<double> BruteForceCostToGo(const LatticeGraph& g, const std::vector<std::pair<int, double>>& dest) {
  const int n = g.num_nodes();
  std::vector<double> d(n, kInf);
  std::vector<bool> done(n, false);
  for (const auto& [node, c] : dest) d[node] = std::min(d[node], c);
  for (int iter = 0; iter < n; ++iter) {
    int u = -1;
    for (int v = 0; v < n; ++v) {
      if (!done[v] && d[v] < kInf && (u < 0 || d[v] < d[u])) u = v;
    }
    if (u < 0) break;
    done[u] = true;
    for (int e = 0; e < g.num_edges(); ++e) {
      const LatticeEdge& edge = g.edge(e);
      if (edge.enabled && edge.to == u) d[edge.from] = std::min(d[edge.from], edge.cost + d[u]);
    }
  }
  return d;
}

void ExpectSame(const ReverseTree& tree, const std::vector<double>& expected) {
  for (int v = 0; v < static_cast<int>(expected.size()); ++v) {
    if (expected[v] == kInf) {
      EXPECT_EQ(tree.cost_to_go(v), kInf) << "node " << v;
    } else {
      EXPECT_NEAR(tree.cost_to_go(v), expected[v], 1e-9) << "node " << v;
    }
  }
}

LatticeGraph SmallLattice(int lanes, double length, bool reversed_top = false) {
  std::vector<LineType> lines(static_cast<std::size_t>(lanes) + 1, LineType::kDashed);
  lines.front() = lines.back() = LineType::kRoadEdge;
  std::vector<bool> rev(static_cast<std::size_t>(lanes), false);
  if (reversed_top) rev.back() = true;
  LatticeConfig config;
  config.lane_change_lengths_m = {8.0, 12.0, 20.0};
  config.turn_radius_margin = 1.0;
  return BuildLattice(map::BuildProceduralMap(testing::Road(lanes, length, lines, rev)), VehicleParams{}, config);
}

TEST(ReverseTree, MatchesBruteForceDijkstraOnSmallMaps) {
  for (const auto& [lanes, length, reversed] : {std::tuple{2, 40.0, false}, std::tuple{3, 60.0, false}, std::tuple{3, 50.0, true}}) {
    const LatticeGraph g = SmallLattice(lanes, length, reversed);
    std::mt19937 rng(3);
    for (int trial = 0; trial < 4; ++trial) {
      std::vector<std::pair<int, double>> dest;
      std::uniform_int_distribution<int> node(0, g.num_nodes() - 1);
      std::uniform_real_distribution<double> term(0.0, 2.0);
      for (int k = 0; k < 1 + trial; ++k) dest.emplace_back(node(rng), term(rng));
      ReverseTree tree(g);
      tree.SetDestination(dest);
      ExpectSame(tree, BruteForceCostToGo(g, dest));
      // The tree's first edges lead to the destination at the stated cost.
      for (int v = 0; v < g.num_nodes(); ++v) {
        if (tree.cost_to_go(v) == kInf || tree.next_edge(v) < 0) continue;
        const LatticeEdge& e = g.edge(tree.next_edge(v));
        EXPECT_EQ(e.from, v);
        EXPECT_NEAR(tree.cost_to_go(v), e.cost + tree.cost_to_go(e.to), 1e-9);
      }
    }
  }
}

TEST(ReverseTree, IncrementalRepairEqualsAFreshDijkstra) {
  LatticeGraph g = SmallLattice(3, 60.0);
  const std::vector<std::pair<int, double>> dest{{60, 0.0}, {121, 0.5}};   // the ends of lanes 0 and 1
  ReverseTree tree(g);
  tree.SetDestination(dest);
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> pick_edge(0, g.num_edges() - 1);
  long full = tree.settled_last();
  long repaired_total = 0;
  int repairs = 0;
  for (int step = 0; step < 60; ++step) {
    const int e = pick_edge(rng);
    if (!g.edge(e).enabled) continue;
    g.DisableEdge(e);
    tree.OnEdgeDisabled(e);
    repaired_total += tree.settled_last();
    ++repairs;
    ExpectSame(tree, BruteForceCostToGo(g, dest));
    if (step % 5 == 4) {
      // Add a node between two random nodes, as a free-space sample would be.
      std::uniform_int_distribution<int> pick_node(0, g.num_nodes() - 1);
      const int a = pick_node(rng), b = pick_node(rng);
      const LatticeNode na = g.node(a), nb = g.node(b);
      LatticeNode s{{0.5 * (na.pose.x_m + nb.pose.x_m), 0.5 * (na.pose.y_m + nb.pose.y_m), na.pose.yaw_rad}, na.lane, -1, 0.0};
      const int sn = g.AddNode(s);
      tree.OnNodeAdded(sn);
      for (const auto& [from, to] : {std::pair{a, sn}, std::pair{sn, b}}) {
        LatticeEdge edge;
        edge.from = from;
        edge.to = to;
        edge.kind = EdgeKind::kSample;
        edge.length_m = (g.node(to).pose.position() - g.node(from).pose.position()).norm();
        edge.cost = edge.length_m;
        tree.OnEdgeAdded(g.AddEdge(edge));
      }
      ExpectSame(tree, BruteForceCostToGo(g, dest));
    }
  }
  ASSERT_GT(repairs, 30);
  // Local repair: far fewer nodes re-settled per edit than a full computation.
  EXPECT_LT(static_cast<double>(repaired_total) / repairs, 0.5 * static_cast<double>(full));
}

}  // namespace
}  // namespace autopath::planning
