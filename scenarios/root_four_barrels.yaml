description: >
  The root scenario of the SCP study (section IV-A): four barrels on a straight two-lane road, two in
  each lane, staggered 15 m apart. The study perturbs each barrel by N(0, 1) m (kept on the road).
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
  - {id: barrel_1, kind: barrel, x_m: 40.0, y_m: 1.75}
  - {id: barrel_2, kind: barrel, x_m: 55.0, y_m: 5.25}
  - {id: barrel_3, kind: barrel, x_m: 70.0, y_m: 1.75}
  - {id: barrel_4, kind: barrel, x_m: 85.0, y_m: 5.25}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 40.0
seed: 1
