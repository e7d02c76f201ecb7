// The SCP corridor MPC (paper section III-C): one problem optimises a kinematically feasible
// trajectory and the commands that drive it inside the corridor of section III-B. Each SCP iteration
// solves the NLP of corridor_nlp.h with Ipopt (exact sparse derivatives, primal-dual warm start from
// the previous iterate) and then re-linearises the corridor about the new solution, so the next
// iteration uses the boundary points nearest it; k iterations, or fewer once the plan moves less than
// converged_tol_m when stop_when_converged is set. Receding horizon: the caller applies the first
// command; the rest of the solution, with its multipliers, shifted by the distance the car has
// travelled, warm-starts the next Solve.
//
// Choices where the paper is silent:
// - The corridor constrains the whole footprint rectangle (centred rear axle + centre_offset_m along
//   the heading): its support in each half-plane's normal direction (corridor_nlp.h) is kept
//   margin_m + buffer inside the boundary point nearest the rectangle, with the slack letting it into
//   the buffer at a linear cost. (A first version constrained the centre with the half width: on
//   MuJoCo the yawed chassis then grazed scenario B's barricade at 1 cm clearance.)
// - What the corridor is first linearised about is config first_linearization (mpc_config.h): the
//   warm start (the previous solution shifted; on a cold start, the cold guess, a rollout towards the
//   reference), the default, or, as the paper's section III-C, the planner's path at the reference's
//   stations ("the raw planner solution") every tick, Ipopt still starting from the warm start. Where
//   the first point lies beyond a hard edge, the recovery below moves the half-plane out to it.
// - Recovery from an infeasible start: where the linearisation point lies beyond a half-plane's hard
//   edge (gamma + buffer), that half-plane is moved out to pass through the point for this iteration
//   (counted in MpcIteration::relaxed_sides), so the NLP stays feasible and the slack cost pulls the
//   plan back in by up to the buffer per iteration. The reported violation is always measured against
//   the unrelaxed corridor.
// - The elastic slack (corridor_nlp.h) keeps every NLP solvable. A solution whose exact rectangle
//   (not the NLP's smoothed support, which overstates it by up to 0.04 m when the car is parallel to
//   a side) reaches beyond the hard edge (gamma + buffer; a side moved out for recovery, below, where
//   it was moved to) by more than kExcessTolerance_m plus the car's own excess now, in a stage the
//   car is committed to (those within a stop from the start speed at max_accel_mps2, plus two
//   steps), is a failed iteration (kInfeasible on the first, else the
//   previous iterate is kept), so the car never drives a plan that leaves the corridor where it
//   cannot stop first. Beyond, it is accepted: the pinch lies further than the car can go before
//   later ticks (or the stop governor, which stops before whatever blocks the path) see it again.
// - Violation of an iteration: the largest distance by which a footprint of its solution (the exact
//   rectangle) reaches beyond the hard edge (gamma + buffer) of the half-planes re-linearised about
//   that solution.
// - The start state is a parameter; its speed is clamped into [0, max_speed_mps] and its steering
//   angle into +-max_steer_rad so the bounds are satisfiable. Stopping (v -> 0) is the caller's job:
//   the spatial model needs v >= min_speed_mps > 0.
// - Warm-start shift: the start is projected on the previous trajectory, giving a fractional state
//   index tau (the car moves about 0.4 m of a 1 m step per 20 Hz tick); the primal and the
//   multipliers are shifted by tau, interpolated linearly between stages. Past the old horizon the
//   tail continues straight at constant speed and steering, with the last stage's multipliers. A start more than warm_start_max_offset_m
//   off the previous trajectory, or a failed previous tick, gives a cold start.
// - A warm start can fail where a cold one succeeds: seen at standstill on a perturbed root scenario,
//   where the previous tick's solution had relaxed half-planes (recovery, below) and its multipliers
//   left Ipopt at 100 iterations with a large dual infeasibility every other tick, and the car, its
//   command reset by each failure, never moved off. So a failed warm solve is retried cold at once.
// - The solver's time limit (max_solver_time_s, of the solving thread's CPU time, checked once an
//   Ipopt iteration by the NLP: corridor_mpc.cc replaces Ipopt 3.11's getrusage timing, a quarter of
//   a tick in perf) is the one decision that depends on time; it is set well above a normal solve so
//   results are reproducible.
//
// Ipopt is created and initialised once per CorridorMpc (Initialize(""), so no ipopt.opt is read); its
// options are set once there, but for the few that differ between a warm and a cold solve and the
// iteration limit, which are set when they change. One Ipopt algorithm (with its NLP adapter, KKT
// structure and scaling) is kept across SCP iterations and ticks and re-optimises
// (warm_start_same_structure) while what Ipopt built it from stays the same: the same warm or cold
// option set, the same corridor sides bounded, the same gradient-based scaling at the starting point
// (CorridorNlp::Structure), and a last solve that ended cleanly; otherwise a new one is built. That
// spares Ipopt's per-solve set-up (the adapter's spaces, the scaling, the algorithm's objects, the
// KKT triplet-to-CSR conversion: 8.5 % of a tick in perf alone), 17 % of autopath_bench_mpc's k = 4
// tick, and gives the bits a new algorithm gives (corridor_nlp_test). On scenario B about 94 % of
// the solves re-optimise; the others follow a switch between cold and warm, a corridor side that
// opened or closed, or a solve that ran out of iterations.
// Linear solver (config linear_solver): Eigen's simplicial LDL^T through Ipopt's custom-solver hook
// (eigen_ldlt_solver.h), or MUMPS; autopath_bench_mpc times both side by side. Not perturb_always_cd:
// regularising the constraint block in every iteration (which would spare LDL^T its failed first
// factorisation when it meets a zero pivot) made scenario B's first SCP iterations run out of
// iterations 36 times instead of 8 and the car graze the barricade. The other
// options are those of shared/MPC-IPOPT.md (sb yes, exact Hessian, mumps_mem_percent 5, and on
// warm solves warm_start_init_point with every push/frac 1e-6 and mu_init 1e-6), with two findings:
// mehrotra_algorithm is on for warm solves only (cold solves with it ran out of iterations on the
// infeasible-start and cut-corner cases), and never in the restoration phase
// (resto.mehrotra_algorithm no): Ipopt 3.11 segfaults in PDSearchDirCalculator::ComputeSearchDirection
// when the restoration phase runs with Mehrotra's algorithm. Solve never throws. Not thread-safe.
#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "common/geometry.h"
#include "corridor/corridor.h"
#include "mpc/mpc_config.h"

