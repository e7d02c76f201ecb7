#include "manoeuvres.h"

#include <algorithm>
#include <cmath>

#include "plant/mujoco_plant.h"

namespace autopath::plant::testing {
namespace {

constexpr double kSpeedGain = 1.0;  // 1/s

void Tick(Plant& plant, double t, double accel, double steer) {
  plant.Apply(Command{t, accel, steer});
  plant.AdvanceTo(t + kTickS);
}

int Ticks(double seconds) { return static_cast<int>(std::lround(seconds / kTickS)); }

}  // namespace

SteadyState SteadyCorner(Plant& plant, double speed_mps, double steer_rad, double duration_s, double average_s) {
  plant.Reset(VehicleState{Pose2{}, speed_mps, 0.0});
  const auto* mujoco = dynamic_cast<const MujocoPlant*>(&plant);
  SteadyState out;
  out.min_wheel_load_n = mujoco ? 1e9 : 0.0;
  const int n = Ticks(duration_s), n_avg = Ticks(average_s);
  for (int i = 0; i < n; ++i) {
    const double t = i * kTickS;
    const Measurement m = plant.Measure();
    Tick(plant, t, kSpeedGain * (speed_mps - m.speed_mps), steer_rad * std::min(1.0, t));
    if (mujoco) {
      for (double load : mujoco->wheel_loads_n()) out.min_wheel_load_n = std::min(out.min_wheel_load_n, load);
      out.min_up_z = std::min(out.min_up_z, mujoco->chassis_up_z());
    }
    if (i >= n - n_avg) {
      const Measurement after = plant.Measure();
      out.speed_mps += after.speed_mps / n_avg;
      out.yaw_rate_radps += after.yaw_rate_radps / n_avg;
      out.steer_rad += after.steer_rad / n_avg;
    }
  }
  out.lat_accel_mps2 = out.speed_mps * out.yaw_rate_radps;
  return out;
}

double SteerFor(Plant& plant, double speed_mps, double lat_accel_mps2) {
  double steer = 2.675 * lat_accel_mps2 / (speed_mps * speed_mps);
  for (int pass = 0; pass < 2; ++pass) steer *= lat_accel_mps2 / SteadyCorner(plant, speed_mps, steer).lat_accel_mps2;
  return steer;
}

double UndersteerGradient(Plant& plant, double speed_mps, const std::vector<double>& steers, double wheelbase_m) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(steers.size());
  for (double steer : steers) {
    const SteadyState s = SteadyCorner(plant, speed_mps, steer);
    const double x = s.lat_accel_mps2;
    const double y = s.steer_rad - wheelbase_m * s.yaw_rate_radps / s.speed_mps;
    sx += x;
    sy += y;
    sxx += x * x;
    sxy += x * y;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

double YawRateRiseTime(Plant& plant, double speed_mps, double steer_rad) {
  plant.Reset(VehicleState{Pose2{}, speed_mps, 0.0});
  constexpr double kStepAtS = 1.0, kEndS = 4.0, kDt = 0.002;
  std::vector<double> t, r;
  for (double now = 0.0; now < kEndS - 1e-9; now += kDt) {
    const Measurement m = plant.Measure();
    plant.Apply(Command{now, kSpeedGain * (speed_mps - m.speed_mps), now >= kStepAtS - 1e-9 ? steer_rad : 0.0});
    plant.AdvanceTo(now + kDt);
    t.push_back(plant.time_s());
    r.push_back(plant.Measure().yaw_rate_radps);
  }
  const double final_r = r.back();
  double t10 = -1.0, t90 = -1.0;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (t10 < 0.0 && r[i] >= 0.1 * final_r) t10 = t[i];
    if (t90 < 0.0 && r[i] >= 0.9 * final_r) t90 = t[i];
  }
  return t90 - t10;
}

std::vector<double> AccelerationWindows(Plant& plant, double start_speed_mps, double request_mps2, double from_s,
                                        double to_s, double window_s) {
  plant.Reset(VehicleState{Pose2{}, start_speed_mps, 0.0});
  std::vector<double> windows;
  double sum = 0.0;
  int count = 0;
  for (int i = 0; i < Ticks(to_s); ++i) {
    const double t = i * kTickS;
    Tick(plant, t, request_mps2, 0.0);
    if (plant.time_s() > from_s + 1e-9) {
      sum += plant.Measure().long_accel_mps2;
      if (++count == Ticks(window_s)) {
        windows.push_back(sum / count);
        sum = 0.0;
        count = 0;
      }
    }
  }
  return windows;
}

double StoppingDistance(Plant& plant, double speed_mps, double decel_mps2) {
  plant.Reset(VehicleState{Pose2{}, speed_mps, 0.0});
  for (int i = 0; i < Ticks(4.0 * speed_mps / decel_mps2); ++i) {
    Tick(plant, i * kTickS, -decel_mps2, 0.0);
    if (plant.Measure().speed_mps < 0.01) break;
  }
  return plant.Measure().pose.x_m;
}

double FullLockRadius(Plant& plant, double max_steer_rad) {
  plant.Reset(VehicleState{Pose2{}, 0.0, max_steer_rad});
  constexpr double kSpeed = 2.0;
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (int i = 0; i < Ticks(30.0); ++i) {
    const double t = i * kTickS;
    const Measurement m = plant.Measure();
    Tick(plant, t, kSpeedGain * (kSpeed - m.speed_mps), max_steer_rad);
    if (t > 10.0) {  // at least a full circle after the speed has settled
      xmin = std::min(xmin, m.pose.x_m);
      xmax = std::max(xmax, m.pose.x_m);
      ymin = std::min(ymin, m.pose.y_m);
      ymax = std::max(ymax, m.pose.y_m);
    }
  }
  return 0.25 * ((xmax - xmin) + (ymax - ymin));
}

double TimeToSpeed(Plant& plant, double target_mps, double request_mps2, double limit_s) {
  plant.Reset(VehicleState{Pose2{}, 0.0, 0.0});
  constexpr double kDt = 0.002;
  for (double t = 0.0; t < limit_s; t += kDt) {
    plant.Apply(Command{t, request_mps2, 0.0});
    plant.AdvanceTo(t + kDt);
    if (plant.Measure().speed_mps >= target_mps) return plant.time_s();
  }
  return limit_s;
}

std::vector<Measurement> ScriptedRun(Plant& plant, double duration_s) {
  plant.Reset(VehicleState{Pose2{1.0, 2.0, 0.3}, 6.0, 0.0});
  std::vector<Measurement> out;
  for (int i = 0; i < Ticks(duration_s); ++i) {
    const double t = i * kTickS;
    const double accel = t < 2.0 ? 1.5 : (t < 4.0 ? 0.0 : -2.0);
    const double steer = 0.2 * std::sin(1.3 * t) + (t > 3.0 ? 0.1 : 0.0);
    Tick(plant, t, accel, steer);
    out.push_back(plant.Measure());
  }
  return out;
}

}  // namespace autopath::plant::testing
