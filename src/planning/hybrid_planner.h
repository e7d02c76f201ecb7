// The aUToPath hybrid planner (paper section III-A, Algorithms 1-3; issue 5, item 1): a lattice search
// first, then focused free-space sampling on a graph that grows, with a reverse tree kept for the
// planner's lifetime.
//
// Plan(start, condition) runs, until the condition's time budget (planner.h) or the stop rule:
// 1. A forward A* from the start over the graph (lattice plus the samples so far) in order of cost plus
//    the reverse tree's cost-to-go, checking an edge for collision only when it is taken (lazy). An
//    edge found in collision is disabled in the graph at once and both its nodes are recorded as
//    invalid; the tree is repaired incrementally (LPA*-style, ReverseTree::OnEdgesDisabled) for all
//    the edges one search disabled, in one settle when that search ends. Within the search the
//    unrepaired cost-to-go is the exact cost-to-go of a supergraph, so it stays consistent and edges
//    still come out in order of optimality; the repair then serves the next searches and replans. The
//    search ends when the queue's best entry cannot improve the solution (Algorithm 1, "if the edge
//    may improve the solution"). The first iteration therefore searches the lattice alone and
//    exhaustively.
// 2. Sampling (Algorithm 3): `samples_per_batch` draws, each uniform over the drivable area with
//    probability `uniform_share` (always when nothing is invalid), else Gaussian around a random invalid
//    node (focused_sampler.h); once a solution exists a uniform draw that cannot lie on a shorter path
//    (|p - start| + |p - goal| > best cost) is dropped (informed sampling, Gammell et al. 2014).
//    Each kept sample becomes a node with the lane of the map point it was drawn around and is
//    connected (ConnectSample) to the samples, then the map points, within `sample_radius_m`, nearest
//    first, up to `max_connections` edges: when the heading difference is at most
//    `sample_max_heading_rad`, the other node lies ahead (edge out of the sample) or behind (edge into
//    it) along both headings, the HermiteCurve's radius is at least MinTurnRadius, and the curve is
//    legal by the map (map_rules.h). Its cost is its length plus the lattice's `lane_change_penalty_m`
//    for each lane change it makes (MapRules::LaneChanges): a path through samples pays for crossing a
//    lane line what the lattice's lane change pays, so on an open road the samples do not trade the
//    centreline for a path that weaves across the lanes to cut a bend by centimetres. The tree is updated (OnNodeAdded/OnEdgeAdded) and the next search
//    starts with a fresh queue.
// Start connection (fixes the lattice planner's limit): curves to every map point and sample within
// `connect_radius_m` ahead of the start, on any lane, heading within `connect_max_heading_rad`,
// radius at or above MinTurnRadius (or as StartConnectionCurvature allows on a tighter road), legal by
// the map (checked lazily, when the search takes the
// connection, like its collisions); a car mid lane change so reaches both lanes.
// Samples added later within that radius get a start connection too; if nothing connects at first,
// the nearest map point becomes a sampling centre, so the start can be joined through samples.
//
// Choices:
// - Preference for the lattice (`lattice_preference`, 0 in the paper's planner and the benches, 0.01 in
//   controllers/autopath.yaml): while the best solution is the lattice's own (no sample on it), a
//   solution through samples replaces it only when it costs at least that share less; once a path
//   through samples is the best, every improvement counts. With no obstacle on the road the uniform
//   samples otherwise trade the centreline, which the MPC tracks and whose curvature is smooth, for a
//   racing line through the bends a fraction of a percent shorter that the speed reference then
//   drives slower (demo_curve, seed 2: 0.6% shorter, its curvature kinks at the samples cut the speed
//   to 3.6 m/s and the run ran out of time). Where the lattice is blocked it has no solution to prefer.
// - Anytime: each improvement is reported with its time from the start of Plan. Status found with the
//   best path at the budget or at the stop rule (first solution; or no improvement for
//   `no_improvement_s` once a solution exists), no_path when the budget or the sample limit ends the
//   search without one, invalid_start / invalid_goal as the lattice planner's.
// - Persistence: samples, their edges and the disabled edges stay in the graph across Plan calls and
//   destinations (the obstacles are assumed static while a planner lives: make a new planner when they
//   change). Collision results of free edges are kept only within one Plan.
// - Determinism: one std::mt19937_64 seeded with `seed` when the planner is made; a plan's draws
//   depend only on the seed and the plans before it. The condition's clock can be replaced (tests);
//   with `max_batches` the amount of work does not depend on the clock.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "common/vehicle_params.h"
#include "map/map_index.h"
#include "planning/focused_sampler.h"
#include "planning/lattice_builder.h"
#include "planning/lattice_graph.h"
#include "planning/lattice_planner.h"
#include "planning/map_rules.h"
#include "planning/plan_result.h"
#include "planning/planner.h"
#include "planning/reverse_tree.h"

