#include "config/suite_loader.h"

#include <glob.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

#include "common/input_error.h"
#include "config/yaml_reader.h"

namespace autopath::config {
namespace {

namespace fs = std::filesystem;
using suite::Case;
using suite::CasePerturbation;
using suite::Expectation;
using suite::MetricThreshold;
using suite::Suite;

const std::map<std::string, std::string> kPlants = {{"mujoco", "mujoco"}, {"bicycle", "bicycle"}};
const std::map<std::string, Expectation::Kind> kExpectations = {{"success", Expectation::Kind::kSuccess},
                                                                 {"stop", Expectation::Kind::kStop}};
const Range kWallLimit = Range{0.0, 86400.0, true, false};

// Files matching `pattern` (a file or a glob) relative to `base`, sorted; throws when there is none.
std::vector<std::string> Expand(const YamlMap& entry, const std::string& pattern, const fs::path& base) {
  const fs::path p = fs::path(pattern).is_absolute() ? fs::path(pattern) : base / pattern;
  glob_t g{};
  const int rc = glob(p.c_str(), 0, nullptr, &g);
  std::vector<std::string> out;
  if (rc == 0) {
    for (std::size_t i = 0; i < g.gl_pathc; ++i) {
      if (fs::is_regular_file(g.gl_pathv[i])) out.push_back(fs::weakly_canonical(g.gl_pathv[i]).string());
    }
  }
  globfree(&g);
  if (out.empty()) entry.Fail("scenarios", "'" + pattern + "' names no scenario file (looked for " + p.string() + ")");
  return out;
}

std::vector<std::uint64_t> ReadSeeds(YamlMap& entry) {
  const bool list = entry.Has("seeds"), range = entry.Has("seed_range");
  if (list == range) entry.Fail("seeds", "give exactly one of seeds (a list) and seed_range {from, to}");
  std::vector<std::uint64_t> seeds;
  if (list) {
    for (int s : entry.GetIntList("seeds", Range::AtLeast(0))) seeds.push_back(static_cast<std::uint64_t>(s));
    if (seeds.empty()) entry.Fail("seeds", "must list at least one seed");
    return seeds;
  }
  YamlMap r = entry.Child("seed_range");
  const int from = r.GetInt("from", Range::AtLeast(0));
  const int to = r.GetInt("to", Range::Closed(from, from + 9999.0));
  r.Finish();
  for (int s = from; s <= to; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  return seeds;
}

Expectation ReadExpectation(YamlMap& entry) {
  Expectation e;
  e.kind = entry.GetEnumOr("expect", Expectation::Kind::kSuccess, kExpectations);
  std::optional<YamlMap> metrics = entry.OptionalChild("metrics");
  if (!metrics) return e;
  for (const std::string& key : suite::ThresholdMetrics()) {
    std::optional<YamlMap> bound = metrics->OptionalChild(key);
    if (!bound) continue;
    MetricThreshold t{key, std::nullopt, std::nullopt};
    if (bound->Has("min")) t.min = bound->GetDouble("min");
    if (bound->Has("max")) t.max = bound->GetDouble("max");
    if (!t.min && !t.max) bound->Fail("min", "give min, max or both");
    if (t.min && t.max && *t.min > *t.max) bound->Fail("max", "must be >= min");
    bound->Finish();
    e.thresholds.push_back(t);
  }
  metrics->Finish();  // a key that is no metric of metrics.json
  return e;
}

std::string ControllerOf(const std::string& name, const fs::path& base) {
  if (name.find('/') == std::string::npos && !name.ends_with(".yaml")) return name;  // a name in controllers/
  const fs::path p = fs::path(name).is_absolute() ? fs::path(name) : base / name;
  return fs::weakly_canonical(p).string();
}

std::string ControllerLabel(const std::string& controller) { return fs::path(controller).stem().string(); }

}  // namespace

suite::Suite LoadSuite(const std::string& path) {
  YamlMap root = YamlMap::LoadFile(path);
  Suite suite;
  suite.file = path;
  suite.name = fs::path(path).stem().string();
  suite.description = root.GetStringOr("description", "");
  const double default_limit = root.GetDoubleOr("wall_limit_s", 600.0, kWallLimit);
  const fs::path base = fs::absolute(path).parent_path();
  std::vector<YamlMap> entries = root.ChildList("cases");
  if (entries.empty()) root.Fail("cases", "must hold at least one entry");
  std::map<std::string, std::string> seen;  // case id -> where it was defined
  for (YamlMap& entry : entries) {
    const std::string name = entry.GetStringOr("name", "");
    std::vector<std::string> scenarios;
    for (const std::string& pattern : entry.GetStringList("scenarios")) {
      for (std::string& f : Expand(entry, pattern, base)) scenarios.push_back(std::move(f));
    }
    if (scenarios.empty()) entry.Fail("scenarios", "must list at least one file or glob");
    std::vector<std::string> controllers;
    for (const std::string& c : entry.GetStringList("controllers")) controllers.push_back(ControllerOf(c, base));
    if (controllers.empty()) entry.Fail("controllers", "must list at least one controller stack");
    const std::vector<std::string> plants = entry.GetEnumList("plants", kPlants);
    if (plants.empty()) entry.Fail("plants", "must list at least one plant");
    const std::vector<std::uint64_t> seeds = ReadSeeds(entry);
    std::optional<CasePerturbation> perturb;
    if (std::optional<YamlMap> p = entry.OptionalChild("perturb")) {
      perturb = CasePerturbation{p->GetDoubleOr("obstacles_sigma_m", 0.0, Range::Closed(0.0, 10.0)),
                                 p->GetDoubleOr("start_radius_m", 0.0, Range::Closed(0.0, 10.0))};
      p->Finish();
    }
    const Expectation expect = ReadExpectation(entry);
    const double limit = entry.GetDoubleOr("wall_limit_s", default_limit, kWallLimit);
    const std::string where = entry.file() + ":" + std::to_string(entry.line());
    entry.Finish();
    for (const std::string& sc : scenarios) {
      for (const std::string& ctl : controllers) {
        for (const std::string& plant : plants) {
          for (std::uint64_t seed : seeds) {
            Case c{(name.empty() ? fs::path(sc).stem().string() : name) + "-" + ControllerLabel(ctl) + "-" + plant +
                       "-s" + std::to_string(seed),
                   sc, ctl, plant, seed, perturb, expect, limit};
            if (c.id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_.+-") !=
                std::string::npos) {
              entry.Fail(name.empty() ? "scenarios" : "name",
                         "case id '" + c.id + "' must be letters, digits and _ . + - only (it names a folder)");
            }
            const auto [it, fresh] = seen.emplace(c.id, where);
            if (!fresh) {
              entry.Fail("scenarios", "case " + c.id + " is also made by the entry at " + it->second +
                                          " (give one of them a name)");
            }
            suite.cases.push_back(std::move(c));
          }
        }
      }
    }
  }
  root.Finish();
  return suite;
}

}  // namespace autopath::config
