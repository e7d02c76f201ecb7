#include "mpc/corridor_nlp.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

#include "common/cpu_time.h"

namespace autopath::mpc {
namespace {

constexpr double kInf = 2e19;  // beyond Ipopt's nlp_upper_bound_inf (1e19): no bound

double Sec2(double a) {
  const double c = std::cos(a);
  return 1.0 / (c * c);
}

// cos and sin of a stage's heading, computed once for every term of an evaluation that uses them.
struct CosSin {
  explicit CosSin(double angle) : c(std::cos(angle)), s(std::sin(angle)) {}
  double c, s;
};

// The footprint's support in direction (alpha, beta) at (x, y, theta) and its first and second
// derivatives in theta (it is linear in x and y).
struct SupportTerm {
  double value = 0.0;
  double d_theta = 0.0;
  double dd_theta = 0.0;
};

SupportTerm FootprintSupport(const MpcConfig& config, double alpha, double beta, double x, double y, const CosSin& th) {
  const double e2 = CorridorNlp::kCornerSmoothing * CorridorNlp::kCornerSmoothing;
  const double c = config.centre_offset_m, l = config.half_length_m, w = config.half_width_m;
  const double u1 = alpha * th.c + beta * th.s;   // normal . heading; d/dtheta = u2
  const double u2 = -alpha * th.s + beta * th.c;  // normal . left;    d/dtheta = -u1
  const double s1 = std::sqrt(u1 * u1 + e2), s2 = std::sqrt(u2 * u2 + e2);
  SupportTerm t;
  t.value = alpha * x + beta * y + c * u1 + l * s1 + w * s2;
  t.d_theta = c * u2 + l * (u1 / s1) * u2 - w * (u2 / s2) * u1;
  t.dd_theta = -c * u1 + l * (e2 / (s1 * s1 * s1) * u2 * u2 - (u1 / s1) * u1) +
               w * (e2 / (s2 * s2 * s2) * u1 * u1 - (u2 / s2) * u2);
  return t;
}

}  // namespace

CorridorNlp::CorridorNlp(const MpcConfig& config) : config_(config) {
  const int N = config_.horizon;
  n_ = kStageVars * N;
  m_ = kStageCons * N;
  stages.assign(N, Stage{});
  x0.assign(n_, 0.0);
  z_l0.assign(n_, 0.0);
  z_u0.assign(n_, 0.0);
  lambda0.assign(m_, 0.0);
  x.assign(n_, 0.0);
  z_l.assign(n_, 0.0);
  z_u.assign(n_, 0.0);
  lambda.assign(m_, 0.0);
  // The patterns do not depend on the point: record them once with a dummy point.
  const std::vector<double> z(n_, 0.5), l(m_, 1.0);
  std::vector<std::pair<int, int>> emitted;
  EmitJacobian(z.data(), [&](int r, int c, double) { emitted.emplace_back(r, c); });
  jac_ = MakePattern(emitted, false);
  emitted.clear();
  EmitHessian(z.data(), 1.0, l.data(), [&](int r, int c, double) { emitted.emplace_back(r, c); });
  hess_ = MakePattern(emitted, true);
}

CorridorNlp::Pattern CorridorNlp::MakePattern(const std::vector<std::pair<int, int>>& emitted, bool symmetric) {
  Pattern p;
  std::map<std::pair<int, int>, int> index;
  for (auto [r, c] : emitted) {
    if (symmetric && c > r) std::swap(r, c);  // lower triangle
    const auto [it, inserted] = index.emplace(std::make_pair(r, c), static_cast<int>(p.rows.size()));
    if (inserted) {
      p.rows.push_back(r);
      p.cols.push_back(c);
    }
    p.slot.push_back(it->second);
  }
  return p;
}

// Emits (row, col, value) of every structural non-zero of the constraint Jacobian, in an order that
// does not depend on z.
template <typename Emit>
void CorridorNlp::EmitJacobian(const double* z, Emit&& emit) const {
  const int N = config_.horizon;
  const double d = config_.step_m, L = config_.wheelbase_m;
  for (int k = 0; k < N; ++k) {
    const int b = kStageVars * k, p = b - kStageVars, r = kStageCons * k;
    const double v_prev = k > 0 ? z[p + kV] : start[3];
    const double a_prev = k > 0 ? z[p + kA] : previous_accel;
    const double v = z[b + kV], psi = z[b + kPsi];
    const CosSin th(z[b + kTheta]);
    const CosSin mid(0.5 * ((k > 0 ? z[p + kTheta] : start[2]) + z[b + kTheta]));   // the step's mean heading
    const double t = std::tan(psi), s2 = Sec2(psi);
    emit(r + 0, b + kX, 1.0);
    emit(r + 0, b + kTheta, 0.5 * d * mid.s);
    if (k > 0) {
      emit(r + 0, p + kX, -1.0);
      emit(r + 0, p + kTheta, 0.5 * d * mid.s);
    }
    emit(r + 1, b + kY, 1.0);
    emit(r + 1, b + kTheta, -0.5 * d * mid.c);
    if (k > 0) {
      emit(r + 1, p + kY, -1.0);
      emit(r + 1, p + kTheta, -0.5 * d * mid.c);
    }
    emit(r + 2, b + kTheta, 1.0);
    emit(r + 2, b + kPsi, -d * s2 / L);
    if (k > 0) emit(r + 2, p + kTheta, -1.0);
    emit(r + 3, b + kV, 2.0 * v);
    emit(r + 3, b + kA, -2.0 * d);
    if (k > 0) emit(r + 3, p + kV, -2.0 * v_prev);
    emit(r + 4, b + kPsi, 1.0);
    emit(r + 4, b + kDpsi, -1.0);
    if (k > 0) emit(r + 4, p + kPsi, -1.0);
    const Stage& s = stages[k];
    const double xk = z[b + kX], yk = z[b + kY];
    emit(r + 5, b + kX, s.alpha_l);
    emit(r + 5, b + kY, s.beta_l);
    emit(r + 5, b + kTheta, FootprintSupport(config_, s.alpha_l, s.beta_l, xk, yk, th).d_theta);
    emit(r + 5, b + kSigmaL, -1.0);
    emit(r + 5, b + kElasticL, -1.0);
    emit(r + 6, b + kX, s.alpha_r);
    emit(r + 6, b + kY, s.beta_r);
    emit(r + 6, b + kTheta, FootprintSupport(config_, s.alpha_r, s.beta_r, xk, yk, th).d_theta);
    emit(r + 6, b + kSigmaR, -1.0);
    emit(r + 6, b + kElasticR, -1.0);
    emit(r + 7, b + kV, 2.0 * v * t / L);
    emit(r + 7, b + kPsi, v * v * s2 / L);
    emit(r + 8, b + kDpsi, v);
    emit(r + 8, b + kV, z[b + kDpsi]);
    emit(r + 9, b + kA, v);
    emit(r + 9, b + kV, z[b + kA] - a_prev);
    if (k > 0) emit(r + 9, p + kA, -v);
  }
}

// Emits (row, col, value) of the Hessian of obj_factor f + lambda' g.
template <typename Emit>
void CorridorNlp::EmitHessian(const double* z, double obj_factor, const double* lambda_in, Emit&& emit) const {
  const int N = config_.horizon;
  const double d = config_.step_m, L = config_.wheelbase_m;
  const MpcWeights& w = config_.weights;
  for (int k = 0; k < N; ++k) {
    const int b = kStageVars * k, p = b - kStageVars, r = kStageCons * k;
    const Stage& s = stages[k];
    const double v = z[b + kV], psi = z[b + kPsi];
    const CosSin th(z[b + kTheta]);
    const double* l = lambda_in + r;
    // Cost, eq. (4).
    emit(b + kA, b + kA, obj_factor * 2.0 * w.accel);
    emit(b + kDpsi, b + kDpsi, obj_factor * 2.0 * w.steer_step);
    emit(b + kX, b + kX, obj_factor * 2.0 * (s.track ? w.tracking : 0.0));
    emit(b + kY, b + kY, obj_factor * 2.0 * (s.track ? w.tracking : 0.0));
    emit(b + kV, b + kV, obj_factor * 2.0 * w.speed);
    emit(b + kPsi, b + kPsi, obj_factor * 2.0 * w.steer);
    // Model.
    const CosSin mid(0.5 * ((k > 0 ? z[p + kTheta] : start[2]) + z[b + kTheta]));
    const double chord = 0.25 * d * (l[0] * mid.c + l[1] * mid.s);
    emit(b + kTheta, b + kTheta, chord);
    if (k > 0) {
      emit(p + kTheta, p + kTheta, chord);
      emit(b + kTheta, p + kTheta, chord);
      emit(p + kV, p + kV, -2.0 * l[3]);
    }
    const double t = std::tan(psi), s2 = Sec2(psi);
    emit(b + kPsi, b + kPsi, -l[2] * d * 2.0 * s2 * t / L);
    emit(b + kV, b + kV, 2.0 * l[3]);
    // Corridor.
    const double xk = z[b + kX], yk = z[b + kY];
    emit(b + kTheta, b + kTheta,
         l[5] * FootprintSupport(config_, s.alpha_l, s.beta_l, xk, yk, th).dd_theta +
             l[6] * FootprintSupport(config_, s.alpha_r, s.beta_r, xk, yk, th).dd_theta);
    // Lateral acceleration v^2 tan(psi) / L.
    emit(b + kV, b + kV, l[7] * 2.0 * t / L);
    emit(b + kV, b + kPsi, l[7] * 2.0 * v * s2 / L);
    emit(b + kPsi, b + kPsi, l[7] * v * v * 2.0 * s2 * t / L);
    // Steering rate dpsi v, jerk (a - a_prev) v.
    emit(b + kV, b + kDpsi, l[8]);
    emit(b + kV, b + kA, l[9]);
    if (k > 0) emit(b + kV, p + kA, -l[9]);
  }
}

double CorridorNlp::Support(const MpcConfig& config, double alpha, double beta, double x, double y, double theta) {
  return FootprintSupport(config, alpha, beta, x, y, CosSin(theta)).value;
}

void CorridorNlp::Constraints(const double* z, double* g) const {
  const int N = config_.horizon;
  const double d = config_.step_m, L = config_.wheelbase_m;
  for (int k = 0; k < N; ++k) {
    const int b = kStageVars * k, p = b - kStageVars, r = kStageCons * k;
    const double x_prev = k > 0 ? z[p + kX] : start[0];
    const double y_prev = k > 0 ? z[p + kY] : start[1];
    const double theta_prev = k > 0 ? z[p + kTheta] : start[2];
    const double v_prev = k > 0 ? z[p + kV] : start[3];
    const double psi_prev = k > 0 ? z[p + kPsi] : start[4];
    const double a_prev = k > 0 ? z[p + kA] : previous_accel;
    const double xk = z[b + kX], yk = z[b + kY], theta = z[b + kTheta], v = z[b + kV], psi = z[b + kPsi];
    const CosSin th(theta);
    const CosSin mid(0.5 * (theta_prev + theta));
    const double t = std::tan(psi);
    g[r + 0] = xk - x_prev - d * mid.c;
    g[r + 1] = yk - y_prev - d * mid.s;
    g[r + 2] = theta - theta_prev - d * t / L;
    g[r + 3] = v * v - v_prev * v_prev - 2.0 * z[b + kA] * d;
    g[r + 4] = psi - psi_prev - z[b + kDpsi];
    const Stage& s = stages[k];
    g[r + 5] = FootprintSupport(config_, s.alpha_l, s.beta_l, xk, yk, th).value - z[b + kSigmaL] - z[b + kElasticL];
    g[r + 6] = FootprintSupport(config_, s.alpha_r, s.beta_r, xk, yk, th).value - z[b + kSigmaR] - z[b + kElasticR];
    g[r + 7] = v * v * t / L;
    g[r + 8] = z[b + kDpsi] * v;
    g[r + 9] = (z[b + kA] - a_prev) * v;
  }
}

void CorridorNlp::ConstraintBounds(double* g_l, double* g_u) const {
  const int N = config_.horizon;
  const double d = config_.step_m;
  for (int k = 0; k < N; ++k) {
    const int r = kStageCons * k;
    for (int i = 0; i < 5; ++i) g_l[r + i] = g_u[r + i] = 0.0;
    g_l[r + 5] = g_l[r + 6] = -kInf;
    g_u[r + 5] = std::isfinite(stages[k].gamma_l) ? stages[k].gamma_l : kInf;
    g_u[r + 6] = std::isfinite(stages[k].gamma_r) ? stages[k].gamma_r : kInf;
    g_l[r + 7] = -config_.max_lat_accel_mps2;
    g_u[r + 7] = config_.max_lat_accel_mps2;
    g_l[r + 8] = -config_.max_steer_rate_radps * d;
    g_u[r + 8] = config_.max_steer_rate_radps * d;
    g_l[r + 9] = -config_.max_jerk_mps3 * d;
    g_u[r + 9] = config_.max_jerk_mps3 * d;
  }
}

bool CorridorNlp::get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g, Ipopt::Index& nnz_h_lag,
                               IndexStyleEnum& index_style) {
  n = n_;
  m = m_;
  nnz_jac_g = static_cast<Ipopt::Index>(jac_.rows.size());
  nnz_h_lag = static_cast<Ipopt::Index>(hess_.rows.size());
  index_style = C_STYLE;
  return true;
}

