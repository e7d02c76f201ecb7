#include "planning/hybrid_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>
#include <stdexcept>
#include <tuple>
#include <utility>


#include "common/invalid_config.h"
#include "common/format.h"
#include "map/planar_rtree.h"
#include "planning/drivable_curve.h"
#include "planning/plan_diagnosis.h"

namespace autopath::planning {
namespace {

using namespace map::planar;  // NOLINT(build/namespaces): the R-tree's point and box types (map/planar_rtree.h)

constexpr double kInf = std::numeric_limits<double>::infinity();

bool InCarGraph(const LatticeGraph& g, int node) { return !g.out_edges(node).empty() || !g.in_edges(node).empty(); }

// A node's lane frame: its own map point, or the one a sample was drawn around.
int FramePoint(const LatticeNode& n) { return n.map_point >= 0 ? n.map_point : n.source_map_point; }

}  // namespace

// Samples (graph node ids) in an R-tree that grows as samples are added.
struct HybridPlanner::SampleIndex {
  bgi::rtree<std::pair<BPoint, int>, bgi::quadratic<16>> rtree;
};

// What one Plan call keeps: the start, its connections, the searches' figures and the best solution.
struct HybridPlanner::PlanState {
  Pose2 start;
  double start_road_1pm = 0.0;             // StartRoadCurvature(start)
  const TerminationCondition* condition = nullptr;
  double t0 = 0.0;
  std::vector<LatticeEdge> connections;   // from the start (-1) to a node
  std::vector<char> connection_state;     // 0 not yet taken, 1 legal and free, 2 illegal or blocked
  std::vector<int> disabled;               // edges found blocked by the current search, to repair
  std::vector<int> blockers;               // per edge found blocked in this plan, its obstacle (-1: unknown)
  int illegal_connections = 0;             // start connections the map rules refused
  std::vector<char> edge_free;             // graph edges found free in this plan
  double best_cost = kInf;
  double bar = kInf;                       // the cost a new solution must beat (lattice_preference)
  double last_improvement_s = 0.0;
  PlanResult result;
  bool out_of_time = false;
  bool search_again = false;   // a search ended early because the graph changed under it

