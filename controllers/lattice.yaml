# The paper's "Lattice" baseline stack: the lattice planner over the map (no free-space sampling),
# replanning through the path supervisor, and the same corridor and SCP corridor MPC as the aUToPath
# stack (sections III-B, III-C). Schema: controllers/README.md.
type: corridor_mpc
rate_hz: 20
command_latency: {mode: fixed, fixed_s: 0.02}   # simulated; the MPC tick's p95 on an idle machine is 17 ms (README "Latency")
corridor_mpc:
  planner: lattice
  lattice:
    lane_change_lengths_m: [12.0, 20.0, 30.0]
    lane_change_penalty_m: 2.0
    turn_radius_margin: 1.5
    curve_step_m: 1.0
  lattice_planner:
    time_budget_s: 0.5
    connect_radius_m: 12.0
    connect_max_heading_rad: 0.6
  collision:
    safety_margin_m: 0.2
    edge_resolution_m: 0.25
  supervisor:
    stray_threshold_m: 1.5
    moved_threshold_m: 0.2
    min_replan_interval_s: 1.0
    check_horizon_m: 80.0
    improvement_threshold_m: 1.0
    replan_lead_m: 3.0              # a replan starts on the path, this far ahead of the car
    planner_latency: {mode: modelled, base_s: 0.0, per_check_s: 6.0e-6, per_expansion_s: 0.0}   # simulated: about 6 us of CPU a footprint check, fitted to measured plans (README "Latency")
  corridor:
    search_radius_m: 12.0
    lane_window_m: 10.0
    off_centre_m: 0.3
    crossed_line_distance_m: 0.5
    boundary_spacing_m: 0.5
    circle_points: 16
    box_edge_spacing_m: 0.5
  mpc:
    horizon: 40
    step_m: 1.0
    scp_iterations: 4               # the paper's k
    stop_when_converged: false
    converged_tol_m: 0.001
    buffer_m: 0.3
    margin_m: 0.05                  # between the Bolt's rectangle and a boundary point
    min_speed_mps: 0.1
    max_speed_mps: 15.0
    max_steer_rad: 0.52
    max_accel_mps2: 2.0             # comfort; Table II allows 3.0
    max_steer_step_rad: 0.1
    max_steer_rate_radps: 0.6
    max_jerk_mps3: 0.9
    max_lat_accel_mps2: 3.0
    max_solver_iterations: 100
    max_warm_solver_iterations: 30  # a warm start not converged by then is retried cold
    max_solver_time_s: 0.5
    linear_solver: eigen_ldlt       # Eigen's LDL^T under Ipopt; mumps: Ipopt's MUMPS
    first_linearization: previous_solution   # or planner_path (the paper's III-C; controllers/README.md)
    weights: {speed: 1.0, steer: 1.0, accel: 1.0, steer_step: 200.0, tracking: 0.5, slack_left: 50.0, slack_right: 50.0}
  speed:
    cruise_mps: 10.0
    lat_accel_fraction: 0.7
    stop_decel_mps2: 1.0
  stop_governor:                    # the speed reference stays one the car can stop from (jerk-limited)
    decel_mps2: 2.5                 # the runner's comfort stop: below Table II's 3.0 for the plants' overshoot
    jerk_mps3: 0.9                  # Table II
    margin_m: 1.0                   # before the first blocked or unseen point of the path
  fallback_tracker:
    lookahead_min_m: 4.0
    lookahead_time_s: 0.5
    cruise_speed_mps: 10.0
    speed_gain_1ps: 0.8
    max_accel_mps2: 1.5
    stop_decel_mps2: 1.2
    max_decel_mps2: 2.5
    max_lat_accel_mps2: 2.5
    stop_offset_m: 0.3
  mpc_failure_grace_s: 1.0
