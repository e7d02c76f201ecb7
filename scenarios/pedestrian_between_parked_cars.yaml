description: >
  A street at 30 km/h with cars parked along the right kerb, off the road. A pedestrian waits in the
  gap between two of them at x = 80 and steps out across the road as the car comes (its front 38 m
  away); the parked cars hide the pedestrian until they step past them, about 0.8 s later. The car
  must stop or slow for them with no contact and drive on to the goal once they have crossed.
road:
  origin: {x_m: 0.0, y_m: 0.0, yaw_rad: 0.0}
  lanes: 2
  lane_width_m: 3.5
  lines: [road_edge, dashed, road_edge]
  speed_limit_mps: 8.3
  segments: [{kind: straight, length_m: 170.0}]
start: {x_m: 5.0, y_m: 1.75, yaw_rad: 0.0}
goal: {x_m: 155.0, y_m: 1.75, yaw_rad: 0.0}
obstacles:
  - {id: parked_1, kind: parked_car, x_m: 57.5, y_m: -1.1}
  - {id: parked_2, kind: parked_car, x_m: 63.0, y_m: -1.1}
  - {id: parked_3, kind: parked_car, x_m: 68.5, y_m: -1.1}
  - {id: parked_4, kind: parked_car, x_m: 75.5, y_m: -1.1}
  - {id: parked_5, kind: parked_car, x_m: 84.5, y_m: -1.1}
  - {id: parked_6, kind: parked_car, x_m: 90.0, y_m: -1.1}
moving_obstacles:
  - {id: pedestrian, kind: pedestrian, path: [[80.0, -1.6], [80.0, 9.0]], speed_mps: 1.4, trigger: {within_m: 38.0}}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 60.0
seed: 1
