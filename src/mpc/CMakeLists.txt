autopath_module(mpc
  SOURCES mpc_config.cc corridor_nlp.cc corridor_mpc.cc reference.cc corridor_mpc_tracker.cc eigen_ldlt_solver.cc
  PUBLIC_DEPS autopath::common autopath::corridor
  PRIVATE_DEPS PkgConfig::IPOPT)
# Ipopt 3.11.9's headers for a custom linear solver, which Debian's coinor-libipopt-dev does not install.
target_include_directories(autopath_mpc SYSTEM PRIVATE ${PROJECT_SOURCE_DIR}/third_party/ipopt-3.11.9-internal/include)
