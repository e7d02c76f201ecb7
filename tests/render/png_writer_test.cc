#include "render/png_writer.h"

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "common/input_error.h"
#include "image_probe.h"
#include "render/renderer.h"
#include "test_scene.h"

namespace autopath::render {
namespace {

namespace fs = std::filesystem;

Image ReadPng(const fs::path& path) {
  cairo_surface_t* surface = cairo_image_surface_create_from_png(path.c_str());
  EXPECT_EQ(cairo_surface_status(surface), CAIRO_STATUS_SUCCESS);
  Image image;
  image.width = cairo_image_surface_get_width(surface);
  image.height = cairo_image_surface_get_height(surface);
  const int stride = cairo_image_surface_get_stride(surface);
  const unsigned char* data = cairo_image_surface_get_data(surface);
  for (int y = 0; y < image.height; ++y) {
    const auto* row = reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      image.rgb.push_back(static_cast<std::uint8_t>(row[x] >> 16));
      image.rgb.push_back(static_cast<std::uint8_t>(row[x] >> 8));
      image.rgb.push_back(static_cast<std::uint8_t>(row[x]));
    }
  }
  cairo_surface_destroy(surface);
  return image;
}

TEST(PngWriterTest, ARenderedFrameRoundTripsExactly) {
  const fs::path folder = fs::temp_directory_path() / ("autopath_png_" + std::to_string(::getpid()));
  fs::create_directories(folder);
  testing::TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options;
  options.width = 200;
  options.height = 120;
  options.camera.body = "car";
  Renderer renderer(scene.model(), options);
  Overlay overlay;
  overlay.text = StatusText(1.0, 2.0, 0.1, "ok");
  const Image& frame = renderer.Render(scene.data(), overlay);
  WritePng(frame, folder / "still.png");
  const Image back = ReadPng(folder / "still.png");
  EXPECT_EQ(back.width, 200);
  EXPECT_EQ(back.height, 120);
  EXPECT_EQ(back.rgb, frame.rgb);
  EXPECT_GT(testing::GreyStdDev(back), 10.0);
  EXPECT_EQ(std::distance(fs::directory_iterator(folder), fs::directory_iterator()), 1);  // no partial left
  EXPECT_THROW(WritePng(frame, folder / "missing" / "still.png"), InputError);
  fs::remove_all(folder);
}

}  // namespace
}  // namespace autopath::render
