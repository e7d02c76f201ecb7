#include "suite/suite.h"

#include "sim/run_output.h"

namespace autopath::suite {

std::vector<std::string> ThresholdMetrics() {
  std::vector<std::string> keys;
  const nlohmann::json metrics = sim::MetricsToJson(sim::RunMetrics{});
  for (const auto& [key, value] : metrics.items()) {
    if ((value.is_number() || value.is_null()) && key != "seed") keys.push_back(key);
  }
  return keys;
}

std::vector<std::string> CaseArguments(const Case& c, const std::string& out_dir, const std::string& video) {
  std::vector<std::string> args = {"run",     c.scenario, "--controller", c.controller, "--plant", c.plant,
                                   "--seed",  std::to_string(c.seed),     "--out",      out_dir};
  if (c.perturb) {
    args.insert(args.end(), {"--perturb-obstacles-sigma", std::to_string(c.perturb->obstacles_sigma_m),
                             "--perturb-start-radius", std::to_string(c.perturb->start_radius_m)});
  }
  if (!video.empty()) args.insert(args.end(), {"--video", video});
  return args;
}

}  // namespace autopath::suite
