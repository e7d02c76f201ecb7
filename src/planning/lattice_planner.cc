#include "planning/lattice_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <queue>
#include <stdexcept>
#include <tuple>

#include "common/invalid_config.h"
#include "common/format.h"
#include "planning/drivable_curve.h"
#include "planning/plan_diagnosis.h"

namespace autopath::planning {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

bool InCarGraph(const LatticeGraph& g, int node) { return !g.out_edges(node).empty() || !g.in_edges(node).empty(); }

std::string Fmt(double v) { return FormatFigure(v); }

}  // namespace

void AppendEdgeToPath(const LatticeEdge& e, PlanResult* result) {
  result->lane_changes += e.kind == EdgeKind::kLaneChange;
  for (std::size_t i = 0; i < e.poses.size(); ++i) {
    PathPoint p{e.poses[i], 0.0, e.curvature_1pm[i], e.lanes[i], e.parking_lot, e.parking_slot};
    if (!result->path.empty()) {
      const double ds = (p.pose.position() - result->path.back().pose.position()).norm();
      if (ds < 1e-6) continue;   // the joint between two edges
      p.s_m = result->path.back().s_m + ds;
    }
    result->path.push_back(p);
  }
}

std::vector<std::pair<int, double>> DestinationNodes(const LatticeGraph& graph, const map::MapIndex& index,
                                                     const collision::CollisionChecker& checker,
                                                     const Destination& destination, std::string* error) {
  std::vector<std::pair<int, double>> out;
  if (!checker.IsPoseFree(destination.pose)) {
    *error = "the goal pose is in collision";
    return out;
  }
  if (destination.parking_slot) {
    const int slot = *destination.parking_slot;
    const std::string name = "parking slot " + std::to_string(slot);
    const map::RoadMap& map = index.map();
    if (map.parking_lots.empty()) {
      *error = name + ": the map has no parking lot";
      return out;
    }
    const std::vector<map::ParkingSlot>& slots = map.parking_lots.front().slots;
    if (slot < 0 || slot >= static_cast<int>(slots.size())) {
      *error = name + " is out of range: the parking lot has " + std::to_string(slots.size()) + " slots";
      return out;
    }
    if (slots[static_cast<std::size_t>(slot)].occupied) {
      *error = name + " is occupied";
      return out;
    }
    for (int node = static_cast<int>(map.points.size()); node < graph.num_nodes(); ++node) {
      const LatticeNode& n = graph.node(node);
      if (n.parking_lot != 0 || n.parking_slot != slot) continue;
      const double d = (n.pose.position() - destination.pose.position()).norm();
      const double dyaw = std::abs(WrapAngle(n.pose.yaw_rad - destination.pose.yaw_rad));
      if (d > destination.tolerance_m || dyaw > destination.yaw_tolerance_rad) {
        *error = name + "'s parked pose (" + Fmt(n.pose.x_m) + ", " + Fmt(n.pose.y_m) + ", " + Fmt(n.pose.yaw_rad) +
                 ") is " + Fmt(d) + " m and " + Fmt(dyaw) + " rad from the goal, beyond its tolerances";
        return out;
      }
      if (graph.in_edges(node).empty()) {
        *error = name + ": no park edge reaches it (no lane point where a turn of the park radii fits)";
        return out;
      }
      out.emplace_back(node, d);
      return out;
    }
    *error = name + ": the lattice has no node for it";
    return out;
  }
  std::map<int, std::pair<double, int>> nearest_per_lane;   // lane -> (distance, node)
  for (int node : index.InRadius(destination.pose.position(), destination.tolerance_m)) {
    const LatticeNode& n = graph.node(node);
    if (!InCarGraph(graph, node)) continue;
    if (std::abs(WrapAngle(n.pose.yaw_rad - destination.pose.yaw_rad)) > destination.yaw_tolerance_rad) continue;
    const double d = (n.pose.position() - destination.pose.position()).norm();
    auto it = nearest_per_lane.find(n.lane);
    if (it == nearest_per_lane.end() || d < it->second.first) nearest_per_lane[n.lane] = {d, node};
  }
  for (const auto& [lane, entry] : nearest_per_lane) out.emplace_back(entry.second, entry.first);
  if (out.empty()) {
    *error = "no map point within " + Fmt(destination.tolerance_m) + " m of the goal with a heading within the yaw tolerance";
  }
  return out;
}

// The ranges controllers/*.yaml is held to (config/controller_loader.cc reads the section through this).
bool LatticePlannerConfig::IsValid(std::string* error) const {
  return InRange(error, "LatticePlannerConfig", "connect_radius_m", connect_radius_m, Range::OpenClosed(0.0, 100.0)) &&
         InRange(error, "LatticePlannerConfig", "connect_max_heading_rad", connect_max_heading_rad,
                 Range{0.0, M_PI_2, true, true});
}