  double Elapsed() const { return condition->Now() - t0; }
  bool OutOfTime() const { return Elapsed() > condition->budget_s; }
};

// The ranges controllers/*.yaml is held to (config/controller_loader.cc reads the section through this).
bool HybridPlannerConfig::IsValid(std::string* error) const {
  auto in = [&](const char* field, double value, const Range& range) {
    return InRange(error, "HybridPlannerConfig", field, value, range);
  };
  const Range radius = Range::OpenClosed(0.0, 100.0), heading{0.0, M_PI_2, true, true};
  if (!in("no_improvement_s", no_improvement_s, Range::OpenClosed(0.0, 60.0)) ||
      !in("lattice_preference", lattice_preference, Range{0.0, 0.5, false, true}) ||
      !in("connect_radius_m", connect_radius_m, radius) ||
      !in("connect_max_heading_rad", connect_max_heading_rad, heading) ||
      !in("sample_radius_m", sample_radius_m, radius) ||
      !in("sample_max_heading_rad", sample_max_heading_rad, heading) ||
      !in("max_connections", max_connections, Range::Closed(1, 1000)) ||
      !in("samples_per_batch", samples_per_batch, Range::Closed(1, 100000)) ||
      !in("uniform_share", uniform_share, Range::Closed(0.0, 1.0)) ||
      !in("max_batches", max_batches, Range::Closed(0, 100000)) ||
      !in("max_samples", max_samples, Range::Closed(1, 10000000))) {
    return false;
  }
  return sampler.IsValid(error);
}

HybridPlanner::HybridPlanner(const LatticeGraph& lattice, const map::MapIndex& index,
                             const collision::CollisionChecker& checker, const VehicleParams& vehicle,
                             const LatticeConfig& lattice_config, const HybridPlannerConfig& config)
    : graph_(lattice), lattice_nodes_(lattice.num_nodes()), tree_(graph_), index_(&index), checker_(&checker), lattice_(lattice_config), config_(config),
      max_curvature_1pm_(1.0 / MinTurnRadius(vehicle, lattice_config)), rules_(index, vehicle),
      sampler_(rules_, checker, config.sampler), rng_(config.seed),
      samples_(std::make_unique<SampleIndex>()), is_invalid_(static_cast<std::size_t>(graph_.num_nodes()), 0) {
  std::string error;
  if (!lattice_config.IsValid(&error) || !config.IsValid(&error)) throw std::invalid_argument(error);
}

HybridPlanner::~HybridPlanner() = default;

bool HybridPlanner::DoSetDestination(const Destination& destination, std::string* message) {
  std::string error;
  destination_pose_ = destination;
  destination_ = DestinationNodes(graph_, *index_, *checker_, destination, &error);
  tree_.SetDestination(destination_);
  destination_error_ = error;
  if (message) *message = error;
  return !destination_.empty();
}

std::vector<int> HybridPlanner::NodesNear(const Vec2& p, double radius_m) const {
  std::vector<std::pair<double, int>> near;
  const BBox box(BPoint(p.x() - radius_m, p.y() - radius_m), BPoint(p.x() + radius_m, p.y() + radius_m));
  for (auto it = samples_->rtree.qbegin(bgi::intersects(box)); it != samples_->rtree.qend(); ++it) {
    const double d = (graph_.node(it->second).pose.position() - p).norm();
    if (d <= radius_m) near.emplace_back(d, it->second);
  }
  std::sort(near.begin(), near.end());
  std::vector<int> out;
  for (const auto& [d, node] : near) out.push_back(node);
  for (int node : index_->InRadius(p, radius_m)) {
    if (InCarGraph(graph_, node)) out.push_back(node);
  }
  return out;
}

std::optional<LatticeEdge> HybridPlanner::StartEdge(const Pose2& start, double start_road_1pm, int node) const {
  const LatticeNode& n = graph_.node(node);
  if (std::abs(WrapAngle(n.pose.yaw_rad - start.yaw_rad)) > config_.connect_max_heading_rad) return std::nullopt;
  const Vec2 d = n.pose.position() - start.position();
  LatticeEdge e;
  e.from = -1;
  e.to = node;
  e.kind = EdgeKind::kSample;
  if (d.norm() < 0.05 && std::abs(WrapAngle(n.pose.yaw_rad - start.yaw_rad)) < 0.05) {
    e.poses = {start, n.pose};
    e.curvature_1pm = {n.curvature_1pm, n.curvature_1pm};
    e.length_m = d.norm();
  } else {
    if (d.dot(start.heading()) <= 0.0) return std::nullopt;   // behind the vehicle
    DrivableCurve curve = HermiteCurve(start, n.pose, lattice_.curve_step_m);
    if (!(curve.max_abs_curvature_1pm <=
          StartConnectionCurvature(graph_, checker_->vehicle(), max_curvature_1pm_, start_road_1pm, node))) {
      return std::nullopt;
    }
    e.length_m = curve.length_m;
    e.poses = std::move(curve.poses);
    e.curvature_1pm = std::move(curve.curvature_1pm);
  }
  e.cost = e.length_m;
  e.lanes.assign(e.poses.size(), n.lane);
  return e;
}

void HybridPlanner::AddInvalid(int node, PlanState& st) {
  // Samples are drawn in a lane's frame: a park node (in a slot, off every lane) is no sampling centre.
  if (is_invalid_[node] || FramePoint(graph_.node(node)) < 0) return;
  is_invalid_[node] = 1;
  invalid_.push_back(node);
  if (st.result.trace) st.result.trace->invalid_nodes.push_back(graph_.node(node).pose);
}

int HybridPlanner::EdgeBlocker(const LatticeEdge& edge) const {
  if (const int hit = checker_->PathBlocker(edge.poses); hit >= 0) return hit;
  // The model samples an edge every edge_resolution_m; its own poses are points of the path too
  // (checked where an obstacle is within reach).
  for (std::size_t i = 1; i + 1 < edge.poses.size(); ++i) {
    if (!NearObstacle(edge.poses[i])) continue;
    if (const int hit = checker_->PoseBlocker(edge.poses[i]); hit >= 0) return hit;
  }
  return -1;
}

void HybridPlanner::BlockEdge(int ref, const LatticeEdge& edge, int blocker, PlanState& st) {
  ++st.result.edges_in_collision;
  st.blockers.push_back(blocker);
  AddInvalid(edge.to, st);
  if (ref >= 0) {
    AddInvalid(edge.from, st);
    graph_.DisableEdge(ref);
    st.disabled.push_back(ref);
  } else {
    st.connection_state[static_cast<std::size_t>(-1 - ref)] = 2;
  }
}

// Assembles the path of `refs` into `path` and returns -1 if the collision model finds it free as a
// whole; else the index of the first edge whose prefix of the path is not (prefixes fail
// monotonically, so a bisection finds it).
int HybridPlanner::FirstBlockedPrefix(const std::vector<int>& refs, const std::function<const LatticeEdge&(int)>& edge_of,
                                      PlanResult* path) const {
  std::vector<std::size_t> ends;   // path size after each edge
  for (int ref : refs) {
    AppendEdgeToPath(edge_of(ref), path);
    ends.push_back(path->path.size());
  }
  auto prefix_free = [&](std::size_t k) {
    std::vector<Pose2> poses;
    for (std::size_t i = 0; i < ends[k]; ++i) poses.push_back(path->path[i].pose);
    return checker_->IsPathFree(poses);
  };
  if (NearObstaclesFree(path->path) || prefix_free(ends.size() - 1)) return -1;
  std::size_t lo = 0, hi = ends.size() - 1;   // the first failing prefix is in [lo, hi]
  while (lo < hi) {
    const std::size_t mid = (lo + hi) / 2;
    if (prefix_free(mid)) lo = mid + 1;
    else hi = mid;
  }
  return static_cast<int>(lo);
}

// The collision model's check of the whole path (IsPathFree from its start) restricted to the stretches
// where the car's bounding circle can reach an obstacle's, which is where it can fail: each stretch is
// checked from the pose the whole-path check would check at the multiple of edge_resolution_m just
// before it (position interpolated linearly, yaw the shorter way, as the model does), so the poses
// checked are the whole-path check's. Far from every obstacle nothing can collide.
bool HybridPlanner::NearObstacle(const Pose2& p) const {
  const VehicleParams& car = checker_->vehicle();
  const double car_radius = 0.5 * std::hypot(car.length_m, car.width_m) + checker_->config().safety_margin_m;
  const double reach = car_radius + 1.6;   // plus the longest path segment (a lane's point spacing)
  const Vec2 c = p.Transform(car.rear_axle_to_centre_m(), 0.0);
  for (const Obstacle& o : checker_->obstacles()) {
    const double r = ShapeOf(o.kind) == ObstacleShape::kCylinder ? o.radius_m : 0.5 * std::hypot(o.length_m, o.width_m);
    if ((c - o.pose.position()).norm() <= r + reach) return true;
  }
  return false;
}

bool HybridPlanner::NearObstaclesFree(const std::vector<PathPoint>& path) const {
  const double step = checker_->config().edge_resolution_m;
  auto near = [&](const Pose2& p) { return NearObstacle(p); };
  const std::size_t n = path.size();
  for (std::size_t i = 0; i < n;) {
    if (!near(path[i].pose)) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end + 1 < n && near(path[end + 1].pose)) ++end;
    const std::size_t first = i > 0 ? i - 1 : 0, last = std::min(n - 1, end + 1);
    // The model's check pose at or before path[first]: k * step, interpolated on the segment before.
    const double s0 = step * std::floor(path[first].s_m / step + 1e-12);
    std::size_t j = first;
    while (j > 0 && path[j].s_m > s0) --j;
    std::vector<Pose2> poses;
    const Pose2& a = path[j].pose;
    if (j + 1 < n && path[j + 1].s_m > path[j].s_m && s0 > path[j].s_m) {
      const Pose2& b = path[j + 1].pose;
      const double t = (s0 - path[j].s_m) / (path[j + 1].s_m - path[j].s_m);
      poses.push_back({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m), WrapAngle(a.yaw_rad + t * WrapAngle(b.yaw_rad - a.yaw_rad))});
    } else {
      poses.push_back(a);
    }
    for (std::size_t k = j + 1; k <= last; ++k) poses.push_back(path[k].pose);
    if (!checker_->IsPathFree(poses)) return false;
    i = last + 1;
  }
  return true;
}

