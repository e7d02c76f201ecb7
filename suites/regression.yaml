# The nightly regression: every shipped scenario with both stacks of the paper (aUToPath:
# controllers/autopath.yaml, and the lattice-only baseline: controllers/lattice.yaml) on the MuJoCo
# Bolt and on the dynamic bicycle model, three seeds each (`make regression`). Schema: suites/README.md.
# Each case states what the stack must do there, so the suite passes when nothing has regressed:
# aUToPath reaches every goal; the lattice-only baseline reaches the goals whose lane is open and,
# where an obstacle blocks the lane it would have to leave the lattice to pass (paper_b: the paper's
# Table I; the barrels of root_four_barrels, the course and kashiwanoha_barrel), stops before it with
# no contact; narrow_gap is a stop for both (the gap is narrower than the car). The pedestrian
# scenarios (issue 16) are aUToPath's, each with at least 0.5 m to the pedestrians.
description: every shipped scenario, both stacks, MuJoCo and the bicycle model, seeds 1-3
wall_limit_s: 900
cases:
  - scenarios: [../scenarios/paper_a.yaml, ../scenarios/paper_b.yaml, ../scenarios/root_four_barrels.yaml,
                ../scenarios/in_car_course.yaml, ../scenarios/demo_curve.yaml,
                ../scenarios/kashiwanoha_right_turn.yaml, ../scenarios/kashiwanoha_barrel.yaml]
    controllers: [autopath]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
  - scenarios: [../scenarios/paper_a.yaml, ../scenarios/demo_curve.yaml, ../scenarios/kashiwanoha_right_turn.yaml]
    controllers: [lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
  - scenarios: [../scenarios/paper_b.yaml, ../scenarios/root_four_barrels.yaml, ../scenarios/in_car_course.yaml,
                ../scenarios/kashiwanoha_barrel.yaml]
    controllers: [lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
    expect: stop
  - scenarios: [../scenarios/pedestrian_between_parked_cars.yaml, ../scenarios/in_car_course_pedestrians.yaml]
    controllers: [autopath]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
    metrics: {min_moving_clearance_m: {min: 0.5}}
  - scenarios: [../scenarios/narrow_gap.yaml]
    controllers: [autopath, lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
    expect: stop
  # Issue 16, item 1: a signalised crossing on the Karlsruhe map; both stacks stop on red, go on green.
  - scenarios: [../scenarios/karlsruhe_traffic_light.yaml]
    controllers: [autopath, lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
