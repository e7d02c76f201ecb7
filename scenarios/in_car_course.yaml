description: >
  The in-car course of section V (Fig. 9): four barrels 6 m apart in alternating lanes, then a gently
  curved road, then a parking area on the right with one open slot to park in. Six metres is too short
  to change lanes between barrels, so the lattice alone fails between the first and the second barrel;
  the passage runs along the lane line.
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
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 60.0
seed: 1
