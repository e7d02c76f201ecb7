# Regression suites (issue 15). suite_test: the library alone (unit); suite_run_test: `autopath suite`
# on short bicycle-model cases (closed_loop); suite_page_test: the review page in headless Chromium
# (render); suite_slurm_test: suites/smoke.yaml as a job array on a private single-node Slurm cluster.
autopath_test(suite_test SOURCES suite_test.cc DEPS autopath::suite autopath::suite_config)

autopath_test(suite_run_test SOURCES suite_run_test.cc DEPS nlohmann_json::nlohmann_json LABELS closed_loop)
target_compile_definitions(suite_run_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(suite_run_test autopath)

autopath_test(suite_page_test SOURCES page_test.cc DEPS nlohmann_json::nlohmann_json LABELS render)
target_compile_definitions(suite_page_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(suite_page_test autopath)

autopath_test(suite_slurm_test SOURCES slurm_test.cc DEPS nlohmann_json::nlohmann_json LABELS closed_loop)
target_compile_definitions(suite_slurm_test PRIVATE AUTOPATH_BINARY="$<TARGET_FILE:autopath>")
add_dependencies(suite_slurm_test autopath)
