#include "plant/mujoco_plant.h"

#include <mujoco/mujoco.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <string_view>
#include <regex>
#include <sstream>

#include "common/input_error.h"
#include "common/invalid_config.h"
#include "common/markup.h"
#include "common/text_file.h"
#include "plant/ackermann.h"
#include "plant/longitudinal_controller.h"
#include "plant/mujoco_errors.h"
#include "plant/steering_servo.h"
#include "plant/tyre_model.h"

namespace autopath::plant {
namespace {

constexpr double kMaxSpeedMps = 100.0;
constexpr double kMinUpZ = 0.3;               // below this the car has rolled over
constexpr const char* kSceneFileName = "autopath_scene.xml";
constexpr std::array<const char*, 4> kWheelSuffix = {"fl", "fr", "rl", "rr"};
constexpr const char* kObstaclePrefix = "obstacle/";
constexpr const char* kMovingPrefix = "moving/";

std::string Num(double v) {
  std::ostringstream os;
  os << std::setprecision(10) << v;
  return os.str();
}

std::string Vec3(double x, double y, double z) { return Num(x) + " " + Num(y) + " " + Num(z); }

void CheckObstacle(const Obstacle& o, std::size_t index) {
  const std::string key = "obstacles[" + std::to_string(index) + "]";
  auto positive = [&](double v, const char* field) {
    if (!(std::isfinite(v) && v > 0.0)) {
      throw InputError("", 0, key + "." + field, "must be a finite value > 0 (obstacle '" + o.id + "')");
    }
  };
  if (!std::isfinite(o.pose.x_m) || !std::isfinite(o.pose.y_m) || !std::isfinite(o.pose.yaw_rad)) {
    throw InputError("", 0, key + ".pose", "must be finite (obstacle '" + o.id + "')");
  }
  switch (ShapeOf(o.kind)) {
    case ObstacleShape::kCylinder: positive(o.radius_m, "radius_m"); break;
    case ObstacleShape::kBox:
      positive(o.length_m, "length_m");
      positive(o.width_m, "width_m");
      break;
    case ObstacleShape::kPolygon:
      if (o.outline.size() < 3 || o.pieces.empty()) {
        throw InputError("", 0, key + ".points", "a polygon item needs its outline and convex pieces (obstacle '" + o.id + "')");
      }
      break;
  }
  positive(o.height_m, "height_m");
}

std::string MeshName(std::size_t obstacle, std::size_t piece) {
  return "obstacle_piece_" + std::to_string(obstacle) + "_" + std::to_string(piece);
}

// A polygon item's convex pieces as prisms from the ground to its height: one mesh asset each (MuJoCo
// collides a mesh as its convex hull, which for a convex piece is the piece itself).
void PolygonMeshes(std::ostringstream& os, const Obstacle& o, std::size_t index) {
  for (std::size_t k = 0; k < o.pieces.size(); ++k) {
    os << "    <mesh name=\"" << MeshName(index, k) << "\" vertex=\"";
    for (const double z : {0.0, o.height_m}) {
      for (const Vec2& v : o.pieces[k]) os << Vec3(v.x(), v.y(), z) << " ";
    }
    os << "\"/>\n";
  }
}

// One geom line of an item body (position relative to the footprint centre on the ground).
void Geom(std::ostringstream& os, const char* cls, const std::string& size, double x, double y, double z,
          const char* extra = "") {
  os << "      <geom class=\"" << cls << "\" size=\"" << size << "\" pos=\"" << Vec3(x, y, z) << "\"" << extra
     << "/>\n";
}

// A static obstacle's body ("obstacle/ID"), or a moving item's kinematic one ("moving/ID", mocap) at its
// start.
void ObstacleBody(std::ostringstream& os, const Obstacle& o, std::size_t index, bool moving = false) {
  const double half_yaw = 0.5 * o.pose.yaw_rad;
  os << "    <body name=\"" << (moving ? kMovingPrefix : kObstaclePrefix)
     << EscapeMarkup(o.id.empty() ? std::to_string(index) : o.id) << "\" pos=\"" << Vec3(o.pose.x_m, o.pose.y_m, 0.0)
     << "\" quat=\"" << Num(std::cos(half_yaw)) << " 0 0 " << Num(std::sin(half_yaw)) << "\"" << (moving ? " mocap=\"true\"" : "")
     << " childclass=\"item\">\n";
  const double r = o.radius_m, h = o.height_m, l = o.length_m, w = o.width_m;
  switch (o.kind) {
    case ObstacleKind::kBarrel:
      Geom(os, "barrel_collision", Num(r) + " " + Num(0.5 * h), 0, 0, 0.5 * h);
      Geom(os, "barrel_band", Num(1.01 * r) + " " + Num(0.05 * h), 0, 0, 0.62 * h);
      Geom(os, "barrel_band", Num(1.01 * r) + " " + Num(0.05 * h), 0, 0, 0.84 * h);
      break;
    case ObstacleKind::kCone: {
      Geom(os, "cone_collision", Num(r) + " " + Num(0.5 * h), 0, 0, 0.5 * h);
      Geom(os, "cone_base", Vec3(1.1 * r, 1.1 * r, 0.02 * h), 0, 0, 0.02 * h);
      constexpr int kRings = 8;
      for (int i = 0; i < kRings; ++i) {
        const double z0 = 0.04 * h + (0.96 * h) * i / kRings, dz = 0.96 * h / kRings;
        const double ring_r = r * (0.85 - 0.7 * (i + 0.5) / kRings);
        Geom(os, (i == 4 || i == 5) ? "cone_band" : "cone_ring", Num(ring_r) + " " + Num(0.5 * dz), 0, 0, z0 + 0.5 * dz);
      }
      break;
    }
    case ObstacleKind::kBarricade: {
      Geom(os, "barricade_collision", Vec3(0.5 * l, 0.5 * w, 0.5 * h), 0, 0, 0.5 * h);
      for (double side : {-0.42, 0.42}) Geom(os, "barricade_leg", Vec3(0.03, 0.5 * w, 0.5 * h), side * l, 0, 0.5 * h);
      for (double z : {0.5, 0.7, 0.9}) {
        Geom(os, "barricade_rail", Vec3(0.5 * l, 0.02, 0.06 * h), 0, 0, z * h);
        for (int k = 0; k < 4; ++k) {
          Geom(os, "barricade_stripe", Vec3(0.06 * l, 0.025, 0.06 * h), (-0.375 + 0.25 * k) * l, 0, z * h);
        }
      }
      break;
    }
    case ObstacleKind::kSign: {
      Geom(os, "sign_collision", Vec3(0.5 * l, 0.5 * w, 0.5 * h), 0, 0, 0.5 * h);
      const double plate = std::min(l, 0.8 * h);
      Geom(os, "sign_post", Num(0.03) + " " + Num(0.5 * (h - 0.5 * plate)), 0, 0, 0.5 * (h - 0.5 * plate));
      Geom(os, "sign_plate", Vec3(0.5 * plate, 0.015, 0.5 * plate), 0, 0, h - 0.5 * plate);
      break;
    }
    case ObstacleKind::kPillar:
      Geom(os, "pillar_collision", Num(r) + " " + Num(0.5 * h), 0, 0, 0.5 * h);
      break;
    case ObstacleKind::kPolygon:
      for (std::size_t k = 0; k < o.pieces.size(); ++k) {
        os << "      <geom class=\"polygon_collision\" mesh=\"" << MeshName(index, k) << "\"/>\n";
      }
      break;
    case ObstacleKind::kPedestrian:
      Geom(os, "pedestrian_collision", Num(r) + " " + Num(0.5 * h), 0, 0, 0.5 * h);
      break;
    case ObstacleKind::kCyclist:
    case ObstacleKind::kCar:
      Geom(os, "moving_box_collision", Vec3(0.5 * l, 0.5 * w, 0.5 * h), 0, 0, 0.5 * h);
      break;
    case ObstacleKind::kParkedCar: {
      Geom(os, "parked_car_collision", Vec3(0.5 * l, 0.5 * w, 0.5 * h), 0, 0, 0.5 * h);
      Geom(os, "parked_car_body", Vec3(0.5 * l, 0.5 * w, 0.25 * h), 0, 0, 0.38 * h);
      Geom(os, "parked_car_cabin", Vec3(0.3 * l, 0.45 * w, 0.18 * h), -0.05 * l, 0, 0.81 * h);
      const double wheel_r = std::min(0.33, 0.22 * h);
      for (double fx : {-0.32, 0.32}) {
        for (double fy : {-0.5, 0.5}) {
          Geom(os, "parked_car_wheel", Num(wheel_r) + " 0.1", fx * l, fy * (w - 0.2), wheel_r);
        }
      }
      break;
    }
  }
  os << "    </body>\n";
}

// A traffic light's looks (models/items.xml, class light_*): a static body at its pole, the housing
// turned to face its stop line's middle, dark lamps on both faces, and one mocap body per lamp (lit, on
// both faces) that ShowLights puts on its dark lamp or below the floor.
constexpr std::array<const char*, 3> kLampName = {"red", "yellow", "green"};   // LightPhase order
constexpr std::array<const char*, 3> kLampMaterial = {"light_red", "light_yellow", "light_green"};
constexpr std::array<double, 3> kLampZ_m = {3.5, 3.2, 2.9};
constexpr double kHousingZ_m = 3.2, kHousingHalfHeight_m = 0.48, kLampFace_m = 0.14, kLampRadius_m = 0.12;
constexpr double kHiddenZ_m = -10.0;

int LampIndex(LightPhase phase) {
  switch (phase) {
    case LightPhase::kRed: return 0;
    case LightPhase::kYellow: return 1;
    case LightPhase::kGreen: return 2;
  }
  return 0;
}

std::string LightName(const TrafficLight& l) { return "traffic_light/" + l.id; }

void TrafficLightBodies(std::ostringstream& os, const TrafficLight& l) {
  const Vec2 facing = 0.5 * (l.stop_line.a + l.stop_line.b) - l.position;
  const double yaw = facing.norm() > 1e-6 ? std::atan2(facing.y(), facing.x()) : 0.0;
  const std::string quat = Num(std::cos(0.5 * yaw)) + " 0 0 " + Num(std::sin(0.5 * yaw));
  os << "    <body name=\"" << EscapeMarkup(LightName(l)) << "\" pos=\"" << Vec3(l.position.x(), l.position.y(), 0.0) << "\" quat=\""
     << quat << "\">\n";
  const double pole_half = 0.5 * (kHousingZ_m - kHousingHalfHeight_m);
  Geom(os, "light_pole", "0.06 " + Num(pole_half), 0, 0, pole_half);
  Geom(os, "light_housing", Vec3(0.12, 0.2, kHousingHalfHeight_m), 0, 0, kHousingZ_m);
  for (const double z : kLampZ_m) {
    for (const double side : {-1.0, 1.0}) Geom(os, "light_lamp_off", Num(kLampRadius_m), side * kLampFace_m, 0, z);
  }
  os << "    </body>\n";
  for (std::size_t k = 0; k < kLampName.size(); ++k) {
    os << "    <body name=\"" << EscapeMarkup(LightName(l)) << "/" << kLampName[k] << "\" mocap=\"true\" pos=\""
       << Vec3(l.position.x(), l.position.y(), kHiddenZ_m) << "\" quat=\"" << quat << "\">\n";
    for (const double side : {-1.0, 1.0}) {
      os << "      <geom class=\"light_lamp_on\" material=\"" << kLampMaterial[k] << "\" size=\"" << Num(1.05 * kLampRadius_m)
         << "\" pos=\"" << Vec3(side * kLampFace_m, 0, 0) << "\"/>\n";
    }
    os << "    </body>\n";
  }
}

// `text` with each {{name}} replaced by its value; a name without a value is an InputError at its line
// of `file`.
std::string FillTemplate(const std::string& text, const std::string& file,
                         const std::map<std::string, std::string>& values) {
  std::string out;
  std::size_t from = 0;
  for (std::size_t open = text.find("{{"); open != std::string::npos; open = text.find("{{", from)) {
    const std::size_t close = text.find("}}", open);
    const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + open, '\n'));
    if (close == std::string::npos) throw InputError(file, line, "", "'{{' without '}}'");
    const std::string name = text.substr(open + 2, close - open - 2);
    const auto it = values.find(name);
    if (it == values.end()) throw InputError(file, line, name, "the plant has no value for this placeholder");
    out.append(text, from, open - from).append(it->second);
    from = close + 2;
  }
  return out.append(text, from);
}

