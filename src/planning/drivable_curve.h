// Smooth connections between two poses for lane changes, the vehicle's connection to the map and (in
// the hybrid planner) free-space samples: a cubic Hermite curve whose end tangents have the length of
// the chord's projection on each end heading. Between parallel lanes on a straight road it reduces to the classic lateral cubic
// d(x) = D (3 u^2 - 2 u^3), whose largest curvature 6 D / L^2 sits at its ends. Whether the Bolt can
// drive it is decided by its largest curvature against MinTurnRadius (lattice_config.h).
#pragma once

#include <optional>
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

// The shape of a park manoeuvre (lattice_builder.h): a straight lead of `lead_m` along `from`'s
// heading, a turn whose curvature ramps linearly from 0 to 1 / `radius_m`, holds, and ramps back to 0
// (two clothoids around an arc, each clothoid turning `transition_share` of the turn, so the steering
// moves at a bounded rate instead of jumping), then a straight of `straight_m` along `to`'s heading
// that ends exactly at `to`. The turn is `to`'s yaw minus `from`'s, wrapped; the two straights are the
// only lengths that make the curve end at `to`, so the curve exists only when
// 0 <= lead_m <= `max_lead_m` and straight_m >= `min_straight_m`, and when the turn is between 0.1 rad
// and 3/4 pi. Its largest curvature is 1 / radius_m. `radius_m` > 0, 0 <= `transition_share` <= 0.5,
// `step_m` > 0.
struct TurnIn {
  DrivableCurve curve;
  double lead_m = 0.0;
  double straight_m = 0.0;
};
std::optional<TurnIn> TurnInCurve(const Pose2& from, const Pose2& to, double radius_m, double transition_share,
                                  double max_lead_m, double min_straight_m, double step_m);

}  // namespace autopath::planning
