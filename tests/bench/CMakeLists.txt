# Plant speed: physics steps per second of the MuJoCo plant (car alone, and with a scenario's
# obstacles) and of the bicycle plant, side by side (Google Benchmark; not a test).
# Run: build/<preset>/tests/bench/autopath_bench_plant   (or `make bench`)
add_executable(autopath_bench_plant plant_bench.cc)
target_link_libraries(autopath_bench_plant PRIVATE autopath::plant autopath::config benchmark::benchmark
  autopath::warnings)
target_compile_definitions(autopath_bench_plant PRIVATE AUTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
