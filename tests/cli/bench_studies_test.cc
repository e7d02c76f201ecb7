// `autopath bench scp` and `autopath bench course` as a user runs them (issue 6, item 4): the JSON has
// the fields and agrees with itself and with the runs' own logs, and the charts decode at their size
// (bad arguments: bench_studies_args_test.cc). Short: 2 scenarios x k = 1, 2 and one short course trial,
// on the bicycle plant; no outcome is asserted.
#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "../support/run_autopath.h"

namespace {

namespace fs = std::filesystem;
using autopath::testing::Outcome;
using autopath::testing::RunAutopath;
using ::testing::HasSubstr;

fs::path Fresh(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove_all(p);
  return p;
}

nlohmann::json ReadJson(const fs::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

std::pair<int, int> PngSize(const fs::path& p) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(p.c_str());
  std::pair<int, int> size{0, 0};
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) size = {cairo_image_surface_get_width(s), cairo_image_surface_get_height(s)};
  cairo_surface_destroy(s);
  return size;
}

TEST(BenchScp, TwoScenariosTwoIterationCountsWriteRanksSolveTimesAndCharts) {
  const fs::path dir = Fresh("autopath_bench_scp_test");
  fs::create_directories(dir);
  const fs::path json = dir / "scp.json";
  const Outcome o = RunAutopath("bench scp --scenarios 2 --max-iterations 2 --seed 3 --plant bicycle --json " +
                                json.string() + " --png-prefix " + (dir / "scp_").string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("SCP study (section IV-A): 2 scenarios from root_four_barrels"));
  EXPECT_THAT(o.output, HasSubstr("mean +- std (median, p95, ticks)"));
  EXPECT_THAT(o.output, ::testing::Not(HasSubstr("PLPLOT")));

  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["study"], "scp");
  EXPECT_EQ(j["seed"], 3u);
  EXPECT_EQ(j["iteration_counts"], 2);
  ASSERT_EQ(j["scenarios"].size(), 2u);
  std::map<int, std::vector<double>> pooled;   // k -> every tick's solve time
  std::map<int, int> successes;
  std::map<int, std::vector<int>> rank_counts;
  for (const nlohmann::json& sc : j["scenarios"]) {
    ASSERT_EQ(sc["barrels"].size(), 4u);
    for (const nlohmann::json& b : sc["barrels"]) {
      EXPECT_GE(b["y_m"].get<double>(), 0.3);
      EXPECT_LE(b["y_m"].get<double>(), 6.7);
    }
    ASSERT_EQ(sc["runs"].size(), 2u);
    std::vector<double> distance;
    for (const nlohmann::json& r : sc["runs"]) distance.push_back(r["min_distance_m"].get<double>());
    for (std::size_t i = 0; i < 2; ++i) {
      const nlohmann::json& r = sc["runs"][i];
      EXPECT_EQ(r["k"], static_cast<int>(i) + 1);
      for (const char* key : {"success", "reached_goal", "collisions", "end_reason", "sim_time_s"}) EXPECT_TRUE(r.contains(key)) << key;
      // Rank 1 + the number of runs of the scenario with a larger minimum distance.
      const int safer = static_cast<int>(std::count_if(distance.begin(), distance.end(), [&](double d) { return d > distance[i]; }));
      EXPECT_EQ(r["rank"], 1 + safer);
      const std::vector<double> times = r["solve_times_ms"].get<std::vector<double>>();
      EXPECT_EQ(r["solve_time_ms"]["count"], static_cast<int>(times.size()));
      if (!times.empty()) {
        EXPECT_DOUBLE_EQ(r["solve_time_ms"]["max"].get<double>(), *std::max_element(times.begin(), times.end()));
      }
      const int k = r["k"];
      pooled[k].insert(pooled[k].end(), times.begin(), times.end());
      successes[k] += r["success"].get<bool>();
      rank_counts[k].resize(2);
      ++rank_counts[k][r["rank"].get<int>() - 1];
    }
  }
  ASSERT_EQ(j["per_k"].size(), 2u);
  for (const nlohmann::json& pk : j["per_k"]) {
    const int k = pk["k"];
    EXPECT_EQ(pk["runs"], 2);
    EXPECT_EQ(pk["successes"], successes[k]);
    EXPECT_EQ(pk["rank_counts"].get<std::vector<int>>(), rank_counts[k]);
    const std::vector<double>& t = pooled[k];
    ASSERT_FALSE(t.empty()) << "k = " << k << ": the MPC never solved";
    EXPECT_EQ(pk["solve_time_ms"]["count"], static_cast<int>(t.size()));
    double mean = 0.0;
    for (double v : t) mean += v / static_cast<double>(t.size());
    EXPECT_NEAR(pk["solve_time_ms"]["mean"].get<double>(), mean, 1e-9 * std::max(1.0, mean));
    double squares = 0.0;
    for (double v : t) squares += (v - mean) * (v - mean);
    const double std = t.size() > 1 ? std::sqrt(squares / static_cast<double>(t.size() - 1)) : 0.0;
    EXPECT_NEAR(pk["solve_time_ms"]["std"].get<double>(), std, 1e-9 * std::max(1.0, std));  // the sample deviation
  }
  EXPECT_EQ(PngSize(dir / "scp_fig6_safety_ranks.png"), std::make_pair(1000, 600));
  EXPECT_EQ(PngSize(dir / "scp_fig7_solve_time.png"), std::make_pair(1000, 600));
  fs::remove_all(dir);
}

