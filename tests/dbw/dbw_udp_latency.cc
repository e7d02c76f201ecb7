// Measures the figures of issue 7 on UDP loopback, in real time: the command-to-report latency the
// adapter sees (a STEERING_CMD POSITION sent -> the same value echoed as STEERING_RPT COMMANDED_VALUE; it
// includes the wait for the car's next 30 Hz report, up to one period) and the jitter of the 30 Hz
// command stream (the car's arrival times of STEERING_CMD, and the adapter's burst start times).
//   dbw_udp_latency [seconds=20]
// A sine on the steering request makes every burst carry a new POSITION, so each one yields a sample.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <vector>

#include "dbw/dbw_plant.h"
#include "realtime_emulator.h"

namespace {

double Percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())) - 1));
  return v[i];
}

void PrintIntervals(const char* what, const std::vector<double>& times, double period) {
  std::vector<double> dev;
  for (std::size_t i = 1; i < times.size(); ++i) dev.push_back(times[i] - times[i - 1] - period);
  const double mean = std::accumulate(dev.begin(), dev.end(), 0.0) / static_cast<double>(dev.size());
  double var = 0.0;
  for (const double d : dev) var += (d - mean) * (d - mean);
  std::vector<double> abs_dev;
  for (const double d : dev) abs_dev.push_back(std::abs(d));
  std::printf("%s: %zu intervals, period %.3f ms, jitter (interval - period): mean %+.3f ms, std %.3f ms, "
              "p99 |dev| %.3f ms, max |dev| %.3f ms\n",
              what, dev.size(), period * 1e3, mean * 1e3, std::sqrt(var / static_cast<double>(dev.size())) * 1e3,
              Percentile(abs_dev, 0.99) * 1e3, *std::max_element(abs_dev.begin(), abs_dev.end()) * 1e3);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace autopath::dbw;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 20.0;
  auto pose = UdpPoseChannel::Receiver({"127.0.0.1", 0});
  testing::RealtimeEmulator car({"127.0.0.1", 0}, {"127.0.0.1", pose->local_port()});
  auto bus = UdpBus::Connect({"127.0.0.1", car.bus_port()});
  WallClock clock;
  const DbwVehicleConfig config = testing::WallClockTestConfig();   // timeouts widened for loaded machines
  DbwPlant plant(config, {.command_timeout_s = 1.0, .pose_timeout_s = 0.5}, *bus, *pose, clock);
  car.Start();
  plant.Reset({});
  constexpr double kTick = 0.02;
  while (plant.time_s() < seconds && plant.status().ok()) {
    const double t = plant.time_s();
    plant.Apply({t, 0.3, 0.1 * std::sin(2.0 * M_PI * 0.5 * t)});
    plant.AdvanceTo(t + kTick);
  }
  car.Stop();
  if (!plant.status().ok()) {
    std::printf("plant faulted: %s\n", plant.status().reason.c_str());
    return 1;
  }
  const DbwLinkStats stats = plant.stats();
  const std::vector<double>& lat = stats.echo_latency_s;
  std::printf("UDP loopback, %.0f s: command-to-report latency over %zu samples: median %.2f ms, p99 %.2f ms, max %.2f ms\n",
              seconds, lat.size(), Percentile(lat, 0.5) * 1e3, Percentile(lat, 0.99) * 1e3,
              Percentile(lat, 1.0) * 1e3);
  PrintIntervals("STEERING_CMD arrivals at the car", car.vehicle().stats().steering_cmd_arrivals_s, config.command_period_s);
  PrintIntervals("command bursts at the adapter", stats.burst_times_s, config.command_period_s);
  return 0;
}
