// models/bolt_euv.xml against the figures (VehicleParams, VehicleModelConfig), the scene builder,
// and bad model input.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <filesystem>
#include <fstream>

#include "common/input_error.h"
#include "plant/mujoco_plant.h"

namespace autopath::plant {
namespace {

namespace fs = std::filesystem;

class MujocoModel : public ::testing::Test {
 protected:
  MujocoPlant plant_;
  const mjModel* m_ = plant_.model();
  const mjData* d_ = plant_.data();
  VehicleModelConfig config_;

  int Body(const char* name) const { return mj_name2id(m_, mjOBJ_BODY, name); }
  Eigen::Vector3d Pos(const char* body) const {
    const int b = Body(body);
    return {d_->xpos[3 * b], d_->xpos[3 * b + 1], d_->xpos[3 * b + 2]};
  }
};

TEST_F(MujocoModel, MassAndCentreOfMassMatchTheFigures) {
  const int chassis = Body("chassis");
  double mass = 0.0;
  for (int b = 1; b < m_->nbody; ++b) {
    if (m_->body_rootid[b] == chassis) mass += m_->body_mass[b];
  }
  EXPECT_NEAR(mass, config_.vehicle.mass_kg, 1e-6);
  // Centre of mass 0.4 L behind the front axle, at the stated height.
  const Eigen::Vector3d com(d_->subtree_com[3 * chassis], d_->subtree_com[3 * chassis + 1], d_->subtree_com[3 * chassis + 2]);
  const Eigen::Vector3d rear = 0.5 * (Pos("wheel_rl") + Pos("wheel_rr"));
  EXPECT_NEAR((com - rear).x(), config_.vehicle.cg_to_rear_m, 2e-3);
  EXPECT_NEAR(com.y(), 0.0, 1e-9);
  EXPECT_NEAR(com.z(), config_.vehicle.cg_height_m, 0.01);
}

TEST_F(MujocoModel, YawInertiaAboutTheCentreOfMassMatches) {
  const int chassis = Body("chassis");
  const Eigen::Vector3d com(d_->subtree_com[3 * chassis], d_->subtree_com[3 * chassis + 1], d_->subtree_com[3 * chassis + 2]);
  double izz = 0.0;
  for (int b = 1; b < m_->nbody; ++b) {
    if (m_->body_rootid[b] != chassis) continue;
    // Principal inertia rotated into the world: zz of R diag(I) R^T.
    const mjtNum* r = d_->ximat + 9 * b;
    for (int k = 0; k < 3; ++k) izz += r[6 + k] * r[6 + k] * m_->body_inertia[3 * b + k];
    const double dx = d_->xipos[3 * b] - com.x(), dy = d_->xipos[3 * b + 1] - com.y();
    izz += m_->body_mass[b] * (dx * dx + dy * dy);
  }
  EXPECT_NEAR(izz, config_.vehicle.yaw_inertia_kgm2, 0.01 * config_.vehicle.yaw_inertia_kgm2);
}

TEST_F(MujocoModel, WheelbaseTrackAndWheelRadiusMatch) {
  const Eigen::Vector3d fl = Pos("wheel_fl"), fr = Pos("wheel_fr"), rl = Pos("wheel_rl"), rr = Pos("wheel_rr");
  EXPECT_NEAR((fl - rl).norm(), config_.vehicle.wheelbase_m, 1e-3);
  EXPECT_NEAR((fr - rr).norm(), config_.vehicle.wheelbase_m, 1e-3);
  EXPECT_NEAR((fl - fr).norm(), config_.vehicle.track_m, 1e-3);
  EXPECT_NEAR((rl - rr).norm(), config_.vehicle.track_m, 1e-3);
  for (const char* name : {"tyre_fl", "tyre_fr", "tyre_rl", "tyre_rr"}) {
    const int g = mj_name2id(m_, mjOBJ_GEOM, name);
    ASSERT_GE(g, 0) << name;
    EXPECT_EQ(m_->geom_type[g], mjGEOM_SPHERE) << name;
    EXPECT_NEAR(m_->geom_size[3 * g], config_.vehicle.wheel_radius_m, 1e-9) << name;
    // Frictionless in the tangent plane: the tyre model makes the tangential forces.
    EXPECT_EQ(m_->geom_condim[g], 1) << name;
  }
}

TEST_F(MujocoModel, SpinInertiaAndRotorMatchTheLongitudinalModel) {
  for (const char* name : {"spin_fl", "spin_fr", "spin_rl", "spin_rr"}) {
    const int j = mj_name2id(m_, mjOBJ_JOINT, name);
    const int dof = m_->jnt_dofadr[j];
    const int body = m_->jnt_bodyid[j];
    EXPECT_NEAR(m_->body_inertia[3 * body + 1], config_.wheel_spin_inertia_kgm2, 1e-9) << name;
    const bool front = name[5] == 'f';
    const double rotor = front ? 0.5 * config_.motor_rotor_inertia_kgm2 * config_.vehicle.reduction * config_.vehicle.reduction : 0.0;
    EXPECT_NEAR(m_->dof_armature[dof], rotor, 1e-6) << name;
  }
  // Drive actuators can give half the motor's axle torque each; steering servos hold the compliance.
  const int drive = mj_name2id(m_, mjOBJ_ACTUATOR, "drive_fl");
  EXPECT_NEAR(m_->actuator_ctrlrange[2 * drive + 1],
              0.5 * config_.vehicle.motor_torque_max_nm * config_.vehicle.reduction, 1.0);
  const int steer = mj_name2id(m_, mjOBJ_ACTUATOR, "steer_fl");
  EXPECT_NEAR(m_->actuator_gainprm[mjNGAIN * steer], config_.steering_stiffness_nmprad, 1e-9);
}

TEST_F(MujocoModel, RestsLevelOnFourWheelsWithTheStaticLoads) {
  const std::array<double, 4> loads = plant_.wheel_loads_n();
  EXPECT_NEAR(loads[kFrontLeft], config_.static_front_wheel_load_n(), 0.02 * config_.static_front_wheel_load_n());
  EXPECT_NEAR(loads[kFrontRight], config_.static_front_wheel_load_n(), 0.02 * config_.static_front_wheel_load_n());
  EXPECT_NEAR(loads[kRearLeft], config_.static_rear_wheel_load_n(), 0.02 * config_.static_rear_wheel_load_n());
  EXPECT_NEAR(loads[kRearRight], config_.static_rear_wheel_load_n(), 0.02 * config_.static_rear_wheel_load_n());
  EXPECT_GT(plant_.chassis_up_z(), 0.9999);
}

TEST(MujocoScene, PlacesObstaclesWithTheirSizesAndPoses) {
  std::vector<Obstacle> obstacles = {
      {"b1", ObstacleKind::kBarrel, Pose2{10.0, 2.0, 0.0}, 0.3, 0.0, 0.0, 1.0},
      {"c1", ObstacleKind::kCone, Pose2{12.0, -1.0, 0.0}, 0.18, 0.0, 0.0, 0.7},
      {"x1", ObstacleKind::kBarricade, Pose2{20.0, 0.0, 0.5}, 0.0, 2.4, 0.6, 1.5},
      {"s1", ObstacleKind::kSign, Pose2{25.0, 3.0, 0.0}, 0.0, 0.6, 0.6, 2.1},
      {"p<1>", ObstacleKind::kParkedCar, Pose2{30.0, -4.0, 1.57}, 0.0, 4.5, 1.8, 1.5}};
  MujocoPlant plant(MujocoPlantConfig{}, obstacles);
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int barrel = mj_name2id(m, mjOBJ_BODY, "obstacle/b1");
  ASSERT_GE(barrel, 0);
  EXPECT_NEAR(d->xpos[3 * barrel], 10.0, 1e-9);
  EXPECT_NEAR(d->xpos[3 * barrel + 1], 2.0, 1e-9);
  // Its first geom is the collision cylinder of the obstacle's radius and half height.
  const int g = m->body_geomadr[barrel];
  EXPECT_EQ(m->geom_type[g], mjGEOM_CYLINDER);
  EXPECT_NEAR(m->geom_size[3 * g], 0.3, 1e-9);
  EXPECT_NEAR(m->geom_size[3 * g + 1], 0.5, 1e-9);
  const int barricade = mj_name2id(m, mjOBJ_BODY, "obstacle/x1");
  ASSERT_GE(barricade, 0);
  const int gb = m->body_geomadr[barricade];
  EXPECT_EQ(m->geom_type[gb], mjGEOM_BOX);
  EXPECT_NEAR(m->geom_size[3 * gb], 1.2, 1e-9);
  EXPECT_NEAR(m->geom_size[3 * gb + 1], 0.3, 1e-9);
  // Yaw 0.5 rad: the box's x axis in the world.
  EXPECT_NEAR(d->xmat[9 * barricade], std::cos(0.5), 1e-9);
  EXPECT_NEAR(d->xmat[9 * barricade + 3], std::sin(0.5), 1e-9);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "obstacle/p<1>"), 0);  // escaped in the XML, intact in the model
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "obstacle/c1"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "obstacle/s1"), 0);
  EXPECT_EQ(m->vis.global.offwidth, 1280);
  EXPECT_EQ(m->vis.global.offheight, 720);
}