bool CorridorNlp::get_bounds_info(Ipopt::Index, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index,
                                  Ipopt::Number* g_l, Ipopt::Number* g_u) {
  const int N = config_.horizon;
  for (int k = 0; k < N; ++k) {
    const int b = kStageVars * k;
    x_l[b + kA] = -config_.max_accel_mps2;
    x_u[b + kA] = config_.max_accel_mps2;
    x_l[b + kDpsi] = -config_.max_steer_step_rad;
    x_u[b + kDpsi] = config_.max_steer_step_rad;
    for (int v : {kX, kY, kTheta}) {
      x_l[b + v] = -kInf;
      x_u[b + v] = kInf;
    }
    x_l[b + kV] = config_.min_speed_mps;
    x_u[b + kV] = config_.max_speed_mps;
    x_l[b + kPsi] = -config_.max_steer_rad;
    x_u[b + kPsi] = config_.max_steer_rad;
    for (int v : {kSigmaL, kSigmaR}) {
      x_l[b + v] = 0.0;
      x_u[b + v] = config_.buffer_m;
    }
    for (int v : {kElasticL, kElasticR}) {
      x_l[b + v] = 0.0;
      x_u[b + v] = kInf;
    }
  }
  ConstraintBounds(g_l, g_u);
  return true;
}

