#include "suite/summary.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <ctime>
#include <map>
#include <sstream>

#include <pugixml.hpp>

#include "common/output_file.h"

namespace autopath::suite {
namespace {

std::string Seconds(double s) {
  char b[32];
  std::snprintf(b, sizeof(b), "%.3f", s);
  return b;
}

std::string Cell(const nlohmann::json& v, const char* format) {
  if (!v.is_number()) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), format, v.get<double>());
  return b;
}

// XML 1.0 has no control characters but tab and newline (a run's stderr may hold any).
std::string XmlText(std::string s) {
  for (char& c : s) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n' && c != '\t') c = '?';
  }
  return s;
}

}  // namespace

const std::vector<std::string>& WallClockMetrics() {
  static const std::vector<std::string> keys = {"wall_time_s", "real_time_factor", "tick_cpu_s"};
  return keys;
}

nlohmann::json Summarize(const Suite& suite, const std::vector<CaseOutcome>& outcomes, const RunInfo& info) {
  nlohmann::json cases = nlohmann::json::array();
  std::map<std::pair<std::string, std::string>, std::pair<int, int>> groups;  // (controller, plant) -> passed, cases
  int passed = 0;
  for (std::size_t i = 0; i < suite.cases.size(); ++i) {
    const Case& c = suite.cases[i];
    const CaseOutcome& o = outcomes.at(i);
    nlohmann::json metrics = o.metrics, timing = {{"case_wall_s", o.process.wall_s}, {"solve_time_ms", o.solve_time_ms}};
    if (metrics.is_object()) {
      for (const std::string& k : WallClockMetrics()) {
        if (metrics.contains(k)) {
          timing[k] = metrics[k];
          metrics.erase(k);
        }
      }
    }
    const std::string controller = std::filesystem::path(c.controller).stem().string();
    nlohmann::json perturb = nullptr;
    if (c.perturb) perturb = {{"obstacles_sigma_m", c.perturb->obstacles_sigma_m}, {"start_radius_m", c.perturb->start_radius_m}};
    cases.push_back({{"id", c.id},
                     {"scenario", std::filesystem::path(c.scenario).stem().string()},
                     {"controller", controller},
                     {"plant", c.plant},
                     {"seed", c.seed},
                     {"perturb", perturb},
                     {"expect", c.expect.kind == Expectation::Kind::kSuccess ? "success" : "stop"},
                     {"passed", o.passed},
                     {"reason", o.reason},
                     {"process", o.process.Describe()},
                     {"crashed", !o.process.Ok() || o.metrics.is_null()},
                     {"metrics", metrics},
                     {"timing", timing},
                     {"video", o.video},
                     {"charts", o.charts},
                     {"stderr_tail", o.passed ? "" : o.stderr_tail}});
    passed += o.passed ? 1 : 0;
    auto& g = groups[{controller, c.plant}];
    g.first += o.passed ? 1 : 0;
    g.second += 1;
  }
  nlohmann::json jgroups = nlohmann::json::array();
  for (const auto& [key, g] : groups) {
    jgroups.push_back({{"controller", key.first}, {"plant", key.second}, {"passed", g.first}, {"cases", g.second}});
  }
  return {{"suite", suite.name},
          {"file", suite.file},
          {"description", suite.description},
          {"backend", info.backend},
          {"jobs", info.jobs},
          {"wall_s", info.wall_s},
          {"total", suite.cases.size()},
          {"passed", passed},
          {"failed", static_cast<int>(suite.cases.size()) - passed},
          {"groups", jgroups},
          {"cases", cases}};
}

