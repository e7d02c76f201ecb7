// Seeded perturbations of a scenario for the paper's studies: the barrels of the SCP study (section
// IV-A: each barrel moved by N(0, 1) m in x and in y, kept on the road) and the barrels and start of
// the in-car course (section V: within 0.3 m).
//
// "Kept on the road" is done by resampling, not clamping: a draw that would put any part of the
// barrel off the road is drawn again, so the offsets are the chosen distribution cut to the road
// (clamping would pile barrels up on the road edge). On the road means the barrel's centre lies in a
// car lane (between the lane's boundaries) and its footprint circle is clear of every road-edge and
// curb line. The start moves in position only; the rear axle must stay in a car lane.
//
// Determinism: trial `index` of seed `seed` draws from its own generator, seeded with (seed, index),
// so a trial is the same whatever the number of trials.
#pragma once

#include <cstdint>
#include <random>

#include "common/geometry.h"
#include "map/road_map.h"
#include "scenario/scenario.h"

namespace autopath::study {

struct Perturbation {
  enum class Kind { kNormal, kUniformDisc };
  Kind kind = Kind::kNormal;
  double scale_m = 1.0;   // kNormal: the standard deviation of each of x and y; kUniformDisc: the radius
};

// The generator of trial `index` for `seed`.
std::mt19937_64 TrialGenerator(std::uint64_t seed, int index);

// Whether a disc of `radius_m` about `centre` lies on the road of `map` (see above).
bool DiscOnRoad(const map::RoadMap& map, const Vec2& centre, double radius_m);

// `scenario` with each barrel (ObstacleKind::kBarrel) moved by `barrels`, other obstacles kept, and
// the start moved by `start` when given. Throws InputError (the scenario's file, key
// obstacles.<id> or start) when 1000 draws in a row leave an item off the road.
scenario::Scenario Perturb(const scenario::Scenario& scenario, const map::RoadMap& map, const Perturbation& barrels,
                           const Perturbation* start, std::mt19937_64& rng);

}  // namespace autopath::study
