# The nightly regression: every shipped scenario with both stacks of the paper (aUToPath:
# controllers/autopath.yaml, and the lattice-only baseline: controllers/lattice.yaml) on the MuJoCo
# Bolt and on the dynamic bicycle model, three seeds each (`make regression`). Schema: suites/README.md.
# narrow_gap must end in a standstill; the others must reach their goal. The lattice-only baseline is
# expected to miss some where the paper says it does (paper_b has no lattice solution,
# scenarios/README.md): those cases fail here on purpose, and the pass rate per stack shows it.
description: every shipped scenario, both stacks, MuJoCo and the bicycle model, seeds 1-3
wall_limit_s: 900
cases:
  - scenarios: [../scenarios/paper_a.yaml, ../scenarios/paper_b.yaml, ../scenarios/root_four_barrels.yaml,
                ../scenarios/in_car_course.yaml, ../scenarios/demo_curve.yaml]
    controllers: [autopath, lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
  - scenarios: [../scenarios/narrow_gap.yaml]
    controllers: [autopath, lattice]
    plants: [mujoco, bicycle]
    seed_range: {from: 1, to: 3}
    expect: stop
