autopath_module(common
  SOURCES braking.cc format.cc input_error.cc obstacle.cc output_file.cc polygon.cc
  PUBLIC_DEPS Eigen3::Eigen)