namespace autopath::mpc {

struct MpcState {
  Pose2 pose;                    // rear axle
  double speed_mps = 0.0;
  double steer_rad = 0.0;        // road-wheel angle psi
};

struct MpcInput {
  double accel_mps2 = 0.0;       // a
  double steer_step_rad = 0.0;   // delta psi over one step d
};

// One step of the reference: the pose the planner's path gives at s_0 + (k + 1) d (always given:
// it seeds a cold start), the speed reference, and whether the pose is a lane centreline to track
// (eq. (5)).
struct ReferencePoint {
  Pose2 pose;
  double speed_mps = 0.0;
  bool track = false;
};

// kMaxIterations: Ipopt ran out of iterations (max_solver_iterations); kTimeLimit: out of CPU time
// (max_solver_time_s; until issue 14 this was reported as kMaxIterations).
enum class MpcStatus { kSolved, kMaxIterations, kTimeLimit, kInfeasible, kSolverFailure, kInvalidInput };

// "solved", "max_iterations", "time_limit", "infeasible", "solver_failure", "invalid_input".
const char* ToString(MpcStatus status);

struct MpcIteration {
  std::string solver_status;     // Ipopt's return status
  int solver_iterations = 0;
  double solve_time_s = 0.0;
  double violation_m = 0.0;      // see the header comment
  double moved_m = 0.0;          // largest move of a trajectory point against the previous iterate
  int relaxed_sides = 0;         // half-planes moved out for recovery in this iteration
  double elastic_m = 0.0;        // the solution's largest elastic slack (corridor_nlp.h)
};

struct MpcResult {
  MpcStatus status = MpcStatus::kSolverFailure;
  std::string message;
  std::vector<MpcState> trajectory;             // N + 1 states, [0] the start
  std::vector<MpcInput> inputs;                 // N inputs, [0] the one to apply
  std::vector<corridor::CorridorStep> corridor; // the half-planes of the last accepted solve, per state 1..N
  std::vector<Pose2> centres;                   // footprint centre poses of states 1..N
  std::vector<Pose2> first_linearization;       // the rear-axle poses of states 1..N the first SCP
                                                // iteration linearised the corridor about
  double initial_violation_m = 0.0;             // violation of the first linearisation point
  std::vector<MpcIteration> iterations;         // every SCP iteration run, the failed one included
  bool converged = false;                       // stopped because the plan moved < converged_tol_m
  bool warm_started = false;
  bool retried_cold = false;                    // the warm start failed and the tick was solved again cold
  double solve_time_s = 0.0;                    // wall time of the whole Solve

  bool IsSolutionUsable() const { return status == MpcStatus::kSolved; }
  // The command to apply now: acceleration a_0 and the steering angle psi_1 = psi_0 + delta psi_0.
  double accel_command_mps2() const { return inputs.empty() ? 0.0 : inputs.front().accel_mps2; }
  double steer_command_rad() const { return trajectory.size() < 2 ? 0.0 : trajectory[1].steer_rad; }
};

class CorridorNlp;

// The rectangle the MPC constrains (corridor_nlp.h) and its centre pose for a rear-axle pose: the
// corridor about a plan, and the reference's lateral room (reference.h), are measured with them.
corridor::Footprint MpcFootprint(const MpcConfig& config);
Pose2 FootprintCentre(const MpcConfig& config, const Pose2& rear_axle);

class CorridorMpc {
 public:
  // Throws std::invalid_argument when `config` is not valid (the config layer validates it first).
  explicit CorridorMpc(const MpcConfig& config);
  ~CorridorMpc();
  CorridorMpc(CorridorMpc&&) noexcept;
  CorridorMpc& operator=(CorridorMpc&&) noexcept;

