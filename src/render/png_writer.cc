#include "render/png_writer.h"

#include <cairo.h>

#include <memory>
#include <stdexcept>
#include <string>

#include "common/output_file.h"

namespace autopath::render {

void WritePng(const Image& image, const std::filesystem::path& path) {
  OutputFile file(path, "snapshot");
  std::unique_ptr<cairo_surface_t, decltype(&cairo_surface_destroy)> surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, image.width, image.height), &cairo_surface_destroy);
  if (cairo_surface_status(surface.get()) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cairo cannot make a " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + " surface");
  }
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  // CAIRO_FORMAT_RGB24 is one native-endian 32-bit word a pixel, 0x00RRGGBB.
  for (int y = 0; y < image.height; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    for (int x = 0; x < image.width; ++x) {
      const std::uint8_t* p = image.at(x, y);
      row[x] = (std::uint32_t{p[0]} << 16) | (std::uint32_t{p[1]} << 8) | std::uint32_t{p[2]};
    }
  }
  cairo_surface_mark_dirty(surface.get());
  const cairo_status_t status = cairo_surface_write_to_png(surface.get(), file.temporary().c_str());
  if (status != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error("cannot write " + path.string() + ": " + cairo_status_to_string(status));
  }
  file.Commit();
}

}  // namespace autopath::render
