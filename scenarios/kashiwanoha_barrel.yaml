description: >
  scenarios/kashiwanoha_right_turn.yaml with a barrel on lanelet 34976, 1.15 m to the left of its
  centreline (0.1 m from the kerb-side bound of a 3.1 m lane): the car passes it on the right within
  its own lane (the lane's right bound is the centre line of a two-way road, which the map rules do not
  let a plan cross), then takes the junction's right turn.
map:
  lanelet2: ../../shared/maps/kashiwanoha_lanelet2_map.osm
  projection: tangent
start: {x_m: -29.2, y_m: -52.1, yaw_rad: 0.49}
goal: {x_m: 25.3, y_m: -50.8, yaw_rad: -1.08}
obstacles:
  - {id: barrel_1, kind: barrel, x_m: -16.94, y_m: -44.28}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 45.0
seed: 1