LatticePlanner::LatticePlanner(const LatticeGraph& graph, const map::MapIndex& index,
                               const collision::CollisionChecker& checker, const VehicleParams& vehicle,
                               const LatticeConfig& lattice, const LatticePlannerConfig& config)
    : graph_(&graph), index_(&index), checker_(&checker), lattice_(lattice), config_(config),
      max_curvature_1pm_(1.0 / MinTurnRadius(vehicle, lattice)), tree_(graph) {
  std::string error;
  if (!lattice.IsValid(&error) || !config.IsValid(&error)) throw std::invalid_argument(error);
}

bool LatticePlanner::DoSetDestination(const Destination& destination, std::string* message) {
  destination_.clear();
  auto fail = [&](const std::string& m) {
    destination_error_ = m;
    tree_.SetDestination({});
    if (message) *message = m;
    return false;
  };
  std::string error;
  destination_ = DestinationNodes(*graph_, *index_, *checker_, destination, &error);
  if (destination_.empty()) return fail(error);
  tree_.SetDestination(destination_);
  destination_error_.clear();
  return true;
}

double StartConnectionCurvature(const LatticeGraph& graph, const VehicleParams& vehicle, double limit_1pm,
                                double start_road_1pm, int node) {
  const double road = std::max(std::abs(graph.node(node).map_point >= 0 ? graph.node(node).curvature_1pm : 0.0),
                               std::abs(start_road_1pm));
  return std::max(limit_1pm, std::min(1.0 / FullLockRadius(vehicle), 1.2 * road));
}

double StartRoadCurvature(const map::MapIndex& index, const Pose2& start) {
  return index.map().points[index.Nearest(start.position()).front()].curvature_1pm;
}

std::vector<LatticePlanner::Connection> LatticePlanner::ConnectStart(const Pose2& start) const {
  const map::RoadMap& map = index_->map();
  const std::vector<int> near = index_->InRadius(start.position(), config_.connect_radius_m);
  const double start_road_1pm = StartRoadCurvature(*index_, start);
  auto heading_ok = [&](int node) {
    return std::abs(WrapAngle(graph_->node(node).pose.yaw_rad - start.yaw_rad)) <= config_.connect_max_heading_rad;
  };
  int lane = -1;
  for (int node : near) {   // nearest first
    if (InCarGraph(*graph_, node) && heading_ok(node)) {
      lane = graph_->node(node).lane;
      break;
    }
  }
  std::vector<Connection> out;
  if (lane < 0) return out;
  const std::vector<int>& succ = map.lanes[lane].successors;
  for (int node : near) {
    const LatticeNode& n = graph_->node(node);
    if (!InCarGraph(*graph_, node) || !heading_ok(node)) continue;
    if (n.lane != lane && std::find(succ.begin(), succ.end(), n.lane) == succ.end()) continue;
    const Vec2 d = n.pose.position() - start.position();
    Connection c;
    c.node = node;
    c.edge.from = -1;
    c.edge.to = node;
    c.edge.kind = EdgeKind::kSample;
    if (d.norm() < 0.05 && std::abs(WrapAngle(n.pose.yaw_rad - start.yaw_rad)) < 0.05) {
      c.edge.length_m = d.norm();
      c.edge.poses = {start, n.pose};
      c.edge.curvature_1pm = {n.curvature_1pm, n.curvature_1pm};
    } else {
      if (d.dot(start.heading()) <= 0.0) continue;   // behind the vehicle
      DrivableCurve curve = HermiteCurve(start, n.pose, lattice_.curve_step_m);
      if (!(curve.max_abs_curvature_1pm <=
            StartConnectionCurvature(*graph_, checker_->vehicle(), max_curvature_1pm_, start_road_1pm, node))) {
        continue;
      }
      c.edge.length_m = curve.length_m;
      c.edge.poses = std::move(curve.poses);
      c.edge.curvature_1pm = std::move(curve.curvature_1pm);
    }
    c.edge.cost = c.edge.length_m;
    c.edge.lanes.assign(c.edge.poses.size(), n.lane);
    out.push_back(std::move(c));
  }
  return out;
}

std::vector<int> EdgeRefsTo(const LatticeGraph& graph, const std::vector<int>& parent, int node) {
  std::vector<int> refs;
  for (int v = node;;) {
    const int ref = parent[static_cast<std::size_t>(v)];
    refs.push_back(ref);
    if (ref < 0) break;
    v = graph.edge(ref).from;
  }
  std::reverse(refs.begin(), refs.end());
  return refs;
}

