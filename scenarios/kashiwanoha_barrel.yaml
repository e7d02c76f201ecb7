description: >
  scenarios/kashiwanoha_right_turn.yaml with a barrel on lanelet 34976, 1.15 m to the left of its
  centreline (0.1 m from the kerb-side bound of a 3.1 m lane): the car passes it on the right within
  its own lane (the lane's right bound is the centre line of a two-way road, which the map rules do not
  let a plan cross), then takes the junction's right turn. In Autoware's frame: MGRS square 54SVE,
  where the map lies 3.6 km east and 73.7 km north of the square's corner (the same route as the
  right-turn scenario's, converted; the grid's axes are turned 0.63 degrees from east and north here).
map:
  lanelet2: ../../shared/maps/kashiwanoha_lanelet2_map.osm
  projection: mgrs
  mgrs_grid: 54SVE
start: {x_m: 3721.44, y_m: 73725.10, yaw_rad: 0.479}
goal: {x_m: 3775.93, y_m: 73725.80, yaw_rad: -1.091}
obstacles:
  - {id: barrel_1, kind: barrel, x_m: 3733.78, y_m: 73732.78}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 45.0
seed: 1