const LatticeEdge& HybridPlanner::EdgeOf(int ref, const PlanState& st) const {
  return ref >= 0 ? graph_.edge(ref) : st.connections[static_cast<std::size_t>(-1 - ref)];
}

bool HybridPlanner::TakeSolution(const std::vector<int>& refs, double cost, PlanState& st) {
  auto edge_of = [&](int ref) -> const LatticeEdge& { return EdgeOf(ref, st); };
  PlanResult candidate;
  // The whole path is checked as its user will check it: the model samples it every
  // edge_resolution_m from its start, not at each edge's own phase. Where that finds a collision
  // the edits below invalidate this search's tree, so the search starts over.
  const int bad = FirstBlockedPrefix(refs, edge_of, &candidate);
  if (bad >= 0) {
    // Free alone, blocked where the whole path's sampling phase meets it: no obstacle named.
    BlockEdge(refs[static_cast<std::size_t>(bad)], edge_of(refs[static_cast<std::size_t>(bad)]), -1, st);
    st.search_again = true;
    return false;
  }
  PlanResult& r = st.result;
  st.best_cost = cost;
  const bool through_samples = std::any_of(refs.begin(), refs.end(), [&](int ref) {
    return edge_of(ref).to >= lattice_nodes_ || (ref >= 0 && graph_.edge(ref).from >= lattice_nodes_);
  });
  st.bar = through_samples ? st.best_cost : st.best_cost * (1.0 - config_.lattice_preference);
  r.path = std::move(candidate.path);
  r.lane_changes = candidate.lane_changes;
  r.length_m = r.path.back().s_m;
  r.cost = st.best_cost;
  st.last_improvement_s = st.Elapsed();
  r.improvements.push_back({st.last_improvement_s, r.length_m, r.cost});
  return true;
}

