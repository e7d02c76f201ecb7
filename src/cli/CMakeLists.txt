add_executable(autopath main.cc dbw_commands.cc run_command.cc data_paths.cc plant_factory.cc bench_planners.cc
  bench_studies.cc plot_plan.cc suite_command.cc)
target_link_libraries(autopath PRIVATE autopath::dbw autopath::dbw_config autopath::planning nlohmann_json::nlohmann_json autopath::controller_config autopath::sim autopath::control autopath::plant
  autopath::sim_video autopath::plot autopath::study autopath::studies autopath::planning_factory autopath::suite autopath::suite_config CLI11::CLI11 autopath::warnings)
target_link_libraries(autopath PRIVATE PkgConfig::CAIRO)
target_compile_definitions(autopath PRIVATE AUTOPATH_SOURCE_ROOT="${AUTOPATH_SOURCE_ROOT}")
