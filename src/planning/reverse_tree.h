// The reverse tree (paper Algorithm 2, InitializeDestination; Algorithm 1 "Build a reverse tree by
// computing cost-to-go values of nodes in the graph"): for every node, the cost of the cheapest path to
// the destination over the enabled edges, ignoring obstacles, and the first edge of that path. The
// forward searches use it as their heuristic.
//
// It is kept as an LPA* (Koenig, Likhachev and Furcy 2004) without a start: each node has g (the
// settled cost-to-go) and rhs (the one-step look-ahead min over out-edges of cost + g(head), or the
// node's terminal cost at the destination), and a queue holds the nodes where they differ. The first
// computation from all destination nodes is a Dijkstra over incoming edges; after an edge is disabled
// or added, or a node is added (issue 5's repair and samples), only the affected nodes are queued and
// re-settled, which gives the same costs as a fresh Dijkstra on the edited graph. The repair runs the
// queue empty rather than stopping at a start, so every node's value stays exact and the tree serves
// any start across replans.
#pragma once

#include <limits>
#include <queue>
#include <utility>
#include <vector>

#include "planning/lattice_graph.h"

namespace autopath::planning {

class ReverseTree {
 public:
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();

  // The graph must outlive the tree; changes to it must be reported through the On... calls.
  explicit ReverseTree(const LatticeGraph& graph);

  // Resets every cost and settles the tree for the destination nodes, each with its terminal cost
  // (the cost from that node to the goal itself).
  void SetDestination(const std::vector<std::pair<int, double>>& destination);

  // Repairs after `graph.DisableEdge(edge)` / `graph.AddEdge(...)` / `graph.AddNode(...)`.
  void OnEdgeDisabled(int edge);
  // As OnEdgeDisabled for each, with one settle for them all (the hybrid planner's batch per search).
  void OnEdgesDisabled(const std::vector<int>& edges);
  void OnEdgeAdded(int edge);
  void OnNodeAdded(int node);

  double cost_to_go(int node) const { return g_[node]; }
  // The first edge of the cheapest path from `node` to the destination, -1 at the destination or
  // when the destination cannot be reached.
  int next_edge(int node) const { return next_[node]; }
  double terminal_cost(int node) const { return terminal_[node]; }
  bool is_destination(int node) const { return terminal_[node] < kInfinity; }

  // Nodes re-settled by the last SetDestination or repair (a measure of the repair's locality).
  long settled_last() const { return settled_last_; }

 private:
  void UpdateNode(int node);
  void Settle();
  double Key(int node) const { return std::min(g_[node], rhs_[node]); }

  const LatticeGraph* graph_;
  std::vector<double> g_, rhs_, terminal_;
  std::vector<int> next_;
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue_;
  long settled_last_ = 0;
};

}  // namespace autopath::planning
