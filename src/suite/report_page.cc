#include "suite/report_page.h"

#include <cstdio>
#include <filesystem>
#include <sstream>

#include "common/markup.h"
#include "common/output_file.h"

namespace autopath::suite {
namespace {

std::string Fixed(const nlohmann::json& v, int digits) {
  if (!v.is_number()) return "";
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", digits, v.get<double>());
  return b;
}

// A numeric cell: sorts by its value; an empty cell sorts first.
std::string NumberCell(const nlohmann::json& v, int digits) {
  const std::string f = Fixed(v, digits);
  return "<td class=\"num\" data-value=\"" + (f.empty() ? std::string("-1e300") : f) + "\">" + f + "</td>";
}

nlohmann::json Metric(const nlohmann::json& c, const char* key) {
  return c["metrics"].is_object() ? c["metrics"].value(key, nlohmann::json()) : nlohmann::json();
}

const char* kStyle = R"(body{font-family:sans-serif;margin:1.5em;color:#222}
table{border-collapse:collapse;margin:.5em 0}th,td{border:1px solid #ccc;padding:.2em .5em;text-align:left}
th{background:#eee;cursor:pointer}td.num{text-align:right}tr.fail td:nth-child(2){color:#b00;font-weight:bold}
tr.pass td:nth-child(2){color:#070}section.case{border-top:2px solid #888;margin-top:2em}
img.chart{max-width:48%;margin:.2em;border:1px solid #ddd}video{max-width:720px;display:block}
pre{background:#f6f6f6;padding:.5em;max-height:20em;overflow:auto}.regression{color:#b00}.improvement{color:#070})";

const char* kScript = R"(
(function(){
  const table=document.getElementById('cases');
  const body=table.tBodies[0];
  const heads=table.tHead.rows[0].cells;
  for(let i=0;i<heads.length;i++){
    heads[i].addEventListener('click',function(){
      const up=this.dataset.order!=='asc';
      for(const h of heads) delete h.dataset.order;
      this.dataset.order=up?'asc':'desc';
      const rows=Array.from(body.rows);
      rows.sort(function(a,b){
        const x=a.cells[i],y=b.cells[i];
        const r=('value' in x.dataset)?parseFloat(x.dataset.value)-parseFloat(y.dataset.value)
                                     :x.textContent.localeCompare(y.textContent);
        return up?r:-r;
      });
      for(const r of rows) body.appendChild(r);
    });
  }
  const filter=document.getElementById('filter');
  filter.addEventListener('change',function(){
    for(const r of body.rows) r.hidden=!(filter.value==='all'||r.dataset.outcome===filter.value);
    for(const s of document.querySelectorAll('section.case'))
      s.hidden=!(filter.value==='all'||s.dataset.outcome===filter.value);
  });
})();
)";

void DiffSection(const nlohmann::json& diff, std::ostringstream& h) {
  h << "<h2 id=\"diff\">Against the baseline</h2>\n<p>" << diff["regressions"].get<int>() << " regressions, "
    << diff["improvements"].get<int>() << " improvements (tolerances: <code>autopath suite diff</code>, README).</p>\n";
  h << "<table id=\"diff-table\"><thead><tr><th>case</th><th>what</th><th>before</th><th>now</th><th></th></tr></thead><tbody>\n";
  for (const nlohmann::json& c : diff["outcomes"]) {
    const bool bad = c["regression"].get<bool>();
    h << "<tr class=\"" << (bad ? "regression" : "improvement") << "\"><td>" << EscapeMarkup(c["id"].get<std::string>())
      << "</td><td>outcome</td><td>" << c["old"].get<std::string>() << "</td><td>" << c["new"].get<std::string>()
      << "</td><td>" << (bad ? "regression" : "improvement") << "</td></tr>\n";
  }
  for (const nlohmann::json& m : diff["moved"]) {
    const bool bad = m["regression"].get<bool>();
    const std::string what = !m["judged"].get<bool>() ? "timing, not judged" : bad ? "regression" : "improvement";
    h << "<tr class=\"" << (bad ? "regression" : "improvement") << "\"><td>" << EscapeMarkup(m["id"].get<std::string>())
      << "</td><td>" << EscapeMarkup(m["metric"].get<std::string>()) << "</td><td>" << Fixed(m["old"], 3) << "</td><td>"
      << Fixed(m["new"], 3) << "</td><td>" << what << " (tolerance "
      << Fixed(m["tolerance"], 3) << ")</td></tr>\n";
  }
  for (const nlohmann::json& id : diff["added"]) h << "<tr><td>" << EscapeMarkup(id.get<std::string>()) << "</td><td>added</td><td></td><td></td><td></td></tr>\n";
  for (const nlohmann::json& id : diff["removed"]) h << "<tr><td>" << EscapeMarkup(id.get<std::string>()) << "</td><td>removed</td><td></td><td></td><td></td></tr>\n";
  h << "</tbody></table>\n";
}

void CaseSection(const nlohmann::json& c, std::ostringstream& h) {
  const std::string id = c["id"].get<std::string>();
  const bool passed = c["passed"].get<bool>();
  h << "<section class=\"case\" id=\"case-" << EscapeMarkup(id) << "\" data-outcome=\"" << (passed ? "pass" : "fail") << "\">\n"
    << "<h2>" << EscapeMarkup(id) << " &mdash; " << (passed ? "pass" : "FAIL") << "</h2>\n<p>" << EscapeMarkup(c["scenario"].get<std::string>())
    << ", " << EscapeMarkup(c["controller"].get<std::string>()) << " on " << EscapeMarkup(c["plant"].get<std::string>()) << ", seed "
    << c["seed"].get<std::uint64_t>() << ", expect " << c["expect"].get<std::string>() << "; " << EscapeMarkup(c["process"].get<std::string>());
  if (!passed) h << "<br><b>why:</b> " << EscapeMarkup(c["reason"].get<std::string>());
  h << "</p>\n";
  if (!c["video"].get<std::string>().empty()) {
    h << "<video class=\"run\" controls muted preload=\"auto\" src=\"" << EscapeMarkup(id + "/" + c["video"].get<std::string>())
      << "\" data-sim-time=\"" << Fixed(Metric(c, "sim_time_s"), 3) << "\"></video>\n";
  }
  for (const nlohmann::json& png : c["charts"]) {
    h << "<img class=\"chart\" alt=\"" << EscapeMarkup(png.get<std::string>()) << "\" src=\"" << EscapeMarkup(id + "/" + png.get<std::string>()) << "\">\n";
  }
  if (c["metrics"].is_object()) {
    h << "<details><summary>metrics</summary><table>";
    for (const auto& [k, v] : c["metrics"].items()) h << "<tr><td>" << EscapeMarkup(k) << "</td><td>" << EscapeMarkup(v.dump()) << "</td></tr>";
    for (const auto& [k, v] : c["timing"].items()) h << "<tr><td>" << EscapeMarkup(k) << " (wall clock)</td><td>" << EscapeMarkup(v.dump()) << "</td></tr>";
    h << "</table></details>\n";
  }
  if (!c["stderr_tail"].get<std::string>().empty()) {
    h << "<details open><summary>stderr (end)</summary><pre>" << EscapeMarkup(c["stderr_tail"].get<std::string>()) << "</pre></details>\n";
  }
  h << "</section>\n";
}

}  // namespace

void WriteReviewPage(const nlohmann::json& summary, const nlohmann::json& diff, const std::string& dir) {
  std::ostringstream h;
  const std::string name = summary["suite"].get<std::string>();
  h << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><link rel=\"icon\" href=\"data:,\">"
    << "<title>suite " << EscapeMarkup(name) << "</title>\n<style>" << kStyle << "</style></head><body>\n"
    << "<h1>Suite " << EscapeMarkup(name) << "</h1>\n<p>" << EscapeMarkup(summary["description"].get<std::string>()) << "</p>\n<p id=\"totals\">"
    << summary["passed"].get<int>() << " of " << summary["total"].get<int>() << " cases passed; "
    << EscapeMarkup(summary["backend"].get<std::string>()) << " backend, " << summary["jobs"].get<int>() << " jobs, "
    << Fixed(summary["wall_s"], 1) << " s wall.</p>\n";
  h << "<table id=\"groups\"><thead><tr><th>controller</th><th>plant</th><th>passed</th></tr></thead><tbody>\n";
  for (const nlohmann::json& g : summary["groups"]) {
    h << "<tr><td>" << EscapeMarkup(g["controller"].get<std::string>()) << "</td><td>" << EscapeMarkup(g["plant"].get<std::string>())
      << "</td><td>" << g["passed"].get<int>() << "/" << g["cases"].get<int>() << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  if (diff.is_object()) DiffSection(diff, h);
  h << "<h2>Cases</h2>\n<p><label>outcome <select id=\"filter\"><option value=\"all\">all</option>"
    << "<option value=\"pass\">pass</option><option value=\"fail\">fail</option></select></label></p>\n"
    << "<table id=\"cases\"><thead><tr><th>case</th><th>outcome</th><th>scenario</th><th>controller</th><th>plant</th>"
    << "<th>seed</th><th>sim time [s]</th><th>min clearance [m]</th><th>max jerk [m/s&sup3;]</th>"
    << "<th>max lat. accel. [m/s&sup2;]</th><th>solve p95 [ms]</th><th>end / why not</th></tr></thead><tbody>\n";
  for (const nlohmann::json& c : summary["cases"]) {
    const bool passed = c["passed"].get<bool>();
    const std::string id = c["id"].get<std::string>();
    const nlohmann::json& solve = c["timing"]["solve_time_ms"];
    const nlohmann::json end = Metric(c, "end_reason");
    h << "<tr class=\"" << (passed ? "pass" : "fail") << "\" data-outcome=\"" << (passed ? "pass" : "fail")
      << "\"><td><a href=\"#case-" << EscapeMarkup(id) << "\">" << EscapeMarkup(id) << "</a></td><td>" << (passed ? "pass" : "FAIL")
      << "</td><td>" << EscapeMarkup(c["scenario"].get<std::string>()) << "</td><td>" << EscapeMarkup(c["controller"].get<std::string>())
      << "</td><td>" << EscapeMarkup(c["plant"].get<std::string>()) << "</td>" << NumberCell(c["seed"], 0)
      << NumberCell(Metric(c, "sim_time_s"), 1) << NumberCell(Metric(c, "min_obstacle_distance_m"), 2)
      << NumberCell(Metric(c, "max_long_jerk_mps3"), 2) << NumberCell(Metric(c, "max_lat_accel_mps2"), 2)
      << NumberCell(solve.is_object() ? solve["p95"] : nlohmann::json(), 1) << "<td>"
      << EscapeMarkup(passed ? (end.is_string() ? end.get<std::string>() : "") : c["reason"].get<std::string>()) << "</td></tr>\n";
  }
  h << "</tbody></table>\n";
  for (const nlohmann::json& c : summary["cases"]) CaseSection(c, h);
  h << "<script>" << kScript << "</script>\n</body></html>\n";
  WriteWholeFile(std::filesystem::path(dir) / "index.html", h.str(), "--out");
}

}  // namespace autopath::suite
