# tests/suite: the review page test; one case that passes, one that fails (and so, with --video
# failed, is run again for its video: 4 s of driving).
description: a passing and a failing case
wall_limit_s: 120
cases:
  - scenarios: [../../../scenarios/demo_curve.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seeds: [1]
  - scenarios: [impossible_goal.yaml]
    controllers: [lane_follower]
    plants: [bicycle]
    seeds: [1]
