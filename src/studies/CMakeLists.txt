# The paper's studies as functions returning their results (issue 14, item 2): Table I's planners,
# section IV-A's SCP study, the robustness study (issue 16) and section V's course. Above sim and the planner factory, so a module of
# its own (src/study's pieces sit below sim, which uses them); the bench commands (src/cli/bench_*.cc)
# print and write what these return.
autopath_module(studies
  SOURCES planner_study.cc closed_loop_study.cc robustness_study.cc
  PUBLIC_DEPS autopath::study autopath::sim autopath::control autopath::planning_factory)
