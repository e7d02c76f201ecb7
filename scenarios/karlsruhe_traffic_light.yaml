description: >
  A signalised crossing on the Lanelet2 example map of Karlsruhe (../shared/maps/lanelet2_mapping_example.osm,
  right-hand traffic, 50 km/h): westbound on lanelet 45080 towards the junction at about (1168, 580),
  whose stop line (way 43548, across the three approach lanes) holds the traffic_light regulatory
  elements 45232 and 45234; straight on through it to lanelet 45154. The lights' timing is set
  here (the map has none): red for the first 15 s, then 30 s of green; the car reaches the line on red,
  stops with its bumper behind it, and goes on green. About 120 m.
map:
  lanelet2: ../../shared/maps/lanelet2_mapping_example.osm
  origin: {lat_deg: 49.0, lon_deg: 8.4}
start: {x_m: 1217.7, y_m: 562.1, yaw_rad: 2.78}
goal: {x_m: 1104.5, y_m: 604.2, yaw_rad: 2.81}
traffic_lights:
  - {id: "45232", phases: {red_s: 15.0, yellow_s: 4.0, green_s: 30.0}}
  - {id: "45234", phases: {red_s: 15.0, yellow_s: 4.0, green_s: 30.0}}
sensor: {range_m: 40.0, fov_rad: 1.75}
time_limit_s: 60.0
seed: 1
