autopath_test(autopath_mpc_test
  SOURCES corridor_mpc_test.cc corridor_nlp_test.cc corridor_mpc_tracker_test.cc eigen_ldlt_solver_test.cc
  DEPS autopath::mpc PkgConfig::IPOPT)
target_include_directories(autopath_mpc_test PRIVATE ${PROJECT_SOURCE_DIR})
target_include_directories(autopath_mpc_test SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/ipopt-3.11.9-internal/include)
# The MPC's solve time per tick (issue 6, item 4); run by hand, not by ctest.
add_executable(autopath_bench_mpc bench_mpc.cc)
target_link_libraries(autopath_bench_mpc PRIVATE autopath::mpc benchmark::benchmark autopath::warnings)
target_include_directories(autopath_bench_mpc PRIVATE ${PROJECT_SOURCE_DIR})
autopath_test(autopath_mpc_config_test
  SOURCES mpc_config_loader_test.cc
  DEPS autopath::mpc_config)
