#include "dbw/pedal_map.h"

#include <algorithm>
#include <cstddef>

namespace autopath::dbw {
namespace {

double Interpolate(const std::vector<double>& xs, const std::vector<double>& ys, double q) {
  if (q <= xs.front()) return ys.front();
  if (q >= xs.back()) return ys.back();
  const auto it = std::upper_bound(xs.begin(), xs.end(), q);
  const std::size_t i = static_cast<std::size_t>(it - xs.begin());
  const double t = (q - xs[i - 1]) / (xs[i] - xs[i - 1]);
  return ys[i - 1] + t * (ys[i] - ys[i - 1]);
}

}  // namespace

double PiecewiseLinear::At(double xq) const { return Interpolate(x, y, xq); }
double PiecewiseLinear::Inverse(double yq) const { return Interpolate(y, x, yq); }

PedalCommand PedalMap::ToPedals(double a_mps2, double max_accel_pedal, double max_brake_pedal) const {
  PedalCommand out;
  if (a_mps2 >= coast_accel_mps2()) {
    out.accel_pedal = std::clamp(accel_.Inverse(a_mps2), 0.0, max_accel_pedal);
  } else {
    out.brake_pedal = std::clamp(brake_.Inverse(coast_accel_mps2() - a_mps2), 0.0, max_brake_pedal);
  }
  return out;
}

double PedalMap::ToAccel(const PedalCommand& pedals) const {
  return accel_.At(pedals.accel_pedal) - brake_.At(pedals.brake_pedal);
}

}  // namespace autopath::dbw
