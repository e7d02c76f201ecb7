description: >
  The in-car course of section V (Fig. 9, in_car_course.yaml) with two pedestrians (issue 16): one steps
  off the right kerb at x = 62, after the barrels, when the car's front is 35 m away, and crosses both
  lanes; one crosses the curve (20 m into it) from the right kerb when the car is 30 m away. The car
  stops or slows for each, touches no one, and parks in the open slot.
road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 8.0
  segments:
    - {kind: straight, length_m: 70.0}
    - {kind: arc, length_m: 40.0, radius_m: 120.0}
    - {kind: straight, length_m: 60.0}
  parking:
    side: right
    start_s_m: 125.0
    slot_width_m: 2.7
    slot_length_m: 5.5
    slots: 6
    occupied: [0, 1, 2, 4, 5]
start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0, speed_mps: 0.0}
# Parked nose-in in the open slot 3, between the parked cars of slots 2 and 4: the rear axle 1.38 m behind
# the slot's centre (133.27, 12.01) and 0.15 m towards slot 2 (planning/lattice_builder.h says why).
goal: {x_m: 132.68, y_m: 13.26, yaw_rad: -1.2375, tolerance_m: 1.0, max_speed_mps: 0.5, parking_slot: 3}
obstacles:
  - {id: barrel_1, kind: barrel, x_m: 30.0, y_m: 1.75}
  - {id: barrel_2, kind: barrel, x_m: 36.0, y_m: 5.25}
  - {id: barrel_3, kind: barrel, x_m: 42.0, y_m: 1.75}
  - {id: barrel_4, kind: barrel, x_m: 48.0, y_m: 5.25}
moving_obstacles:
  - {id: pedestrian_1, kind: pedestrian, path: [[62.0, -1.0], [62.0, 8.0]], speed_mps: 1.4, trigger: {within_m: 35.0}}
  - {id: pedestrian_2, kind: pedestrian, path: [[90.07, 0.68], [88.58, 9.55]], speed_mps: 1.4, trigger: {within_m: 30.0}}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 60.0
seed: 1
