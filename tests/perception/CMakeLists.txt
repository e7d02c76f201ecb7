autopath_test(perception_test SOURCES perception_test.cc DEPS autopath::perception)
autopath_test(upstream_errors_test SOURCES upstream_errors_test.cc DEPS autopath::perception)
autopath_test(traffic_light_perception_test SOURCES traffic_light_perception_test.cc DEPS autopath::perception)