bool CorridorNlp::get_starting_point(Ipopt::Index, bool init_x, Ipopt::Number* x_init, bool init_z,
                                     Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index, bool init_lambda,
                                     Ipopt::Number* lambda_init) {
  if (init_x) std::copy(x0.begin(), x0.end(), x_init);
  if (init_z) {
    std::copy(z_l0.begin(), z_l0.end(), z_L);
    std::copy(z_u0.begin(), z_u0.end(), z_U);
  }
  if (init_lambda) std::copy(lambda0.begin(), lambda0.end(), lambda_init);
  return true;
}

bool CorridorNlp::eval_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number& obj_value) {
  const MpcWeights& w = config_.weights;
  double f = 0.0;
  for (int k = 0; k < config_.horizon; ++k) {
    const int b = kStageVars * k;
    const Stage& s = stages[k];
    const double dv = z[b + kV] - s.v_ref;
    f += w.speed * dv * dv + w.steer * z[b + kPsi] * z[b + kPsi] + w.accel * z[b + kA] * z[b + kA] +
         w.steer_step * z[b + kDpsi] * z[b + kDpsi] + w.slack_left * z[b + kSigmaL] + w.slack_right * z[b + kSigmaR] +
         w.elastic * (z[b + kElasticL] + z[b + kElasticR]);
    if (s.track) {
      const double ex = z[b + kX] - s.x_ref, ey = z[b + kY] - s.y_ref;
      f += w.tracking * (ex * ex + ey * ey);
    }
  }
  obj_value = f;
  return true;
}

