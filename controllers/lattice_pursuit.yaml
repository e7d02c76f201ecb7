# The lattice pursuit stack: the lattice planner over the map against the obstacles perception reports,
# replanning when one appears or the car strays, and the path tracker (pure pursuit) driving the path.
# The paper's "Lattice" baseline with a pure-pursuit tracker in place of the corridor MPC (the baseline
# itself is controllers/lattice.yaml). Schema: controllers/README.md.
type: lattice_pursuit
rate_hz: 20
command_latency: {mode: fixed, fixed_s: 0.001}   # simulated; a pure-pursuit tick takes well under 1 ms (README "Latency")
lattice_pursuit:
  tracker:
    lookahead_min_m: 4.0
    lookahead_time_s: 0.5
    cruise_speed_mps: 10.0
    speed_gain_1ps: 0.8
    max_accel_mps2: 1.5
    stop_decel_mps2: 1.2
    max_decel_mps2: 2.5
    max_lat_accel_mps2: 2.5
    stop_offset_m: 0.3
  lattice:
    lane_change_lengths_m: [12.0, 20.0, 30.0]
    lane_change_penalty_m: 2.0
    turn_radius_margin: 1.5
    curve_step_m: 1.0
  planner:
    time_budget_s: 0.5
    connect_radius_m: 12.0
    connect_max_heading_rad: 0.6
  collision:
    safety_margin_m: 0.3           # room for the path tracker's tracking error on lane changes
    edge_resolution_m: 0.25
  supervisor:
    stray_threshold_m: 1.5
    moved_threshold_m: 0.2
    min_replan_interval_s: 1.0
    check_horizon_m: 80.0
    improvement_threshold_m: 1.0
    replan_lead_m: 3.0              # a replan starts on the path, this far ahead of the car
    planner_latency: {mode: modelled, base_s: 0.0, per_check_s: 6.0e-6, per_expansion_s: 0.0}   # simulated: about 6 us of CPU a footprint check, fitted to measured plans (README "Latency")
  stop_governor:                    # the speed reference stays one the car can stop from (jerk-limited)
    decel_mps2: 2.5                 # the runner's comfort stop: below Table II's 3.0 for the plants' overshoot
    jerk_mps3: 0.9                  # Table II
    margin_m: 1.0                   # before the first blocked or unseen point of the path
