// The NLP of one SCP iteration of the corridor MPC as an Ipopt TNLP (internal to src/mpc): exact
// sparse Jacobian and Hessian of the Lagrangian, each structural non-zero once, and a primal-dual
// starting point that the SCP loop fills (shared/MPC-IPOPT.md).
//
// Variables, stage by stage (stage k = 0..N-1 holds the input u_k and the state x_(k+1) it leads to,
// so the KKT matrix is banded): [a, dpsi, x, y, theta, v, psi, sigma_l, sigma_r, e_l, e_r]. The start
// state x_0 and the previous acceleration are parameters.
// Constraints per stage: the five model equations, the left and right corridor half-planes (6)-(7),
// lateral acceleration, steering rate and longitudinal jerk.
//
// Model (eq. (3), the physically sensible form of shared/MPC-IPOPT.md, rear-axle reference point):
//   x_(k+1) = x_k + d cos(m_k)          y_(k+1) = y_k + d sin(m_k),   m_k = (theta_k + theta_(k+1)) / 2
//   theta_(k+1) = theta_k + d tan(psi_(k+1)) / L,   psi_(k+1) = psi_k + dpsi_k
//   v_(k+1)^2 = v_k^2 + 2 a_k d             (the squared form, smooth; v >= v_min > 0)
// The position advances along the step's mean heading m_k (the midpoint rule: the chord of an arc of
// constant curvature points along it), not along theta_k as in shared/MPC-IPOPT.md's forward Euler
// form. At d = 1 m the Euler form lags every turn by half a step: at full lock (0.21 rad a step) the
// model's path runs 0.1 m a step outside the one the car drives, so the MPC steered early and the car
// cut the inside of the turns tighter than full lock in the Kashiwanoha map's junctions (0.09 m past
// the kerb of lanelet 34750, issue 13); with the midpoint rule it keeps inside the lanelet.
// L is the wheelbase: x, y is the rear axle (the planner's and the plant's reference point), about
// which the kinematic bicycle turns with curvature tan(psi) / L; the paper's l (rear axle to centre of
// mass) belongs to a centre-of-mass model and would over-steer this one by L / l.
// Corridor: the whole footprint, a rectangle of half length l and half width w about the centre
// c_k = (x, y) + c (cos theta, sin theta), c = centre_offset_m, heading h = (cos theta, sin theta) and
// left normal n = (-sin theta, cos theta), must satisfy, for each half-plane,
//   alpha c_k,x + beta c_k,y + l |(alpha, beta) . h| + w |(alpha, beta) . n| - sigma <= gamma,
// 0 <= sigma <= buffer (the paper's slack), less an elastic slack e >= 0 (below): the left side of
// eq. (6)-(7) is the rectangle's support in the direction of the half-plane's normal, so its corners,
// not only its centre line, stay inside (a 4.3 m car yawed 5 deg against a line reaches 0.19 m
// further than its half width). |u| is smoothed as sqrt(u^2 + e^2),
// e = kCornerSmoothing, which is >= |u|, so the NLP's constraint is never looser than the rectangle's;
// it costs at most e l = 0.04 m when the car is parallel to the line.
// Elastic slack (not in the paper): each corridor constraint also subtracts e >= 0, unbounded, costed
// linearly at weights.elastic (an exact penalty: when the corridor is satisfiable and the weight
// exceeds the constraint's multiplier, the solution is the hard-constrained one, e = 0). Without it a
// corridor that cannot be met anywhere in the horizon, typically its far end (a pinch the car will
// stop before, or half-planes linearised about a poor iterate), made the whole NLP infeasible: Ipopt
// stalled at a constraint violation of 1e-4 until max_iter (the safety suite's barrel fields, 2 to 37
// ticks a run), and the near stages, the ones the car drives, were thrown away with it. What a
// solution's e means is the SCP loop's decision (corridor_mpc.h).
// Limits the paper's bounds stand for, with the time of a step taken as d / v_(k+1):
//   |v^2 tan(psi) / L| <= a_lat,max     |dpsi_k| v_(k+1) <= rate_max d     |a_k - a_(k-1)| v_(k+1) <= jerk_max d
#pragma once

#include <IpTNLP.hpp>

#include <chrono>
#include <limits>
#include <vector>

#include "mpc/mpc_config.h"

namespace autopath::mpc {

// A primal-dual point of the NLP: variables, bound multipliers and constraint multipliers.
struct PrimalDual {
  std::vector<double> x, z_l, z_u, lambda;
};

class CorridorNlp : public Ipopt::TNLP {
 public:
  static constexpr int kStageVars = 11;
  static constexpr double kCornerSmoothing = 0.02;
  static constexpr int kStageCons = 10;
  enum Var { kA = 0, kDpsi, kX, kY, kTheta, kV, kPsi, kSigmaL, kSigmaR, kElasticL, kElasticR };

