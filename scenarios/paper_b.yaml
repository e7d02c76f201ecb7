description: >
  The paper's scenario B (section IV-B, Fig. 8): two obstructions, a parked car in the right lane and a
  barricade in the left lane, 2 m apart across the lane line, leave a passage only slightly wider than
  the car (1.77 m). Both lane centrelines are blocked and a lane change cannot thread the gap at an
  angle, so there is no lattice solution; the destination is 188 m down the road.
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
  # Right obstruction spans y in [0.40, 2.50]; left one spans y in [4.50, 7.00]: a 2.0 m gap about y = 3.5.
  - {id: parked_car_1, kind: parked_car, x_m: 80.0, y_m: 1.45, length_m: 4.6, width_m: 2.1}
  - {id: barricade_1, kind: barricade, x_m: 80.0, y_m: 5.75, length_m: 4.6, width_m: 2.5}
sensor: {range_m: 40.0, fov_rad: 1.75}
# A guard against a run that never ends, not a figure of the paper: the default stack takes 39 s (it
# threads the 2.0 m gap at the lateral-room speed limit, controllers/README.md), so 60 s.
time_limit_s: 60.0
seed: 1