namespace autopath::planning {

struct HybridPlannerConfig {
  enum class StopRule { kBudget, kFirstSolution, kNoImprovement };

  StopRule stop_rule = StopRule::kNoImprovement;
  double no_improvement_s = 0.2;
  double lattice_preference = 0.0;   // in [0, 0.5): see "Choices" above
  double connect_radius_m = 12.0;
  double connect_max_heading_rad = 0.6;
  double sample_radius_m = 15.0;
  double sample_max_heading_rad = 0.5;
  int max_connections = 24;           // per sample
  int samples_per_batch = 40;
  double uniform_share = 0.1;
  int max_batches = 0;                // 0: no limit; else stop after this many sample batches
  int max_samples = 20000;            // over the planner's life
  std::uint64_t seed = 1;
  bool record_trace = false;
  FocusedSamplerConfig sampler;

  bool IsValid(std::string* error) const;
};

// The result's improvements, iterations, samples_added, samples_rejected and (with record_trace) trace
// are this planner's figures (plan_result.h).
class HybridPlanner final : public Planner {
 public:
  // `lattice` is copied (the planner edits its copy); `index` must index the lattice's map; index and
  // checker must outlive the planner. Throws std::invalid_argument if a config is not valid.
  HybridPlanner(const LatticeGraph& lattice, const map::MapIndex& index, const collision::CollisionChecker& checker,
                const VehicleParams& vehicle, const LatticeConfig& lattice_config, const HybridPlannerConfig& config);
  ~HybridPlanner() override;

  const LatticeGraph& graph() const { return graph_; }
  const ReverseTree& reverse_tree() const { return tree_; }
  const HybridPlannerConfig& config() const { return config_; }

 private:
  // Paper Algorithm 2, InitializeDestination: builds the reverse tree. False (and Plan then returns
  // invalid_goal with the message) when no map point qualifies or the goal is in collision.
  bool DoSetDestination(const Destination& destination, std::string* message) override;
  PlanResult DoPlan(const Pose2& start, const TerminationCondition& condition) override;

  struct PlanState;
  // The start connection to `node`; `start_road_1pm` is StartRoadCurvature(start) (lattice_planner.h).
  std::optional<LatticeEdge> StartEdge(const Pose2& start, double start_road_1pm, int node) const;
  std::vector<int> NodesNear(const Vec2& p, double radius_m) const;   // samples first, then map points
  bool Search(PlanState& st);
  // A search's edge ref: a graph edge (>= 0) or a start connection (-1 - k).
  const LatticeEdge& EdgeOf(int ref, const PlanState& st) const;
  // Takes the path of `refs` (cost `cost`) as the best solution when the collision model finds it free
  // as a whole; else blocks the edge where it is not, sets st.search_again and returns false.
  bool TakeSolution(const std::vector<int>& refs, double cost, PlanState& st);
  // Why a plan found no path (plan_diagnosis.h), and where it stopped (`why`).
  std::string NoPathMessage(const PlanState& st, const std::string& why) const;
  // The obstacle (index into the checker's) blocking `edge`, -1 when it is free.
  int EdgeBlocker(const LatticeEdge& edge) const;
  bool NearObstaclesFree(const std::vector<PathPoint>& path) const;
  // Whether the car's bounding circle at `p` can reach an obstacle's (with a path segment's slack).
  bool NearObstacle(const Pose2& p) const;
  void BlockEdge(int ref, const LatticeEdge& edge, int blocker, PlanState& st);
  int FirstBlockedPrefix(const std::vector<int>& refs, const std::function<const LatticeEdge&(int)>& edge_of,
                         PlanResult* path) const;
  void SampleBatch(PlanState& st);
  void AddSample(PlanState& st, const Sample& s);
  void AddInvalid(int node, PlanState& st);

  LatticeGraph graph_;
  int lattice_nodes_;                 // the lattice's nodes (map points, park nodes); samples follow
  ReverseTree tree_;
  const map::MapIndex* index_;
  const collision::CollisionChecker* checker_;
  LatticeConfig lattice_;
  HybridPlannerConfig config_;
  double max_curvature_1pm_;
  MapRules rules_;
  FocusedSampler sampler_;
  std::mt19937_64 rng_;
  struct SampleIndex;
  std::unique_ptr<SampleIndex> samples_;
  std::vector<int> invalid_;          // sampling centres, in the order found
  std::vector<char> is_invalid_;
  Destination destination_pose_;
  std::vector<std::pair<int, double>> destination_;
  std::string destination_error_ = "no destination set";
};

}  // namespace autopath::planning
