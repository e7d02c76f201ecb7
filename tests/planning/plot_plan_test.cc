// `autopath plot-plan` as a user runs it (issue 5, item 4): the PNG is written at the requested size
// and shows something; bad input exits 2.
#include <cairo.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <set>
#include <string>

#include "../support/run_autopath.h"

namespace {

using ::testing::HasSubstr;

using autopath::testing::Outcome;
using autopath::testing::RunAutopath;

TEST(PlotPlan, ScenarioBPictureHasTheSizeAndTheColoursOfTheSearch) {
  const std::filesystem::path png = std::filesystem::temp_directory_path() / "autopath_plot_plan_test.png";
  std::filesystem::remove(png);
  const Outcome o = RunAutopath("plot-plan paper_b --out " + png.string() + " --width 800 --height 300 --budget-s 0.5");
  ASSERT_EQ(o.code, 0) << o.output;
  EXPECT_THAT(o.output, HasSubstr("paper_b: hybrid found"));
  cairo_surface_t* s = cairo_image_surface_create_from_png(png.c_str());
  ASSERT_EQ(cairo_surface_status(s), CAIRO_STATUS_SUCCESS);
  EXPECT_EQ(cairo_image_surface_get_width(s), 800);
  EXPECT_EQ(cairo_image_surface_get_height(s), 300);
  // Not blank: the background, lines, obstacles, samples, invalid nodes and path give many colours,
  // among them the obstacles' orange and the path's green.
  cairo_surface_flush(s);
  const unsigned char* data = cairo_image_surface_get_data(s);
  const int stride = cairo_image_surface_get_stride(s);
  std::set<std::uint32_t> colours;
  for (int y = 0; y < 300; ++y) {
    for (int x = 0; x < 800; ++x) colours.insert(*reinterpret_cast<const std::uint32_t*>(data + y * stride + 4 * x) & 0xffffff);
  }
  cairo_surface_destroy(s);
  EXPECT_GT(colours.size(), 20u);
  EXPECT_TRUE(colours.count(0xf08c00));
  EXPECT_TRUE(colours.count(0x0b6e2e));
}

// On a real map the picture shows the start, the goal and the search, not the whole map (the Karlsruhe
// map spans about 2 km): a 150 m route fits in a view a few times its size.
TEST(PlotPlan, OnARealMapTheViewIsTheSearchNotTheMap) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "autopath_plot_plan_map";
  std::filesystem::create_directories(dir);
  const std::string yaml = (dir / "route.yaml").string();
  {
    std::FILE* f = std::fopen(yaml.c_str(), "w");
    ASSERT_NE(f, nullptr);
    // A Karlsruhe route of the map routes test (lanelet 45360 -> 45548, 168 m along the road).
    std::fprintf(f, "map:\n  lanelet2: %s/maps/lanelet2_mapping_example.osm\n  origin: {lat_deg: 49.0, lon_deg: 8.4}\n"
                    "start: {x_m: 1746.21, y_m: 1058.28, yaw_rad: -0.28}\ngoal: {x_m: 1907.29, y_m: 1011.56, yaw_rad: -0.279}\n"
                    "sensor: {range_m: 40, fov_rad: 2.0}\ntime_limit_s: 60\n", AUTOPATH_SHARED_DIR);
    std::fclose(f);
  }
  const Outcome o = RunAutopath("plot-plan " + yaml + " --out " + (dir / "route.png").string() + " --width 800 --height 600");
  EXPECT_THAT(o.output, HasSubstr("a view of"));
  double w = 0.0, h = 0.0;
  const std::size_t at = o.output.find("a view of ");
  ASSERT_NE(at, std::string::npos) << o.output;
  ASSERT_EQ(std::sscanf(o.output.c_str() + at, "a view of %lf x %lf m", &w, &h), 2) << o.output;
  EXPECT_LT(std::max(w, h), 400.0) << o.output;
  EXPECT_GT(std::max(w, h), 168.0) << o.output;   // the start and the goal are 167.8 m apart
  std::filesystem::remove_all(dir);
}

TEST(PlotPlan, BadInputExitsTwo) {
  const std::string png = (std::filesystem::temp_directory_path() / "autopath_plot_plan_bad.png").string();
  Outcome o = RunAutopath("plot-plan no_such_scenario --out " + png);
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("no_such_scenario"));
  o = RunAutopath("plot-plan paper_b --out " + png + " --width 10");
  EXPECT_EQ(o.code, 2) << o.output;
  o = RunAutopath("plot-plan paper_b --out /no/such/folder/x.png --budget-s 0.2");
  EXPECT_EQ(o.code, 2) << o.output;
  EXPECT_THAT(o.output, HasSubstr("cannot write the PNG file"));
  o = RunAutopath("plot-plan paper_b");
  EXPECT_EQ(o.code, 2) << o.output;
}

}  // namespace
