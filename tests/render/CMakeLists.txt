# Render checks: offscreen MuJoCo frames, overlays, mp4 and PNG output. Small frames, few of them.
add_library(autopath_render_test_support STATIC test_scene.cc image_probe.cc video_decode.cc)
target_link_libraries(autopath_render_test_support
  PUBLIC autopath::render mujoco::mujoco Eigen3::Eigen
  PRIVATE autopath::warnings PkgConfig::AV)

add_executable(autopath_video_kill_helper video_kill_helper.cc)
target_link_libraries(autopath_video_kill_helper PRIVATE autopath::render autopath::warnings)

autopath_test(render_overlay_test SOURCES overlay_test.cc frame_clock_test.cc DEPS autopath::render)
autopath_test(render_road_overlay_test SOURCES road_overlay_test.cc DEPS autopath::render_recorder)
autopath_test(render_test
  SOURCES renderer_test.cc png_writer_test.cc video_writer_test.cc
  DEPS autopath_render_test_support PkgConfig::CAIRO
  LABELS render)
target_compile_definitions(render_test PRIVATE
  AUTOPATH_VIDEO_KILL_HELPER="$<TARGET_FILE:autopath_video_kill_helper>")
add_dependencies(render_test autopath_video_kill_helper)

autopath_test(render_recorder_test
  SOURCES video_recorder_test.cc
  DEPS autopath_render_test_support autopath::sim_video autopath::controller_config
  LABELS render)
target_compile_definitions(render_recorder_test PRIVATE AUTOPATH_CLI="$<TARGET_FILE:autopath>")
add_dependencies(render_recorder_test autopath)

# Rendered + encoded frames per second (not a test): build/<dir>/tests/render/autopath_bench_render
add_executable(autopath_bench_render render_bench.cc)
target_link_libraries(autopath_bench_render PRIVATE autopath::render_recorder autopath::sim autopath::controller_config
  mujoco::mujoco benchmark::benchmark autopath::warnings)
target_compile_definitions(autopath_bench_render PRIVATE AUTOPATH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
