// What the stack expects of the moving items perception reports (issue 16, item 2): each one keeps its
// reported velocity (a constant-velocity prediction, the brief's start: common/moving_obstacle.h's
// PredictedAt), over kPredictionHorizon_s.
//
// How the stack keeps the body clear of a prediction:
// - The planner ignores moving items: they never reach the path supervisor (TickInput::moving is a
//   list of its own), so a pedestrian that crosses does not block the path forever as a remembered
//   static obstacle would, and the path is not bent around where it was.
// - The corridor (corridor/corridor.h, SetMoving) takes each item's predicted position at the time the
//   MPC's plan reaches each horizon step as that step's boundary points.
// - The speed governor yields (control/stop_governor.h, the same function as for static items): the
//   car must be able to stop before the first path pose whose footprint meets the item's swept
//   prediction, the bodies at 0, kSweepStep_s, ... kPredictionHorizon_s. When even a comfort stop
//   cannot end before it, the stack reports kFailed and the runner's minimum-risk stop (with its
//   emergency limits) stops before the same swept bodies (sim/runner.h).
//
// Choices: 3 s covers a pedestrian's 4.2 m at 1.4 m/s, more than a lane, and the time the Bolt needs to
// stop from 8 m/s at the comfort limits; the sweep's 0.2 s step moves a pedestrian 0.28 m, less than
// its 0.6 m width, and a cyclist at 6 m/s 1.2 m, less than its length, so the swept bodies overlap.
// A faster item (a car) is swept with a step short enough that its bodies overlap too.
#pragma once

#include <vector>

#include "common/moving_obstacle.h"
#include "common/obstacle.h"
#include "corridor/corridor.h"

namespace autopath::control {

constexpr double kPredictionHorizon_s = corridor::Corridor::kMovingHorizon_s;
constexpr double kSweepStep_s = 0.2;

// The bodies each of `moving` may occupy over the prediction horizon (see the header), ids "ID@k".
std::vector<Obstacle> SweptPrediction(const std::vector<Obstacle>& moving);

}  // namespace autopath::control
