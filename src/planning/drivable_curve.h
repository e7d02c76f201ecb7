// Smooth connections between two poses for lane changes, the vehicle's connection to the map and (in
// the hybrid planner) free-space samples: a cubic Hermite curve whose end tangents have the length of
// the chord's projection on each end heading. Between parallel lanes on a straight road it reduces to the classic lateral cubic
// d(x) = D (3 u^2 - 2 u^3), whose largest curvature 6 D / L^2 sits at its ends. Whether the Bolt can
// drive it is decided by its largest curvature against MinTurnRadius (lattice_config.h).
#pragma once

#include <vector>

#include "common/geometry.h"

namespace autopath::planning {

struct DrivableCurve {
  std::vector<Pose2> poses;             // from `from` to `to`, about `step_m` apart, both ends included
  std::vector<double> curvature_1pm;    // signed, one per pose
  double length_m = 0.0;
  double max_abs_curvature_1pm = 0.0;   // over a sampling four times denser than `poses`
};

// `step_m` > 0. `from` and `to` must differ in position; a curve whose tangent vanishes or turns back
// gets an infinite max curvature, so a curvature limit refuses it.
DrivableCurve HermiteCurve(const Pose2& from, const Pose2& to, double step_m);

}  // namespace autopath::planning
