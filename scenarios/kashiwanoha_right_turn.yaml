description: >
  Autoware's Kashiwanoha map (scenario_simulator_v2, ../shared/maps/README.md): left-hand traffic,
  10 km/h, short lanelets with untyped bounds, right bounds stored backwards. From lanelet 34976 east
  through the junction at about (4, -35), taking its right turn (lanelet 34651, turn_direction right:
  the long turn across the opposite lane), to lanelet 34630 heading south-east; about 70 m, no obstacles.
map:
  lanelet2: ../../shared/maps/kashiwanoha_lanelet2_map.osm
  projection: tangent               # about the map's first node (35.903556 N, 139.933400 E)
start: {x_m: -29.2, y_m: -52.1, yaw_rad: 0.49}
goal: {x_m: 25.3, y_m: -50.8, yaw_rad: -1.08}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 45.0
seed: 1