// One forward search over the current graph (Algorithm 2, FindPath's inner loop). False when the
// budget ran out during it.
bool HybridPlanner::Search(PlanState& st) {
  const int n = graph_.num_nodes();
  std::vector<double> g(static_cast<std::size_t>(n), kInf);
  std::vector<int> parent(static_cast<std::size_t>(n), 0);
  std::vector<char> reached(static_cast<std::size_t>(n), 0);
  using Entry = std::tuple<double, double, int>;   // f, -g (deeper first on ties), edge ref
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  // Queue entries refer to graph edges (>= 0) or start connections (-1 - k).
  for (int k = 0; k < static_cast<int>(st.connections.size()); ++k) {
    const double h = tree_.cost_to_go(st.connections[k].to);
    if (st.connection_state[k] != 2 && h < kInf) queue.push({st.connections[k].cost + h, -st.connections[k].cost, -1 - k});
  }
  PlanResult& r = st.result;
  while (!queue.empty()) {
    if (st.OutOfTime()) return false;
    const auto [f, neg_g, ref] = queue.top();
    queue.pop();
    if (f >= st.bar) break;   // nothing left can improve the solution
    const LatticeEdge& edge = EdgeOf(ref, st);
    const int v = edge.to;
    if (reached[v] || (ref >= 0 && !edge.enabled)) continue;
    const double gv = -neg_g;
    if (ref < 0 && st.connection_state[static_cast<std::size_t>(-1 - ref)] == 0 &&
        !rules_.IsPathLegal(edge.poses, /*skip_first=*/true)) {
      st.connection_state[static_cast<std::size_t>(-1 - ref)] = 2;   // legality too is checked lazily
      ++st.illegal_connections;
      continue;
    }
    bool free = ref >= 0 ? st.edge_free[ref] != 0 : st.connection_state[static_cast<std::size_t>(-1 - ref)] == 1;
    int blocker = -1;
    if (!free) {
      blocker = EdgeBlocker(edge);
      free = blocker < 0;
      if (r.trace.has_value()) {
        const bool to_sample = graph_.node(v).source_map_point >= 0 || (edge.from >= 0 && graph_.node(edge.from).source_map_point >= 0);
        r.trace->edges_checked.push_back({edge.poses, !free, to_sample});
      }
    }
    if (!free) {
      BlockEdge(ref, edge, blocker, st);
      continue;
    }
    if (ref >= 0) st.edge_free[ref] = 1;
    else st.connection_state[static_cast<std::size_t>(-1 - ref)] = 1;
    reached[v] = 1;
    g[v] = gv;
    parent[v] = ref;
    ++r.expansions;
    if (tree_.is_destination(v) && gv + tree_.terminal_cost(v) < st.bar &&
        !TakeSolution(EdgeRefsTo(graph_, parent, v), gv + tree_.terminal_cost(v), st)) {
      return true;   // the graph changed under this search: st.search_again
    }
    for (int e : graph_.out_edges(v)) {
      const LatticeEdge& out = graph_.edge(e);
      if (!out.enabled || reached[out.to]) continue;
      const double ho = tree_.cost_to_go(out.to);
      if (ho < kInf) queue.push({gv + out.cost + ho, -(gv + out.cost), e});
    }
  }
  return true;
}

