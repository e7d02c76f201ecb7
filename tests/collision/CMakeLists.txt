autopath_test(collision_test SOURCES collision_checker_test.cc DEPS autopath::collision)
autopath_test(signed_distance_test SOURCES signed_distance_test.cc DEPS autopath::collision)

# Collision checker speed (not a test): build/<preset>/tests/collision/autopath_bench_collision
add_executable(autopath_bench_collision collision_bench.cc)
target_link_libraries(autopath_bench_collision PRIVATE autopath::collision benchmark::benchmark autopath::warnings)
autopath_test(polygon_collision_test SOURCES polygon_collision_test.cc DEPS autopath::collision)
