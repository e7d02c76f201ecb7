#include "mpc/corridor_mpc.h"

#include <IpAlgBuilder.hpp>
#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpStdAugSystemSolver.hpp>
#include <IpTNLPAdapter.hpp>
#include <IpTSymLinearSolver.hpp>
#include <IpUtils.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <exception>
#include <stdexcept>

#include "mpc/corridor_nlp.h"
#include "mpc/eigen_ldlt_solver.h"

// Ipopt 3.11 times every task it runs (each function evaluation, each linear solve, the convergence
// check) with Ipopt::CpuTime and Ipopt::SysTime, two getrusage(RUSAGE_SELF) calls each, whatever the
// options (print_timing_statistics only chooses whether the totals are printed; 3.11 has no
// timing_statistics option). perf on autopath_bench_mpc put a quarter of a tick in those system calls
// (issue 17). libipopt calls both through its PLT, so these definitions, linked into the program,
// take their place for every Ipopt solve in it: the timing statistics read 0, and the one decision
// Ipopt took on them, max_cpu_time, is the NLP's own check instead (CorridorNlp::LimitCpuTime, at
// most one clock read an iteration, on the solving thread's CPU time rather than the whole process's).
// corridor_mpc_test checks that they are in force.
namespace Ipopt {
Number CpuTime() { return 0.0; }
Number SysTime() { return 0.0; }
}  // namespace Ipopt

namespace autopath::mpc {
namespace {

using Clock = std::chrono::steady_clock;
using V = CorridorNlp;

double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

// One step of the NLP's model (corridor_nlp.h) from (x, y, theta) with the step's steering angle psi:
// the heading turns by d tan(psi) / L and the position advances d along the step's mean heading.
struct StepEnd {
  double x, y, theta;
};
StepEnd ModelStep(double x, double y, double theta, double psi, double d, double L) {
  const double theta_next = theta + d * std::tan(psi) / L;
  const double mid = 0.5 * (theta + theta_next);
  return {x + d * std::cos(mid), y + d * std::sin(mid), theta_next};
}

const char* IpoptStatusName(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "Solve_Succeeded";
    case Ipopt::Solved_To_Acceptable_Level: return "Solved_To_Acceptable_Level";
    case Ipopt::Infeasible_Problem_Detected: return "Infeasible_Problem_Detected";
    case Ipopt::Search_Direction_Becomes_Too_Small: return "Search_Direction_Becomes_Too_Small";
    case Ipopt::Diverging_Iterates: return "Diverging_Iterates";
    case Ipopt::User_Requested_Stop: return "User_Requested_Stop";
    case Ipopt::Feasible_Point_Found: return "Feasible_Point_Found";
    case Ipopt::Maximum_Iterations_Exceeded: return "Maximum_Iterations_Exceeded";
    case Ipopt::Restoration_Failed: return "Restoration_Failed";
    case Ipopt::Error_In_Step_Computation: return "Error_In_Step_Computation";
    case Ipopt::Maximum_CpuTime_Exceeded: return "Maximum_CpuTime_Exceeded";
    case Ipopt::Not_Enough_Degrees_Of_Freedom: return "Not_Enough_Degrees_Of_Freedom";
    case Ipopt::Invalid_Problem_Definition: return "Invalid_Problem_Definition";
    case Ipopt::Invalid_Option: return "Invalid_Option";
    case Ipopt::Invalid_Number_Detected: return "Invalid_Number_Detected";
    case Ipopt::Unrecoverable_Exception: return "Unrecoverable_Exception";
    case Ipopt::NonIpopt_Exception_Thrown: return "NonIpopt_Exception_Thrown";
    case Ipopt::Insufficient_Memory: return "Insufficient_Memory";
    case Ipopt::Internal_Error: return "Internal_Error";
  }
  return "unknown";
}

MpcStatus StatusOf(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
    case Ipopt::Solved_To_Acceptable_Level: return MpcStatus::kSolved;
    case Ipopt::Maximum_Iterations_Exceeded: return MpcStatus::kMaxIterations;
    case Ipopt::Maximum_CpuTime_Exceeded: return MpcStatus::kTimeLimit;
    case Ipopt::Infeasible_Problem_Detected:
    case Ipopt::Restoration_Failed: return MpcStatus::kInfeasible;
    default: return MpcStatus::kSolverFailure;
  }
}

