# The paper's studies (sections IV-A and V): scenario perturbations, safety ranks and summaries. The
# bench commands (src/cli/bench_studies.cc) run them through the closed-loop runner.
autopath_module(study
  SOURCES perturbation.cc statistics.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map)
