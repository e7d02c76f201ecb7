autopath_test(study_test SOURCES study_test.cc DEPS autopath::study autopath::sim autopath::config)
# The studies as functions (issue 14, item 2): stand-in trial runners and Table I's planner runs.
autopath_test(study_runs_test SOURCES study_runs_test.cc DEPS autopath::studies autopath::controller_config)
# The robustness study (issue 16, item 4) with a stand-in trial runner.
autopath_test(robustness_study_test SOURCES robustness_study_test.cc DEPS autopath::studies autopath::controller_config)
