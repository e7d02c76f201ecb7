// The chart module (src/plot): PNGs of the requested size that show the series' colours, written
// whole; clear errors for a path that cannot be written, an inconsistent chart and a missing device.
#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <stdexcept>
#include <string>

#include "common/input_error.h"
#include "plot/chart.h"

namespace {

namespace fs = std::filesystem;
using autopath::InputError;
using autopath::plot::BarChart;
using autopath::plot::BarSeries;
using autopath::plot::Line;
using autopath::plot::Panel;
using autopath::plot::TimeSeriesChart;
using autopath::plot::WritePng;
using ::testing::HasSubstr;

struct Png {
  int width = 0, height = 0;
  std::set<std::uint32_t> colours;   // 0xRRGGBB
};

Png Decode(const fs::path& file) {
  cairo_surface_t* s = cairo_image_surface_create_from_png(file.c_str());
  Png png;
  if (cairo_surface_status(s) == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    png.width = cairo_image_surface_get_width(s);
    png.height = cairo_image_surface_get_height(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    const int stride = cairo_image_surface_get_stride(s);
    for (int y = 0; y < png.height; ++y) {
      for (int x = 0; x < png.width; ++x) png.colours.insert(*reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x) & 0xffffff);
    }
  }
  cairo_surface_destroy(s);
  return png;
}

fs::path Temp(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / name;
  fs::remove(p);
  return p;
}

BarChart Bars(BarChart::Layout layout) {
  BarChart c;
  c.title = "title";
  c.x_label = "SCP iterations";
  c.y_label = "value";
  c.categories = {"k = 1", "k = 2", "k = 3"};
  c.layout = layout;
  c.series.push_back({"first", {200, 30, 40}, {1.0, 2.0, 3.0}, {}});
  c.series.push_back({"second", {20, 160, 60}, {2.0, 1.0, 0.5}, {}});
  return c;
}

// Nothing but the PNG at the target: no temporary file is left beside it.
void ExpectOnlyFile(const fs::path& png) {
  for (const fs::directory_entry& e : fs::directory_iterator(png.parent_path())) {
    EXPECT_THAT(e.path().filename().string(), ::testing::Not(HasSubstr(png.filename().string() + ".partial")));
  }
}

TEST(Chart, GroupedBarsWithErrorBarsHaveTheSizeAndTheSeriesColours) {
  const fs::path png = Temp("autopath_chart_grouped.png");
  BarChart c = Bars(BarChart::Layout::kGrouped);
  c.series[0].errors = {0.2, 0.3, 0.4};
  WritePng(c, png.string(), {640, 400}, "--png");
  const Png p = Decode(png);
  EXPECT_EQ(p.width, 640);
  EXPECT_EQ(p.height, 400);
  EXPECT_TRUE(p.colours.count(0xc81e28));
  EXPECT_TRUE(p.colours.count(0x14a03c));
  EXPECT_TRUE(p.colours.count(0xffffff));
  EXPECT_TRUE(p.colours.count(0x000000));
  ExpectOnlyFile(png);
  fs::remove(png);
}

TEST(Chart, StackedBarsDrawEverySeries) {
  const fs::path png = Temp("autopath_chart_stacked.png");
  WritePng(Bars(BarChart::Layout::kStacked), png.string(), {500, 300}, "--png");
  const Png p = Decode(png);
  EXPECT_EQ(p.width, 500);
  EXPECT_EQ(p.height, 300);
  EXPECT_TRUE(p.colours.count(0xc81e28));
  EXPECT_TRUE(p.colours.count(0x14a03c));
  fs::remove(png);
}

TEST(Chart, TimeSeriesPanelsShowLinesAndLimits) {
  const fs::path png = Temp("autopath_chart_series.png");
  TimeSeriesChart c;
  c.title = "commands";
  c.x_label = "time [s]";
  Line a{"measured", {31, 119, 180}, {0.0, 1.0, 2.0, 3.0}, {0.0, 1.0, -1.0, 0.5}};
  Line b{"commanded", {255, 127, 14}, {0.0, 1.0, 2.0, 3.0}, {0.2, 0.8, -0.7, 0.1}};
  c.panels.push_back({"accel [m/s#u2#d]", {a, b}, {{3.0, "limit"}, {-3.0, "limit"}}});
  c.panels.push_back({"steer [rad]", {a}, {{0.52, "limit", {0, 150, 0}}}});
  WritePng(c, png.string(), {800, 700}, "--png");
  const Png p = Decode(png);
  EXPECT_EQ(p.width, 800);
  EXPECT_EQ(p.height, 700);
  EXPECT_TRUE(p.colours.count(0x1f77b4));
  EXPECT_TRUE(p.colours.count(0xff7f0e));
  EXPECT_TRUE(p.colours.count(0xc80000));
  EXPECT_TRUE(p.colours.count(0x009600));
  fs::remove(png);
}

TEST(Chart, UnwritablePathsAreInputErrorsNamingTheOption) {
  const BarChart c = Bars(BarChart::Layout::kGrouped);
  try {
    WritePng(c, "/no/such/folder/chart.png", {640, 400}, "--png");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--png");
    EXPECT_THAT(e.message(), HasSubstr("does not exist"));
  }
  EXPECT_THROW(WritePng(c, fs::temp_directory_path().string(), {640, 400}, "--png"), InputError);
  // A folder that exists but takes no files (a regular file as the folder).
  const fs::path file = Temp("autopath_chart_not_a_folder");
  { std::FILE* f = std::fopen(file.c_str(), "w"); std::fclose(f); }
  EXPECT_THROW(WritePng(c, (file / "chart.png").string(), {640, 400}, "--png"), InputError);
  fs::remove(file);
  EXPECT_THROW(WritePng(c, Temp("autopath_chart_small.png").string(), {20, 400}, "--png"), InputError);
}

TEST(Chart, InconsistentChartsAreRefused) {
  const std::string png = Temp("autopath_chart_bad.png").string();
  BarChart c = Bars(BarChart::Layout::kGrouped);
  c.series[1].values.pop_back();
  EXPECT_THROW(WritePng(c, png, {640, 400}, "--png"), std::invalid_argument);
  c = Bars(BarChart::Layout::kStacked);
  c.series[0].errors = {0.1, 0.1, 0.1};
  EXPECT_THROW(WritePng(c, png, {640, 400}, "--png"), std::invalid_argument);
  TimeSeriesChart t;
  EXPECT_THROW(WritePng(t, png, {640, 400}, "--png"), std::invalid_argument);
  t.panels.push_back({"y", {{"l", {}, {0.0, 1.0}, {0.0}}}, {}});
  EXPECT_THROW(WritePng(t, png, {640, 400}, "--png"), std::invalid_argument);
  EXPECT_FALSE(fs::exists(png));
}

// PLplot finds its devices in PLPLOT_DRV_DIR; one with only the null driver has no pngcairo. Runs in
// its own process (gtest_discover_tests), before PLplot has loaded its device table.
TEST(Chart, MissingPngDeviceIsAClearError) {
  const fs::path drivers = fs::temp_directory_path() / "autopath_chart_null_driver";
  fs::remove_all(drivers);
  fs::create_directories(drivers);
  const fs::path system = AUTOPATH_PLPLOT_DRV_DIR;
  if (!fs::exists(system / "null.driver_info")) GTEST_SKIP() << "no PLplot null driver at " << system;
  fs::create_symlink(system / "null.driver_info", drivers / "null.driver_info");
  fs::create_symlink(system / "null.so", drivers / "null.so");
  ::setenv("PLPLOT_DRV_DIR", drivers.c_str(), 1);
  const fs::path png = Temp("autopath_chart_no_device.png");
  try {
    WritePng(Bars(BarChart::Layout::kGrouped), png.string(), {640, 400}, "--png");
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_THAT(e.what(), HasSubstr("pngcairo"));
    EXPECT_THAT(e.what(), HasSubstr("plplot-driver-cairo"));
  }
  EXPECT_FALSE(fs::exists(png));
  ::unsetenv("PLPLOT_DRV_DIR");
  fs::remove_all(drivers);
}

}  // namespace
