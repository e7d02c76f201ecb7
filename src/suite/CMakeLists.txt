# Regression suites (issue 15): suite files, cases as processes, summaries, JUnit XML, the diff of two
# runs and the review page. The `autopath suite` command (src/cli/suite_command.cc) is a thin layer on it.
autopath_module(suite
  SOURCES suite.cc process.cc case_runner.cc run_charts.cc summary.cc suite_diff.cc report_page.cc suite_runner.cc
  PUBLIC_DEPS autopath::sim nlohmann_json::nlohmann_json
  PRIVATE_DEPS autopath::plot autopath::study pugixml::pugixml)
