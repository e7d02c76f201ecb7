#include "test_scene.h"

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace autopath::render::testing {

std::string CarOnPlaneXml() {
  return R"(<mujoco model="car_on_plane">
  <visual><global offwidth="64" offheight="48"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.35 0.37 0.40" rgb2="0.45 0.47 0.50"
             width="64" height="64"/>
    <material name="ground" texture="grid" texrepeat="50 50" reflectance="0.1"/>
  </asset>
  <worldbody>
    <light directional="true" pos="0 0 50" dir="0.3 0.2 -1" castshadow="true"/>
    <geom name="ground" type="plane" size="100 100 0.1" material="ground"/>
    <body name="car" pos="0 0 0.5">
      <freejoint/>
      <geom type="box" size="2 1 0.5" rgba="0.8 0.1 0.1 1" mass="1500"/>
    </body>
  </worldbody>
</mujoco>)";
}

TestScene::TestScene(const std::string& xml) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  const char* name = "scene.xml";
  if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(xml.size())) != 0) {
    throw std::runtime_error("mjVFS is full");
  }
  std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], xml.data(), xml.size());
  char error[1000] = {};
  model_ = mj_loadXML(name, &vfs, error, sizeof error);
  mj_deleteVFS(&vfs);
  if (model_ == nullptr) throw std::runtime_error(std::string("MJCF refused: ") + error);
  data_ = mj_makeData(model_);
  mj_forward(model_, data_);
}

TestScene::~TestScene() {
  mj_deleteData(data_);
  mj_deleteModel(model_);
}

void TestScene::PlaceCar(double x_m, double y_m, double yaw_rad) {
  const int joint = model_->body_jntadr[mj_name2id(model_, mjOBJ_BODY, "car")];
  mjtNum* q = data_->qpos + model_->jnt_qposadr[joint];
  q[0] = x_m;
  q[1] = y_m;
  q[2] = 0.5;
  q[3] = std::cos(0.5 * yaw_rad);
  q[4] = 0.0;
  q[5] = 0.0;
  q[6] = std::sin(0.5 * yaw_rad);
  mj_forward(model_, data_);
}

}  // namespace autopath::render::testing
