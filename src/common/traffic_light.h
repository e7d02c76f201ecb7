// Traffic lights and the stop lines they govern (issue 16, item 1): what a scenario places or a
// Lanelet2 map's traffic_light regulatory elements give, and its phase at any time. The phase is a
// pure function of time (PhaseAt): the MuJoCo plant's lamps, the perception of the bicycle-model runs
// and the runner's red-light count all ask it, so every plant sees the same lights.
//
// Choices:
// - The cycle is red, then green, then yellow (the German and North American order; no red-yellow):
//   a light at time t is in the phase that (t + offset_s) falls in, modulo the cycle. Offset 0: red
//   from t = 0.
// - The default plan (kDefaultPlan), for a map's lights, which carry no timing: red 20 s, yellow 4 s,
//   green 20 s. 4 s of yellow is the urban amber of 50 km/h roads (3 s at 50 km/h is the German
//   minimum; 4 s also covers the stacks' 8-10 m/s with Table II braking: a car that cannot stop
//   within the limits when the yellow starts crosses the line before the red).
// - A stop line is a segment; a crossing is the front bumper centre's passage across it (inside its
//   two ends), in either direction: a Lanelet2 ref_line spans its own lane only, so the other
//   direction's traffic does not cross it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "common/geometry.h"

namespace autopath {

enum class LightPhase { kRed, kYellow, kGreen };
const char* ToString(LightPhase phase);

struct PhasePlan {
  double red_s = 20.0;
  double yellow_s = 4.0;
  double green_s = 20.0;
  double cycle_s() const { return red_s + yellow_s + green_s; }
};

inline constexpr PhasePlan kDefaultPlan{};

// A stop line: a segment across the lane(s) it holds, world frame.
struct StopLine {
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
};

struct TrafficLight {
  std::string id;                         // unique within a run; a map's lights: the regulatory element's
  Vec2 position = Vec2::Zero();           // the light's pole (what the sensor must see), world frame
  StopLine stop_line;                     // the stop line it governs
  PhasePlan plan;
  double offset_s = 0.0;                  // where in its cycle the light is at t = 0
};

// The phase of `light` at time `t_s` (see above).
LightPhase PhaseAt(const TrafficLight& light, double t_s);

// Where the segment from `p` to `q` crosses `line`: the fraction along p-q in [0, 1],
// or none (parallel, or passing beyond an end of the line). A touch at p counts, one at q does not,
// so a point moving along a chain of segments crosses once.
std::optional<double> StopLineCrossing(const StopLine& line, const Vec2& p, const Vec2& q);

}  // namespace autopath
