#include "collision/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <stdexcept>

namespace autopath::collision {
namespace {

using Object = fcl::CollisionObject<double>;

// Every shape is this tall and centred on the ground plane, so FCL's 3D answers are planar ones.
constexpr double kExtrusionHeightM = 20.0;

fcl::Transform3<double> PlanarTransform(double x, double y, double yaw) {
  fcl::Transform3<double> tf = fcl::Transform3<double>::Identity();
  tf.translation() = fcl::Vector3<double>(x, y, 0.0);
  tf.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return tf;
}

struct CollideData {
  bool hit = false;
};

bool CollideCallback(Object* o1, Object* o2, void* data) {
  auto* d = static_cast<CollideData*>(data);
  fcl::CollisionRequest<double> request;
  fcl::CollisionResult<double> result;
  fcl::collide(o1, o2, request, result);
  d->hit = d->hit || result.isCollision();
  return d->hit;
}

struct DistanceData {
  const Object* query = nullptr;
  ObstacleDistance best;
};

bool DistanceCallback(Object* o1, Object* o2, void* data, double& dist) {
  auto* d = static_cast<DistanceData*>(data);
  fcl::DistanceRequest<double> request;
  request.enable_signed_distance = true;
  request.enable_nearest_points = true;   // needed by libccd's signed distance
  fcl::DistanceResult<double> result;
  double r = 0.0;
  try {
    r = fcl::distance(o1, o2, request, result);
  } catch (const std::exception&) {
    // libccd's signed distance can throw on shapes that touch ("Cannot compute face normal for a
    // degenerate (zero-area) triangle"). Then they touch or nearly so: 0 if FCL's collision test says
    // they meet, else the unsigned distance (0 if that fails too).
    fcl::CollisionRequest<double> collide_request;
    fcl::CollisionResult<double> collide_result;
    if (fcl::collide(o1, o2, collide_request, collide_result) == 0) {
      try {
        fcl::DistanceRequest<double> unsigned_request;
        fcl::DistanceResult<double> unsigned_result;
        r = std::max(0.0, fcl::distance(o1, o2, unsigned_request, unsigned_result));
      } catch (const std::exception&) {
        r = 0.0;
      }
    }
  }
  if (r < d->best.distance_m) {
    const Object* obstacle = o1 == d->query ? o2 : o1;
    d->best.distance_m = r;
    d->best.obstacle = static_cast<int>(reinterpret_cast<std::intptr_t>(obstacle->getUserData()));
  }
  dist = d->best.distance_m;
  return false;   // keep going: FCL prunes pairs farther than `dist`
}

}  // namespace

bool CollisionConfig::IsValid(std::string* error) const {
  auto fail = [&](const std::string& m) {
    if (error) *error = "Invalid configuration. " + m;
    return false;
  };
  if (!(safety_margin_m >= 0.0 && safety_margin_m < 5.0)) {
    return fail("CollisionConfig::safety_margin_m = " + std::to_string(safety_margin_m) + ". Violated constraint: 0 <= x < 5");
  }
  if (!(edge_resolution_m > 0.0 && edge_resolution_m <= 2.0)) {
    return fail("CollisionConfig::edge_resolution_m = " + std::to_string(edge_resolution_m) + ". Violated constraint: 0 < x <= 2");
  }
  return true;
}

struct CollisionChecker::Fcl {
  std::shared_ptr<fcl::Box<double>> grown;
  std::shared_ptr<fcl::Box<double>> real;
  std::vector<std::unique_ptr<Object>> objects;
  fcl::DynamicAABBTreeCollisionManager<double> manager;

  fcl::Transform3<double> FootprintTransform(const VehicleParams& v, const Pose2& pose) const {
    const Vec2 c = pose.Transform(v.rear_axle_to_centre_m(), 0.0);
    return PlanarTransform(c.x(), c.y(), pose.yaw_rad);
  }
};

CollisionChecker::CollisionChecker(const VehicleParams& vehicle, const CollisionConfig& config)
    : vehicle_(vehicle), config_(config), fcl_(std::make_unique<Fcl>()) {
  std::string error;
  if (!config.IsValid(&error)) throw std::invalid_argument(error);
  const double m = config.safety_margin_m;
  fcl_->grown = std::make_shared<fcl::Box<double>>(vehicle.length_m + 2 * m, vehicle.width_m + 2 * m, kExtrusionHeightM);
  fcl_->real = std::make_shared<fcl::Box<double>>(vehicle.length_m, vehicle.width_m, kExtrusionHeightM);
  fcl_->manager.setup();
}

CollisionChecker::~CollisionChecker() = default;
CollisionChecker::CollisionChecker(CollisionChecker&&) noexcept = default;
CollisionChecker& CollisionChecker::operator=(CollisionChecker&&) noexcept = default;

void CollisionChecker::SetObstacles(const std::vector<Obstacle>& obstacles) {
  obstacles_ = obstacles;
  fcl_->manager.clear();
  fcl_->objects.clear();
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& o = obstacles[i];
    std::shared_ptr<fcl::CollisionGeometry<double>> geom;
    if (ShapeOf(o.kind) == ObstacleShape::kCylinder) {
      geom = std::make_shared<fcl::Cylinder<double>>(o.radius_m, kExtrusionHeightM);
    } else {
      geom = std::make_shared<fcl::Box<double>>(o.length_m, o.width_m, kExtrusionHeightM);
    }
    auto obj = std::make_unique<Object>(geom, PlanarTransform(o.pose.x_m, o.pose.y_m, o.pose.yaw_rad));
    obj->setUserData(reinterpret_cast<void*>(static_cast<std::intptr_t>(i)));
    obj->computeAABB();
    fcl_->manager.registerObject(obj.get());
    fcl_->objects.push_back(std::move(obj));
  }
  fcl_->manager.update();
}

bool CollisionChecker::IsPoseFree(const Pose2& pose) const {
  ++pose_checks_;
  if (fcl_->objects.empty()) return true;
  Object query(fcl_->grown, fcl_->FootprintTransform(vehicle_, pose));
  CollideData data;
  fcl_->manager.collide(&query, &data, CollideCallback);
  return !data.hit;
}

bool CollisionChecker::IsPathFree(const std::vector<Pose2>& poses) const {
  if (poses.empty()) return true;
  if (!IsPoseFree(poses.front())) return false;
  const double step = config_.edge_resolution_m;
  double carry = 0.0;   // path length since the last checked pose
  for (std::size_t i = 1; i < poses.size(); ++i) {
    const Pose2& a = poses[i - 1];
    const Pose2& b = poses[i];
    const double len = (b.position() - a.position()).norm();
    const double dyaw = WrapAngle(b.yaw_rad - a.yaw_rad);
    double s = step - carry;
    for (; s < len; s += step) {
      const double t = s / len;
      if (!IsPoseFree({a.x_m + t * (b.x_m - a.x_m), a.y_m + t * (b.y_m - a.y_m), WrapAngle(a.yaw_rad + t * dyaw)})) {
        return false;
      }
    }
    carry = len - (s - step);
  }
  return carry < 1e-9 || IsPoseFree(poses.back());
}

ObstacleDistance CollisionChecker::Distance(const Pose2& pose) const {
  if (fcl_->objects.empty()) return {};
  Object query(fcl_->real, fcl_->FootprintTransform(vehicle_, pose));
  DistanceData data;
  data.query = &query;
  fcl_->manager.distance(&query, &data, DistanceCallback);
  return data.best;
}

}  // namespace autopath::collision
