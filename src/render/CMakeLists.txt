autopath_module(render
  SOURCES
    frame_clock.cc
    output_file.cc
    overlay.cc
    png_writer.cc
    render_options.cc
    renderer.cc
    video_writer.cc
  PUBLIC_DEPS autopath::common mujoco::mujoco Eigen3::Eigen
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::AV PkgConfig::CAIRO)
