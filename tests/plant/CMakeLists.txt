autopath_test(plant_tyre_model_test SOURCES tyre_model_test.cc DEPS autopath::plant)
autopath_test(plant_interface_test SOURCES plant_interface_test.cc DEPS autopath::plant)
autopath_test(plant_mujoco_model_test SOURCES mujoco_model_test.cc DEPS autopath::plant mujoco::mujoco)
autopath_test(plant_fidelity_test SOURCES fidelity_test.cc manoeuvres.cc DEPS autopath::plant)
