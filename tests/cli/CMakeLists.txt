autopath_test(cli_test SOURCES cli_test.cc DEPS nlohmann_json::nlohmann_json LABELS closed_loop)
target_compile_definitions(cli_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(cli_test autopath)

# The study bench commands (issue 6, item 4): short closed-loop runs, and the argument checks apart.
autopath_test(bench_studies_test SOURCES bench_studies_test.cc DEPS nlohmann_json::nlohmann_json PkgConfig::CAIRO
  LABELS closed_loop)
target_compile_definitions(bench_studies_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(bench_studies_test autopath)
autopath_test(bench_studies_args_test SOURCES bench_studies_args_test.cc)
target_compile_definitions(bench_studies_args_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(bench_studies_args_test autopath)

# `bench map` on Autoware's Kashiwanoha map (issue 13, item 3): a map load per test, no closed loop.
autopath_test(bench_map_test SOURCES bench_map_test.cc)
target_compile_definitions(bench_map_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(bench_map_test autopath)
