add_executable(autopath main.cc dbw_commands.cc run_command.cc data_paths.cc plant_factory.cc bench_planners.cc
  bench_studies.cc plot_plan.cc suite_command.cc)
target_link_libraries(autopath PRIVATE autopath::dbw autopath::dbw_config autopath::planning nlohmann_json::nlohmann_json autopath::controller_config autopath::sim autopath::control autopath::plant
  autopath::render_recorder autopath::plot autopath::study autopath::study_runs autopath::planning_factory autopath::suite CLI11::CLI11 autopath::warnings)
target_link_libraries(autopath PRIVATE PkgConfig::CAIRO)
target_compile_definitions(autopath PRIVATE AUTOPATH_SOURCE_ROOT="${AUTOPATH_SOURCE_ROOT}")