void PrintTable(const nlohmann::json& summary, std::FILE* out) {
  std::fprintf(out, "%-44s %-5s %8s %9s %8s %8s  %s\n", "case", "", "sim [s]", "clear [m]", "jerk", "wall [s]", "end / why not");
  for (const nlohmann::json& c : summary["cases"]) {
    const nlohmann::json& m = c["metrics"];
    const std::string why = c["passed"].get<bool>() ? (m.is_object() ? m.value("end_reason", "") : "")
                                                    : c["reason"].get<std::string>();
    std::fprintf(out, "%-44s %-5s %8s %9s %8s %8.1f  %s\n", c["id"].get<std::string>().c_str(),
                 c["passed"].get<bool>() ? "pass" : "FAIL",
                 Cell(m.is_object() ? m.value("sim_time_s", nlohmann::json()) : nlohmann::json(), "%.1f").c_str(),
                 Cell(m.is_object() ? m.value("min_obstacle_distance_m", nlohmann::json()) : nlohmann::json(), "%.2f").c_str(),
                 Cell(m.is_object() ? m.value("max_long_jerk_mps3", nlohmann::json()) : nlohmann::json(), "%.2f").c_str(),
                 c["timing"]["case_wall_s"].get<double>(), why.substr(0, 100).c_str());
  }
  std::fprintf(out, "\n%-12s %-8s %s\n", "controller", "plant", "passed");
  for (const nlohmann::json& g : summary["groups"]) {
    const int p = g["passed"], n = g["cases"];
    std::fprintf(out, "%-12s %-8s %d/%d (%.0f %%)\n", g["controller"].get<std::string>().c_str(),
                 g["plant"].get<std::string>().c_str(), p, n, 100.0 * p / n);
  }
  std::fprintf(out, "suite %s: %d of %d cases passed (%s backend, %d jobs, %.1f s wall)\n",
               summary["suite"].get<std::string>().c_str(), summary["passed"].get<int>(), summary["total"].get<int>(),
               summary["backend"].get<std::string>().c_str(), summary["jobs"].get<int>(), summary["wall_s"].get<double>());
}

void WriteJUnit(const nlohmann::json& summary, const std::string& path) {
  pugi::xml_document doc;
  pugi::xml_node decl = doc.append_child(pugi::node_declaration);
  decl.append_attribute("version") = "1.0";
  decl.append_attribute("encoding") = "UTF-8";
  int errors = 0, failures = 0;
  for (const nlohmann::json& c : summary["cases"]) {
    if (!c["passed"].get<bool>()) (c["crashed"].get<bool>() ? errors : failures) += 1;
  }
  const std::string name = "autopath." + summary["suite"].get<std::string>();
  const std::string tests = std::to_string(summary["total"].get<int>());
  const std::string time = Seconds(summary["wall_s"].get<double>());
  pugi::xml_node suites = doc.append_child("testsuites");
  suites.append_attribute("name") = name.c_str();
  suites.append_attribute("tests") = tests.c_str();
  suites.append_attribute("failures") = std::to_string(failures).c_str();
  suites.append_attribute("errors") = std::to_string(errors).c_str();
  suites.append_attribute("time") = time.c_str();
  pugi::xml_node suite = suites.append_child("testsuite");
  suite.append_attribute("name") = name.c_str();
  suite.append_attribute("tests") = tests.c_str();
  suite.append_attribute("failures") = std::to_string(failures).c_str();
  suite.append_attribute("errors") = std::to_string(errors).c_str();
  suite.append_attribute("skipped") = "0";
  suite.append_attribute("time") = time.c_str();
  char host[256] = "localhost";
  gethostname(host, sizeof(host) - 1);
  suite.append_attribute("hostname") = host;
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  char stamp[32];
  std::strftime(stamp, sizeof(stamp), "%Y-%m-%dT%H:%M:%S", std::gmtime(&now));
  suite.append_attribute("timestamp") = stamp;
  for (const nlohmann::json& c : summary["cases"]) {
    pugi::xml_node tc = suite.append_child("testcase");
    tc.append_attribute("name") = c["id"].get<std::string>().c_str();
    tc.append_attribute("classname") =
        (name + "." + c["controller"].get<std::string>() + "." + c["plant"].get<std::string>()).c_str();
    tc.append_attribute("time") = Seconds(c["timing"]["case_wall_s"].get<double>()).c_str();
    if (c["passed"].get<bool>()) continue;
    const bool crashed = c["crashed"].get<bool>();
    pugi::xml_node f = tc.append_child(crashed ? "error" : "failure");
    f.append_attribute("type") = crashed ? "crash" : "expectation";
    f.append_attribute("message") = XmlText(c["reason"].get<std::string>()).c_str();
    f.text() = XmlText(c["process"].get<std::string>() + ": " + c["reason"].get<std::string>()).c_str();
    tc.append_child("system-err").text() = XmlText(c["stderr_tail"].get<std::string>()).c_str();
  }
  std::ostringstream s;
  doc.save(s, "  ", pugi::format_default, pugi::encoding_utf8);
  WriteWholeFile(path, s.str(), "--junit");
}

}  // namespace autopath::suite