// MuJoCo's messages name the line in the included file as "Line number=N" (XML syntax errors) or
// "line N" / "line = N" (model errors); the former is the more precise, so it is tried first.
int LineOf(const std::string& message) {
  std::smatch m;
  static const std::regex kXmlLine(R"(Line number=(\d+))");
  static const std::regex kModelLine(R"(line[ =]*(\d+))");
  if (std::regex_search(message, m, kXmlLine) || std::regex_search(message, m, kModelLine)) return std::stoi(m[1]);
  return 0;
}

}  // namespace

std::string DefaultModelDir() { return AUTOPATH_MODELS_DIR; }

bool MujocoPlantConfig::IsValid(std::string* error) const {
  if (!model.IsValid(error)) return false;
  auto fail = [&](const std::string& field, const std::string& value, const std::string& rule) {
    return InvalidConfig(error, "MujocoPlantConfig", field, value, rule);
  };
  if (scene_file.empty()) return fail("scene_file", "''", "not empty");
  if (car_file.empty()) return fail("car_file", "''", "not empty");
  if (items_file.empty()) return fail("items_file", "''", "not empty");
  if (!(std::isfinite(settle_time_s) && settle_time_s >= 0.0 && settle_time_s <= 10.0)) {
    return fail("settle_time_s", Num(settle_time_s), "0 <= settle_time_s <= 10");
  }
  if (!(std::isfinite(floor_half_size_m) && floor_half_size_m >= 10.0)) {
    return fail("floor_half_size_m", Num(floor_half_size_m), ">= 10");
  }
  return true;
}

