#include "suite/case_runner.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/output_file.h"
#include "sim/run_output.h"
#include "study/statistics.h"
#include "suite/run_charts.h"

namespace autopath::suite {
namespace {

namespace fs = std::filesystem;

std::string Tail(const fs::path& file, std::size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return "";
  std::stringstream s;
  s << in.rdbuf();
  std::string t = s.str();
  if (t.size() > bytes) t = t.substr(t.size() - bytes);
  // Plain text for JSON and XML alike: a cut multi-byte character or a terminal escape would make
  // summary.json or the JUnit file invalid.
  for (char& ch : t) {
    const unsigned char u = static_cast<unsigned char>(ch);
    if ((u < 0x20 && ch != '\n' && ch != '\t') || u >= 0x7f) ch = '?';
  }
  return t;
}

std::string LastLine(const std::string& text) {
  std::string t = text;
  while (!t.empty() && (t.back() == '\n' || t.back() == '\r')) t.pop_back();
  const std::size_t nl = t.rfind('\n');
  return nl == std::string::npos ? t : t.substr(nl + 1);
}

nlohmann::json ReadMetrics(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return nullptr;
  try {
    return nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception&) {
    return nullptr;
  }
}

std::string Number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

ProcessResult Launch(const std::string& program, const Case& c, const fs::path& dir, const std::string& video) {
  return RunProcess(program, CaseArguments(c, dir.string(), video), dir / "stdout.txt", dir / "stderr.txt",
                    c.wall_limit_s);
}

}  // namespace

nlohmann::json ToJson(const CaseOutcome& o) {
  const ProcessResult& p = o.process;
  return {{"id", o.id},
          {"passed", o.passed},
          {"reason", o.reason},
          {"process", {{"started", p.started}, {"exit_code", p.exit_code}, {"signal", p.signal},
                       {"timed_out", p.timed_out}, {"wall_s", p.wall_s}, {"error", p.error},
                       {"describe", p.Describe()}}},
          {"metrics", o.metrics},
          {"solve_time_ms", o.solve_time_ms},
          {"video", o.video},
          {"charts", o.charts},
          {"stderr_tail", o.stderr_tail}};
}

CaseOutcome CaseOutcomeFromJson(const nlohmann::json& j) {
  CaseOutcome o;
  o.id = j.at("id").get<std::string>();
  o.passed = j.at("passed").get<bool>();
  o.reason = j.at("reason").get<std::string>();
  const nlohmann::json& p = j.at("process");
  o.process = {p.at("started").get<bool>(), p.at("exit_code").get<int>(), p.at("signal").get<int>(),
               p.at("timed_out").get<bool>(), p.at("wall_s").get<double>(), p.at("error").get<std::string>()};
  o.metrics = j.at("metrics");
  o.solve_time_ms = j.at("solve_time_ms");
  o.video = j.at("video").get<std::string>();
  o.charts = j.at("charts").get<std::vector<std::string>>();
  o.stderr_tail = j.at("stderr_tail").get<std::string>();
  return o;
}

std::string Judge(const Expectation& expect, const ProcessResult& process, const nlohmann::json& metrics) {
  if (!process.Ok()) return process.Describe();
  if (process.exit_code == 2) return "bad input (exit 2)";
  if (metrics.is_null()) return "wrote no metrics.json (" + process.Describe() + ")";
  if (process.exit_code != 0 && process.exit_code != 1) return "unexpected " + process.Describe();
  const std::string end = metrics.value("end_reason", "");
  if (expect.kind == Expectation::Kind::kSuccess) {
    if (!metrics.value("success", false)) {
      std::string why = "not a success: " + end;
      if (metrics.value("collisions", 0) > 0) why += "; " + std::to_string(metrics.value("collisions", 0)) + " collisions";
      if (metrics.value("max_road_departure_m", 0.0) > 0.0) why += "; left the road";
      for (const nlohmann::json& v : metrics.value("limit_violations", nlohmann::json::array())) {
        why += "; " + v.value("name", "") + " " + Number(v.value("max_value", 0.0)) + " > " + Number(v.value("limit", 0.0));
      }
      return why;
    }
    if (process.exit_code != 0) return "a success, but the run exited 1 (see stderr: a video not written?)";
  } else {
    if (end.rfind("stopped", 0) != 0) return "expected a standstill, the run ended: " + end;
    if (metrics.value("collisions", 0) > 0) return "stopped, but after " + std::to_string(metrics.value("collisions", 0)) + " collisions";
    if (metrics.value("max_road_departure_m", 0.0) > 0.0) return "stopped, but left the road";
  }
  for (const MetricThreshold& t : expect.thresholds) {
    const nlohmann::json v = metrics.value(t.metric, nlohmann::json());
    if (!v.is_number()) return t.metric + " is not measured in this run (null)";
    const double x = v.get<double>();
    if (t.min && x < *t.min) return t.metric + " " + Number(x) + " < min " + Number(*t.min);
    if (t.max && x > *t.max) return t.metric + " " + Number(x) + " > max " + Number(*t.max);
  }
  return "";
}

CaseOutcome RunCase(const std::string& program, const Case& c, const fs::path& case_dir, VideoPolicy video) {
  fs::remove_all(case_dir);
  fs::create_directories(case_dir);
  CaseOutcome o;
  o.id = c.id;
  const std::string video_file = (case_dir / "video.mp4").string();
  o.process = Launch(program, c, case_dir, video == VideoPolicy::kAll ? video_file : "");
  o.metrics = ReadMetrics(case_dir / "metrics.json");
  o.reason = Judge(c.expect, o.process, o.metrics);
  o.passed = o.reason.empty();
  o.stderr_tail = Tail(case_dir / "stderr.txt", 2000);
  if (!o.passed && !o.stderr_tail.empty() && o.process.exit_code != 0) o.reason += ": " + LastLine(o.stderr_tail);
  if (video == VideoPolicy::kFailed && !o.passed && o.process.Ok() && !o.metrics.is_null()) {
    const fs::path again = case_dir / "video_run";
    fs::create_directories(again);
    Launch(program, c, again, video_file);
  }
  if (fs::is_regular_file(video_file)) o.video = "video.mp4";

  const fs::path csv = case_dir / "trajectory.csv";
  if (fs::is_regular_file(csv)) {
    try {
      const std::vector<sim::TickRecord> log = sim::ReadRunLog(case_dir.string());
      const double dt = log.size() >= 2 ? log[1].t_s - log[0].t_s : 0.05;
      o.charts = WriteRunCharts(log, dt, c.id, case_dir.string());
      std::vector<double> solve_ms;
      for (const sim::TickRecord& r : log) {
        if (r.solve_time_s) solve_ms.push_back(*r.solve_time_s * 1e3);
      }
      if (!solve_ms.empty()) {
        const study::Summary s = study::Summarise(solve_ms);
        o.solve_time_ms = {{"median", s.median}, {"p95", s.p95}, {"max", s.max}};
      }
    } catch (const std::exception& e) {
      o.passed = false;
      o.reason += std::string(o.reason.empty() ? "" : "; ") + "its trajectory.csv could not be charted: " + e.what();
    }
  }
  WriteWholeFile(case_dir / "case.json", ToJson(o).dump(2) + "\n", "--out");
  return o;
}

}  // namespace autopath::suite