void HybridPlanner::AddSample(PlanState& st, const Sample& s) {
  const map::RoadMap& map = index_->map();
  LatticeNode node{s.pose, map.points[s.source_map_point].lane, -1, 0.0, s.source_map_point};
  const int id = graph_.AddNode(node);
  is_invalid_.push_back(0);
  tree_.OnNodeAdded(id);
  const Vec2 p = s.pose.position(), h = s.pose.heading();
  int connected = 0;
  for (int other : NodesNear(p, config_.sample_radius_m)) {
    if (connected >= config_.max_connections) break;
    const LatticeNode& o = graph_.node(other);
    const Vec2 d = o.pose.position() - p;
    if (d.norm() < 0.5) continue;
    if (std::abs(WrapAngle(o.pose.yaw_rad - s.pose.yaw_rad)) > config_.sample_max_heading_rad) continue;
    const bool ahead = d.dot(h) > 0.0 && d.dot(o.pose.heading()) > 0.0;
    const bool behind = d.dot(h) < 0.0 && d.dot(o.pose.heading()) < 0.0;
    if (!ahead && !behind) continue;
    const int from = ahead ? id : other, to = ahead ? other : id;
    DrivableCurve curve = HermiteCurve(graph_.node(from).pose, graph_.node(to).pose, lattice_.curve_step_m);
    if (!(curve.max_abs_curvature_1pm <= max_curvature_1pm_)) continue;
    const std::optional<int> lane_changes = rules_.LaneChanges(curve.poses);
    if (!lane_changes) continue;
    LatticeEdge e;
    e.from = from;
    e.to = to;
    e.kind = EdgeKind::kSample;
    e.length_m = curve.length_m;
    e.cost = curve.length_m + lattice_.lane_change_penalty_m * *lane_changes;
    e.poses = std::move(curve.poses);
    e.curvature_1pm = std::move(curve.curvature_1pm);
    for (std::size_t i = 0; i < e.poses.size(); ++i) {
      e.lanes.push_back(graph_.node(2 * i < e.poses.size() ? from : to).lane);
    }
    tree_.OnEdgeAdded(graph_.AddEdge(std::move(e)));
    st.edge_free.push_back(0);
    ++connected;
  }
  samples_->rtree.insert({BPoint(p.x(), p.y()), id});
  if ((p - st.start.position()).norm() <= config_.connect_radius_m) {
    if (std::optional<LatticeEdge> e = StartEdge(st.start, st.start_road_1pm, id)) {
      st.connections.push_back(std::move(*e));
      st.connection_state.push_back(0);
    }
  }
  ++st.result.samples_added;
  if (st.result.trace) st.result.trace->samples.push_back({s.pose, s.uniform, s.retracted});
}

// Algorithm 3, Sample: one batch of draws.
void HybridPlanner::SampleBatch(PlanState& st) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec2 goal = destination_pose_.pose.position();
  for (int i = 0; i < config_.samples_per_batch; ++i) {
    if (st.OutOfTime()) {
      st.out_of_time = true;
      return;
    }
    if (graph_.num_nodes() - lattice_nodes_ >= config_.max_samples) return;
    std::optional<Sample> s;
    if (invalid_.empty() || u(rng_) < config_.uniform_share) {
      s = sampler_.DrawUniform(rng_);
      if (s && st.best_cost < kInf) {
        const Vec2 p = s->pose.position();
        if ((p - st.start.position()).norm() + (p - goal).norm() > st.bar) s.reset();
      }
    } else {
      std::uniform_int_distribution<std::size_t> pick(0, invalid_.size() - 1);
      const LatticeNode& centre = graph_.node(invalid_[pick(rng_)]);
      s = sampler_.DrawGaussian(centre.pose, FramePoint(centre), rng_);
    }
    if (!s) {
      ++st.result.samples_rejected;
      if (st.result.trace) ++st.result.trace->samples_rejected;
      continue;
    }
    AddSample(st, *s);
  }
}