bool CorridorNlp::eval_grad_f(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number* grad_f) {
  ObjectiveGradient(z, grad_f);
  return true;
}

void CorridorNlp::ObjectiveGradient(const double* z, double* grad_f) const {
  const MpcWeights& w = config_.weights;
  for (int k = 0; k < config_.horizon; ++k) {
    const int b = kStageVars * k;
    const Stage& s = stages[k];
    grad_f[b + kA] = 2.0 * w.accel * z[b + kA];
    grad_f[b + kDpsi] = 2.0 * w.steer_step * z[b + kDpsi];
    grad_f[b + kX] = s.track ? 2.0 * w.tracking * (z[b + kX] - s.x_ref) : 0.0;
    grad_f[b + kY] = s.track ? 2.0 * w.tracking * (z[b + kY] - s.y_ref) : 0.0;
    grad_f[b + kTheta] = 0.0;
    grad_f[b + kV] = 2.0 * w.speed * (z[b + kV] - s.v_ref);
    grad_f[b + kPsi] = 2.0 * w.steer * z[b + kPsi];
    grad_f[b + kSigmaL] = w.slack_left;
    grad_f[b + kSigmaR] = w.slack_right;
    grad_f[b + kElasticL] = w.elastic;
    grad_f[b + kElasticR] = w.elastic;
  }
}

