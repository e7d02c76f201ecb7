// models/bolt_euv.xml against the figures (VehicleParams, VehicleModelConfig), the scene builder,
// and bad model input.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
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

// Roll and pitch of the chassis (the ZYX angles of its orientation; the plants' pose is the yaw).
Eigen::Vector2d RollPitch(const mjData* d, int chassis) {
  const mjtNum* q = d->xquat + 4 * chassis;
  const double roll = std::atan2(2.0 * (q[0] * q[1] + q[2] * q[3]), 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]));
  const double pitch = std::asin(std::clamp(2.0 * (q[0] * q[2] - q[3] * q[1]), -1.0, 1.0));
  return {roll, pitch};
}

// The largest |roll| while the steering ramps slowly (quasi steady state) at 10 m/s up to the Table II
// lateral acceleration, and the largest |pitch| in steps to +-3 m/s^2 (a step overshoots more than the
// jerk-limited commands the stack sends): VehicleParams::max_body_roll_rad and max_body_pitch_rad hold them.
TEST_F(MujocoModel, RollAndPitchAtTheTableIILimitsStayWithinTheBodyAngles) {
  const int chassis = Body("chassis");
  const VehicleParams& v = config_.vehicle;
  double roll = 0.0, lat_reached = 0.0;
  plant_.Reset(VehicleState{Pose2{}, 10.0, 0.0});
  for (double t = 0.0, steer = 0.0; lat_reached < v.max_lat_accel_mps2 && t < 30.0; t += 0.01, steer += 0.01 * 0.01) {
    const Measurement m = plant_.Measure();
    const double lat = std::abs(m.speed_mps * m.yaw_rate_radps);
    if (lat <= v.max_lat_accel_mps2) roll = std::max(roll, std::abs(RollPitch(d_, chassis).x()));
    lat_reached = std::max(lat_reached, lat);
    plant_.Apply(Command{t, 2.0 * (10.0 - m.speed_mps), steer});
    plant_.AdvanceTo(t + 0.01);
  }
  ASSERT_GE(lat_reached, v.max_lat_accel_mps2);
  double pitch = 0.0;
  for (double request : {v.max_long_accel_mps2, -v.max_long_accel_mps2}) {
    plant_.Reset(VehicleState{Pose2{}, 10.0, 0.0});
    for (double t = 0.0; t < 3.0 && plant_.Measure().speed_mps > 1.0; t += 0.01) {
      plant_.Apply(Command{t, request, 0.0});
      plant_.AdvanceTo(t + 0.01);
      pitch = std::max(pitch, std::abs(RollPitch(d_, chassis).y()));
    }
  }
  std::printf("max roll %.4f rad (%.2f deg) up to %.2f m/s^2 lateral, max pitch %.4f rad (%.2f deg)\n", roll,
              roll * 180.0 / M_PI, v.max_lat_accel_mps2, pitch, pitch * 180.0 / M_PI);
  EXPECT_GT(roll, 0.0);
  EXPECT_LE(roll, v.max_body_roll_rad);
  EXPECT_LE(pitch, v.max_body_pitch_rad);
}

// One body: every chassis geom that can touch an obstacle (its contype/conaffinity meet the items'),
// rolled and pitched by up to the body angles about the chassis origin (the pose the plants report),
// projects inside the footprint rectangle grown by VehicleParams::body_sway_m; and level, it fills
// exactly the rectangle (so the footprint is no larger than the body either).
TEST_F(MujocoModel, TheCollisionBodyLiesInTheFootprintGrownByTheSway) {
  const VehicleParams& v = config_.vehicle;
  const int chassis = Body("chassis");
  const double front = v.length_m - v.rear_overhang_m(), rear = -v.rear_overhang_m(), half = 0.5 * v.width_m;
  Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);   // level extent
  double sway = 0.0;
  int body_geoms = 0;
  for (int g = 0; g < m_->ngeom; ++g) {
    if (m_->body_rootid[m_->geom_bodyid[g]] != chassis) continue;
    if ((m_->geom_contype[g] & 1) == 0 && (m_->geom_conaffinity[g] & 1) == 0) continue;  // the items are contype 1, conaffinity 1
    ASSERT_EQ(m_->geom_bodyid[g], chassis) << "a collision geom on a sprung part of the body: extend this test";
    ASSERT_EQ(m_->geom_type[g], mjGEOM_BOX) << "a body collision geom that is not a box: extend this test";
    ++body_geoms;
    // In the chassis frame, whose origin is the pose the plants report.
    mjtNum r[9];
    mju_quat2Mat(r, m_->geom_quat + 4 * g);
    for (int corner = 0; corner < 8; ++corner) {
      Eigen::Vector3d local;
      for (int k = 0; k < 3; ++k) local[k] = ((corner >> k) & 1 ? 1.0 : -1.0) * m_->geom_size[3 * g + k];
      Eigen::Vector3d p(m_->geom_pos[3 * g], m_->geom_pos[3 * g + 1], m_->geom_pos[3 * g + 2]);
      for (int i = 0; i < 3; ++i) {
        for (int k = 0; k < 3; ++k) p[i] += r[3 * i + k] * local[k];
      }
      lo = lo.cwiseMin(p.head<2>());
      hi = hi.cwiseMax(p.head<2>());
      constexpr int kSteps = 10;
      for (int i = -kSteps; i <= kSteps; ++i) {
        for (int j = -kSteps; j <= kSteps; ++j) {
          const double roll = v.max_body_roll_rad * i / kSteps, pitch = v.max_body_pitch_rad * j / kSteps;
          const Eigen::Vector3d q =
              (Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX())) * p;
          sway = std::max({sway, q.x() - front, rear - q.x(), std::abs(q.y()) - half});
        }
      }
    }
  }
  EXPECT_GE(body_geoms, 1);
  EXPECT_NEAR(lo.x(), rear, 1e-9);
  EXPECT_NEAR(hi.x(), front, 1e-9);
  EXPECT_NEAR(lo.y(), -half, 1e-9);
  EXPECT_NEAR(hi.y(), half, 1e-9);
  std::printf("body sway beyond the footprint at the body angles: %.4f m\n", sway);
  EXPECT_LE(sway, v.body_sway_m);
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

