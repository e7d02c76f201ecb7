// Seeded random barrel fields on StraightRoad (straight_road.h), issue 12's safety suite: 6 to 10
// barrels, each 8 to 14 m beyond the one before (the first 35 m ahead of the start, so the car meets it
// near cruise speed), each in a random lane at a random lateral offset of up to kMaxOffsetM from the lane
// centre (the barrel then stays inside its lane). The goal is kGoalBeyondM beyond the last barrel, in
// lane 0, and the road ends 20 m after it: the run is as short as the field allows.
//
// Determinism: everything is drawn, in the order above, from one std::mt19937_64 seeded with `seed`, with
// the standard integer and real distributions: the same seed gives the same field with this standard
// library.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "../support/obstacles.h"
#include "../support/straight_road.h"

namespace autopath::testing {

inline constexpr double kFirstBarrelAheadM = 35.0;
inline constexpr double kMaxOffsetM = 0.8;
inline constexpr double kGoalBeyondM = 25.0;

inline scenario::Scenario RandomBarrelField(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const int count = std::uniform_int_distribution<int>(6, 10)(rng);
  std::uniform_real_distribution<double> spacing(8.0, 14.0), offset(-kMaxOffsetM, kMaxOffsetM);
  std::uniform_int_distribution<int> lane(0, 1);
  const double start_x = StraightRoad(0.0).start.x_m;
  std::vector<Obstacle> barrels;
  double x = start_x + kFirstBarrelAheadM;
  for (int i = 0; i < count; ++i) {
    if (i > 0) x += spacing(rng);
    const double lane_centre = 1.75 + 3.5 * lane(rng);
    barrels.push_back(MakeBarrel(x, lane_centre + offset(rng), 0.3, "barrel_" + std::to_string(i)));
  }
  scenario::Scenario sc = StraightRoad(x + kGoalBeyondM + 20.0);
  sc.name = "barrel_field_" + std::to_string(seed);
  sc.seed = seed;
  sc.obstacles = std::move(barrels);
  return sc;
}

}  // namespace autopath::testing