  // One tick. `previous_accel_mps2` is the acceleration applied since the last tick (for the jerk
  // limit); `reference` has horizon() points; `corridor` has its path set. When a warm-started solve
  // fails, the tick is solved again from a cold start (retried_cold; both solves' iterations and time
  // are reported). Never throws.
  MpcResult Solve(const MpcState& start, double previous_accel_mps2, const std::vector<ReferencePoint>& reference,
                  const corridor::Corridor& corridor);

  // Forgets the warm start (a new plan, a reset).
  void ResetWarmStart();

  // A real-time stack's wall-clock budget for one Solve (0, the default: none). Once it is spent the
  // SCP loop stops and keeps the last accepted iterate ("stopped at the tick budget"), and a failed
  // warm start is not retried cold in the same tick (the next tick starts cold: a failed tick keeps
  // no warm start). On the car a tick so never holds the command past its period; in simulation no
  // budget is set, so runs are reproducible, and the tick's cost is charged as its command latency
  // (sim/runner.h) and reported.
  void SetTickBudget(double seconds) { tick_budget_s_ = seconds; }

  const MpcConfig& config() const { return config_; }
  int horizon() const { return config_.horizon; }

  static constexpr double kWarmStartMaxOffsetM = 2.0;
  // A committed stage may reach this much further beyond the hard edge than the car is now.
  static constexpr double kExcessTolerance_m = 1e-3;

 private:
  struct Solver;
  // `t_tick` is when the tick's Solve began (for the tick budget).
  MpcResult SolveOnce(const MpcState& start, double previous_accel_mps2, const std::vector<ReferencePoint>& reference,
                      const corridor::Corridor& corridor, std::chrono::steady_clock::time_point t_tick);
  bool BudgetSpent(std::chrono::steady_clock::time_point t_tick) const;
  // Why the inputs cannot be solved ("": they can).
  std::string CheckInput(const MpcState& start, double previous_accel_mps2, const std::vector<ReferencePoint>& reference,
                         const corridor::Corridor& corridor) const;
  // Fills the NLP's start, reference and starting point (the warm start shifted, or a cold guess);
  // returns the start state as solved (speed and steering clamped, heading unwrapped).
  MpcState SetUpProblem(const MpcState& start, double previous_accel_mps2, const std::vector<ReferencePoint>& reference,
                        bool* warm_started);
  // The SCP loop from the NLP's starting point, into `result`.
  // The first SCP iteration's linearisation point (config first_linearization), as stage variables of
  // which x, y and theta are read: `x0` (the previous solution shifted), or it with the reference poses
  // (the planner's path); recorded in result->first_linearization.
  std::vector<double> FirstLinearizationPoint(const std::vector<double>& x0, const std::vector<ReferencePoint>& reference,
                                              MpcResult* result) const;
  void RunScp(const MpcState& start, const std::vector<ReferencePoint>& reference, const corridor::Corridor& corridor,
              std::chrono::steady_clock::time_point t_tick, MpcResult* result);
  // Sets the NLP's half-planes from `steps` (linearised about `at`, whose footprint centres are
  // `centres`), moving out for recovery those `at` lies beyond; returns how many were moved.
  int SetHalfPlanes(const std::vector<corridor::CorridorStep>& steps, const std::vector<Pose2>& centres,
                    const std::vector<double>& at);
  // One Ipopt solve of the NLP as set up, recorded in `record`; a solution that leaves the corridor
  // where the car is committed is kInfeasible.
  MpcStatus SolveNlp(int max_iterations, const MpcState& start, double start_excess_m, MpcIteration* record);
  // Where a solution `z` takes the car's exact rectangle beyond the hard edge (gamma + buffer) of the
  // half-planes it was solved with (a side moved out for recovery where it was moved to) by more than
  // the car's own excess `start_excess_m` now, in a stage the car is committed to (see the header):
  // the first such stage (-1: none) and by how much; and the solution's largest elastic slack.
  struct Excess {
    double elastic_m = 0.0;
    int committed_stage = -1;
    double beyond_m = 0.0;
  };
  Excess CommittedExcess(const std::vector<double>& z, double start_speed_mps, double start_excess_m) const;
  void ColdGuess(const MpcState& start, const std::vector<ReferencePoint>& reference);
  bool ShiftWarmStart(const MpcState& start);
  std::vector<Pose2> Centres(const std::vector<double>& z) const;
  double Violation(const std::vector<Pose2>& centres, const std::vector<corridor::CorridorStep>& steps) const;
  double Moved(const std::vector<double>& a, const std::vector<double>& b) const;
  void Fill(const std::vector<double>& z, const MpcState& start, MpcResult* result) const;

  MpcConfig config_;
  double tick_budget_s_ = 0.0;
  std::unique_ptr<Solver> solver_;
  // Whether the last accepted solution and its multipliers (Solver::warm) warm-start the next tick.
  bool have_warm_ = false;
  std::vector<Vec2> warm_positions_;            // rear-axle positions of states 0..N
};

}  // namespace autopath::mpc
