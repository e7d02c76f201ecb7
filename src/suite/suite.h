// A regression suite (issue 15): which scenarios, controller stacks, plants and seeds to run, and what
// each case must show. Loaded strictly from `suites/*.yaml` (schema: suites/README.md) by the config
// layer (config/suite_loader.h), so a suite file is refused exactly like a scenario file: one InputError
// naming the file, the line and the key path.
//
// Each entry of `cases` is a cross product: every scenario (files and globs, relative to the suite
// file's folder, like a scenario's map path) x controller x plant x seed is one Case. A Case is run as
// its own process, `autopath run` with the case's arguments (CaseArguments), so any case of a suite can
// be re-run by hand with the same command line.
//
// Choices left open by the issue, and why:
//  - `perturb` moves the barrels by N(0, sigma) in x and y and the start uniformly within a disc
//    (study/perturbation.h, the studies' own code); each seed draws its own offsets, so seeds turn one
//    scenario into many. The run's seed is the same seed.
//  - `expect: stop` means the run ended in a standstill ("stopped: ..."), touching nothing and staying
//    on the road; Table II limits are not judged there, an emergency stop may exceed them by design.
//  - A metric threshold names a numeric key of metrics.json; one whose value is null in the run (no
//    obstacle, so no clearance) fails the case: the threshold asked for a figure the run did not give.
//  - Case ids are NAME-CONTROLLER-PLANT-sSEED (NAME: the entry's `name`, else the scenario file's stem),
//    letters, digits and _ . + - only, since an id names the case's folder; two cases with one id are
//    refused at load time, since their outputs would share a folder.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace autopath::suite {

struct MetricThreshold {
  std::string metric;              // a numeric key of metrics.json
  std::optional<double> min;       // the value must be >= min
  std::optional<double> max;       // and <= max
};

struct Expectation {
  enum class Kind { kSuccess, kStop };
  Kind kind = Kind::kSuccess;
  std::vector<MetricThreshold> thresholds;
};

struct CasePerturbation {
  double obstacles_sigma_m = 0.0;  // the barrels' offset, N(0, sigma) in x and in y
  double start_radius_m = 0.0;     // the start's offset, uniform within this disc
};

struct Case {
  std::string id;
  std::string scenario;            // scenario file, absolute
  std::string controller;          // a name in controllers/ or an absolute file
  std::string plant;               // "mujoco" or "bicycle"
  std::uint64_t seed = 0;
  std::optional<CasePerturbation> perturb;
  Expectation expect;
  double wall_limit_s = 600.0;     // the case's process is killed past this wall-clock time
};

struct Suite {
  std::string file;                // as given
  std::string name;                // the file's stem
  std::string description;
  std::vector<Case> cases;         // in file order, then scenario, controller, plant, seed
};

// The arguments after the program's name that run `c`, writing into `out_dir`, with a video at `video`
// when not empty: `run SCENARIO --controller C --plant P --seed S --out DIR [--perturb-...] [--video F]`.
std::vector<std::string> CaseArguments(const Case& c, const std::string& out_dir, const std::string& video);

// The metrics.json keys a threshold may name: the numeric (or null) values of sim::MetricsToJson.
std::vector<std::string> ThresholdMetrics();

}  // namespace autopath::suite