std::string BuildSceneXml(const MujocoPlantConfig& config, const std::vector<Obstacle>& obstacles,
                          const std::vector<MovingObstacle>& moving, const std::vector<TrafficLight>& lights) {
  const std::filesystem::path dir(config.model_dir);
  std::ostringstream assets, bodies, light_bodies;
  for (const TrafficLight& l : lights) TrafficLightBodies(light_bodies, l);
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    CheckObstacle(obstacles[i], i);
    if (obstacles[i].kind == ObstacleKind::kPolygon) PolygonMeshes(assets, obstacles[i], i);
  }
  for (std::size_t i = 0; i < obstacles.size(); ++i) ObstacleBody(bodies, obstacles[i], i);
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const Obstacle start = MovingBodyAt(moving[i], -1.0);
    CheckObstacle(start, i);
    ObstacleBody(bodies, start, i, true);
  }
  const std::string scene = (dir / config.scene_file).string();
  return FillTemplate(ReadTextFile(scene), scene,
                      {{"car_file", EscapeMarkup((dir / config.car_file).string())},
                       {"items_file", EscapeMarkup((dir / config.items_file).string())},
                       {"obstacle_assets", assets.str()},
                       {"floor_size", Vec3(config.floor_half_size_m, config.floor_half_size_m, 1.0)},
                       {"obstacle_bodies", bodies.str()},
                       {"traffic_light_bodies", light_bodies.str()}});
}

struct MujocoPlant::Impl {
  MujocoPlantConfig config;
  TyreModel tyre;
  SteeringServo servo;
  LongitudinalController longitudinal;
  mjModel* m = nullptr;
  mjData* d = nullptr;

  // Indices into the model.
  int chassis_body = -1;
  int free_qpos = -1, free_dof = -1;
  std::array<int, 4> wheel_body{}, tyre_geom{}, spin_dof{};
  std::array<int, 2> steer_qpos{}, steer_actuator{}, drive_actuator{};

