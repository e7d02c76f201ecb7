#include "suite/suite_diff.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>

#include "common/input_error.h"
#include "common/vehicle_params.h"

namespace autopath::suite {
namespace {

struct Rule {
  std::string metric;     // a key of a case's `metrics`, or "timing.solve_time_ms.p95"
  bool higher_is_worse;
  bool judged;            // false: listed, but neither a regression nor an improvement
  std::function<double(double)> tolerance;  // of the old value
};

std::vector<Rule> Rules() {
  const VehicleParams v;
  auto limit = [](double l) { return [l](double) { return 0.05 * l; }; };
  return {{"min_obstacle_distance_m", false, true, [](double) { return 0.05; }},
          {"max_long_accel_mps2", true, true, limit(v.max_long_accel_mps2)},
          {"max_long_jerk_mps3", true, true, limit(v.max_long_jerk_mps3)},
          {"max_lat_accel_mps2", true, true, limit(v.max_lat_accel_mps2)},
          {"max_steering_angle_rad", true, true, limit(v.max_steer_rad)},
          {"max_steering_rate_radps", true, true, limit(v.max_steer_rate_radps)},
          {"collisions", true, true, [](double) { return 0.0; }},
          {"max_road_departure_m", true, true, [](double) { return 0.01; }},
          {"sim_time_s", true, true, [](double old) { return std::max(0.5, 0.05 * std::abs(old)); }},
          {"timing.solve_time_ms.p95", true, false, [](double old) { return std::max(5.0, 0.5 * std::abs(old)); }}};
}

nlohmann::json ValueOf(const nlohmann::json& c, const std::string& metric) {
  if (metric == "timing.solve_time_ms.p95") {
    const nlohmann::json& s = c["timing"]["solve_time_ms"];
    return s.is_object() ? s["p95"] : nlohmann::json();
  }
  const nlohmann::json& m = c["metrics"];
  return m.is_object() ? m.value(metric, nlohmann::json()) : nlohmann::json();
}

bool ReachedGoal(const nlohmann::json& c) {
  return c["metrics"].is_object() && c["metrics"].value("reached_goal", false);
}

}  // namespace

nlohmann::json LoadSummary(const std::string& dir, const char* key) {
  const std::filesystem::path file = std::filesystem::path(dir) / "summary.json";
  std::ifstream in(file);
  if (!in) throw InputError(file.string(), 0, key, "no summary.json: not the folder of a suite run");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file.string(), 0, key, std::string("not valid JSON: ") + e.what());
  }
  if (!j.is_object() || !j.contains("cases") || !j["cases"].is_array() || !j.contains("suite")) {
    throw InputError(file.string(), 0, key, "not a suite summary (no suite or cases)");
  }
  return j;
}

nlohmann::json DiffSummaries(const nlohmann::json& old_summary, const nlohmann::json& new_summary) {
  std::map<std::string, const nlohmann::json*> old_cases;
  for (const nlohmann::json& c : old_summary["cases"]) old_cases[c["id"].get<std::string>()] = &c;
  nlohmann::json outcomes = nlohmann::json::array(), moved = nlohmann::json::array(), added = nlohmann::json::array(),
                 removed = nlohmann::json::array();
  int regressions = 0, improvements = 0;
  std::map<std::string, bool> seen;
  for (const nlohmann::json& c : new_summary["cases"]) {
    const std::string id = c["id"].get<std::string>();
    seen[id] = true;
    const auto it = old_cases.find(id);
    if (it == old_cases.end()) {
      added.push_back(id);
      continue;
    }
    const nlohmann::json& o = *it->second;
    const bool was = o["passed"].get<bool>(), is = c["passed"].get<bool>();
    if (was != is) {
      outcomes.push_back({{"id", id}, {"old", was ? "pass" : "fail"}, {"new", is ? "pass" : "fail"},
                          {"reason", c["reason"]}, {"regression", was && !is}});
      (was ? regressions : improvements) += 1;
    }
    for (const Rule& r : Rules()) {
      if (r.metric == "sim_time_s" && !(ReachedGoal(o) && ReachedGoal(c))) continue;
      const nlohmann::json a = ValueOf(o, r.metric), b = ValueOf(c, r.metric);
      if (!a.is_number() || !b.is_number()) continue;
      const double x = a.get<double>(), y = b.get<double>(), tol = r.tolerance(x);
      if (std::abs(y - x) <= tol) continue;
      const bool worse = r.higher_is_worse ? y > x : y < x;
      moved.push_back({{"id", id}, {"metric", r.metric}, {"old", x}, {"new", y}, {"tolerance", tol},
                       {"regression", r.judged && worse}, {"judged", r.judged}});
      if (r.judged) (worse ? regressions : improvements) += 1;
    }
  }
  for (const auto& [id, c] : old_cases) {
    if (!seen.count(id)) removed.push_back(id);
  }
  return {{"old", old_summary.value("suite", "")},
          {"new", new_summary.value("suite", "")},
          {"regressions", regressions},
          {"improvements", improvements},
          {"outcomes", outcomes},
          {"added", added},
          {"removed", removed},
          {"moved", moved}};
}

void PrintDiff(const nlohmann::json& diff, std::FILE* out) {
  std::fprintf(out, "\ndiff against the baseline: %d regressions, %d improvements\n", diff["regressions"].get<int>(),
               diff["improvements"].get<int>());
  for (const nlohmann::json& c : diff["outcomes"]) {
    std::fprintf(out, "  %s %-44s %s -> %s  %s\n", c["regression"].get<bool>() ? "REGRESSION " : "improvement",
                 c["id"].get<std::string>().c_str(), c["old"].get<std::string>().c_str(),
                 c["new"].get<std::string>().c_str(), c["reason"].get<std::string>().c_str());
  }
  for (const nlohmann::json& m : diff["moved"]) {
    const char* what = !m["judged"].get<bool>() ? "timing     " : m["regression"].get<bool>() ? "REGRESSION " : "improvement";
    std::fprintf(out, "  %s %-44s %s %.4g -> %.4g (tolerance %.3g)\n", what,
                 m["id"].get<std::string>().c_str(), m["metric"].get<std::string>().c_str(), m["old"].get<double>(),
                 m["new"].get<double>(), m["tolerance"].get<double>());
  }
  for (const nlohmann::json& id : diff["added"]) std::fprintf(out, "  added       %s\n", id.get<std::string>().c_str());
  for (const nlohmann::json& id : diff["removed"]) std::fprintf(out, "  removed     %s\n", id.get<std::string>().c_str());
}

}  // namespace autopath::suite
