// The lattice planner (issue 4, item 5): the paper's first iteration of the hybrid planner and its
// "Lattice" baseline of Table I. An A* over the lattice from the vehicle pose to the destination that
// takes edges from its queue in order of cost plus the reverse tree's cost-to-go (Algorithm 1:
// "Select the edge from the queue with the minimum cost using the cost-to-go heuristic from the
// reverse tree") and checks an edge for collision only when it is taken (lazy). The reverse tree is
// built once per destination (SetDestination) and reused by every Plan.
//
// Choices:
// - The heuristic is the exact collision-free cost-to-go, so it is consistent and stays admissible
//   when edges turn out blocked; the first time a node is reached it is reached optimally, and each
//   edge is checked at most once per plan. Blocked edges are not removed from the tree here (the
//   hybrid planner of issue 5 does that, with the tree's incremental repair), so the tree stays the
//   same for every plan and plans are independent and deterministic.
// - Destination: on each car lane with map points within the goal tolerance, the point nearest the
//   goal whose heading is within the yaw tolerance; its terminal cost is its distance to the goal.
//   A parking goal (Destination::parking_slot) is that slot's park node alone (lattice_builder.h),
//   which must lie within the tolerances of the goal pose.
// - Start: the vehicle pose connects by a HermiteCurve (radius at or above MinTurnRadius, or on a
//   tighter road as tight as StartConnectionCurvature allows) to the map
//   points within `connect_radius_m` on the lane of the nearest heading-compatible map point and its
//   successors, ahead of the vehicle, with heading within `connect_max_heading_rad`; a point at the
//   pose itself connects directly. No connection across lane lines: that is what lane-change edges are for.
// - Time budget: the TerminationCondition's (planner.h), read before every queue pop; when it runs out
//   the status is timeout and no path is returned.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_graph.h"
#include "planning/plan_result.h"
#include "planning/planner.h"
#include "planning/reverse_tree.h"

namespace autopath::planning {

struct LatticePlannerConfig {
  double connect_radius_m = 12.0;
  double connect_max_heading_rad = 0.6;

  bool IsValid(std::string* error) const;
};

// The destination nodes of `destination` (see the Choices above) as (node, terminal cost), or empty with
// `*error` saying why. Shared by the lattice and the hybrid planner.
std::vector<std::pair<int, double>> DestinationNodes(const LatticeGraph& graph, const map::MapIndex& index,
                                                     const collision::CollisionChecker& checker,
                                                     const Destination& destination, std::string* error);

// Appends `edge`'s poses to `result->path` (the joint with the previous edge once), with arc length
// and the edge's parking slot, and counts a lane change.
void AppendEdgeToPath(const LatticeEdge& edge, PlanResult* result);

// The edges of a search tree's path from the start to `node`, first to last: `parent[v]` is the edge
// that reached v, a graph edge (>= 0) or a start connection (< 0, the first). Shared by both planners.
std::vector<int> EdgeRefsTo(const LatticeGraph& graph, const std::vector<int>& parent, int node);

// The tightest curvature a start connection to `node` may have: the lattice's `limit_1pm`
// (MinTurnRadius), or where the road itself turns tighter there, up to 1.2 times the centreline's
// curvature at the node or `start_road_1pm` (StartRoadCurvature: at the map point nearest the start),
// but never past the Bolt's full lock. A car standing or replanning on a junction's turn
// (Kashiwanoha's have radii of 3 to 7 m, under the lattice's 7.0 m) is otherwise never joined to the
// lattice (issue 13). Shared by both planners.
double StartConnectionCurvature(const LatticeGraph& graph, const VehicleParams& vehicle, double limit_1pm,
                                double start_road_1pm, int node);
// The centreline curvature at the map point nearest `start`, found once per plan.
double StartRoadCurvature(const map::MapIndex& index, const Pose2& start);

class LatticePlanner final : public Planner {
 public:
  // Everything given must outlive the planner; `index` must index the map the lattice was built on.
  // Throws std::invalid_argument if a config is not valid.
  LatticePlanner(const LatticeGraph& graph, const map::MapIndex& index, const collision::CollisionChecker& checker,
                 const VehicleParams& vehicle, const LatticeConfig& lattice, const LatticePlannerConfig& config);

  const ReverseTree& reverse_tree() const { return tree_; }
  const std::vector<std::pair<int, double>>& destination_nodes() const { return destination_; }

 private:
  // Paper Algorithm 2, InitializeDestination. False (and Plan then returns invalid_goal with the same
  // message) when no map point qualifies or the goal pose itself is in collision.
  bool DoSetDestination(const Destination& destination, std::string* message) override;
  PlanResult DoPlan(const Pose2& start, const TerminationCondition& condition) override;

  struct Connection {
    int node = -1;
    LatticeEdge edge;      // from -1 (the start pose) to `node`
  };
  std::vector<Connection> ConnectStart(const Pose2& start) const;
  // Why no path was found: the destination not reachable from the connections, or blocked.
  std::string NoPathMessage(const Pose2& start, const std::vector<Connection>& connections, const std::vector<int>& blockers) const;

  const LatticeGraph* graph_;
  const map::MapIndex* index_;
  const collision::CollisionChecker* checker_;
  LatticeConfig lattice_;
  LatticePlannerConfig config_;
  double max_curvature_1pm_;
  ReverseTree tree_;
  std::vector<std::pair<int, double>> destination_;
  std::string destination_error_ = "no destination set";
};

}  // namespace autopath::planning