  std::array<TyreSlipState, 4> slip{};
  std::array<double, 4> load{};
  Command command;
  PlantStatus status;
  bool frozen = false;
  std::int64_t steps = 0;
  std::vector<char> is_obstacle_body;      // per body: one of the scenario's obstacles or moving items
  std::vector<int> moving_mocap;           // per moving item: its body's mocap index
  const MovingWorld* moving_world = nullptr;
  std::int64_t obstacle_contact_steps = 0;
  bool touching_obstacle = false;          // the last step had an obstacle contact
  Pose2 obstacle_contact_pose;
  Vec2 prev_com_velocity = Vec2::Zero();
  double ax = 0.0, ay = 0.0;
  std::vector<TrafficLight> lights;
  std::vector<std::array<int, 3>> lamp_mocap;   // per light, the mocap index of each lamp (kLampName order)

  explicit Impl(const MujocoPlantConfig& c)
      : config(c),
        tyre(c.model.tyre),
        servo(c.model.steering),
        longitudinal(c.model.longitudinal, c.model.vehicle, c.model.road_load, c.model.equivalent_mass_kg()) {}

  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  void Load(const std::vector<Obstacle>& obstacles, const std::vector<MovingObstacle>& moving);
  void MoveItems();
  // Puts each light's lit lamp of its phase at `t_s` on its dark lamp, the others below the floor.
  void ShowLights(double t_s) {
    for (std::size_t i = 0; i < lights.size(); ++i) {
      const int lit = LampIndex(PhaseAt(lights[i], t_s));
      for (int k = 0; k < 3; ++k) d->mocap_pos[3 * lamp_mocap[i][k] + 2] = k == lit ? kLampZ_m[k] : kHiddenZ_m;
    }
  }
  void CountObstacleContacts();
  void Resolve();
  void CheckAgainstParams() const;
  void StepOnce();
  void ApplyControls();
  void ApplyTyreForces();
  void ReadLoads();
  void UpdateAcceleration();
  void CheckHealth();
  void Fault(const std::string& reason) {
    frozen = true;
    if (status.ok()) status = PlantStatus{PlantStatus::Code::kFault, reason};
  }

  double Yaw() const {
    const mjtNum* q = d->qpos + free_qpos + 3;
    return std::atan2(2.0 * (q[0] * q[3] + q[1] * q[2]), 1.0 - 2.0 * (q[2] * q[2] + q[3] * q[3]));
  }
  // The planar pose the plant reports: the chassis origin (the rear-axle centre) and its yaw.
  Pose2 Pose() const { return {d->qpos[free_qpos], d->qpos[free_qpos + 1], WrapAngle(Yaw())}; }
  double UpZ() const {
    const mjtNum* q = d->qpos + free_qpos + 3;
    return 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  }
  // Planar yaw rate (world z of the body's angular velocity).
  double YawRate() const {
    const mjtNum* q = d->qpos + free_qpos + 3;
    mjtNum w_local[3] = {d->qvel[free_dof + 3], d->qvel[free_dof + 4], d->qvel[free_dof + 5]}, w_world[3];
    mju_rotVecQuat(w_world, w_local, q);
    return w_world[2];
  }
  // Planar velocity of the rear-axle centre, and of the centre of mass from the planar rigid motion.
  Vec2 RearVelocity() const { return {d->qvel[free_dof], d->qvel[free_dof + 1]}; }
  Vec2 ComVelocity() const {
    const double yaw = Yaw(), r = YawRate(), lr = config.model.vehicle.cg_to_rear_m;
    return RearVelocity() + r * lr * Vec2(-std::sin(yaw), std::cos(yaw));
  }
};

void MujocoPlant::Impl::Load(const std::vector<Obstacle>& obstacles, const std::vector<MovingObstacle>& moving) {
  InstallMujocoErrorHandlers();
  const std::filesystem::path dir(config.model_dir);
  for (const std::string& f : {config.scene_file, config.car_file, config.items_file}) {
    const std::filesystem::path p = dir / f;
    if (!std::filesystem::is_regular_file(p)) throw InputError(p.string(), 0, "", "model file not found");
    std::ifstream in(p);
    if (!in) throw InputError(p.string(), 0, "", "model file cannot be read");
  }
  const std::string xml = BuildSceneXml(config, obstacles, moving, lights);

  mjVFS vfs;
  mj_defaultVFS(&vfs);
  if (mj_makeEmptyFileVFS(&vfs, kSceneFileName, static_cast<int>(xml.size())) != 0) {
    mj_deleteVFS(&vfs);
    throw InputError(kSceneFileName, 0, "", "cannot create the in-memory scene file");
  }
  const int index = mj_findFileVFS(&vfs, kSceneFileName);
  std::memcpy(vfs.filedata[index], xml.data(), xml.size());
  char error[1024] = "";
  try {
    m = mj_loadXML(kSceneFileName, &vfs, error, sizeof(error));
  } catch (const MujocoError& e) {
    mj_deleteVFS(&vfs);
    throw InputError((dir / config.car_file).string(), 0, "", e.what());
  }
  mj_deleteVFS(&vfs);
  if (!m) {
    // Name the file the error is in: MuJoCo's message names it when it is an included file.
    std::string message = error;
    std::string file = (dir / config.car_file).string();
    if (message.find(config.items_file) != std::string::npos) file = (dir / config.items_file).string();
    throw InputError(file, LineOf(message), "", "MuJoCo could not load the model: " + message);
  }
  m->opt.timestep = config.model.timestep_s;
  d = mj_makeData(m);
  Resolve();
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const std::string name = kMovingPrefix + (moving[i].id.empty() ? std::to_string(i) : moving[i].id);
    moving_mocap.push_back(m->body_mocapid[mj_name2id(m, mjOBJ_BODY, name.c_str())]);
  }
  CheckAgainstParams();
}

