autopath_test(collision_test SOURCES collision_checker_test.cc DEPS autopath::collision)
