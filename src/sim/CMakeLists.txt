autopath_module(sim
  SOURCES runner.cc run_output.cc world.cc
  PUBLIC_DEPS autopath::common autopath::scenario autopath::map autopath::plant autopath::control
              autopath::perception autopath::collision autopath::study nlohmann_json::nlohmann_json
  PRIVATE_DEPS autopath::commonroad)
# The runner's video observer (sim/video_observer.h): the recorder fed by the closed loop. Its own
# target so that the runner does not link the renderer.
autopath_module(sim_video
  SOURCES video_observer.cc
  PUBLIC_DEPS autopath::sim autopath::render_recorder)
