# Issue 12's safety suite (ctest -L safety): whole runs on the MuJoCo car, several tests so ctest -j runs them side by side.
autopath_test(safety_test SOURCES safety_test.cc DEPS autopath::sim autopath::controller_config LABELS safety)
