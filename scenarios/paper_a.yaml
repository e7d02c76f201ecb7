description: >
  The paper's scenario A (section IV-B, Fig. 8): four roadway items 7 m apart in the right lane of a
  straight two-lane road; the destination is 188 m down the road. A lattice solution exists: change to
  the left lane, pass the items, change back.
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
  - {id: barrel_1, kind: barrel, x_m: 60.0, y_m: 1.75}
  - {id: cone_1, kind: cone, x_m: 67.0, y_m: 1.75}
  - {id: sign_1, kind: sign, x_m: 74.0, y_m: 1.75}
  - {id: barrel_2, kind: barrel, x_m: 81.0, y_m: 1.75}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 40.0
seed: 1
