# The studies' pieces: scenario perturbations, safety ranks and summaries. Below sim (its runs use the
# perturbations).
autopath_module(study
  SOURCES perturbation.cc statistics.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map)

# The paper's studies as functions returning their results (issue 14, item 2): Table I's planners,
# section IV-A's SCP study and section V's course. Above sim and the planner factory; the bench
# commands (src/cli/bench_*.cc) print and write what these return.
autopath_module(study_runs
  SOURCES planner_study.cc closed_loop_study.cc
  PUBLIC_DEPS autopath::study autopath::sim autopath::control autopath::planning_factory)
