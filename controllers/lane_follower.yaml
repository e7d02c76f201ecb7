# The testbed's lane follower: pure pursuit on the start lane's centreline with a jerk-limited speed
# loop. It ignores obstacles. Schema: controllers/README.md.
type: lane_follower
rate_hz: 20
command_latency: {mode: fixed, fixed_s: 0.001}   # simulated; a pure-pursuit tick takes well under 1 ms (README "Latency")
lane_follower:
  max_start_offset_m: 3.0
  tracker:
    lookahead_min_m: 4.0
    lookahead_time_s: 0.9
    cruise_speed_mps: 10.0
    speed_gain_1ps: 0.8
    max_accel_mps2: 1.5
    stop_decel_mps2: 1.2
    max_decel_mps2: 2.5
    max_lat_accel_mps2: 2.5
    stop_offset_m: 0.3
