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

# The video of a run (render/video_recorder.h): the renderer and encoder above, fed tick by tick.
# Its own target so that the renderer itself knows no road map or plant; sim::VideoObserver feeds it from the
# closed loop.
autopath_module(render_recorder
  SOURCES recorder_args.cc road_overlay.cc video_recorder.cc
  PUBLIC_DEPS autopath::render autopath::map autopath::plant
  PRIVATE_DEPS mujoco::mujoco)
