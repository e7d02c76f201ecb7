#include "plant/tyre_model.h"

#include <algorithm>
#include <cmath>

#include "common/input_error.h"
#include "common/invalid_config.h"

namespace autopath::plant {
namespace {

// The states are slips (or deflections over the relaxation length at standstill); beyond these the
// tyre is sliding anyway and the force is on its sliding level, so the states are bounded there.
constexpr double kMaxSlip = 2.0;

bool Fail(std::string* error, const std::string& field, double value, const std::string& rule) {
  return InvalidConfig(error, "TyreParams", field, value, rule);
}

}  // namespace

bool TyreParams::IsValid(std::string* error) const {
  auto positive = [&](double v, const char* name) { return std::isfinite(v) && v > 0.0 ? true : Fail(error, name, v, "> 0"); };
  if (!positive(mu, "mu") || !positive(nominal_load_n, "nominal_load_n") || !positive(ky1, "ky1") ||
      !positive(ky2, "ky2") || !positive(kx1, "kx1") || !positive(relaxation_length_x_m, "relaxation_length_x_m") ||
      !positive(relaxation_length_y_m, "relaxation_length_y_m") || !positive(low_speed_mps, "low_speed_mps")) {
    return false;
  }
  if (!(shape_c > 1.0 && shape_c < 2.0)) return Fail(error, "shape_c", shape_c, "1 < shape_c < 2");
  if (!(std::isfinite(curvature_e) && curvature_e <= 1.0)) return Fail(error, "curvature_e", curvature_e, "<= 1");
  if (!(std::isfinite(low_speed_damping_x_nspm) && low_speed_damping_x_nspm >= 0.0)) {
    return Fail(error, "low_speed_damping_x_nspm", low_speed_damping_x_nspm, ">= 0");
  }
  if (!(std::isfinite(low_speed_damping_y_nspm) && low_speed_damping_y_nspm >= 0.0)) {
    return Fail(error, "low_speed_damping_y_nspm", low_speed_damping_y_nspm, ">= 0");
  }
  if (!(std::isfinite(pneumatic_trail_m) && pneumatic_trail_m >= 0.0 && pneumatic_trail_m < 0.2)) {
    return Fail(error, "pneumatic_trail_m", pneumatic_trail_m, "0 <= t < 0.2");
  }
  return true;
}

TyreModel::TyreModel(const TyreParams& params) : params_(params) {
  std::string error;
  if (!params_.IsValid(&error)) throw InputError("", 0, "tyre", error);
  // Peak of sin(C atan(y)) is at y = tan(pi / (2C)); y(x) = Bx - E(Bx - atan(Bx)) is monotonic for
  // E <= 1, so bisect for the x that gives it.
  const double c = params_.shape_c, e = params_.curvature_e, b = 1.0 / c;
  const double y_peak = std::tan(M_PI / (2.0 * c));
  double lo = 0.0, hi = 1.0;
  auto y_of = [&](double x) { return b * x - e * (b * x - std::atan(b * x)); };
  while (y_of(hi) < y_peak) hi *= 2.0;
  for (int i = 0; i < 100; ++i) {
    const double mid = 0.5 * (lo + hi);
    (y_of(mid) < y_peak ? lo : hi) = mid;
  }
  x_peak_ = 0.5 * (lo + hi);
}

double TyreModel::CorneringStiffness(double load_n) const {
  if (load_n <= 0.0) return 0.0;
  const double fz0 = params_.nominal_load_n;
  return params_.ky1 * fz0 * std::sin(2.0 * std::atan(load_n / (params_.ky2 * fz0)));
}

double TyreModel::SlipStiffness(double load_n) const { return load_n <= 0.0 ? 0.0 : params_.kx1 * load_n; }

double TyreModel::LowSpeedWeight(double vx_mps) const {
  return std::max(0.0, 1.0 - std::abs(vx_mps) / params_.low_speed_mps);
}

TyreForce TyreModel::Combine(double fz, double ux, double uy) const {
  TyreForce out;
  const double u = std::hypot(ux, uy);
  const double f_max = params_.mu * fz;
  if (u < 1e-9 || f_max <= 0.0) return out;
  const double c = params_.shape_c, e = params_.curvature_e, b = 1.0 / c;
  const double x = u / f_max;
  const double bx = b * x;
  const double f = f_max * std::sin(c * std::atan(bx - e * (bx - std::atan(bx))));
  out.fx_n = f * ux / u;
  out.fy_n = f * uy / u;
  const double trail = params_.pneumatic_trail_m * std::max(0.0, 1.0 - x / x_peak_);
  out.mz_nm = -trail * out.fy_n;
  return out;
}

TyreForce TyreModel::Step(const TyreKinematics& k, double dt_s, TyreSlipState* state) const {
  if (k.load_n <= 0.0) {
    // Off the ground: the tread relaxes at once, no force.
    *state = TyreSlipState{};
    return TyreForce{};
  }
  const double speed = std::abs(k.vx_mps);
  const double sig_x = params_.relaxation_length_x_m, sig_y = params_.relaxation_length_y_m;
  // Implicit Euler of sigma ds/dt + |Vx| s = -Vs.
  state->sx = std::clamp((state->sx - dt_s / sig_x * k.slip_vx_mps) / (1.0 + dt_s * speed / sig_x), -kMaxSlip, kMaxSlip);
  state->sy = std::clamp((state->sy - dt_s / sig_y * k.slip_vy_mps) / (1.0 + dt_s * speed / sig_y), -kMaxSlip, kMaxSlip);
  const double w = LowSpeedWeight(k.vx_mps) * k.load_n / params_.nominal_load_n;
  const double ux = SlipStiffness(k.load_n) * state->sx - w * params_.low_speed_damping_x_nspm * k.slip_vx_mps;
  const double uy = CorneringStiffness(k.load_n) * state->sy - w * params_.low_speed_damping_y_nspm * k.slip_vy_mps;
  return Combine(k.load_n, ux, uy);
}

double TyreModel::StepLateralSlip(double vx_mps, double lateral_slip_vy_mps, double dt_s, double sy) const {
  const double sig_y = params_.relaxation_length_y_m;
  return std::clamp((sy - dt_s / sig_y * lateral_slip_vy_mps) / (1.0 + dt_s * std::abs(vx_mps) / sig_y), -kMaxSlip,
                    kMaxSlip);
}

TyreForce TyreModel::SteadyState(double load_n, double slip_ratio, double slip_angle_rad) const {
  if (load_n <= 0.0) return TyreForce{};
  // Slip angle positive when the wheel moves to the left of its heading: the force points right.
  return Combine(load_n, SlipStiffness(load_n) * slip_ratio, -CorneringStiffness(load_n) * std::tan(slip_angle_rad));
}

}  // namespace autopath::plant
