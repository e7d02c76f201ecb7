description: >
  Issue 12's first case: scenario B's road with the barricade moved 0.43 m towards the parked car, so the
  passage between them is 1.57 m, narrower than the car (1.77 m). No path passes it: the stack must
  stand still before the obstructions (the minimum-risk stop, a margin before them) and touch nothing.
road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 11.0
  segments:
    - {kind: straight, length_m: 220.0}
start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0, speed_mps: 0.0}
goal: {x_m: 193.0, y_m: 1.75, yaw_rad: 0.0, tolerance_m: 2.0, max_speed_mps: 1.0}
obstacles:
  # Right obstruction spans y in [0.40, 2.50]; left one spans y in [4.07, 6.57]: a 1.57 m gap.
  - {id: parked_car_1, kind: parked_car, x_m: 80.0, y_m: 1.45, length_m: 4.6, width_m: 2.1}
  - {id: barricade_1, kind: barricade, x_m: 80.0, y_m: 5.32, length_m: 4.6, width_m: 2.5}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 40.0
seed: 1
