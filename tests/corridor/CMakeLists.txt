autopath_test(autopath_corridor_test
  SOURCES corridor_test.cc
  DEPS autopath::corridor)
target_include_directories(autopath_corridor_test PRIVATE ${PROJECT_SOURCE_DIR})