// One error at two levels on one scenario and seed: the baseline has no drift, the drifted run reports
// its drift, the level's figures are its runs', and one chart per swept error.
TEST(BenchRobustness, OneErrorTwoLevelsWriteRunsFiguresAndItsChart) {
  const fs::path dir = Fresh("autopath_bench_robustness_test");
  fs::create_directories(dir);
  const fs::path json = dir / "robustness.json";
  const Outcome o = RunAutopath("bench robustness --scenarios paper_a --seeds 1 --error drift_sigma_m --levels 0,0.2 "
                                "--plant bicycle --json " + json.string() + " --png-prefix " + (dir / "rob_").string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("localisation drift [m per sqrt(s)]"));
  EXPECT_THAT(o.output, ::testing::Not(HasSubstr("PLPLOT")));
  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["study"], "robustness");
  EXPECT_EQ(j["scenarios"], nlohmann::json::array({"paper_a"}));
  ASSERT_EQ(j["sweeps"].size(), 1u);
  const nlohmann::json& sweep = j["sweeps"][0];
  EXPECT_EQ(sweep["error"], "drift_sigma_m");
  ASSERT_EQ(sweep["levels"].size(), 2u);
  for (const nlohmann::json& level : sweep["levels"]) {
    ASSERT_EQ(level["per_run"].size(), 1u);
    const nlohmann::json& run = level["per_run"][0];
    EXPECT_EQ(level["successes"], run["success"].get<bool>() ? 1 : 0);
    EXPECT_EQ(level["runs_with_contact"], run["collisions"].get<int>() > 0 ? 1 : 0);
    EXPECT_EQ(level["stops"], run["stopped"].get<bool>() ? 1 : 0);
    if (!run["min_distance_m"].is_null()) {
      EXPECT_EQ(level["clearance_m"]["min"], run["min_distance_m"]);
    }
  }
  EXPECT_EQ(sweep["levels"][0]["per_run"][0]["max_localisation_error_m"], 0.0);
  EXPECT_GT(sweep["levels"][1]["per_run"][0]["max_localisation_error_m"].get<double>(), 0.0);
  EXPECT_EQ(PngSize(dir / "rob_drift_sigma_m.png"), std::make_pair(1000, 700));
  EXPECT_FALSE(fs::exists(dir / "rob_miss_probability.png"));   // not swept
  fs::remove_all(dir);
}

// The maxima of a trial from its trajectory.csv, computed here as sim/metrics.h defines them.
struct Maxima {
  double accel = 0.0, jerk = 0.0, lat = 0.0, steer = 0.0, rate = 0.0;
  int rows = 0;
};

