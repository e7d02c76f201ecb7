# tests/suite: a case long enough (about 10 s) to be killed with SIGKILL while it runs, and a short one.
description: the kill -9 test
wall_limit_s: 120
cases:
  - scenarios: [../../../scenarios/root_four_barrels.yaml]
    controllers: [autopath]
    plants: [bicycle]
    seeds: [1]
  - scenarios: [../../../scenarios/demo_curve.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seeds: [1]
