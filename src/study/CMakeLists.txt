# The studies' pieces: scenario perturbations, safety ranks and summaries. Below sim (its runs use the
# perturbations).
autopath_module(study
  SOURCES perturbation.cc statistics.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map)
