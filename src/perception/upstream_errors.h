// The errors between the world and what the stack is told (issue 16, item 3; the paper's conclusion:
// "false detections and localization drift"): a seeded model the closed-loop runner puts between the
// plant's true state and the stack. The stack sees the world only through it (sim/runner.cc); the
// metrics judge the true pose.
//
// Choices:
// - Localisation drift is a bias of the reported position, a random walk in x and y: each tick it moves
//   by N(0, drift_sigma_m^2 * period) per axis, so after t seconds its std per axis is drift_sigma_m *
//   sqrt(t). Heading and speed are reported as they are (the Bolt's IMU and wheel speeds drift far less
//   than its position fix).
// - Detections are what the sensor sees of the true world (perception.h) as a stack with the drifted
//   pose places them: a sensor measures items relative to the car, so a detection's world position
//   carries the same bias as the car's, and the relative geometry holds while the map-relative one
//   drifts. Each detection then gets N(0, detection_sigma_m^2) per axis, fresh each tick, and is
//   dropped with miss_probability (each tick on its own: a missed item is back the next tick).
// - False detections: random ones start as a Poisson process of false_rate_hz, each at a point drawn
//   uniformly over the sensor cone's area (at least 3 m from the sensor), fixed in the world frame the
//   stack believes, a cylinder false_size_m across, reported every tick for false_lifetime_s; scripted
//   ones (the scenario's scripted_false_detections) are reported over their interval while the cone
//   holds them. Ids "false_N" and "false_scripted_N"; neither is missed.
// - Latency: the stack gets, each tick, the detections of the latest tick at least
//   detection_latency_s old (nothing before the first).
// - Determinism: one std::mt19937_64 seeded from the run's seed and a constant, so the errors do not
//   share the planner's stream; the draws of a tick depend only on the seed and the ticks before.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <utility>
#include <vector>

#include "common/geometry.h"
#include "common/obstacle.h"
#include "scenario/scenario.h"

namespace autopath::perception {

// What the model did over a run, for metrics.json.
struct UpstreamErrorCounts {
  int missed_detections = 0;               // detections dropped
  int false_detections = 0;                // false detections started (random and scripted)
  double max_localisation_error_m = 0.0;   // the largest drift bias reported
};

class UpstreamErrorModel {
 public:
  // `period_s` > 0: the control period (one Localise and one Detect per tick).
  UpstreamErrorModel(const scenario::UpstreamErrors& errors, std::uint64_t seed, double period_s);

  // The pose the stack is told this tick for the true rear-axle pose `truth` (advances the drift).
  Pose2 Localise(const Pose2& truth);

  // What the stack is told at `t_s`: `seen` (the true obstacles the sensor sees now) as the model
  // distorts them, with false detections about `believed_sensor` (the sensor pose at the localised
  // pose) in `cone`, delayed by the latency. Call Localise first in the same tick.
  std::vector<Obstacle> Detect(double t_s, const std::vector<Obstacle>& seen, const Pose2& believed_sensor,
                               const scenario::SensorCone& cone);

  const Vec2& bias() const { return bias_; }
  const UpstreamErrorCounts& counts() const { return counts_; }

 private:
  struct Ghost {
    Obstacle obstacle;
    double end_s = 0.0;
  };

  scenario::UpstreamErrors errors_;
  double period_s_;
  std::mt19937_64 rng_;
  Vec2 bias_ = Vec2::Zero();
  std::vector<Ghost> ghosts_;
  std::vector<bool> scripted_started_;
  int next_ghost_ = 0;
  std::deque<std::pair<double, std::vector<Obstacle>>> pending_;   // (tick time, detections), oldest first
  UpstreamErrorCounts counts_;
};

}  // namespace autopath::perception