  struct Stage {
    // Corridor half-planes (alpha x + beta y <= gamma); gamma = +inf: no constraint.
    double alpha_l = 0.0, beta_l = 0.0, gamma_l = 0.0;
    double alpha_r = 0.0, beta_r = 0.0, gamma_r = 0.0;
    double x_ref = 0.0, y_ref = 0.0, v_ref = 0.0;
    bool track = false;                                   // w_(k,5) of eq. (5) on
  };

  explicit CorridorNlp(const MpcConfig& config);

  int num_vars() const { return n_; }
  int num_cons() const { return m_; }

  // Problem data of the next solve.
  double start[5] = {0, 0, 0, 0, 0};                      // x, y, theta, v, psi
  double previous_accel = 0.0;
  std::vector<Stage> stages;
  // Starting point (primal always; the multipliers when warm).
  std::vector<double> x0, z_l0, z_u0, lambda0;
  bool warm = false;
  // Written by finalize_solution.
  std::vector<double> x, z_l, z_u, lambda;
  double objective = 0.0;
  // Limits the next solve to `cpu_s` of the calling thread's CPU time (ThreadCpuSeconds,
  // common/cpu_time.h; +inf: none), from now. intermediate_callback checks it once an Ipopt iteration
  // and stops the solve (User_Requested_Stop) with out_of_time set once it has passed. The thread's
  // CPU time cannot run ahead of the steady clock, so the thread's clock (a system call, 1 % of an MPC
  // tick in perf) is read only once `cpu_s` of steady-clock time has passed since.
  void LimitCpuTime(double cpu_s);
  bool out_of_time = false;

  PrimalDual Solution() const { return {x, z_l, z_u, lambda}; }
  // The next solve starts from `p`, multipliers included (warm).
  void StartFrom(const PrimalDual& p);

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x_init, bool init_z, Ipopt::Number* z_L,
                          Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda, Ipopt::Number* lambda_init) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* z, bool new_x, Ipopt::Number& obj_value) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* z, bool new_x, Ipopt::Number* grad_f) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* z, bool new_x, Ipopt::Index m, Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* z, bool new_x, Ipopt::Index m, Ipopt::Index nele_jac,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* z, bool new_x, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda_in, bool new_lambda, Ipopt::Index nele_hess, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* z, const Ipopt::Number* z_L,
                         const Ipopt::Number* z_U, Ipopt::Index m, const Ipopt::Number* g,
                         const Ipopt::Number* lambda_in, Ipopt::Number obj_value, const Ipopt::IpoptData* ip_data,
                         Ipopt::IpoptCalculatedQuantities* ip_cq) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj_value,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu, Ipopt::Number d_norm,
                             Ipopt::Number regularization_size, Ipopt::Number alpha_du, Ipopt::Number alpha_pr,
                             Ipopt::Index ls_trials, const Ipopt::IpoptData* ip_data,
                             Ipopt::IpoptCalculatedQuantities* ip_cq) override;

  // The smoothed support of the footprint at a stage pose in the direction (alpha, beta) (the left
  // side of a corridor constraint without its slack), as the NLP sees it.
  static double Support(const MpcConfig& config, double alpha, double beta, double x, double y, double theta);

  // What Ipopt derives from the problem once per algorithm it builds, besides the sizes and patterns:
  // which corridor constraints have an upper bound (gamma finite), and its default gradient-based
  // NLP scaling at the starting point x0 (the objective's factor, max_gradient / max |grad f| when
  // that exceeds max_gradient, and whether any constraint row is scaled, i.e. any Jacobian entry
  // exceeds max_gradient). corridor_mpc.cc re-optimises with the algorithm it has while these stay
  // the same.
  struct Structure {
    std::vector<bool> bounded;     // per stage, left then right
    double objective_scaling = 1.0;
    bool constraints_scaled = false;
    bool operator==(const Structure&) const = default;
  };
  Structure StructureAtStart(double max_gradient) const;

  // Constraint values g(z) (for the tests' derivative checks and the residual of a solution).
  void Constraints(const double* z, double* g) const;
  // The bounds of g, as given to Ipopt.
  void ConstraintBounds(double* g_l, double* g_u) const;

 private:
  // Sparse pattern with duplicates merged: emission e of the Jacobian / Hessian routine writes into
  // slot slot[e]; rows/cols hold each slot's position once.
  struct Pattern {
    std::vector<int> rows, cols, slot;
  };
  void ObjectiveGradient(const double* z, double* grad_f) const;
  void JacobianValues(const double* z, double* values) const;
  template <typename Emit>
  void EmitJacobian(const double* z, Emit&& emit) const;
  template <typename Emit>
  void EmitHessian(const double* z, double obj_factor, const double* lambda_in, Emit&& emit) const;
  static Pattern MakePattern(const std::vector<std::pair<int, int>>& emitted, bool symmetric);

  MpcConfig config_;
  double cpu_limit_s_ = std::numeric_limits<double>::infinity();
  double cpu_deadline_s_ = std::numeric_limits<double>::infinity();
  std::chrono::steady_clock::time_point limit_from_;
  int n_ = 0;
  int m_ = 0;
  Pattern jac_;
  Pattern hess_;
};

}  // namespace autopath::mpc