TEST(MujocoScene, TheCarHitsAnObstacleThroughContacts) {
  std::vector<Obstacle> obstacles = {{"b", ObstacleKind::kBarrel, Pose2{8.0, 0.0, 0.0}, 0.3, 0.0, 0.0, 1.0}};
  MujocoPlant plant(MujocoPlantConfig{}, obstacles);
  plant.Reset(VehicleState{Pose2{}, 5.0, 0.0});
  plant.AdvanceTo(2.0);
  // The front bumper (3.535 m ahead of the rear axle) stops at the barrel (7.7 m).
  EXPECT_LT(plant.Measure().pose.x_m, 8.0 - 0.3 - 3.4);
  EXPECT_TRUE(plant.status().ok()) << plant.status().reason;
}

TEST(MujocoScene, RollingOverIsAFaultThatStaysUntilReset) {
  // Spawned with the left half of the body inside a 1.2 m high box: the contact throws the car over.
  std::vector<Obstacle> obstacles = {{"box", ObstacleKind::kBarricade, Pose2{1.4, 0.9, 0.0}, 0.0, 4.0, 1.0, 1.2}};
  MujocoPlant plant(MujocoPlantConfig{}, obstacles);
  EXPECT_FALSE(plant.status().ok());
  EXPECT_NE(plant.status().reason.find("rolled over"), std::string::npos) << plant.status().reason;
  // It keeps answering: the clock runs, the model is frozen.
  const Measurement before = plant.Measure();
  plant.Apply(Command{0.0, 1.0, 0.0});
  plant.AdvanceTo(1.0);
  EXPECT_NEAR(plant.time_s(), 1.0, 1e-12);
  EXPECT_EQ(plant.Measure().pose.x_m, before.pose.x_m);
  EXPECT_FALSE(plant.status().ok());
  // Away from the box, Reset clears the fault.
  plant.Reset(VehicleState{Pose2{-20.0, 0.0, 0.0}, 5.0, 0.0});
  EXPECT_TRUE(plant.status().ok()) << plant.status().reason;
  plant.AdvanceTo(1.0);
  EXPECT_TRUE(plant.status().ok()) << plant.status().reason;
  EXPECT_NEAR(plant.Measure().pose.x_m, -15.0, 0.3);
}

