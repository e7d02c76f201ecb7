// The pedal-to-acceleration calibration of a drive-by-wire car: on a level road at moderate speed, the
// accelerator pedal ratio p_a gives the acceleration A(p_a) (A(0) is the coast deceleration, <= 0, from
// drag and regeneration) and the brake pedal ratio p_b removes B(p_b) >= 0 (B(0) = 0):
//     a = A(p_a) - B(p_b).
// A and B are piecewise linear through the calibration points and strictly increasing, so each has an
// inverse. The adapter inverts the map (one pedal at a time, never both), the emulated car applies it
// forward. Speed dependence is not modelled; the adapter's speed feedback absorbs what the map misses.
#pragma once

#include <utility>
#include <vector>

namespace autopath::dbw {

// y(x) through points with strictly increasing x and y; clamps outside the first/last point.
struct PiecewiseLinear {
  std::vector<double> x;
  std::vector<double> y;

  double At(double xq) const;
  double Inverse(double yq) const;
};

struct PedalCommand {
  double accel_pedal = 0.0;   // ratio 0..1
  double brake_pedal = 0.0;   // ratio 0..1
};

class PedalMap {
 public:
  // `accel`: pedal -> acceleration (m/s^2), first point at pedal 0; `brake`: pedal -> deceleration
  // magnitude (m/s^2), first point (0, 0). Validity is checked by the config (DbwVehicleConfig::IsValid).
  PedalMap(PiecewiseLinear accel, PiecewiseLinear brake) : accel_(std::move(accel)), brake_(std::move(brake)) {}

  // The pedals for acceleration `a_mps2`, each limited to its max ratio: the accelerator when a is at or
  // above the coast deceleration, the brake below it.
  PedalCommand ToPedals(double a_mps2, double max_accel_pedal, double max_brake_pedal) const;
  // The acceleration the pedals give (both may be pressed on the vehicle side).
  double ToAccel(const PedalCommand& pedals) const;
  double coast_accel_mps2() const { return accel_.y.front(); }

 private:
  PiecewiseLinear accel_;
  PiecewiseLinear brake_;
};

}  // namespace autopath::dbw