void MujocoPlant::Impl::Resolve() {
  const std::string car = (std::filesystem::path(config.model_dir) / config.car_file).string();
  auto id = [&](mjtObj type, const std::string& name) {
    const int i = mj_name2id(m, type, name.c_str());
    if (i < 0) throw InputError(car, 0, name, "the car model has no element of this name");
    return i;
  };
  chassis_body = id(mjOBJ_BODY, "chassis");
  lamp_mocap.clear();
  for (const TrafficLight& l : lights) {
    std::array<int, 3> lamps{};
    for (int k = 0; k < 3; ++k) lamps[k] = m->body_mocapid[id(mjOBJ_BODY, LightName(l) + "/" + kLampName[k])];
    lamp_mocap.push_back(lamps);
  }
  is_obstacle_body.assign(m->nbody, 0);
  for (int b = 0; b < m->nbody; ++b) {
    const char* name = mj_id2name(m, mjOBJ_BODY, b);
    is_obstacle_body[b] = name != nullptr && (std::string_view(name).starts_with(kObstaclePrefix) ||
                                              std::string_view(name).starts_with(kMovingPrefix));
  }
  const int free_joint = id(mjOBJ_JOINT, "chassis_free");
  if (m->jnt_type[free_joint] != mjJNT_FREE) throw InputError(car, 0, "chassis_free", "must be a free joint");
  free_qpos = m->jnt_qposadr[free_joint];
  free_dof = m->jnt_dofadr[free_joint];
  for (int w = 0; w < 4; ++w) {
    const std::string s = kWheelSuffix[w];
    wheel_body[w] = id(mjOBJ_BODY, "wheel_" + s);
    tyre_geom[w] = id(mjOBJ_GEOM, "tyre_" + s);
    spin_dof[w] = m->jnt_dofadr[id(mjOBJ_JOINT, "spin_" + s)];
    if (m->geom_type[tyre_geom[w]] != mjGEOM_SPHERE && m->geom_type[tyre_geom[w]] != mjGEOM_ELLIPSOID) {
      throw InputError(car, 0, "tyre_" + s, "the tyre contact must be a sphere or an ellipsoid (shared/vehicle/TYRES.md)");
    }
  }
  for (int k = 0; k < 2; ++k) {
    const std::string s = kWheelSuffix[k];
    steer_qpos[k] = m->jnt_qposadr[id(mjOBJ_JOINT, "steer_" + s)];
    steer_actuator[k] = id(mjOBJ_ACTUATOR, "steer_" + s);
    drive_actuator[k] = id(mjOBJ_ACTUATOR, "drive_" + s);
  }
}

void MujocoPlant::Impl::CheckAgainstParams() const {
  const VehicleParams& v = config.model.vehicle;
  const std::string car = (std::filesystem::path(config.model_dir) / config.car_file).string();
  auto check = [&](double model_value, double param, double tol, const char* what) {
    if (std::abs(model_value - param) > tol) {
      throw InputError(car, 0, what,
                       "model has " + Num(model_value) + ", VehicleParams has " + Num(param) + " (tolerance " + Num(tol) + ")");
    }
  };
  double mass = 0.0;  // the car's bodies only (the obstacles are welded to the world)
  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] == chassis_body) mass += m->body_mass[b];
  }
  check(mass, v.mass_kg, 1e-6 * v.mass_kg, "mass");
  // Wheel centres in the chassis frame (model's reference positions).
  auto wheel_pos = [&](int w, int axis) {
    // knuckle is the wheel's parent, a child of the chassis; the wheel sits at the knuckle origin
    const int knuckle = m->body_parentid[wheel_body[w]];
    return m->body_pos[3 * knuckle + axis] + m->body_pos[3 * wheel_body[w] + axis];
  };
  check(wheel_pos(kFrontLeft, 0) - wheel_pos(kRearLeft, 0), v.wheelbase_m, 1e-6, "wheelbase");
  check(wheel_pos(kFrontRight, 0) - wheel_pos(kRearRight, 0), v.wheelbase_m, 1e-6, "wheelbase");
  check(wheel_pos(kFrontLeft, 1) - wheel_pos(kFrontRight, 1), v.track_m, 1e-6, "track");
  check(wheel_pos(kRearLeft, 1) - wheel_pos(kRearRight, 1), v.track_m, 1e-6, "track");
  for (int w = 0; w < 4; ++w) check(m->geom_size[3 * tyre_geom[w]], v.wheel_radius_m, 1e-6, "wheel_radius");
  // What the bicycle model shares with the multibody: spin inertia, rotor, steering compliance.
  const VehicleModelConfig& c = config.model;
  for (int w = 0; w < 4; ++w) {
    check(m->body_inertia[3 * wheel_body[w] + 1], c.wheel_spin_inertia_kgm2, 1e-9, "wheel_spin_inertia");
    const double rotor = w < 2 ? 0.5 * c.motor_rotor_inertia_kgm2 * v.reduction * v.reduction : 0.0;
    check(m->dof_armature[spin_dof[w]], rotor, 1e-6, "motor_rotor_inertia");
  }
  for (int k = 0; k < 2; ++k) check(m->actuator_gainprm[mjNGAIN * steer_actuator[k]], c.steering_stiffness_nmprad, 1e-9, "steering_stiffness");
}

