#include <yaml-cpp/yaml.h>
#include <mujoco/mujoco.h>
#include "plant/mujoco_plant.h"
void F(const P* p) { dynamic_cast<const plant::MujocoPlant*>(p); }
