#include "common/braking.h"

#include <algorithm>
#include <cmath>

#include "common/invalid_config.h"

namespace autopath {
namespace {

// Advances speed `v` and distance `d` through `t` seconds at acceleration `a` and jerk `jerk`;
// returns true, with `d` at the stop, when the car stands still within them.
bool Advance(double& v, double& d, double a, double jerk, double t) {
  // v + a tau + jerk tau^2 / 2 = 0 at its first root in (0, t].
  double stop = std::numeric_limits<double>::infinity();
  if (std::abs(jerk) < 1e-12) {
    if (a < 0.0) stop = -v / a;
  } else {
    const double disc = a * a - 2.0 * jerk * v;
    if (disc >= 0.0) {
      for (const double root : {(-a - std::sqrt(disc)) / jerk, (-a + std::sqrt(disc)) / jerk}) {
        if (root > 0.0) stop = std::min(stop, root);
      }
    }
  }
  const double tau = std::min(t, stop);
  d += v * tau + a * tau * tau / 2.0 + jerk * tau * tau * tau / 6.0;
  v += a * tau + jerk * tau * tau / 2.0;
  return stop <= t;
}

}  // namespace

bool BrakeLimits::IsValid(std::string* error) const {
  return InRange(error, "BrakeLimits", "decel_mps2", decel_mps2, Range::Positive()) &&
         InRange(error, "BrakeLimits", "jerk_mps3", jerk_mps3, Range::Positive());
}

double BrakingDistance(double v_mps, double accel_mps2, const BrakeLimits& brake, double release_jerk_mps3) {
  double v = std::max(0.0, v_mps);
  double d = 0.0;
  double a = std::max(accel_mps2, -brake.decel_mps2);
  if (a > 0.0) {
    Advance(v, d, a, -release_jerk_mps3, a / release_jerk_mps3);  // speeds up: never stops here
    a = 0.0;
  }
  if (v <= 0.0) return d;
  if (Advance(v, d, a, -brake.jerk_mps3, (a + brake.decel_mps2) / brake.jerk_mps3)) return d;
  return d + v * v / (2.0 * brake.decel_mps2);
}

double StoppableSpeed(double distance_m, double accel_mps2, const BrakeLimits& brake) {
  if (BrakingDistance(0.0, accel_mps2, brake) >= distance_m) return 0.0;
  // BrakingDistance grows with the speed: bisect, from a bound that stops too late.
  double lo = 0.0, hi = 1.0;
  while (BrakingDistance(hi, accel_mps2, brake) <= distance_m) hi *= 2.0;
  for (int i = 0; i < 50 && hi - lo > 1e-6; ++i) {
    const double mid = 0.5 * (lo + hi);
    (BrakingDistance(mid, accel_mps2, brake) <= distance_m ? lo : hi) = mid;
  }
  return lo;
}

double StopPoint::SpeedCap(double at_s_m) const {
  if (!std::isfinite(s_m)) return std::numeric_limits<double>::infinity();
  return StoppableSpeed(s_m - at_s_m, std::max(accel_mps2, 0.0), brake);
}

}  // namespace autopath
