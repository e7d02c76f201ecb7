autopath_test(cli_test SOURCES cli_test.cc DEPS nlohmann_json::nlohmann_json LABELS closed_loop)
target_compile_definitions(cli_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(cli_test autopath)
