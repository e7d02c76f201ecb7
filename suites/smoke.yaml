# The smoke suite: a few short cases on the dynamic bicycle model, under a minute on one core
# (autopath suite run suites/smoke.yaml). Schema: suites/README.md.
description: short bicycle-model runs of both MPC stacks, the stop before a gap too narrow, and the lane follower
wall_limit_s: 120
cases:
  - name: root_perturbed
    scenarios: [../scenarios/root_four_barrels.yaml]
    controllers: [autopath]
    plants: [bicycle]
    seeds: [1]
    perturb: {obstacles_sigma_m: 0.3, start_radius_m: 0.3}
    metrics:
      min_obstacle_distance_m: {min: 0.2}
  - scenarios: [../scenarios/paper_a.yaml]
    controllers: [lattice]
    plants: [bicycle]
    seeds: [1]
  - scenarios: [../scenarios/narrow_gap.yaml]
    controllers: [autopath]
    plants: [bicycle]
    seeds: [1]
    expect: stop
  - scenarios: [../scenarios/demo_curve.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seed_range: {from: 1, to: 2}
