# tests/suite: two cases that pass, one that cannot reach its goal, one that runs past its wall-clock limit.
description: a suite with failures
wall_limit_s: 60
cases:
  - scenarios: [../../../scenarios/demo_curve.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seeds: [1, 2]
  - scenarios: [impossible_goal.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seeds: [1]
  - name: hang
    scenarios: [../../../scenarios/root_four_barrels.yaml]
    controllers: [autopath]
    plants: [bicycle]
    seeds: [1]
    wall_limit_s: 1
