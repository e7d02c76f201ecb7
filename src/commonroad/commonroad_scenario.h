// A CommonRoad scenario file (2018b or 2020a) as a scenario::Scenario (issue 13, item 4): its lanelet
// network is the map (lanelet_network.h, read again from the file by sim::BuildMap), its static
// obstacles the roadway items, one planning problem the start and the goal. Parses text; no file I/O.
//
// What is read, and the choices where CommonRoad leaves room:
// - Reference point: CommonRoad's positions are the centre of the vehicle's rectangle (its shape is
//   centred on its state; commonroad-io's KSState), the project's poses the rear axle's. The start is
//   moved back by VehicleParams::rear_axle_to_centre_m() along its orientation (1.38 m for the Bolt);
//   goal areas are tested on the footprint's centre (scenario/goal_region.h).
// - Static obstacles (2018b <obstacle> with role static, 2020a <staticObstacle>): each shape, placed by
//   the obstacle's initial position and orientation, becomes one roadway item, id "ID" (or "ID.K" for
//   the K-th of several shapes): a rectangle of a vehicle type (parkedVehicle, car, truck, bus,
//   motorcycle, taxi, priorityVehicle) a parked_car box, of a constructionZone a barricade box, of any
//   other type a 4-corner polygon; a circle a pillar; a polygon a polygon item. CommonRoad gives no
//   heights: 3 m for trucks, buses, buildings and pillars, 1.5 m for other vehicles, 1 m for the rest.
//   An initial state with an uncertain (interval or shape) position or orientation is refused.
// - Dynamic obstacles are not driven yet (moving items come with a later issue): their ids go to
//   Scenario::ignored_dynamic_obstacles and a note says so; their trajectories are not read.
// - The planning problem: `planning_problem` names one by id, else the file's first. Its initial state
//   is the start (position, orientation, velocity; yaw rate and slip angle are not used: the plants
//   start straight). Its goal states are the goal region: areas (shapes in the world frame, or lanelet
//   references, which become the lanelets' outlines), orientation, velocity and time intervals (steps
//   times the time step, from the initial state's step). An exact value is taken as an interval of one.
// - The planners' destination (scenario::Goal's pose, which planning::DestinationOf hands on): the
//   planners end on a lane's map point, driving forwards, so the destination is the car-lane map point
//   whose footprint centre lies in a goal state's area with a heading in its orientation interval, with
//   the footprint (grown by 0.1 m) clear of the static obstacles, farthest from the start among those
//   at least 1 m inside their area (or half as deep as the deepest one), ahead of the start if any is:
//   the car drives through the area and stops in it, off its edge, and a time window finds it inside
//   for as long as can be. Tolerances 1 m and 0.3 rad (the point itself). Arrival speed: the
//   goal's highest velocity if above 0, else 1 m/s (the stacks stop at the path's end in any case).
//   When no map point qualifies, the destination is the first area's centre (moved to the rear axle, at
//   the middle of the orientation interval or the nearest lane's heading) with the area's reach and
//   half the interval as tolerances, and a note says why the planners will refuse it (how far the
//   nearest lane point is, and how far its heading is off).
// - The rest: the time limit is the goal's latest time (at most 3600 s; 60 s when a goal state has no
//   time), the sensor cone 150 m and 2 rad (CommonRoad has none; 150 m sees past the 125 m a
//   highway-speed car needs to stop at the governor's comfort braking), the seed 0; the name is the
//   file's stem, with "_ID" of the planning problem when the file holds more than one.
// Errors (InputError at the element's line): those of commonroad_file.h and lanelet_network.h, a
// duplicate id, an unknown obstacle role or type, an obstacle or goal shape that is not a simple
// polygon, a planning problem that does not exist, an initial state without position, orientation or
// time or with a negative velocity, a goal state without time, or with an empty area.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "common/vehicle_params.h"
#include "scenario/scenario.h"

namespace autopath::commonroad {

struct ScenarioOptions {
  std::optional<std::string> planning_problem;   // an id; none: the file's first
  VehicleParams vehicle;                          // the reference point conversion and the destination's footprint
  double sensor_range_m = 150.0;
  double sensor_fov_rad = 2.0;
};

// `file_name` names the text in errors and is the scenario's map file (Scenario::map, format
// kCommonRoad). Throws InputError.
scenario::Scenario LoadCommonRoadScenario(std::string_view xml, const std::string& file_name, const ScenarioOptions& options = {});

// The ids of the file's planning problems, in file order.
std::vector<std::string> PlanningProblemIds(std::string_view xml, const std::string& file_name);

}  // namespace autopath::commonroad
