autopath_module(plant
  SOURCES
    plant.cc
    tyre_model.cc
    steering_servo.cc
    longitudinal_controller.cc
    vehicle_model_config.cc
    bicycle_plant.cc
    mujoco_errors.cc
    mujoco_plant.cc
  PUBLIC_DEPS autopath::common
  PRIVATE_DEPS mujoco::mujoco)
# Default folder of the MJCF files (the plants also take any folder in their config).
target_compile_definitions(autopath_plant PRIVATE AUTOPATH_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
