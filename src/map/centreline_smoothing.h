// Centrelines of surveyed maps (Lanelet2, CommonRoad) with the road's curvature, not their polyline's.
//
// A mapped centreline is the mean of two bound polylines with a vertex every few metres, and each vertex
// is a kink: sampled at 1 m, a 20 degree kink reads as a 0.17 1/m curvature spike. Before smoothing, 11
// of the Karlsruhe map's 422 car lanes and 16 of Kashiwanoha's 77 turned tighter than the Bolt's
// full-lock radius (4.67 m) somewhere; after it, 0 and 10 (those are turns the road itself makes that
// tight: tests/planning/map_routes_test counts the points).
//
// Each point moves to the Gaussian-weighted mean (standard deviation `sigma_m` of arc length, window
// +-3 sigma) of the raw points around it; yaw and curvature are then taken again from the smoothed
// points (HeadingsAndCurvatures, as AddLane does), and s and each lane's length from their chords.
//
// Choices:
// - Where a lane continues into exactly one lane that has no other predecessor (a plain chain), the
//   window reaches into that lane (and on, over short lanes), so both sides of the joint see the same
//   points and move alike, and the kink of lanelets meeting at an angle is smoothed too. At a branch,
//   a merge or an open end the chain ends: the point there stays, and the window's half-width is at
//   most the distance to it, so every branch still starts where its siblings do.
// - A point the smoothing would move off the drivable area (drivable_area.h: the lanes' polygons, which
//   the smoothing does not change) moves only as far towards its smoothed place as stays on it (a
//   bisection of the shift), so no centreline point leaves the road: on the Karlsruhe map a joint's
//   smoothed point fell 0.14 m outside every lane without this.
#pragma once

#include "map/road_map.h"

namespace autopath::map {

// Throws std::invalid_argument for a sigma_m that is not positive.
void SmoothCentrelines(RoadMap& map, double sigma_m);

}  // namespace autopath::map