Maxima FromTrajectory(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  auto col = [&](const std::string& name) { return std::find(header.begin(), header.end(), name) - header.begin(); };
  const auto t = col("t_s"), v = col("speed_mps"), w = col("yaw_rate_radps"), psi = col("steer_rad"), a = col("cmd_accel_mps2");
  Maxima m;
  std::vector<double> prev;
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',') && row.size() < header.size() - 1;) row.push_back(std::atof(cell.c_str()));
    m.lat = std::max(m.lat, std::abs(row[v] * row[w]));
    m.steer = std::max(m.steer, std::abs(row[psi]));
    if (!prev.empty()) {
      const double dt = row[t] - prev[t];
      m.accel = std::max(m.accel, std::abs(row[v] - prev[v]) / dt);
      m.jerk = std::max(m.jerk, std::abs(row[a] - prev[a]) / dt);
      m.rate = std::max(m.rate, std::abs(row[psi] - prev[psi]) / dt);
    }
    prev = row;
    ++m.rows;
  }
  return m;
}

double MaxAbs(const nlohmann::json& series) {
  double m = 0.0;
  for (const nlohmann::json& v : series) m = std::max(m, std::abs(v.get<double>()));
  return m;
}

TEST(BenchCourse, OneShortTrialReportsTheMaximaOfItsOwnLog) {
  const fs::path dir = Fresh("autopath_bench_course_test");
  fs::create_directories(dir);
  const fs::path json = dir / "course.json", png = dir / "fig10.png";
  const Outcome o = RunAutopath("bench course --trials 1 --controller autopath --plant bicycle --time-limit-s 8 --out " +
                                (dir / "runs").string() + " --json " + json.string() + " --png " + png.string());
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("TABLE III"));
  EXPECT_THAT(o.output, HasSubstr("| Steering rate [rad/s]  |"));
  EXPECT_THAT(o.output, ::testing::Not(HasSubstr("PLPLOT")));

  const nlohmann::json j = ReadJson(json);
  EXPECT_EQ(j["study"], "course");
  EXPECT_EQ(j["scenario"], "in_car_course");
  EXPECT_EQ(j["limits"]["long_accel_mps2"], 3.0);   // Table II
  EXPECT_EQ(j["limits"]["long_jerk_mps3"], 0.9);
  EXPECT_EQ(j["limits"]["lat_accel_mps2"], 3.0);
  EXPECT_EQ(j["limits"]["steering_angle_rad"], 0.52);
  ASSERT_EQ(j["controllers"].size(), 1u);
  const nlohmann::json& c = j["controllers"][0];
  EXPECT_EQ(c["controller"], "autopath");
  ASSERT_EQ(c["trials"].size(), 1u);
  const nlohmann::json& trial = c["trials"][0];
  EXPECT_EQ(c["successes"], trial["metrics"]["success"].get<bool>() ? 1 : 0);
  EXPECT_LE(std::hypot(trial["start"]["x_m"].get<double>() - 5.0, trial["start"]["y_m"].get<double>() - 1.75), 0.3);
  ASSERT_EQ(trial["barrels"].size(), 4u);

  // Table III of one trial is that trial's maxima, which its own trajectory.csv gives too.
  const nlohmann::json& max = c["maxima"];
  const nlohmann::json& m = trial["metrics"];
  const Maxima log = FromTrajectory(dir / "runs" / "autopath_trial0" / "trajectory.csv");
  EXPECT_EQ(log.rows, m["ticks"].get<int>());
  const std::vector<std::pair<const char*, double>> expected{
      {"long_accel_mps2", log.accel}, {"long_jerk_mps3", log.jerk}, {"lat_accel_mps2", log.lat},
      {"steering_angle_rad", log.steer}, {"steering_rate_radps", log.rate}};
  for (const auto& [key, value] : expected) {
    EXPECT_EQ(max[key], m[std::string("max_") + key]) << key;
    EXPECT_NEAR(max[key].get<double>(), value, 1e-6 * std::max(1.0, value)) << key;
    // Held: within the limit up to rounding of a command put exactly at it.
    EXPECT_EQ(c["limits_held"][key], max[key].get<double>() <= j["limits"][key].get<double>() * (1.0 + 1e-9)) << key;
  }
  // The plotted trial's series (Fig. 10) are the ones the maxima come from.
  const nlohmann::json& p = j["plotted_trial"];
  EXPECT_EQ(p["trial"], 0);
  EXPECT_EQ(p["t_s"].size(), static_cast<std::size_t>(log.rows));
  for (const auto& [key, value] : expected) EXPECT_DOUBLE_EQ(MaxAbs(p[key]), max[key].get<double>()) << key;
  EXPECT_EQ(PngSize(png), std::make_pair(1100, 1300));
  fs::remove_all(dir);
}

}  // namespace