bool CorridorNlp::eval_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Number* g) {
  Constraints(z, g);
  return true;
}

bool CorridorNlp::eval_jac_g(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Index, Ipopt::Index,
                             Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(jac_.rows.begin(), jac_.rows.end(), i_row);
    std::copy(jac_.cols.begin(), jac_.cols.end(), j_col);
    return true;
  }
  JacobianValues(z, values);
  return true;
}

void CorridorNlp::JacobianValues(const double* z, double* values) const {
  std::fill(values, values + jac_.rows.size(), 0.0);
  int e = 0;
  EmitJacobian(z, [&](int, int, double v) { values[jac_.slot[e++]] += v; });
}

CorridorNlp::Structure CorridorNlp::StructureAtStart(double max_gradient) const {
  // As Ipopt 3.11's GradientScaling::DetermineScalingParametersImpl at the user's starting point, with
  // nlp_scaling_min_value 1e-8.
  constexpr double kMinScaling = 1e-8;
  Structure s;
  s.bounded.reserve(2 * stages.size());
  for (const Stage& st : stages) {
    s.bounded.push_back(std::isfinite(st.gamma_l));
    s.bounded.push_back(std::isfinite(st.gamma_r));
  }
  std::vector<double> v(n_);
  ObjectiveGradient(x0.data(), v.data());
  double max_grad_f = 0.0;
  for (double g : v) max_grad_f = std::max(max_grad_f, std::abs(g));
  s.objective_scaling = std::max(max_grad_f > max_gradient ? max_gradient / max_grad_f : 1.0, kMinScaling);
  v.resize(jac_.rows.size());
  JacobianValues(x0.data(), v.data());
  s.constraints_scaled = std::any_of(v.begin(), v.end(), [&](double j) { return std::abs(j) > max_gradient; });
  return s;
}

bool CorridorNlp::eval_h(Ipopt::Index, const Ipopt::Number* z, bool, Ipopt::Number obj_factor, Ipopt::Index,
                         const Ipopt::Number* lambda_in, bool, Ipopt::Index, Ipopt::Index* i_row, Ipopt::Index* j_col,
                         Ipopt::Number* values) {
  if (values == nullptr) {
    std::copy(hess_.rows.begin(), hess_.rows.end(), i_row);
    std::copy(hess_.cols.begin(), hess_.cols.end(), j_col);
    return true;
  }
  std::fill(values, values + hess_.rows.size(), 0.0);
  int e = 0;
  EmitHessian(z, obj_factor, lambda_in, [&](int, int, double v) { values[hess_.slot[e++]] += v; });
  return true;
}

void CorridorNlp::finalize_solution(Ipopt::SolverReturn, Ipopt::Index, const Ipopt::Number* z,
                                    const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index, const Ipopt::Number*,
                                    const Ipopt::Number* lambda_in, Ipopt::Number obj_value, const Ipopt::IpoptData*,
                                    Ipopt::IpoptCalculatedQuantities*) {
  std::copy(z, z + n_, x.begin());
  std::copy(z_L, z_L + n_, z_l.begin());
  std::copy(z_U, z_U + n_, z_u.begin());
  std::copy(lambda_in, lambda_in + m_, lambda.begin());
  objective = obj_value;
}

bool CorridorNlp::intermediate_callback(Ipopt::AlgorithmMode, Ipopt::Index, Ipopt::Number, Ipopt::Number,
                                        Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number, Ipopt::Number,
                                        Ipopt::Number, Ipopt::Index, const Ipopt::IpoptData*,
                                        Ipopt::IpoptCalculatedQuantities*) {
  if (std::chrono::duration<double>(std::chrono::steady_clock::now() - limit_from_).count() < cpu_limit_s_) return true;
  out_of_time = ThreadCpuSeconds() > cpu_deadline_s_;
  return !out_of_time;
}

void CorridorNlp::LimitCpuTime(double cpu_s) {
  cpu_limit_s_ = cpu_s;
  cpu_deadline_s_ = ThreadCpuSeconds() + cpu_s;
  limit_from_ = std::chrono::steady_clock::now();
  out_of_time = false;
}

void CorridorNlp::StartFrom(const PrimalDual& p) {
  x0 = p.x;
  z_l0 = p.z_l;
  z_u0 = p.z_u;
  lambda0 = p.lambda;
  warm = true;
}

}  // namespace autopath::mpc
