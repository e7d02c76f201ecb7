autopath_test(perception_test SOURCES perception_test.cc DEPS autopath::perception)
