autopath_test(autopath_mpc_test
  SOURCES corridor_mpc_test.cc corridor_nlp_test.cc
  DEPS autopath::mpc PkgConfig::IPOPT)
target_include_directories(autopath_mpc_test PRIVATE ${PROJECT_SOURCE_DIR})
