description: >
  Scenario #10 of `autopath bench scp --seed 1` (root_four_barrels with each barrel moved by N(0, 1) m),
  kept as a regression case: from standstill, the corridor MPC's warm starts failed every other tick
  here and the car never moved off until a failed warm solve was retried cold in the same tick.
road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 8.0
  segments:
    - {kind: straight, length_m: 130.0}
start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0, speed_mps: 0.0}
goal: {x_m: 115.0, y_m: 1.75, yaw_rad: 0.0, tolerance_m: 2.0, max_speed_mps: 1.0}
obstacles:
  - {id: barrel_1, kind: barrel, x_m: 39.05209208813933, y_m: 2.303515935901432}
  - {id: barrel_2, kind: barrel, x_m: 55.80505324125307, y_m: 5.073354512267638}
  - {id: barrel_3, kind: barrel, x_m: 70.08951953792862, y_m: 1.075269394476231}
  - {id: barrel_4, kind: barrel, x_m: 83.9178578602189, y_m: 4.485784559643893}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 10.0
seed: 11
