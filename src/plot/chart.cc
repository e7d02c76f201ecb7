#include "plot/chart.h"

#include <plplot/plstream.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <limits>
#include <memory>
#include <stdexcept>

#include "common/input_error.h"
#include "common/output_file.h"

namespace autopath::plot {
namespace {

constexpr const char* kDevice = "pngcairo";
constexpr int kBackground = 0;   // cmap0 indices: PLplot paints the page with index 0
constexpr int kInk = 1;          // axes, text, error bars
constexpr int kFirstColour = 2;  // the series', lines' and limits' colours from here on
constexpr int kMinSizePx = 200;
constexpr int kMaxSizePx = 8000;
// Viewport of the plot area (normalised page coordinates): room left for the y label, right for the
// legend; a stack of panels takes more of the page's height.
constexpr double kLeft = 0.09, kRight = 0.77, kBottom = 0.12, kTop = 0.91;
constexpr double kPanelsBottom = 0.06, kPanelsTop = 0.95;
// Text height as a factor of PLplot's default, which grows with the page: smaller on a tall stack of panels.
constexpr double kBarText = 0.85, kPanelText = 0.6;

// What PLplot's abort handler reported while drawing: a plain C callback, so a plain global.
std::string& AbortMessages() {
  static std::string messages;
  return messages;
}

void OnPlplotAbort(const char* message) {
  if (!AbortMessages().empty()) AbortMessages() += "; ";
  AbortMessages() += message;
}

bool HasDevice(const char* name) {
  std::vector<const char*> menu(256), names(256);
  const char** m = menu.data();
  const char** d = names.data();
  int n = static_cast<int>(names.size());   // in: the arrays' size; out: the devices found
  plgDevs(&m, &d, &n);
  for (int i = 0; i < n; ++i) {
    if (std::strcmp(d[i], name) == 0) return true;
  }
  return false;
}

// One PNG being drawn: checks everything PLplot would exit the process on, opens a stream on the
// temporary file and, in Finish, closes it, turns PLplot's complaints into an exception and renames.
class Canvas {
 public:
  Canvas(const std::string& path, const ImageSize& size, const char* key, int colours, double text_scale)
      : file_(path, key) {
    if (size.width_px < kMinSizePx || size.width_px > kMaxSizePx || size.height_px < kMinSizePx ||
        size.height_px > kMaxSizePx) {
      throw InputError(path, 0, key, "image size " + std::to_string(size.width_px) + "x" +
                                         std::to_string(size.height_px) + " is outside 200..8000 px");
    }
    if (!HasDevice(kDevice)) {
      throw std::runtime_error(std::string("PLplot has no '") + kDevice +
                               "' device: install plplot-driver-cairo (scripts/setup-debian.sh)");
    }
    FILE* probe = std::fopen(file_.temporary().c_str(), "wb");
    if (probe == nullptr) {
      throw InputError(path, 0, key, std::string("cannot write the PNG file: ") + std::strerror(errno));
    }
    std::fclose(probe);
    AbortMessages().clear();
    plsabort(OnPlplotAbort);
    pls_ = std::make_unique<plstream>();
    pls_->sdev(kDevice);
    pls_->sfnam(file_.temporary().c_str());
    pls_->spage(0.0, 0.0, size.width_px, size.height_px, 0, 0);
    pls_->scmap0n(kFirstColour + colours);
    pls_->scol0(kBackground, 255, 255, 255);
    pls_->scol0(kInk, 0, 0, 0);
    pls_->init();
    pls_->adv(0);
    pls_->schr(0.0, text_scale);
  }

  ~Canvas() { plsabort(nullptr); }

  plstream& pls() { return *pls_; }

  // Sets the cmap0 entry of colour `i` (0-based among the chart's colours) and returns its index.
  int Colour(int i, const Rgb& c) {
    const int index = kFirstColour + i;
    pls_->scol0(index, c.r, c.g, c.b);
    return index;
  }

  void Finish() {
    pls_.reset();   // plend1: the device writes the PNG and closes the file
    if (!AbortMessages().empty()) throw std::runtime_error("PLplot: " + AbortMessages());
    std::error_code ec;
    if (std::filesystem::file_size(file_.temporary(), ec) == 0 || ec) {
      throw std::runtime_error("PLplot wrote no image to " + file_.temporary().string());
    }
    file_.Commit();
  }