bool Finite(const MpcState& s) {
  return std::isfinite(s.pose.x_m) && std::isfinite(s.pose.y_m) && std::isfinite(s.pose.yaw_rad) &&
         std::isfinite(s.speed_mps) && std::isfinite(s.steer_rad);
}

// When the plan `z` reaches each stage, from `start_speed_mps` (issue 16, item 2: the corridor places
// the moving items' predictions there): each step of `step_m` at the mean of its two speeds, at least
// kMinStepSpeed_mps (a standing plan's times run past the prediction horizon, where the corridor caps
// them). Empty when `corridor` has no moving items.
std::vector<double> StepTimes(const corridor::Corridor& corridor, const std::vector<double>& z, int horizon,
                              double step_m, double start_speed_mps) {
  constexpr double kMinStepSpeed_mps = 0.1;
  if (!corridor.has_moving()) return {};
  std::vector<double> t(horizon);
  double before = start_speed_mps, at = 0.0;
  for (int k = 0; k < horizon; ++k) {
    const double v = z[V::kStageVars * k + V::kV];
    at += step_m / std::max(0.5 * (before + v), kMinStepSpeed_mps);
    t[k] = at;
    before = v;
  }
  return t;
}

}  // namespace

const char* ToString(MpcStatus status) {
  switch (status) {
    case MpcStatus::kSolved: return "solved";
    case MpcStatus::kMaxIterations: return "max_iterations";
    case MpcStatus::kTimeLimit: return "time_limit";
    case MpcStatus::kInfeasible: return "infeasible";
    case MpcStatus::kSolverFailure: return "solver_failure";
    case MpcStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

struct CorridorMpc::Solver {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<CorridorNlp> nlp;
  // With the Eigen LDL^T solver: the builder that hands it to every solve's algorithm (one solver
  // object for the MPC's lifetime, so its symbolic analysis carries over between solves). With MUMPS:
  // null until the first solve makes Ipopt's default builder.
  Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder;
  // The last accepted solution and its multipliers (the warm start of the next tick).
  PrimalDual warm;
  // The options of the last Configure (-1: none yet).
  int configured_warm = -1;
  int configured_max_iter = -1;

  // The options that differ between a solve from a primal-dual warm start and a cold one, and the
  // iteration limit; set only when they change (the rest are set once, in the constructor).
  void Configure(bool warm_start, int max_iterations) {
    Ipopt::OptionsList& o = *app->Options();
    if (max_iterations != configured_max_iter) o.SetIntegerValue("max_iter", max_iterations);
    configured_max_iter = max_iterations;
    if (static_cast<int>(warm_start) == configured_warm) return;
    configured_warm = warm_start;
    o.SetStringValue("warm_start_init_point", warm_start ? "yes" : "no");
    o.SetStringValue("mehrotra_algorithm", warm_start ? "yes" : "no");
    o.SetNumericValue("mu_init", warm_start ? 1e-6 : 0.1);
  }

  // One Ipopt solve of `nlp` within `cpu_s` of the calling thread's CPU time. Re-optimises with the
  // algorithm of the last solve (warm_start_same_structure) when that ended cleanly and was built for
  // the same structure (CorridorNlp::Structure) and the same warm/cold option set (mehrotra_algorithm
  // chooses the algorithm's parts); otherwise builds a new one.
  Ipopt::ApplicationReturnStatus Optimize(double cpu_s) {
    nlp->LimitCpuTime(cpu_s);
    CorridorNlp::Structure structure = nlp->StructureAtStart(kScalingMaxGradient);
    const bool reuse = reusable && built_warm == nlp->warm && structure == built;
    if (reuse != same_structure_set) {
      app->Options()->SetStringValue("warm_start_same_structure", reuse ? "yes" : "no");
      same_structure_set = reuse;
    }
    Ipopt::ApplicationReturnStatus status;
    if (reuse) {
      status = app->ReOptimizeNLP(adapter);
    } else {
      adapter = new Ipopt::TNLPAdapter(Ipopt::GetRawPtr(nlp), Ipopt::ConstPtr(app->Jnlst()));
      built = std::move(structure);
      built_warm = nlp->warm;
      status = app->OptimizeNLP(adapter, builder);
    }
    reusable = !nlp->out_of_time && (status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level);
    return nlp->out_of_time ? Ipopt::Maximum_CpuTime_Exceeded : status;
  }

  // Ipopt's nlp_scaling_max_gradient, set in the constructor.
  static constexpr double kScalingMaxGradient = 100.0;
  // The adapter and what the algorithm of the last OptimizeNLP was built for; whether its last solve
  // ended cleanly (then it may re-optimise).
  Ipopt::SmartPtr<Ipopt::NLP> adapter;
  CorridorNlp::Structure built;
  bool built_warm = false;
  bool reusable = false;
  bool same_structure_set = false;
};

CorridorMpc::CorridorMpc(const MpcConfig& config) : config_(config) {
  std::string error;
  if (!config_.IsValid(&error)) throw std::invalid_argument(error);
  solver_ = std::make_unique<Solver>();
  solver_->nlp = new CorridorNlp(config_);
  solver_->app = IpoptApplicationFactory();
  Ipopt::OptionsList& o = *solver_->app->Options();
  const bool eigen = config_.linear_solver == LinearSolver::kEigenLdlt;
  if (eigen) {
    Ipopt::SmartPtr<Ipopt::SymLinearSolver> linear = new Ipopt::TSymLinearSolver(new EigenLdltSolver(), nullptr);
    solver_->builder = new Ipopt::AlgorithmBuilder(new Ipopt::StdAugSystemSolver(*linear));
  }
  bool options_ok = o.SetStringValue("sb", "yes") && o.SetIntegerValue("print_level", 0) &&
                    o.SetStringValue("hessian_approximation", "exact") &&
                    o.SetStringValue("linear_solver", eigen ? "custom" : "mumps") &&
                    o.SetIntegerValue("mumps_mem_percent", 5) && o.SetStringValue("resto.mehrotra_algorithm", "no") &&
                    o.SetNumericValue("nlp_scaling_max_gradient", Solver::kScalingMaxGradient);
  // Used by warm solves only (warm_start_init_point yes).
  for (const char* name : {"warm_start_bound_push", "warm_start_mult_bound_push", "warm_start_bound_frac",
                           "warm_start_slack_bound_push", "warm_start_slack_bound_frac"}) {
    options_ok = options_ok && o.SetNumericValue(name, 1e-6);
  }
  if (!options_ok) throw std::runtime_error("Ipopt refused an option");
  if (solver_->app->Initialize("") != Ipopt::Solve_Succeeded) {
    throw std::runtime_error("Ipopt failed to initialise");
  }
}

CorridorMpc::~CorridorMpc() = default;
CorridorMpc::CorridorMpc(CorridorMpc&&) noexcept = default;
CorridorMpc& CorridorMpc::operator=(CorridorMpc&&) noexcept = default;

void CorridorMpc::ResetWarmStart() { have_warm_ = false; }

Pose2 FootprintCentre(const MpcConfig& config, const Pose2& rear_axle) {
  const Vec2 c = rear_axle.Transform(config.centre_offset_m, 0.0);
  return {c.x(), c.y(), rear_axle.yaw_rad};
}

corridor::Footprint MpcFootprint(const MpcConfig& config) { return {config.half_length_m, config.half_width_m}; }

std::vector<Pose2> CorridorMpc::Centres(const std::vector<double>& z) const {
  std::vector<Pose2> c(config_.horizon);
  for (int k = 0; k < config_.horizon; ++k) {
    const double* s = z.data() + V::kStageVars * k;
    c[k] = FootprintCentre(config_, {s[V::kX], s[V::kY], s[V::kTheta]});
  }
  return c;
}

double CorridorMpc::Violation(const std::vector<Pose2>& centres, const std::vector<corridor::CorridorStep>& steps) const {
  double worst = 0.0;
  const corridor::Footprint fp = MpcFootprint(config_);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    worst = std::max({worst, corridor::FootprintExcess(steps[k].left, centres[k], fp) - config_.buffer_m,
                      corridor::FootprintExcess(steps[k].right, centres[k], fp) - config_.buffer_m});
  }
  return worst;
}

double CorridorMpc::Moved(const std::vector<double>& a, const std::vector<double>& b) const {
  double worst = 0.0;
  for (int k = 0; k < config_.horizon; ++k) {
    const int i = V::kStageVars * k;
    worst = std::max(worst, std::hypot(a[i + V::kX] - b[i + V::kX], a[i + V::kY] - b[i + V::kY]));
  }
  return worst;
}

void CorridorMpc::ColdGuess(const MpcState& start, const std::vector<ReferencePoint>& reference) {
  // A rollout of the model from the start that steers (pure pursuit, kLookaheadSteps ahead) towards
  // the reference, within the bounds: dynamically consistent, so the first linearisation is about
  // states the car can reach.
  constexpr int kLookaheadSteps = 5;
  CorridorNlp& nlp = *solver_->nlp;
  const double d = config_.step_m, L = config_.wheelbase_m;
  double x = start.pose.x_m, y = start.pose.y_m, th = start.pose.yaw_rad, v = start.speed_mps, psi = start.steer_rad;
  for (int k = 0; k < config_.horizon; ++k) {
    double* s = nlp.x0.data() + V::kStageVars * k;
    const ReferencePoint& r = reference[std::min(k + kLookaheadSteps, config_.horizon - 1)];
    const Vec2 to_target = r.pose.position() - Vec2(x, y);
    const double alpha = WrapAngle(std::atan2(to_target.y(), to_target.x()) - th);
    const double psi_want = std::atan(2.0 * L * std::sin(alpha) / std::max(to_target.norm(), d));
    const double v_lo = std::sqrt(std::max(config_.min_speed_mps * config_.min_speed_mps,
                                           v * v - config_.max_accel_mps2 * d));
    const double v_hi = std::sqrt(v * v + config_.max_accel_mps2 * d);
    const double v_next =
        std::clamp(std::clamp(reference[k].speed_mps, v_lo, v_hi), config_.min_speed_mps, config_.max_speed_mps);
    const double psi_lat = std::atan(config_.max_lat_accel_mps2 * L / (v_next * v_next));
    const double psi_max = std::min(config_.max_steer_rad, psi_lat);
    const double psi_next = std::clamp(std::clamp(psi_want, psi - config_.max_steer_step_rad, psi + config_.max_steer_step_rad),
                                       -psi_max, psi_max);
    const StepEnd next = ModelStep(x, y, th, psi_next, d, L);
    s[V::kA] = std::clamp((v_next * v_next - v * v) / (2.0 * d), -config_.max_accel_mps2, config_.max_accel_mps2);
    s[V::kDpsi] = psi_next - psi;
    s[V::kX] = next.x;
    s[V::kY] = next.y;
    s[V::kTheta] = next.theta;
    s[V::kV] = v_next;
    s[V::kPsi] = psi_next;
    s[V::kSigmaL] = 0.0;
    s[V::kSigmaR] = 0.0;
    s[V::kElasticL] = 0.0;
    s[V::kElasticR] = 0.0;
    x = next.x;
    y = next.y;
    th = next.theta;
    v = v_next;
    psi = psi_next;
  }
  std::fill(nlp.z_l0.begin(), nlp.z_l0.end(), 0.0);
  std::fill(nlp.z_u0.begin(), nlp.z_u0.end(), 0.0);
  std::fill(nlp.lambda0.begin(), nlp.lambda0.end(), 0.0);
  nlp.warm = false;
}

bool CorridorMpc::ShiftWarmStart(const MpcState& start) {
  // Where the start lies along the previous trajectory, as a fractional state index tau.
  const int N = config_.horizon;
  double tau = 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int j = 0; j < N; ++j) {
    const Vec2 a = warm_positions_[j], ab = warm_positions_[j + 1] - a;
    const double t = ab.squaredNorm() > 0.0 ? std::clamp((start.pose.position() - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0)
                                            : 0.0;
    const double dist = (a + t * ab - start.pose.position()).norm();
    if (dist < best) {
      best = dist;
      tau = j + t;
    }
  }
  if (best > kWarmStartMaxOffsetM || tau > N - 2) return false;
  CorridorNlp& nlp = *solver_->nlp;
  const int j0 = static_cast<int>(tau);
  const double th_ref = j0 == 0 ? nlp.start[2] : solver_->warm.x[V::kStageVars * (j0 - 1) + V::kTheta];
  if (std::abs(WrapAngle(start.pose.yaw_rad - th_ref)) > 0.5) return false;
  const double d = config_.step_m, L = config_.wheelbase_m;
  // New stage k is old stage k + tau, interpolated (primal and multipliers alike); past the old
  // horizon, one straight step more at constant speed and steering with the last multipliers.
  const auto blend = [&](const std::vector<double>& from, std::vector<double>* to, int width) {
    for (int k = 0; k < N; ++k) {
      const double i = k + tau;
      const int lo = std::min(static_cast<int>(i), N - 1), hi = std::min(lo + 1, N - 1);
      const double f = std::clamp(i - lo, 0.0, 1.0);
      for (int e = 0; e < width; ++e) {
        (*to)[width * k + e] = (1.0 - f) * from[width * lo + e] + f * from[width * hi + e];
      }
    }
  };
  blend(solver_->warm.x, &nlp.x0, V::kStageVars);
  blend(solver_->warm.z_l, &nlp.z_l0, V::kStageVars);
  blend(solver_->warm.z_u, &nlp.z_u0, V::kStageVars);
  blend(solver_->warm.lambda, &nlp.lambda0, V::kStageCons);
  for (int k = 0; k < N; ++k) {
    if (k + tau <= N - 1) continue;
    double* s = nlp.x0.data() + V::kStageVars * k;
    const double* p = s - V::kStageVars;
    s[V::kA] = 0.0;
    s[V::kDpsi] = 0.0;
    const StepEnd next = ModelStep(p[V::kX], p[V::kY], p[V::kTheta], p[V::kPsi], d, L);
    s[V::kX] = next.x;
    s[V::kY] = next.y;
    s[V::kTheta] = next.theta;
    s[V::kV] = p[V::kV];
    s[V::kPsi] = p[V::kPsi];
  }
  nlp.warm = true;
  return true;
}

void CorridorMpc::Fill(const std::vector<double>& z, const MpcState& start, MpcResult* result) const {
  const int N = config_.horizon;
  result->trajectory.assign(N + 1, MpcState{});
  result->inputs.assign(N, MpcInput{});
  result->trajectory[0] = start;
  result->trajectory[0].pose.yaw_rad = WrapAngle(start.pose.yaw_rad);
  for (int k = 0; k < N; ++k) {
    const double* s = z.data() + V::kStageVars * k;
    result->inputs[k] = {s[V::kA], s[V::kDpsi]};
    result->trajectory[k + 1] = {Pose2{s[V::kX], s[V::kY], WrapAngle(s[V::kTheta])}, s[V::kV], s[V::kPsi]};
  }
}

CorridorMpc::Excess CorridorMpc::CommittedExcess(const std::vector<double>& z, double start_speed_mps,
                                                 double start_excess_m) const {
  // The stages within a stop at the MPC's deceleration bound from the start speed, two more for the
  // tick's motion and the stop's ramp.
  const double stop_m = start_speed_mps * start_speed_mps / (2.0 * config_.max_accel_mps2);
  const int committed = std::min(config_.horizon, static_cast<int>(std::ceil(stop_m / config_.step_m)) + 2);
  const std::vector<Pose2> centres = Centres(z);
  const corridor::Footprint fp = MpcFootprint(config_);
  Excess e;
  for (int k = 0; k < config_.horizon; ++k) {
    const double* s = z.data() + V::kStageVars * k;
    e.elastic_m = std::max({e.elastic_m, s[V::kElasticL], s[V::kElasticR]});
    if (k >= committed || e.committed_stage >= 0) continue;
    // Against the half-planes as solved (a side moved out for recovery counts where it was moved to).
    const CorridorNlp::Stage& st = solver_->nlp->stages[k];
    const auto excess = [&](double alpha, double beta, double gamma) {
      return corridor::FootprintExcess({std::isfinite(gamma), alpha, beta, gamma}, centres[k], fp);
    };
    const double beyond = std::max(excess(st.alpha_l, st.beta_l, st.gamma_l), excess(st.alpha_r, st.beta_r, st.gamma_r)) -
                          config_.buffer_m;
    if (beyond > start_excess_m + kExcessTolerance_m) {
      e.committed_stage = k;
      e.beyond_m = beyond;
    }
  }
  return e;
}

bool CorridorMpc::BudgetSpent(Clock::time_point t_tick) const {
  return tick_budget_s_ > 0.0 && Seconds(t_tick) >= tick_budget_s_;
}

MpcResult CorridorMpc::Solve(const MpcState& start, double previous_accel_mps2,
                             const std::vector<ReferencePoint>& reference, const corridor::Corridor& corridor) {
  const auto t_tick = Clock::now();
  MpcResult result = SolveOnce(start, previous_accel_mps2, reference, corridor, t_tick);
  if (!result.warm_started || result.IsSolutionUsable() || result.status == MpcStatus::kInvalidInput) return result;
  if (BudgetSpent(t_tick)) {
    result.message += "; the tick budget is spent: the next tick starts cold";
    return result;
  }
  // A warm start that did not solve: the same tick again from a cold start.
  ResetWarmStart();
  MpcResult cold = SolveOnce(start, previous_accel_mps2, reference, corridor, t_tick);
  cold.message = "warm start failed (" + result.message + "); cold start: " + cold.message;
  cold.retried_cold = true;
  cold.solve_time_s += result.solve_time_s;
  cold.iterations.insert(cold.iterations.begin(), result.iterations.begin(), result.iterations.end());
  return cold;
}

std::string CorridorMpc::CheckInput(const MpcState& start, double previous_accel_mps2,
                                    const std::vector<ReferencePoint>& reference,
                                    const corridor::Corridor& corridor) const {
  if (!corridor.has_path()) return "the corridor has no path";
  if (static_cast<int>(reference.size()) != config_.horizon) {
    return "the reference has " + std::to_string(reference.size()) + " points, the horizon is " +
           std::to_string(config_.horizon);
  }
  if (!Finite(start) || !std::isfinite(previous_accel_mps2)) return "the start state is not finite";
  for (const ReferencePoint& r : reference) {
    if (!std::isfinite(r.pose.x_m) || !std::isfinite(r.pose.y_m) || !std::isfinite(r.pose.yaw_rad) ||
        !std::isfinite(r.speed_mps)) {
      return "the reference is not finite";
    }
  }
  return "";
}

MpcState CorridorMpc::SetUpProblem(const MpcState& start_in, double previous_accel_mps2,
                                   const std::vector<ReferencePoint>& reference, bool* warm_started) {
  CorridorNlp& nlp = *solver_->nlp;
  MpcState start = start_in;
  start.speed_mps = std::clamp(start.speed_mps, 0.0, config_.max_speed_mps);
  start.steer_rad = std::clamp(start.steer_rad, -config_.max_steer_rad, config_.max_steer_rad);
  *warm_started = have_warm_ && ShiftWarmStart(start);
  if (*warm_started) {
    // Keep the heading continuous with the (unwrapped) warm start.
    const double th_next = nlp.x0[V::kTheta];
    start.pose.yaw_rad = th_next + WrapAngle(start.pose.yaw_rad - th_next);
  } else {
    ColdGuess(start, reference);
  }
  nlp.start[0] = start.pose.x_m;
  nlp.start[1] = start.pose.y_m;
  nlp.start[2] = start.pose.yaw_rad;
  nlp.start[3] = start.speed_mps;
  nlp.start[4] = start.steer_rad;
  nlp.previous_accel = std::clamp(previous_accel_mps2, -config_.max_accel_mps2, config_.max_accel_mps2);
  for (int k = 0; k < config_.horizon; ++k) {
    CorridorNlp::Stage& s = nlp.stages[k];
    s.x_ref = reference[k].pose.x_m;
    s.y_ref = reference[k].pose.y_m;
    s.v_ref = std::clamp(reference[k].speed_mps, config_.min_speed_mps, config_.max_speed_mps);
    s.track = reference[k].track;
  }
  return start;
}

int CorridorMpc::SetHalfPlanes(const std::vector<corridor::CorridorStep>& steps, const std::vector<Pose2>& centres,
                               const std::vector<double>& at) {
  const corridor::Footprint fp = MpcFootprint(config_);
  int relaxed = 0;
  for (int k = 0; k < config_.horizon; ++k) {
    CorridorNlp::Stage& s = solver_->nlp->stages[k];
    const auto set = [&](const corridor::HalfPlane& h, double* alpha, double* beta, double* gamma) {
      *alpha = h.alpha;
      *beta = h.beta;
      *gamma = h.gamma;
      if (h.active && corridor::FootprintExcess(h, centres[k], fp) > config_.buffer_m) {
        const double* z = at.data() + V::kStageVars * k;
        *gamma = CorridorNlp::Support(config_, h.alpha, h.beta, z[V::kX], z[V::kY], z[V::kTheta]) - config_.buffer_m;
        ++relaxed;
      }
    };
    set(steps[k].left, &s.alpha_l, &s.beta_l, &s.gamma_l);
    set(steps[k].right, &s.alpha_r, &s.beta_r, &s.gamma_r);
  }
  return relaxed;
}

MpcStatus CorridorMpc::SolveNlp(int max_iterations, const MpcState& start, double start_excess_m,
                                MpcIteration* record) {
  CorridorNlp& nlp = *solver_->nlp;
  solver_->Configure(nlp.warm, max_iterations);
  const auto ts = Clock::now();
  const Ipopt::ApplicationReturnStatus status = solver_->Optimize(config_.max_solver_time_s);
  record->solve_time_s = Seconds(ts);
  record->solver_status = IpoptStatusName(status);
  const Ipopt::SmartPtr<Ipopt::SolveStatistics> stats = solver_->app->Statistics();
  if (Ipopt::IsValid(stats)) record->solver_iterations = stats->IterationCount();
  const MpcStatus code = StatusOf(status);
  if (code != MpcStatus::kSolved) return code;
  const Excess e = CommittedExcess(nlp.x, start.speed_mps, start_excess_m);
  record->elastic_m = e.elastic_m;
  if (e.committed_stage < 0) return MpcStatus::kSolved;
  const long ahead_m = std::lround((e.committed_stage + 1) * config_.step_m);
  record->solver_status = "the corridor is infeasible " + std::to_string(ahead_m) + " m ahead (the car's rectangle " +
                          std::to_string(e.beyond_m).substr(0, 5) + " m beyond its hard edge)";
  return MpcStatus::kInfeasible;
}

std::vector<double> CorridorMpc::FirstLinearizationPoint(const std::vector<double>& x0,
                                                         const std::vector<ReferencePoint>& reference,
                                                         MpcResult* result) const {
  std::vector<double> at = x0;
  if (config_.first_linearization == FirstLinearization::kPlannerPath) {
    for (int k = 0; k < config_.horizon; ++k) {
      double* z = at.data() + V::kStageVars * k;
      z[V::kX] = reference[k].pose.x_m;
      z[V::kY] = reference[k].pose.y_m;
      z[V::kTheta] = reference[k].pose.yaw_rad;
    }
  }
  for (int k = 0; k < config_.horizon; ++k) {
    const double* z = at.data() + V::kStageVars * k;
    result->first_linearization.push_back({z[V::kX], z[V::kY], z[V::kTheta]});
  }
  return at;
}

void CorridorMpc::RunScp(const MpcState& start, const std::vector<ReferencePoint>& reference,
                         const corridor::Corridor& corridor, Clock::time_point t_tick, MpcResult* result) {
  CorridorNlp& nlp = *solver_->nlp;
  const double inset = config_.margin_m + config_.buffer_m;
  const corridor::Footprint fp = MpcFootprint(config_);
  std::vector<double> accepted = nlp.x0;
  std::vector<double> at = FirstLinearizationPoint(accepted, reference, result);
  std::vector<Pose2> centres = Centres(at);
  std::vector<corridor::CorridorStep> steps =
      corridor.Linearize(centres, fp, inset, StepTimes(corridor, accepted, config_.horizon, config_.step_m, start.speed_mps));
  result->initial_violation_m = Violation(centres, steps);
  // How far the car itself is beyond the corridor's hard edge now: a plan may take that long to leave.
  const std::vector<Pose2> start_centre = {FootprintCentre(config_, start.pose)};
  const double start_excess_m = std::max(0.0, Violation(start_centre, corridor.Linearize(start_centre, fp, inset)));
  bool solved_any = false;
  for (int it = 0; it < config_.scp_iterations; ++it) {
    if (solved_any && BudgetSpent(t_tick)) {
      result->message = std::to_string(it) + " SCP iteration(s), stopped at the tick budget";
      break;
    }
    MpcIteration record;
    record.relaxed_sides = SetHalfPlanes(steps, centres, at);
    // The tick's first solve from the previous tick's solution: capped (mpc_config.h).
    const int max_iterations = it == 0 && result->warm_started ? config_.max_warm_solver_iterations
                                                                : config_.max_solver_iterations;
    const MpcStatus code = SolveNlp(max_iterations, start, start_excess_m, &record);
    if (code != MpcStatus::kSolved) {
      result->iterations.push_back(record);
      if (!solved_any) {
        result->status = code;
        result->message = std::string("SCP iteration 1 ended in ") + record.solver_status;
      } else {
        result->message = "SCP iteration " + std::to_string(it + 1) + " ended in " + record.solver_status +
                          "; kept iteration " + std::to_string(it);
      }
      break;
    }
    solved_any = true;
    const std::vector<Pose2> new_centres = Centres(nlp.x);
    steps = corridor.Linearize(new_centres, fp, inset,
                               StepTimes(corridor, nlp.x, config_.horizon, config_.step_m, start.speed_mps));
    record.violation_m = Violation(new_centres, steps);
    record.moved_m = Moved(accepted, nlp.x);
    result->iterations.push_back(record);
    accepted = nlp.x;
    at = nlp.x;
    centres = new_centres;
    solver_->warm = nlp.Solution();
    nlp.StartFrom(solver_->warm);
    if (config_.stop_when_converged && record.moved_m < config_.converged_tol_m) {
      result->converged = true;
      break;
    }
  }
  have_warm_ = solved_any;
  if (!solved_any) return;
  result->status = MpcStatus::kSolved;
  if (result->message.empty()) {
    result->message = std::to_string(result->iterations.size()) + " SCP iteration(s)" +
                      (result->converged ? ", converged" : "");
  }
  Fill(accepted, start, result);
  result->corridor = steps;
  result->centres = centres;
  warm_positions_.clear();
  for (const MpcState& s : result->trajectory) warm_positions_.push_back(s.pose.position());
}

MpcResult CorridorMpc::SolveOnce(const MpcState& start, double previous_accel_mps2,
                                 const std::vector<ReferencePoint>& reference, const corridor::Corridor& corridor,
                                 Clock::time_point t_tick) {
  const auto t0 = Clock::now();
  MpcResult result;
  result.message = CheckInput(start, previous_accel_mps2, reference, corridor);
  if (!result.message.empty()) {
    result.status = MpcStatus::kInvalidInput;
  } else {
    try {
      const MpcState clamped = SetUpProblem(start, previous_accel_mps2, reference, &result.warm_started);
      RunScp(clamped, reference, corridor, t_tick, &result);
    } catch (const std::exception& e) {
      have_warm_ = false;
      result.status = MpcStatus::kSolverFailure;
      result.message = std::string("exception in the solver: ") + e.what();
    }
  }
  result.solve_time_s = Seconds(t0);
  return result;
}

}  // namespace autopath::mpc