void MujocoPlant::Impl::ApplyControls() {
  const VehicleParams& v = config.model.vehicle;
  const double dt = config.model.timestep_s;
  const double steer = servo.Step(command.steer_rad, dt);
  const FrontWheelAngles angles = AckermannAngles(steer, v.wheelbase_m, v.track_m);
  d->ctrl[steer_actuator[0]] = angles.left_rad;
  d->ctrl[steer_actuator[1]] = angles.right_rad;

  const double yaw = Yaw();
  const double speed = RearVelocity().dot(Vec2(std::cos(yaw), std::sin(yaw)));
  const double axle_speed = 0.5 * (d->qvel[spin_dof[kFrontLeft]] + d->qvel[spin_dof[kFrontRight]]);
  const LongitudinalOutput out = longitudinal.Step({command.accel_mps2, speed, ax, axle_speed}, dt);
  d->ctrl[drive_actuator[0]] = 0.5 * out.drive_axle_torque_nm;
  d->ctrl[drive_actuator[1]] = 0.5 * out.drive_axle_torque_nm;
  m->dof_frictionloss[spin_dof[kFrontLeft]] = out.brake_torque_front_nm;
  m->dof_frictionloss[spin_dof[kFrontRight]] = out.brake_torque_front_nm;
  m->dof_frictionloss[spin_dof[kRearLeft]] = out.brake_torque_rear_nm;
  m->dof_frictionloss[spin_dof[kRearRight]] = out.brake_torque_rear_nm;
}

void MujocoPlant::Impl::ApplyTyreForces() {
  mju_zero(d->qfrc_applied, m->nv);
  const double dt = config.model.timestep_s;
  const double radius = config.model.vehicle.wheel_radius_m;
  const double c_rr = config.model.road_load.rolling_resistance_coeff;
  std::array<bool, 4> touching{};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    int w = -1;
    for (int k = 0; k < 4; ++k) {
      if (con.geom1 == tyre_geom[k] || con.geom2 == tyre_geom[k]) w = k;
    }
    if (w < 0 || touching[w]) continue;  // a sphere on the floor has one contact
    touching[w] = true;
    // Normal from the road to the tyre.
    const double sign = con.geom2 == tyre_geom[w] ? 1.0 : -1.0;
    const Eigen::Vector3d n = sign * Eigen::Vector3d(con.frame[0], con.frame[1], con.frame[2]);
    const int b = wheel_body[w];
    const Eigen::Vector3d centre(d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]);
    const Eigen::Vector3d axis(d->xmat[9 * b + 1], d->xmat[9 * b + 4], d->xmat[9 * b + 7]);
    Eigen::Vector3d ex = axis.cross(n);
    if (ex.norm() < 1e-6) continue;  // wheel lying flat: no rolling direction
    ex.normalize();
    const Eigen::Vector3d ey = n.cross(ex);
    mjtNum vel[6];
    mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
    const Eigen::Vector3d omega(vel[0], vel[1], vel[2]), v_centre(vel[3], vel[4], vel[5]);
    const Eigen::Vector3d p(con.pos[0], con.pos[1], con.pos[2]);
    const Eigen::Vector3d v_contact = v_centre + omega.cross(p - centre);
    TyreKinematics kin;
    kin.load_n = load[w];
    kin.vx_mps = v_centre.dot(ex);
    kin.slip_vx_mps = v_contact.dot(ex);
    kin.slip_vy_mps = v_contact.dot(ey);
    const TyreForce f = tyre.Step(kin, dt, &slip[w]);
    mjtNum force[3], torque[3], point[3] = {p.x(), p.y(), p.z()};
    const Eigen::Vector3d fw = f.fx_n * ex + f.fy_n * ey, tw = f.mz_nm * n;
    for (int k = 0; k < 3; ++k) {
      force[k] = fw[k];
      torque[k] = tw[k];
    }
    mj_applyFT(m, d, force, torque, point, b, d->qfrc_applied);
    // Rolling resistance: a moment against the wheel's spin.
    d->qfrc_applied[spin_dof[w]] -= c_rr * load[w] * radius * std::tanh(d->qvel[spin_dof[w]] * radius / config.model.road_load.rolling_sign_speed_mps);
  }
  for (int w = 0; w < 4; ++w) {
    if (!touching[w]) slip[w] = TyreSlipState{};
  }
  // Aero drag on the horizontal velocity, at the chassis' centre of mass.
  const RoadLoadParams& rl = config.model.road_load;
  const int b = chassis_body;
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, b, vel, 0);
  const double vx = vel[3], vy = vel[4], speed = std::hypot(vx, vy);
  const double k = 0.5 * rl.air_density_kgpm3 * rl.drag_area_m2 * speed;
  mjtNum force[3] = {-k * vx, -k * vy, 0.0}, torque[3] = {0.0, 0.0, 0.0};
  mj_applyFT(m, d, force, torque, d->xipos + 3 * b, b, d->qfrc_applied);
}

void MujocoPlant::Impl::ReadLoads() {
  load.fill(0.0);
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    for (int w = 0; w < 4; ++w) {
      if (con.geom1 == tyre_geom[w] || con.geom2 == tyre_geom[w]) {
        mjtNum f[6];
        mj_contactForce(m, d, i, f);
        load[w] += std::max(0.0, static_cast<double>(f[0]));
      }
    }
  }
}

