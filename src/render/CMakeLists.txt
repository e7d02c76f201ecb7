autopath_module(render
  SOURCES
    frame_clock.cc
    overlay.cc
    png_writer.cc
    render_options.cc
    renderer.cc
    video_writer.cc
  PUBLIC_DEPS autopath::common mujoco::mujoco Eigen3::Eigen
  PRIVATE_DEPS autopath::plant PkgConfig::OSMESA PkgConfig::AV PkgConfig::CAIRO)

# The runner's video observer (render/video_recorder.h): the renderer and encoder above, fed by the
# closed loop. Its own target so the renderer itself knows nothing of the runner.
autopath_module(render_recorder
  SOURCES recorder_args.cc road_overlay.cc video_recorder.cc
  PUBLIC_DEPS autopath::render autopath::sim autopath::map autopath::perception autopath::plant
  PRIVATE_DEPS mujoco::mujoco)
