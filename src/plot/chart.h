// Charts of the bench commands (the paper's Figs. 6, 7 and 10) as PNG files, drawn by PLplot's
// pngcairo device: bars over categories (grouped side by side, or stacked) with optional error bars,
// and time series in panels stacked over one time axis with horizontal limit lines.
//
// A PNG is written whole or not at all: to a temporary name beside the target, renamed when PLplot
// has finished (common/output_file.h). PLplot ends the process on a fatal error of its own, so
// everything it could fail on is checked first: the device is there, the file can be written, the
// chart is consistent. What PLplot reports through its abort handler becomes an exception. PLplot
// keeps global state: not thread-safe.
#pragma once

#include <string>
#include <vector>

namespace autopath::plot {

struct Rgb {
  int r = 0, g = 0, b = 0;   // 0..255
};

struct ImageSize {
  int width_px = 1000;
  int height_px = 600;
};

struct BarSeries {
  std::string label;             // legend text
  Rgb colour;
  std::vector<double> values;    // one per category
  std::vector<double> errors;    // empty, or one per category: an error bar of +- this (grouped only)
};

struct BarChart {
  enum class Layout { kGrouped, kStacked };
  std::string title;
  std::string x_label;
  std::string y_label;
  std::vector<std::string> categories;   // one group of bars (or one stack) each, left to right
  std::vector<BarSeries> series;
  Layout layout = Layout::kGrouped;
};

struct Line {
  std::string label;             // legend text
  Rgb colour;
  std::vector<double> x;
  std::vector<double> y;         // as many as x
};

// A horizontal dashed line, e.g. a limit of the paper's Table II.
struct LimitLine {
  double y = 0.0;
  std::string label;             // legend text; lines with the same label share one legend entry
  Rgb colour{200, 0, 0};
};

struct Panel {
  std::string y_label;
  std::vector<Line> lines;
  std::vector<LimitLine> limits;
  bool include_zero = false;     // the y axis reaches 0 (a share, a clearance), however close the values lie
};

// Panels from top to bottom over one x axis (labelled on the bottom panel).
struct TimeSeriesChart {
  std::string title;
  std::string x_label;
  std::vector<Panel> panels;
};

// Texts go through PLplot, where '#' starts an escape (e.g. "m/s#u2#d" for a superscript 2).
// Both throw InputError (key `key`) when the file cannot be written (no such folder, a folder, not
// writable) or the size is outside 200..8000 px, std::invalid_argument when the chart is inconsistent
// (no categories or series, a series of the wrong length, error bars on stacked bars, a line with
// x and y of different lengths, no panel), and std::runtime_error when PLplot lacks the pngcairo
// device (Debian: plplot-driver-cairo) or reports an error while drawing.
void WritePng(const BarChart& chart, const std::string& path, const ImageSize& size, const char* key);
void WritePng(const TimeSeriesChart& chart, const std::string& path, const ImageSize& size, const char* key);

}  // namespace autopath::plot
