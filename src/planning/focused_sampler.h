// The hybrid planner's samples (paper section III-A and Algorithm 3, Sample): poses drawn from a
// Gaussian centred on a node where the previous search met an obstacle, with standard deviations along
// the lane, across it and in yaw in the frame of the lane at that node; and poses drawn uniformly over
// the drivable area (every car lane's band between its boundaries, yaw within a heading window of the
// lane's), so that the planner keeps a uniform component and stays almost-surely asymptotically
// optimal. A sample is kept only if it is collision-free and legal by the map (map_rules.h).
//
// Choice where the paper is silent: narrow passages. Scenario B's gap leaves the grown footprint
// 3 cm of lateral room and about 3 mrad of yaw over nine metres; a plain Gaussian puts a pose there
// about once in ten thousand draws, and the passage needs a chain of them. A Gaussian sample whose
// straight look-ahead and look-behind segment (`probe_m` each way, along the lane's heading) meets an
// obstacle is therefore retracted, as in obstacle-based and medial-axis PRMs (Amato et al. 1998;
// Wilmarth et al. 1999): its yaw becomes the lane's heading and it moves across the lane, by at most
// `retract_max_shift_m`, to the middle of the nearest free interval of the first colliding probe pose
// (to `retract_clearance_m` from the obstacle where the interval is wide). The search across the lane
// steps by the signed distance (1-Lipschitz in translation), so it cannot jump over a free interval
// narrower than a step. Uniform samples are never retracted: they keep the uniform component exact.
#pragma once

#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "collision/collision_checker.h"
#include "planning/map_rules.h"

namespace autopath::planning {

struct FocusedSamplerConfig {
  double sigma_long_m = 4.0;         // Gaussian along the lane
  double sigma_lat_m = 1.2;          // across it
  double sigma_yaw_rad = 0.1;        // in yaw
  double uniform_max_heading_rad = 0.3;   // uniform samples' yaw within the lane heading +- this
  bool retract = true;
  double probe_m = 4.5;              // about the car's length
  double retract_max_shift_m = 2.5;
  double retract_clearance_m = 0.5;
  double retract_min_step_m = 0.002;

  bool IsValid(std::string* error) const;
};

struct Sample {
  Pose2 pose;
  int source_map_point = -1;         // the map point it was drawn around (uniform: the one drawn)
  bool uniform = false;
  bool retracted = false;
};

class FocusedSampler {
 public:
  // Everything given must outlive the sampler. Throws std::invalid_argument if `config` is not valid.
  FocusedSampler(const MapRules& rules, const collision::CollisionChecker& checker, const FocusedSamplerConfig& config);

  // A Gaussian sample around `centre` in the frame of map point `frame_point` (its lane heading), or
  // none if it is in collision or illegal.
  std::optional<Sample> DrawGaussian(const Pose2& centre, int frame_point, std::mt19937_64& rng) const;
  // A uniform sample over the drivable area, or none if in collision or illegal.
  std::optional<Sample> DrawUniform(std::mt19937_64& rng) const;

 private:
  std::optional<Pose2> Retract(Pose2 pose) const;
  std::optional<double> FirstFree(const Pose2& p, const Vec2& dir, double from, double to) const;
  double EndOfFree(const Pose2& p, const Vec2& dir, double from, double to) const;

  const MapRules* rules_;
  const collision::CollisionChecker* checker_;
  FocusedSamplerConfig config_;
  std::vector<int> car_points_;      // map points on car lanes, for the uniform draw
};

}  // namespace autopath::planning