void MujocoPlant::Impl::CountObstacleContacts() {
  bool touching = false;
  for (int i = 0; i < d->ncon && !touching; ++i) {
    const int b1 = m->geom_bodyid[d->contact[i].geom1], b2 = m->geom_bodyid[d->contact[i].geom2];
    touching = (is_obstacle_body[b1] && m->body_rootid[b2] == chassis_body) ||
               (is_obstacle_body[b2] && m->body_rootid[b1] == chassis_body);
  }
  if (touching) {
    ++obstacle_contact_steps;
    if (!touching_obstacle) obstacle_contact_pose = Pose();
  }
  touching_obstacle = touching;
}

void MujocoPlant::Impl::UpdateAcceleration() {
  const Vec2 v = ComVelocity();
  const Vec2 a = (v - prev_com_velocity) / config.model.timestep_s;
  prev_com_velocity = v;
  const double yaw = Yaw();
  ax = a.dot(Vec2(std::cos(yaw), std::sin(yaw)));
  ay = a.dot(Vec2(-std::sin(yaw), std::cos(yaw)));
}

void MujocoPlant::Impl::CheckHealth() {
  for (int i = 0; i < m->nq; ++i) {
    if (!std::isfinite(d->qpos[i])) return Fault("MuJoCo state diverged (non-finite position) at t = " + Num(d->time));
  }
  for (int i = 0; i < m->nv; ++i) {
    if (!std::isfinite(d->qvel[i])) return Fault("MuJoCo state diverged (non-finite velocity) at t = " + Num(d->time));
  }
  if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQVEL].number > 0 ||
      d->warning[mjWARN_BADQPOS].number > 0) {
    return Fault("MuJoCo reset the simulation (bad state): " + LastMujocoWarning());
  }
  if (UpZ() < kMinUpZ) return Fault("the car rolled over");
  if (RearVelocity().norm() > kMaxSpeedMps) return Fault("MuJoCo state diverged (speed above 100 m/s)");
}

// The moving items' bodies where the world has them at this step's start.
void MujocoPlant::Impl::MoveItems() {
  if (moving_world == nullptr) return;
  const double t = static_cast<double>(steps) * config.model.timestep_s;
  for (std::size_t i = 0; i < moving_mocap.size() && i < moving_world->items().size(); ++i) {
    const Pose2 p = moving_world->Body(i, t).pose;
    mjtNum* pos = d->mocap_pos + 3 * moving_mocap[i];
    mjtNum* quat = d->mocap_quat + 4 * moving_mocap[i];
    pos[0] = p.x_m;
    pos[1] = p.y_m;
    pos[2] = 0.0;
    quat[0] = std::cos(0.5 * p.yaw_rad);
    quat[1] = quat[2] = 0.0;
    quat[3] = std::sin(0.5 * p.yaw_rad);
  }
}

void MujocoPlant::Impl::StepOnce() {
  try {
    MoveItems();
    ApplyControls();
    mj_step1(m, d);
    ApplyTyreForces();
    mj_step2(m, d);
    ReadLoads();
    CountObstacleContacts();
    UpdateAcceleration();
    CheckHealth();
  } catch (const MujocoError& e) {
    Fault(e.what());
  }
}

MujocoPlant::MujocoPlant(const MujocoPlantConfig& config, const std::vector<Obstacle>& obstacles,
                         const std::vector<MovingObstacle>& moving, const std::vector<TrafficLight>& lights) {
  config.model.Validate();
  std::string error;
  if (!config.IsValid(&error)) throw InputError("", 0, "mujoco_plant", error);
  impl_ = std::make_unique<Impl>(config);
  impl_->lights = lights;
  impl_->Load(obstacles, moving);
  Reset(VehicleState{});
}

MujocoPlant::~MujocoPlant() = default;

const mjModel* MujocoPlant::model() const { return impl_->m; }
const mjData* MujocoPlant::data() const { return impl_->d; }
const MujocoPlantConfig& MujocoPlant::config() const { return impl_->config; }
std::array<double, 4> MujocoPlant::wheel_loads_n() const { return impl_->load; }
double MujocoPlant::chassis_up_z() const { return impl_->UpZ(); }
std::int64_t MujocoPlant::obstacle_contact_steps() const { return impl_->obstacle_contact_steps; }
Pose2 MujocoPlant::obstacle_contact_pose() const { return impl_->obstacle_contact_pose; }

void MujocoPlant::ShowTrafficLights(double t_s) {
  impl_->ShowLights(t_s);
  mj_kinematics(impl_->m, impl_->d);
}

double MujocoPlant::road_wheel_steer_rad() const {
  const Impl& s = *impl_;
  const VehicleParams& v = s.config.model.vehicle;
  return EquivalentSteerAngle({s.d->qpos[s.steer_qpos[0]], s.d->qpos[s.steer_qpos[1]]}, v.wheelbase_m, v.track_m);
}
PlantStatus MujocoPlant::DoStatus() const { return impl_->status; }
double MujocoPlant::DoTime() const { return static_cast<double>(impl_->steps) * impl_->config.model.timestep_s; }