std::string LatticePlanner::NoPathMessage(const Pose2& start, const std::vector<Connection>& connections,
                                          const std::vector<int>& blockers) const {
  std::vector<int> joined;
  for (const Connection& c : connections) joined.push_back(c.node);
  if (!ReachesDestination(*graph_, tree_, joined)) {
    const std::string on_edge = OnEdgeNote(*graph_, tree_, start, checker_->obstacles(), blockers);
    if (!on_edge.empty()) return "no collision-free path on the lattice: " + on_edge;
    return "the destination is not reachable in the lane graph from the start, obstacles aside (the start joins " +
           std::to_string(joined.size()) + " lattice nodes)";
  }
  return "no collision-free path on the lattice: " + BlockedNote(checker_->obstacles(), blockers);
}

PlanResult LatticePlanner::DoPlan(const Pose2& start, const TerminationCondition& condition) {
  const double t0 = condition.Now();
  const std::int64_t checks0 = checker_->pose_checks();
  PlanResult result;
  auto finish = [&](PlanStatus status, std::string message) {
    result.status = status;
    result.message = std::move(message);
    result.collision_checks = checker_->pose_checks() - checks0;
    result.time_s = condition.Now() - t0;
    if (result.IsSolutionUsable()) result.improvements = {{result.time_s, result.length_m, result.cost}};
    return result;
  };
  if (destination_.empty()) return finish(PlanStatus::kInvalidGoal, destination_error_);
  if (!checker_->IsPoseFree(start)) return finish(PlanStatus::kInvalidStart, "the start pose is in collision");
  const std::vector<Connection> connections = ConnectStart(start);
  if (connections.empty()) {
    return finish(PlanStatus::kInvalidStart, "the start is not joined to the lattice: no map point within " +
                                                 Fmt(config_.connect_radius_m) +
                                                 " m ahead of the start that a drivable curve reaches; " +
                                                 NearestNodeNote(*graph_, *index_, start));
  }

  // Queue entries refer to graph edges (>= 0) or start connections (-1 - k).
  const int n = graph_->num_nodes();
  std::vector<double> g(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), 0);
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  using Entry = std::tuple<double, double, int>;   // f, -g (deeper first on ties), edge ref
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  for (int k = 0; k < static_cast<int>(connections.size()); ++k) {
    const double h = tree_.cost_to_go(connections[k].node);
    if (h < kInf) queue.push({connections[k].edge.cost + h, -connections[k].edge.cost, -1 - k});
  }
  auto edge_of = [&](int ref) -> const LatticeEdge& {
    return ref >= 0 ? graph_->edge(ref) : connections[static_cast<std::size_t>(-1 - ref)].edge;
  };
  double best = kInf;
  int best_node = -1;
  std::vector<int> blockers;   // per edge found in collision, its obstacle (the diagnosis)
  while (!queue.empty()) {
    if (condition.Now() - t0 > condition.budget_s) {
      return finish(PlanStatus::kTimeout, "time budget of " + Fmt(condition.budget_s) + " s ran out");
    }
    const auto [f, neg_g, ref] = queue.top();
    queue.pop();
    if (f >= best) break;
    const LatticeEdge& edge = edge_of(ref);
    const int v = edge.to;
    if (reached[v]) continue;   // already reached at a lower or equal cost
    if (const int blocker = checker_->PathBlocker(edge.poses); blocker >= 0) {
      ++result.edges_in_collision;
      blockers.push_back(blocker);
      continue;
    }
    reached[v] = 1;
    g[v] = -neg_g;
    parent[v] = ref;
    ++result.expansions;
    if (tree_.is_destination(v) && g[v] + tree_.terminal_cost(v) < best) {
      best = g[v] + tree_.terminal_cost(v);
      best_node = v;
    }
    for (int e : graph_->out_edges(v)) {
      const LatticeEdge& out = graph_->edge(e);
      if (!out.enabled || reached[out.to]) continue;
      const double h = tree_.cost_to_go(out.to);
      if (h < kInf) queue.push({g[v] + out.cost + h, -(g[v] + out.cost), e});
    }
  }
  if (best_node < 0) return finish(PlanStatus::kNoPath, NoPathMessage(start, connections, blockers));
  for (int ref : EdgeRefsTo(*graph_, parent, best_node)) AppendEdgeToPath(edge_of(ref), &result);
  result.length_m = result.path.back().s_m;
  result.cost = best;
  return finish(PlanStatus::kFound, "found");
}

}  // namespace autopath::planning