// A polygon item (issue 13, item 4) is one prism mesh per convex piece, where its outline says, and the
// car stops against it.
TEST(MujocoScene, APolygonItemIsThePrismOfItsPiecesAndStopsTheCar) {
  // An L across the road ahead: its arm at x 10-11 from y -3 to 3, its foot along y 2-3 back to x 5.
  const Obstacle wall = MakePolygonObstacle("L", {{10, -3}, {11, -3}, {11, 3}, {5, 3}, {5, 2}, {10, 2}}, 1.2);
  ASSERT_EQ(wall.pieces.size(), 2u);
  MujocoPlant plant(MujocoPlantConfig{}, {wall});
  const mjModel* m = plant.model();
  const mjData* d = plant.data();
  const int body = mj_name2id(m, mjOBJ_BODY, "obstacle/L");
  ASSERT_GE(body, 0);
  ASSERT_EQ(m->body_geomnum[body], 2);
  for (int k = 0; k < 2; ++k) {
    const int g = m->body_geomadr[body] + k;
    ASSERT_EQ(m->geom_type[g], mjGEOM_MESH);
    const int mesh = m->geom_dataid[g];
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (int v = 0; v < m->mesh_vertnum[mesh]; ++v) {
      const float* p = m->mesh_vert + 3 * (m->mesh_vertadr[mesh] + v);
      const Eigen::Vector3d local(p[0], p[1], p[2]);
      Eigen::Matrix3d r;
      for (int i = 0; i < 9; ++i) r(i / 3, i % 3) = d->geom_xmat[9 * g + i];
      const Eigen::Vector3d w = Eigen::Vector3d(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]) + r * local;
      lo = lo.cwiseMin(w);
      hi = hi.cwiseMax(w);
    }
    Vec2 plo = Vec2::Constant(1e9), phi = -plo;
    for (const Vec2& v : ToWorld(wall, wall.pieces[static_cast<std::size_t>(k)])) {
      plo = plo.cwiseMin(v);
      phi = phi.cwiseMax(v);
    }
    EXPECT_NEAR(lo.x(), plo.x(), 1e-5);
    EXPECT_NEAR(lo.y(), plo.y(), 1e-5);
    EXPECT_NEAR(hi.x(), phi.x(), 1e-5);
    EXPECT_NEAR(hi.y(), phi.y(), 1e-5);
    EXPECT_NEAR(lo.z(), 0.0, 1e-5);
    EXPECT_NEAR(hi.z(), 1.2, 1e-5);
  }
  plant.Reset(VehicleState{Pose2{}, 5.0, 0.0});
  plant.AdvanceTo(3.0);
  // The front bumper (3.535 m ahead of the rear axle) stops at the arm (x 10); the foot, above the
  // car's side, is never touched.
  EXPECT_LT(plant.Measure().pose.x_m, 10.0 - 3.4);
  EXPECT_GT(plant.Measure().pose.x_m, 10.0 - 3.535 - 0.5);
  EXPECT_GT(plant.obstacle_contact_steps(), 0);
  EXPECT_TRUE(plant.status().ok()) << plant.status().reason;
}

TEST(MujocoScene, APillarIsACylinder) {
  Obstacle pillar;
  pillar.id = "p";
  pillar.kind = ObstacleKind::kPillar;
  pillar.pose = {10.0, 0.0, 0.0};
  pillar.radius_m = 0.4;
  pillar.height_m = 3.0;
  MujocoPlant plant(MujocoPlantConfig{}, {pillar});
  const int body = mj_name2id(plant.model(), mjOBJ_BODY, "obstacle/p");
  ASSERT_GE(body, 0);
  const int g = plant.model()->body_geomadr[body];
  EXPECT_EQ(plant.model()->geom_type[g], mjGEOM_CYLINDER);
  EXPECT_NEAR(plant.model()->geom_size[3 * g], 0.4, 1e-9);
  EXPECT_NEAR(plant.model()->geom_size[3 * g + 1], 1.5, 1e-9);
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
  fs::copy_file(fs::path(DefaultModelDir()) / "scene.xml", dir / "scene.xml", fs::copy_options::overwrite_existing);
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
