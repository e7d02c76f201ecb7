autopath_test(commonroad_test SOURCES commonroad_loader_test.cc DEPS autopath::commonroad autopath::config)
