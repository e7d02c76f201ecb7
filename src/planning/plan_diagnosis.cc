#include "planning/plan_diagnosis.h"

#include <algorithm>
#include <cmath>
#include <queue>

#include "common/format.h"

namespace autopath::planning {

std::string NearestNodeNote(const LatticeGraph& graph, const map::MapIndex& index, const Pose2& start) {
  const std::vector<int> nearest = index.Nearest(start.position(), 1);
  if (nearest.empty()) return "the map has no points";
  const LatticeNode& n = graph.node(nearest.front());   // a map point's node has the point's index
  return "the nearest lattice node is " + std::to_string(nearest.front()) + " (lane " + std::to_string(n.lane) + ") at (" +
         FormatFigure(n.pose.x_m) + ", " + FormatFigure(n.pose.y_m) + "), " +
         FormatFigure((n.pose.position() - start.position()).norm()) + " m away, heading " +
         FormatFigure(std::abs(WrapAngle(n.pose.yaw_rad - start.yaw_rad))) + " rad off the start's";
}

bool ReachesDestination(const LatticeGraph& graph, const ReverseTree& tree, const std::vector<int>& from) {
  std::vector<char> seen(static_cast<std::size_t>(graph.num_nodes()), 0);
  std::queue<int> open;
  for (int v : from) {
    if (v >= 0 && v < graph.num_nodes() && !seen[v]) {
      seen[v] = 1;
      open.push(v);
    }
  }
  while (!open.empty()) {
    const int v = open.front();
    open.pop();
    if (tree.is_destination(v)) return true;
    for (int e : graph.out_edges(v)) {
      const int w = graph.edge(e).to;
      if (!seen[w]) {
        seen[w] = 1;
        open.push(w);
      }
    }
  }
  return false;
}

bool OnEdgeToDestination(const LatticeGraph& graph, const ReverseTree& tree, const Pose2& start) {
  for (int e = 0; e < graph.num_edges(); ++e) {
    const LatticeEdge& edge = graph.edge(e);
    const bool passes = std::any_of(edge.poses.begin(), edge.poses.end(), [&](const Pose2& p) {
      return (p.position() - start.position()).norm() <= 0.5 && std::abs(WrapAngle(p.yaw_rad - start.yaw_rad)) <= 0.3;
    });
    if (passes && ReachesDestination(graph, tree, {edge.to})) return true;
  }
  return false;
}

std::string OnEdgeNote(const LatticeGraph& graph, const ReverseTree& tree, const Pose2& start,
                       const std::vector<Obstacle>& obstacles, const std::vector<int>& blockers) {
  if (!OnEdgeToDestination(graph, tree, start)) return "";
  return "the start lies part way along a lattice edge into the destination, which a plan cannot join part way; "
         "the way in was " + BlockedNote(obstacles, blockers);
}

std::string BlockedNote(const std::vector<Obstacle>& obstacles, const std::vector<int>& blockers) {
  std::vector<std::string> ids;
  for (int hit : blockers) {
    if (hit < 0 || hit >= static_cast<int>(obstacles.size())) continue;
    const std::string& id = obstacles[static_cast<std::size_t>(hit)].id;
    if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
  }
  if (blockers.empty()) return "blocked by edges found in collision by earlier plans";
  std::string note = "blocked";
  for (std::size_t i = 0; i < ids.size(); ++i) note += (i ? ", " : " by ") + ids[i];
  return note + " (" + std::to_string(blockers.size()) + " edges in collision in this plan)";
}

}  // namespace autopath::planning
