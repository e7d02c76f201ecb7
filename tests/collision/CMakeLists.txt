autopath_test(collision_test SOURCES collision_checker_test.cc DEPS autopath::collision)
autopath_test(signed_distance_test SOURCES signed_distance_test.cc DEPS autopath::collision)
