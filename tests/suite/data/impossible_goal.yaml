description: >
  scenarios/demo_curve.yaml with 4 s to drive its 180 m: a goal no stack can reach in time (tests/suite).
road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 12.0
  segments:
    - {kind: straight, length_m: 40.0}
    - {kind: arc, length_m: 50.0, radius_m: 80.0}
    - {kind: arc, length_m: 50.0, radius_m: -80.0}
    - {kind: straight, length_m: 50.0}
start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0, speed_mps: 0.0}
goal: {x_m: 178.6, y_m: 32.0, yaw_rad: 0.0, tolerance_m: 2.5, max_speed_mps: 1.0}
obstacles:
  - {id: parked_car_1, kind: parked_car, x_m: 25.0, y_m: -1.6}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 4.0
seed: 1
