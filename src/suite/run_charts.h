// The charts of one run as PNGs drawn by the plot module (PLplot): the paper's Fig. 10 (the commands and
// the measured motion against the Table II limits, section V) and the review page's speed, clearance and
// MPC solve-time charts (issue 15). The series are computed as sim/metrics.h defines the metrics
// (sim::DynamicsAt), so a chart and metrics.json agree.
//
// PLplot keeps global state: every chart here is drawn under one process-wide lock, so cases run on
// several threads may call these at once.
#pragma once

#include <string>
#include <vector>

#include "sim/runner.h"

namespace autopath::suite {

// The series of the paper's Fig. 10 from a run's log; `dt` is the control period.
struct CommandSeries {
  std::vector<double> t_s, long_accel, cmd_accel, long_jerk, lat_accel, steer, cmd_steer, steer_rate;
};
CommandSeries SeriesOf(const std::vector<sim::TickRecord>& log, double dt);

// Fig. 10: five panels over time with the Table II limits (VehicleParams). Throws as plot::WritePng
// does, InputError with key `key` when `path` cannot be written.
void WriteCommandChart(const CommandSeries& s, const std::string& title, const std::string& path, const char* key);

// The charts of the review page into `dir`: commands.png (Fig. 10), speed.png, clearance.png (when the
// run saw an obstacle) and solve_time.png (when the stack ran an optimiser). Returns the file names
// written, in that order. `title` heads each chart.
std::vector<std::string> WriteRunCharts(const std::vector<sim::TickRecord>& log, double dt, const std::string& title,
                                        const std::string& dir);

}  // namespace autopath::suite
