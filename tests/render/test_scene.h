// Small MuJoCo scenes for the render tests, built from MJCF text: a checkered ground plane, a light
// and a red box "car" body on a free joint that the tests move between frames.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

namespace autopath::render::testing {

// A 4 m x 2 m x 1 m red box named "car" resting on a 200 m ground plane. The model's offscreen
// buffer is deliberately small (64x48): the renderer must size its own.
std::string CarOnPlaneXml();

class TestScene {
 public:
  explicit TestScene(const std::string& xml);  // throws std::runtime_error if MuJoCo refuses it
  ~TestScene();
  TestScene(const TestScene&) = delete;
  TestScene& operator=(const TestScene&) = delete;

  const mjModel* model() const { return model_; }
  mjData* data() { return data_; }
  // Puts the free body "car" at (x, y) on the ground with heading yaw and updates positions.
  void PlaceCar(double x_m, double y_m, double yaw_rad);

 private:
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
};

}  // namespace autopath::render::testing
