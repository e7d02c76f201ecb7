// The planning graph (paper section III-A, Algorithm 2 InitializeMap): nodes are map points (node i is
// map point i) and, later, free-space samples appended after them; edges are drivable connections with
// their shape. Edges can be disabled (found in collision) and added (sample connections), and each
// node keeps both its outgoing and its incoming edge lists, which the reverse tree's incremental
// repair needs (reverse_tree.h).
#pragma once

#include <vector>

#include "common/geometry.h"

namespace autopath::planning {

enum class EdgeKind {
  kFollow,       // to the next map point of the same lane
  kJunction,     // from a lane's last point to a successor lane's first point
  kLaneChange,   // a drivable curve into the neighbour lane, across a line that allows it
  kSample,       // to or from a free-space sample (hybrid planner)
  kPark,         // from a lane point into a free parking slot's parked pose
};

struct LatticeNode {
  Pose2 pose;
  int lane = -1;            // the map lane the node lies on (a sample: the lane of its parent point)
  int map_point = -1;       // -1 for a free-space sample
  double curvature_1pm = 0.0;
  int source_map_point = -1;  // a sample: the map point it was drawn around (its lane's frame)
  int parking_lot = -1;       // a slot's parked pose: indices into RoadMap::parking_lots and its slots
  int parking_slot = -1;
};

struct LatticeEdge {
  int from = -1;
  int to = -1;
  EdgeKind kind = EdgeKind::kFollow;
  double length_m = 0.0;
  double cost = 0.0;                    // length plus the lane-change penalty
  bool enabled = true;
  // Shape, from the `from` node's pose to the `to` node's pose (both included), with the curvature and
  // the lane of each point.
  std::vector<Pose2> poses;
  std::vector<double> curvature_1pm;
  std::vector<int> lanes;
  int parking_lot = -1;                 // a park edge: the lot and slot of its `to` node, else -1
  int parking_slot = -1;
};

class LatticeGraph {
 public:
  int AddNode(const LatticeNode& node);
  int AddEdge(LatticeEdge edge);        // both end nodes must exist; returns the edge id
  void DisableEdge(int edge) { edges_[edge].enabled = false; }

  int num_nodes() const { return static_cast<int>(nodes_.size()); }
  int num_edges() const { return static_cast<int>(edges_.size()); }
  const LatticeNode& node(int i) const { return nodes_[i]; }
  const LatticeEdge& edge(int e) const { return edges_[e]; }
  const std::vector<int>& out_edges(int node) const { return out_[node]; }
  const std::vector<int>& in_edges(int node) const { return in_[node]; }

 private:
  std::vector<LatticeNode> nodes_;
  std::vector<LatticeEdge> edges_;
  std::vector<std::vector<int>> out_;
  std::vector<std::vector<int>> in_;
};

}  // namespace autopath::planning