PlanResult HybridPlanner::DoPlan(const Pose2& start, const TerminationCondition& condition) {
  PlanState st;
  st.start = start;
  st.condition = &condition;
  st.t0 = condition.Now();
  const std::int64_t checks0 = checker_->pose_checks();
  if (config_.record_trace) st.result.trace.emplace();
  auto finish = [&](PlanStatus status, std::string message) {
    PlanResult& r = st.result;
    r.status = status;
    r.message = std::move(message);
    if (status != PlanStatus::kFound) {
      r.path.clear();
      r.length_m = r.cost = 0.0;
      r.lane_changes = 0;
    }
    r.collision_checks = checker_->pose_checks() - checks0;
    r.time_s = st.Elapsed();
    return std::move(st.result);
  };
  if (destination_.empty()) return finish(PlanStatus::kInvalidGoal, destination_error_);
  if (!checker_->IsPoseFree(start)) return finish(PlanStatus::kInvalidStart, "the start pose is in collision");
  st.start_road_1pm = StartRoadCurvature(*index_, start);
  for (int node : NodesNear(start.position(), config_.connect_radius_m)) {
    if (std::optional<LatticeEdge> e = StartEdge(start, st.start_road_1pm, node)) st.connections.push_back(std::move(*e));
  }
  st.connection_state.assign(st.connections.size(), 0);
  if (st.connections.empty()) {
    // Nothing reachable from here yet: sample around the nearest map point (the start may then be
    // joined through samples).
    AddInvalid(rules_.NearestPoint(start.position()), st);
  }
  st.edge_free.assign(static_cast<std::size_t>(graph_.num_edges()), 0);
  int batches = 0;
  std::string why;
  for (;;) {
    st.search_again = false;
    const bool in_time = Search(st);
    ++st.result.iterations;
    if (!st.disabled.empty()) {   // one repair for the edges this search found blocked
      tree_.OnEdgesDisabled(st.disabled);
      st.disabled.clear();
    }
    if (in_time && st.search_again) continue;
    const bool found = st.best_cost < kInf;
    if (!in_time || st.out_of_time) {
      why = "the time budget of " + FormatFigure(condition.budget_s) + " s ran out";
      break;
    }
    if (found && config_.stop_rule == HybridPlannerConfig::StopRule::kFirstSolution) {
      why = "first solution";
      break;
    }
    if (found && config_.stop_rule == HybridPlannerConfig::StopRule::kNoImprovement &&
        st.Elapsed() - st.last_improvement_s >= config_.no_improvement_s) {
      why = "no improvement for " + FormatFigure(config_.no_improvement_s) + " s";
      break;
    }
    if (config_.max_batches > 0 && batches >= config_.max_batches) {
      why = "the limit of " + std::to_string(config_.max_batches) + " sample batches";
      break;
    }
    if (graph_.num_nodes() - lattice_nodes_ >= config_.max_samples) {
      why = "the limit of " + std::to_string(config_.max_samples) + " samples";
      break;
    }
    SampleBatch(st);
    ++batches;
  }
  if (st.best_cost < kInf) {
    return finish(PlanStatus::kFound, "found (" + std::to_string(st.result.improvements.size()) +
                                          " solutions; stopped at " + why + ")");
  }
  return finish(PlanStatus::kNoPath, NoPathMessage(st, why));
}

// Why (plan_diagnosis.h): not joined, not reachable with the obstacles aside, or blocked.
std::string HybridPlanner::NoPathMessage(const PlanState& st, const std::string& why) const {
  std::vector<int> joined;
  for (const LatticeEdge& c : st.connections) joined.push_back(c.to);
  std::string diagnosis;
  if (joined.empty()) {
    diagnosis = "the start is not joined to the graph: no map point or sample within " +
                FormatFigure(config_.connect_radius_m) + " m ahead of it that a drivable curve reaches; " +
                NearestNodeNote(graph_, *index_, st.start);
  } else if (st.illegal_connections == static_cast<int>(joined.size())) {
    diagnosis = "the start is not joined to the graph: each of its " + std::to_string(joined.size()) +
                " connections crosses a line the map does not let a car cross or leaves the road; " +
                NearestNodeNote(graph_, *index_, st.start);
  } else if (!ReachesDestination(graph_, tree_, joined)) {
    diagnosis = OnEdgeNote(graph_, tree_, st.start, checker_->obstacles(), st.blockers);
    if (diagnosis.empty()) {
      diagnosis = "the destination is not reachable in the lane graph from the start, obstacles aside (the start joins " +
                  std::to_string(joined.size()) + " nodes)";
    }
  } else {
    diagnosis = BlockedNote(checker_->obstacles(), st.blockers);
  }
  return "no collision-free path found (" + diagnosis + "); stopped at " + why;
}

}  // namespace autopath::planning