 private:
  OutputFile file_;
  std::unique_ptr<plstream> pls_;
};

struct LegendEntry {
  std::string text;
  int colour = kInk;
  bool box = true;     // a filled box (a bar series), else a line
  int line_style = 1;  // PLplot's pllsty: 1 solid, 2 dashed
};

// Outside the plot area, on its right; PLplot sizes legend text apart from schr, hence `text_scale`.
void DrawLegend(plstream& p, const std::vector<LegendEntry>& entries, double text_scale) {
  if (entries.empty()) return;
  const int n = static_cast<int>(entries.size());
  std::vector<PLINT> opt(n), text_colours(n, kInk), colours(n), patterns(n, 0), styles(n);
  std::vector<PLFLT> box_scales(n, 0.8), box_widths(n, 1.0), line_widths(n, 2.0);
  std::vector<const char*> text(n);
  for (int i = 0; i < n; ++i) {
    opt[i] = entries[i].box ? PL_LEGEND_COLOR_BOX : PL_LEGEND_LINE;
    colours[i] = entries[i].colour;
    styles[i] = entries[i].line_style;
    text[i] = entries[i].text.c_str();
  }
  PLFLT width = 0.0, height = 0.0;
  p.legend(&width, &height, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
           PL_POSITION_RIGHT | PL_POSITION_OUTSIDE, 0.02, 0.0, 0.05, kBackground, kInk, 1, 0, 0, n,
           opt.data(), 0.8, 0.9 * text_scale, 2.0, 0.0, text_colours.data(), text.data(), colours.data(), patterns.data(),
           box_scales.data(), box_widths.data(), colours.data(), styles.data(), line_widths.data(), nullptr, nullptr,
           nullptr, nullptr);
}

void FillRect(plstream& p, double x0, double x1, double y0, double y1, int colour) {
  PLFLT x[] = {x0, x1, x1, x0, x0};
  PLFLT y[] = {y0, y0, y1, y1, y0};
  p.col0(colour);
  p.fill(4, x, y);
  p.col0(kInk);
  p.width(0.5);
  p.line(5, x, y);
}

// [lo, hi] grown by a margin; a flat range is opened to one unit.
std::pair<double, double> Padded(double lo, double hi) {
  if (!(hi > lo)) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.08 * (hi - lo);
  return {lo - pad, hi + pad};
}

void CheckFinite(double v, const std::string& what) {
  if (!std::isfinite(v)) throw std::invalid_argument("plot: " + what + " is not finite");
}

void Validate(const BarChart& c) {
  if (c.categories.empty() || c.series.empty()) throw std::invalid_argument("plot: a bar chart needs categories and series");
  for (const BarSeries& s : c.series) {
    if (s.values.size() != c.categories.size()) {
      throw std::invalid_argument("plot: series '" + s.label + "' has " + std::to_string(s.values.size()) +
                                  " values for " + std::to_string(c.categories.size()) + " categories");
    }
    if (!s.errors.empty() && s.errors.size() != s.values.size()) {
      throw std::invalid_argument("plot: series '" + s.label + "' has error bars of the wrong count");
    }
    if (!s.errors.empty() && c.layout == BarChart::Layout::kStacked) {
      throw std::invalid_argument("plot: stacked bars take no error bars (series '" + s.label + "')");
    }
    for (double v : s.values) CheckFinite(v, "a value of series '" + s.label + "'");
    for (double e : s.errors) CheckFinite(e, "an error bar of series '" + s.label + "'");
  }
}

void Validate(const TimeSeriesChart& c) {
  if (c.panels.empty()) throw std::invalid_argument("plot: a time series chart needs a panel");
  for (const Panel& panel : c.panels) {
    std::size_t points = 0;
    for (const Line& l : panel.lines) {
      if (l.x.size() != l.y.size()) throw std::invalid_argument("plot: line '" + l.label + "' has x and y of different lengths");
      for (std::size_t i = 0; i < l.x.size(); ++i) {
        CheckFinite(l.x[i], "an x of line '" + l.label + "'");
        CheckFinite(l.y[i], "a y of line '" + l.label + "'");
      }
      points += l.x.size();
    }
    if (points == 0) throw std::invalid_argument("plot: panel '" + panel.y_label + "' has no point");
    for (const LimitLine& limit : panel.limits) CheckFinite(limit.y, "limit '" + limit.label + "'");
  }
}

}  // namespace

void WritePng(const BarChart& chart, const std::string& path, const ImageSize& size, const char* key) {
  Validate(chart);
  const int n = static_cast<int>(chart.categories.size());
  const int m = static_cast<int>(chart.series.size());
  const bool stacked = chart.layout == BarChart::Layout::kStacked;
  double lo = 0.0, hi = 0.0;
  for (int i = 0; i < n; ++i) {
    double up = 0.0, down = 0.0;
    for (const BarSeries& s : chart.series) {
      const double v = s.values[i];
      const double e = s.errors.empty() ? 0.0 : std::abs(s.errors[i]);
      if (stacked) {
        (v >= 0.0 ? up : down) += v;
      } else {
        hi = std::max(hi, v + e);
        lo = std::min(lo, v - e);
      }
    }
    hi = std::max(hi, up);
    lo = std::min(lo, down);
  }
  const auto [y0, y1] = Padded(lo, hi);

  Canvas canvas(path, size, key, m, kBarText);
  plstream& p = canvas.pls();
  p.vpor(kLeft, kRight, kBottom, kTop);
  p.wind(-0.5, n - 0.5, lo < 0.0 ? y0 : 0.0, y1);
  p.col0(kInk);
  p.box("bc", 0.0, 0, "bcgnstv", 0.0, 0);
  for (int i = 0; i < n; ++i) p.mtex("b", 1.2, (i + 0.5) / n, 0.5, chart.categories[i].c_str());
  p.mtex("b", 3.0, 0.5, 0.5, chart.x_label.c_str());
  p.mtex("l", 4.5, 0.5, 0.5, chart.y_label.c_str());
  p.mtex("t", 1.5, 0.5, 0.5, chart.title.c_str());

  std::vector<LegendEntry> legend;
  std::vector<int> colours;
  for (int j = 0; j < m; ++j) {
    colours.push_back(canvas.Colour(j, chart.series[j].colour));
    legend.push_back({chart.series[j].label, colours.back()});
  }
  constexpr double kGroupWidth = 0.8;
  for (int i = 0; i < n; ++i) {
    double up = 0.0, down = 0.0;
    for (int j = 0; j < m; ++j) {
      const BarSeries& s = chart.series[j];
      const double v = s.values[i];
      if (stacked) {
        double& base = v >= 0.0 ? up : down;
        FillRect(p, i - 0.5 * kGroupWidth, i + 0.5 * kGroupWidth, base, base + v, colours[j]);
        base += v;
        continue;
      }
      const double w = kGroupWidth / m;
      const double x0 = i - 0.5 * kGroupWidth + j * w;
      FillRect(p, x0 + 0.05 * w, x0 + 0.95 * w, 0.0, v, colours[j]);
      if (!s.errors.empty()) {
        PLFLT xc = x0 + 0.5 * w, e0 = v - std::abs(s.errors[i]), e1 = v + std::abs(s.errors[i]);
        p.col0(kInk);
        p.width(1.5);
        p.erry(1, &xc, &e0, &e1);
      }
    }
  }
  DrawLegend(p, legend, kBarText);
  canvas.Finish();
}

void WritePng(const TimeSeriesChart& chart, const std::string& path, const ImageSize& size, const char* key) {
  Validate(chart);
  double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
  int colours = 0;
  for (const Panel& panel : chart.panels) {
    colours += static_cast<int>(panel.lines.size() + panel.limits.size());
    for (const Line& l : panel.lines) {
      for (double x : l.x) {
        x_lo = std::min(x_lo, x);
        x_hi = std::max(x_hi, x);
      }
    }
  }
  if (!(x_hi > x_lo)) x_hi = x_lo + 1.0;

  Canvas canvas(path, size, key, colours, kPanelText);
  plstream& p = canvas.pls();
  const int n = static_cast<int>(chart.panels.size());
  const double height = (kPanelsTop - kPanelsBottom) / n;
  int colour = 0;
  for (int k = 0; k < n; ++k) {
    const Panel& panel = chart.panels[k];
    double lo = panel.include_zero ? 0.0 : std::numeric_limits<double>::infinity();
    double hi = panel.include_zero ? 0.0 : -std::numeric_limits<double>::infinity();
    for (const Line& l : panel.lines) {
      for (double y : l.y) {
        lo = std::min(lo, y);
        hi = std::max(hi, y);
      }
    }
    for (const LimitLine& limit : panel.limits) {
      lo = std::min(lo, limit.y);
      hi = std::max(hi, limit.y);
    }
    const auto [y0, y1] = Padded(lo, hi);
    const double top = kPanelsTop - k * height;
    p.vpor(kLeft, kRight, top - 0.84 * height, top);
    p.wind(x_lo, x_hi, y0, y1);
    p.col0(kInk);
    p.width(0.5);
    p.box(k + 1 == n ? "bcgnst" : "bcgst", 0.0, 0, "bcgnstv", 0.0, 0);
    // The panel's label above it on the left (a rotated label would not fit a short panel).
    p.mtex("t", 0.5, 0.0, 0.0, panel.y_label.c_str());
    if (k == 0) p.mtex("t", 2.0, 0.5, 0.5, chart.title.c_str());
    if (k + 1 == n) p.mtex("b", 2.8, 0.5, 0.5, chart.x_label.c_str());

    std::vector<LegendEntry> legend;
    for (const Line& l : panel.lines) {
      const int c = canvas.Colour(colour++, l.colour);
      p.col0(c);
      p.width(1.5);
      if (!l.x.empty()) p.line(static_cast<PLINT>(l.x.size()), l.x.data(), l.y.data());
      legend.push_back({l.label, c, false, 1});
    }
    for (const LimitLine& limit : panel.limits) {
      const int c = canvas.Colour(colour++, limit.colour);
      PLFLT x[] = {x_lo, x_hi};
      PLFLT y[] = {limit.y, limit.y};
      p.col0(c);
      p.width(1.5);
      p.lsty(2);
      p.line(2, x, y);
      p.lsty(1);
      const bool listed = std::any_of(legend.begin(), legend.end(), [&](const LegendEntry& e) { return e.text == limit.label; });
      if (!listed) legend.push_back({limit.label, c, false, 2});
    }
    DrawLegend(p, legend, kPanelText);
  }
  canvas.Finish();
}

}  // namespace autopath::plot
