#include "render/render_options.h"

#include <charconv>
#include <sstream>

#include "common/input_error.h"
#include "common/invalid_config.h"

namespace autopath::render {
namespace {

constexpr int kMinSide = 16;
constexpr int kMaxSide = 8192;  // llvmpipe's renderbuffers go to 16384; 8192 keeps memory sane

template <typename T>
bool Fail(std::string* error, const char* field, const T& value, const char* rule) {
  std::ostringstream out;
  out << value;
  return InvalidConfig(error, "RenderOptions", field, out.str(), rule);
}

bool CameraValid(const CameraSpec& c, const char* prefix, std::string* error) {
  const std::string p = prefix;
  if (c.kind != CameraSpec::Kind::kOverview && c.body.empty()) {
    return Fail(error, (p + ".body").c_str(), "\"\"", "a chase or top camera names the body it follows");
  }
  if (!(c.chase_distance_m > 0.0)) {
    return Fail(error, (p + ".chase_distance_m").c_str(), c.chase_distance_m, "> 0");
  }
  if (!(c.chase_elevation_deg > -89.0 && c.chase_elevation_deg < 89.0)) {
    return Fail(error, (p + ".chase_elevation_deg").c_str(), c.chase_elevation_deg, "in (-89, 89)");
  }
  if (!(c.top_height_m > 0.0)) return Fail(error, (p + ".top_height_m").c_str(), c.top_height_m, "> 0");
  if (c.kind == CameraSpec::Kind::kOverview) {
    const Vec2 span = c.overview.max_m - c.overview.min_m;
    if (!(span.x() > 0.0 && span.y() > 0.0)) {
      return Fail(error, (p + ".overview").c_str(), "empty", "max_m > min_m on both axes");
    }
    if (!(c.overview_margin >= 1.0)) {
      return Fail(error, (p + ".overview_margin").c_str(), c.overview_margin, ">= 1");
    }
  }
  return true;
}

}  // namespace

bool RenderOptions::IsValid(std::string* error) const {
  if (width < kMinSide || width > kMaxSide) return Fail(error, "width", width, "in [16, 8192]");
  if (height < kMinSide || height > kMaxSide) return Fail(error, "height", height, "in [16, 8192]");
  if (!(fovy_deg > 1.0 && fovy_deg < 170.0)) return Fail(error, "fovy_deg", fovy_deg, "in (1, 170)");
  if (max_overlay_geoms < 0) return Fail(error, "max_overlay_geoms", max_overlay_geoms, ">= 0");
  if (!(inset_fraction > 0.0 && inset_fraction < 1.0)) {
    return Fail(error, "inset_fraction", inset_fraction, "in (0, 1)");
  }
  if (!CameraValid(camera, "camera", error)) return false;
  if (layout != Layout::kSingle && !CameraValid(second_camera, "second_camera", error)) return false;
  return true;
}

void ParseSize(const std::string& text, const std::string& flag, int* width, int* height) {
  const auto x = text.find('x');
  auto parse = [&](std::string_view part, int* out) {
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), *out);
    return ec == std::errc() && end == part.data() + part.size() && !part.empty();
  };
  const std::string_view all = text;
  int w = 0, h = 0;
  if (x == std::string::npos || !parse(all.substr(0, x), &w) || !parse(all.substr(x + 1), &h)) {
    throw InputError("", 0, flag, "'" + text + "' is not WIDTHxHEIGHT, e.g. 1280x720");
  }
  if (w < kMinSide || w > kMaxSide || h < kMinSide || h > kMaxSide) {
    throw InputError("", 0, flag, "'" + text + "': each side must be in [16, 8192] pixels");
  }
  *width = w;
  *height = h;
}

Quality ParseQuality(const std::string& text, const std::string& flag) {
  for (Quality q : {Quality::kFull, Quality::kReview, Quality::kFast}) {
    if (text == ToString(q)) return q;
  }
  throw InputError("", 0, flag, "'" + text + "' is not one of fast, review, full");
}

const char* ToString(Quality quality) {
  switch (quality) {
    case Quality::kFull: return "full";
    case Quality::kReview: return "review";
    case Quality::kFast: return "fast";
  }
  return "?";
}

CameraSpec::Kind ParseCameraKind(const std::string& text, const std::string& flag) {
  if (text == "chase") return CameraSpec::Kind::kChase;
  if (text == "top") return CameraSpec::Kind::kTop;
  if (text == "overview") return CameraSpec::Kind::kOverview;
  throw InputError("", 0, flag, "'" + text + "' is not one of chase, top, overview");
}

const char* ToString(CameraSpec::Kind kind) {
  switch (kind) {
    case CameraSpec::Kind::kChase: return "chase";
    case CameraSpec::Kind::kTop: return "top";
    case CameraSpec::Kind::kOverview: return "overview";
  }
  return "?";
}

}  // namespace autopath::render