TEST(MujocoScene, InvalidObstacleIsAnInputErrorNamingIt) {
  std::vector<Obstacle> obstacles = {{"bad", ObstacleKind::kBarrel, Pose2{}, -0.3, 0.0, 0.0, 1.0}};
  try {
    MujocoPlant plant(MujocoPlantConfig{}, obstacles);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "obstacles[0].radius_m");
  }
}

TEST(MujocoScene, MissingModelFileIsAnInputError) {
  MujocoPlantConfig config;
  config.car_file = "no_such_car.xml";
  try {
    MujocoPlant plant(config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("no_such_car.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("not found"), std::string::npos) << e.what();
  }
}

TEST(MujocoScene, MalformedModelIsAnInputErrorNotACrash) {
  const fs::path dir = fs::path(::testing::TempDir()) / "autopath_plant_malformed";
  fs::create_directories(dir);
  fs::copy_file(fs::path(DefaultModelDir()) / "items.xml", dir / "items.xml", fs::copy_options::overwrite_existing);
  {
    std::ofstream out(dir / "bolt_euv.xml");
    out << "<mujoco model=\"broken\">\n  <worldbody>\n    <body name=\"chassis\">\n  </worldbody>\n</mujoco>\n";
  }
  MujocoPlantConfig config;
  config.model_dir = dir.string();
  try {
    MujocoPlant plant(config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("bolt_euv.xml"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 3) << e.what();  // the unclosed <body>
  }
  // A well-formed model without the car's parts is refused too, naming the missing part.
  {
    std::ofstream out(dir / "bolt_euv.xml");
    out << "<mujoco model=\"empty\">\n  <worldbody>\n    <body name=\"chassis\"><freejoint name=\"chassis_free\"/>"
           "<geom size=\"0.1\"/></body>\n  </worldbody>\n</mujoco>\n";
  }
  try {
    MujocoPlant plant(config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wheel_fl") << e.what();
  }
  // A car whose figures disagree with VehicleParams is refused.
  config.model_dir = DefaultModelDir();
  config.model.vehicle.wheelbase_m = 2.8;
  config.model.vehicle.cg_to_front_m = 0.4 * 2.8;
  config.model.vehicle.cg_to_rear_m = 0.6 * 2.8;
  try {
    MujocoPlant plant(config);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "wheelbase") << e.what();
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace autopath::plant
