autopath_test(common_test SOURCES geometry_test.cc input_error_test.cc braking_test.cc polygon_test.cc invalid_config_test.cc DEPS autopath::common)
