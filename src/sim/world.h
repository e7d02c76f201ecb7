// The static world of a scenario as the stack and the runner use it: the road map (built from the
// procedural road, or read from the Lanelet2 file) and the collision model holding every obstacle
// (the ground truth the runner measures clearance against; perception decides what the stack sees).
#pragma once

#include "collision/collision_checker.h"
#include "map/road_map.h"
#include "scenario/scenario.h"

namespace autopath::sim {

// Throws InputError for a map file that cannot be read or parsed.
map::RoadMap BuildMap(const scenario::Scenario& scenario);

// A collision model of the car against all of the scenario's obstacles, with no safety margin: what
// the car really touches.
collision::CollisionChecker GroundTruthCollision(const scenario::Scenario& scenario, const VehicleParams& vehicle);

}  // namespace autopath::sim