void MujocoPlant::DoReset(const VehicleState& state) {
  Impl& s = *impl_;
  mjModel* m = s.m;
  mjData* d = s.d;
  const VehicleParams& v = s.config.model.vehicle;
  mj_resetData(m, d);
  // The brakes live in the model (frictionloss): clear them so every Reset starts from the same model.
  for (int w = 0; w < 4; ++w) m->dof_frictionloss[s.spin_dof[w]] = 0.0;
  ClearMujocoWarning();
  s.status = PlantStatus{};
  s.frozen = false;
  s.slip.fill(TyreSlipState{});
  s.servo.Reset(state.steer_rad);
  s.longitudinal.Reset();
  s.command = Command{0.0, 0.0, s.servo.angle_rad()};
  const double half = 0.5 * state.pose.yaw_rad;
  auto place = [&](double yaw_half) {
    d->qpos[s.free_qpos] = state.pose.x_m;
    d->qpos[s.free_qpos + 1] = state.pose.y_m;
    d->qpos[s.free_qpos + 3] = std::cos(yaw_half);
    d->qpos[s.free_qpos + 4] = 0.0;
    d->qpos[s.free_qpos + 5] = 0.0;
    d->qpos[s.free_qpos + 6] = std::sin(yaw_half);
  };
  place(half);
  d->qpos[s.free_qpos + 2] = v.wheel_radius_m;
  const FrontWheelAngles angles = AckermannAngles(s.servo.angle_rad(), v.wheelbase_m, v.track_m);
  d->qpos[s.steer_qpos[0]] = angles.left_rad;
  d->qpos[s.steer_qpos[1]] = angles.right_rad;
  mj_forward(m, d);
  s.ReadLoads();
  s.ax = s.ay = 0.0;
  s.prev_com_velocity = Vec2::Zero();

  // Settle at rest with the brakes held, then put the requested pose and speed on the settled car.
  const auto settle_steps = static_cast<int>(std::lround(s.config.settle_time_s / s.config.model.timestep_s));
  for (int i = 0; i < settle_steps && !s.frozen; ++i) s.StepOnce();
  if (s.frozen) return;  // the fault stays until the next Reset
  // Keep the settled roll, pitch and heave; restore x, y, yaw exactly.
  mjtNum* q = d->qpos + s.free_qpos + 3;
  const double settled_yaw = s.Yaw();
  mjtNum turn[4] = {std::cos(0.5 * (state.pose.yaw_rad - settled_yaw)), 0.0, 0.0,
                    std::sin(0.5 * (state.pose.yaw_rad - settled_yaw))};
  mjtNum rotated[4];
  mju_mulQuat(rotated, turn, q);
  mju_normalize4(rotated);
  mju_copy4(q, rotated);
  d->qpos[s.free_qpos] = state.pose.x_m;
  d->qpos[s.free_qpos + 1] = state.pose.y_m;
  mju_zero(d->qvel, m->nv);
  mju_zero(d->qacc_warmstart, m->nv);
  const double speed = std::max(0.0, state.speed_mps);
  d->qvel[s.free_dof] = speed * std::cos(state.pose.yaw_rad);
  d->qvel[s.free_dof + 1] = speed * std::sin(state.pose.yaw_rad);
  for (int w = 0; w < 4; ++w) d->qvel[s.spin_dof[w]] = speed / v.wheel_radius_m;
  d->time = 0.0;
  s.slip.fill(TyreSlipState{});
  s.longitudinal.Reset();
  s.command = Command{0.0, 0.0, s.servo.angle_rad()};
  mj_forward(m, d);
  s.prev_com_velocity = s.ComVelocity();
  s.ax = s.ay = 0.0;
  s.steps = 0;
  s.obstacle_contact_steps = 0;
  s.touching_obstacle = false;
  s.obstacle_contact_pose = s.Pose();
  if (!s.lights.empty()) {
    s.ShowLights(0.0);
    mj_kinematics(m, d);
  }
}

void MujocoPlant::DoSetMovingWorld(const MovingWorld* world) {
  impl_->moving_world = world;
  impl_->MoveItems();
  mj_kinematics(impl_->m, impl_->d);
}

void MujocoPlant::DoApply(const Command& command) {
  impl_->command = command;  // the servo and the longitudinal controller clamp it to their limits
}

void MujocoPlant::DoRefuse(const std::string& reason) {
  if (impl_->status.ok()) impl_->status = PlantStatus{PlantStatus::Code::kFault, reason};
}

void MujocoPlant::DoAdvanceTo(double t_s) {
  Impl& s = *impl_;
  const std::int64_t target = s.config.model.StepAtOrAfter(t_s);
  while (s.steps < target) {
    if (!s.frozen) s.StepOnce();
    ++s.steps;
  }
  // Keep positions in data() current for the renderer (mj_step leaves them one step behind), the
  // lamps showing the phase now.
  s.ShowLights(time_s());
  if (!s.frozen) mj_kinematics(s.m, s.d);
}

Measurement MujocoPlant::DoMeasure() const {
  const Impl& s = *impl_;
  const VehicleParams& v = s.config.model.vehicle;
  const mjData* d = s.d;
  Measurement out;
  out.stamp_s = time_s();
  const double yaw = s.Yaw();
  out.pose = s.Pose();
  const Vec2 heading(std::cos(yaw), std::sin(yaw)), left(-std::sin(yaw), std::cos(yaw));
  const Vec2 vr = s.RearVelocity();
  out.yaw_rate_radps = s.YawRate();
  out.speed_mps = vr.dot(heading);
  out.lateral_speed_mps = vr.dot(left) + out.yaw_rate_radps * v.cg_to_rear_m;
  // What the EPS angle sensor reads: the servo's angle (column side), as on the car; the wheels
  // themselves are turned from it by the steering compliance (road_wheel_steer_rad()).
  out.steer_rad = s.servo.angle_rad();
  for (int w = 0; w < 4; ++w) out.wheel_speed_radps[w] = d->qvel[s.spin_dof[w]];
  out.long_accel_mps2 = s.ax;
  out.lat_accel_mps2 = s.ay;
  return out;
}

}  // namespace autopath::plant
