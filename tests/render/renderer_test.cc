#include "render/renderer.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include "common/input_error.h"
#include "image_probe.h"
#include "test_scene.h"

namespace autopath::render {
namespace {

using ::testing::HasSubstr;
using testing::Blob;
using testing::FindPixels;
using testing::TestScene;

constexpr int kWidth = 240;
constexpr int kHeight = 160;

RenderOptions SmallOptions(CameraSpec::Kind kind, Quality quality = Quality::kFast) {
  RenderOptions options;
  options.width = kWidth;
  options.height = kHeight;
  options.quality = quality;
  options.camera.kind = kind;
  options.camera.body = "car";
  options.camera.overview = {{-20.0, -12.0}, {20.0, 12.0}};
  return options;
}

TEST(RendererTest, RendersANonBlankFrameLargerThanTheModelsOffscreenBuffer) {
  TestScene scene(testing::CarOnPlaneXml());  // the model asks for 64x48
  for (Quality quality : {Quality::kFull, Quality::kReview, Quality::kFast}) {
    SCOPED_TRACE(ToString(quality));
    Renderer renderer(scene.model(), SmallOptions(CameraSpec::Kind::kChase, quality));
    const Image& image = renderer.Render(scene.data(), {});
    EXPECT_EQ(image.width, kWidth);
    EXPECT_EQ(image.height, kHeight);
    ASSERT_EQ(image.rgb.size(), static_cast<size_t>(kWidth * kHeight * 3));
    EXPECT_GT(testing::GreyStdDev(image), 10.0);
    EXPECT_GT(FindPixels(image, testing::IsRed).count, 500);  // the car fills the chase view's middle
  }
}

TEST(RendererTest, TheModelGivenIsLeftAsItWas) {
  TestScene scene(testing::CarOnPlaneXml());
  Renderer renderer(scene.model(), SmallOptions(CameraSpec::Kind::kChase, Quality::kFull));
  renderer.Render(scene.data(), {});
  EXPECT_EQ(scene.model()->vis.global.offwidth, 64);
  EXPECT_EQ(scene.model()->vis.global.offheight, 48);
  EXPECT_EQ(scene.model()->vis.quality.offsamples, 4);  // MuJoCo's default, untouched
}

TEST(RendererTest, TheCarMovesInTheOverviewWhereTheProjectionSays) {
  TestScene scene(testing::CarOnPlaneXml());
  Renderer renderer(scene.model(), SmallOptions(CameraSpec::Kind::kOverview));
  scene.PlaceCar(-6.0, 2.0, 0.0);
  const Image first = renderer.Render(scene.data(), {});
  const Blob car_first = FindPixels(first, testing::IsRed);
  const auto expected_first = renderer.ProjectToPixel({-6.0, 2.0, 1.0});
  scene.PlaceCar(7.0, -3.0, 0.0);
  const Image second = renderer.Render(scene.data(), {});
  const Blob car_second = FindPixels(second, testing::IsRed);
  const auto expected_second = renderer.ProjectToPixel({7.0, -3.0, 1.0});

  EXPECT_GT(testing::MeanAbsDiff(first, second), 0.5);
  ASSERT_GT(car_first.count, 50);
  ASSERT_GT(car_second.count, 50);
  ASSERT_TRUE(expected_first && expected_second);
  // The top face dominates the red blob seen from straight above.
  EXPECT_NEAR(car_first.centroid.x(), expected_first->x(), 1.5);
  EXPECT_NEAR(car_first.centroid.y(), expected_first->y(), 1.5);
  EXPECT_NEAR(car_second.centroid.x(), expected_second->x(), 1.5);
  EXPECT_NEAR(car_second.centroid.y(), expected_second->y(), 1.5);
  EXPECT_GT(car_second.centroid.x(), car_first.centroid.x());  // east is right
  EXPECT_GT(car_second.centroid.y(), car_first.centroid.y());  // south is down
}

// In kReview the scene is drawn at 1.5 times the size and filtered down: the point lands where the
// frame-sized pinhole camera puts it all the same.
TEST(RendererTest, AnOverlayPointAppearsAtThePixelOfTheTopDownProjection) {
  for (Quality quality : {Quality::kFast, Quality::kReview}) {
    SCOPED_TRACE(ToString(quality));
    TestScene scene(testing::CarOnPlaneXml());
    RenderOptions options = SmallOptions(CameraSpec::Kind::kTop, quality);
    options.camera.top_height_m = 20.0;
    Renderer renderer(scene.model(), options);
    scene.PlaceCar(3.0, -2.0, 0.3);
    Overlay overlay;
    const Vec2 point(6.0, 1.5);
    PointSet set = BoundaryPoints({point}, BoundarySide::kLeft);
    set.radius_m = 0.3;
    set.z_m = 0.3;
    overlay.points.push_back(set);
    const Image& image = renderer.Render(scene.data(), overlay);

    // Pinhole camera 20 m above the car's origin, looking down, north up, vertical field of view 45
    // degrees: focal length in pixels = (H / 2) / tan(22.5 deg).
    const double focal_px = 0.5 * kHeight / std::tan(0.5 * options.fovy_deg * M_PI / 180.0);
    const double depth_m = options.camera.top_height_m - set.z_m;
    const double expected_x = 0.5 * kWidth + (point.x() - 3.0) * focal_px / depth_m;
    const double expected_y = 0.5 * kHeight - (point.y() - (-2.0)) * focal_px / depth_m;

    const Blob blob = FindPixels(image, testing::IsMagenta);
    ASSERT_GT(blob.count, 5);
    EXPECT_NEAR(blob.centroid.x(), expected_x, 1.0);
    EXPECT_NEAR(blob.centroid.y(), expected_y, 1.0);
    const auto projected = renderer.ProjectToPixel({point.x(), point.y(), set.z_m});
    ASSERT_TRUE(projected);
    EXPECT_NEAR(projected->x(), expected_x, 1e-3);
    EXPECT_NEAR(projected->y(), expected_y, 1e-3);
  }
}

TEST(RendererTest, ProjectionMatchesMujocoInATiltedChaseView) {
  TestScene scene(testing::CarOnPlaneXml());
  Renderer renderer(scene.model(), SmallOptions(CameraSpec::Kind::kChase));
  scene.PlaceCar(1.0, 1.0, 0.7);
  const Pose2 car{1.0, 1.0, 0.7};
  Overlay overlay;
  PointSet set = BoundaryPoints({car.Transform(12.0, 3.0)}, BoundarySide::kLeft);
  set.radius_m = 0.25;
  overlay.points.push_back(set);
  const Image& image = renderer.Render(scene.data(), overlay);
  const Blob blob = FindPixels(image, testing::IsMagenta);
  const Vec2 p = car.Transform(12.0, 3.0);
  const auto projected = renderer.ProjectToPixel({p.x(), p.y(), set.z_m});
  ASSERT_GT(blob.count, 5);
  ASSERT_TRUE(projected);
  EXPECT_NEAR(blob.centroid.x(), projected->x(), 1.0);
  EXPECT_NEAR(blob.centroid.y(), projected->y(), 1.0);
  // Behind the chase camera: no pixel.
  const Vec2 behind = car.Transform(-30.0, 0.0);
  EXPECT_FALSE(renderer.ProjectToPixel({behind.x(), behind.y(), 0.0}));
}

bool IsFill(std::uint8_t r, std::uint8_t g, std::uint8_t b) { return r < 30 && g > 220 && b < 30; }

TEST(RendererTest, AConcaveRegionFillsItsInsideOnlyAndHidesBehindTheCar) {
  TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options = SmallOptions(CameraSpec::Kind::kTop);
  options.camera.top_height_m = 30.0;
  Renderer renderer(scene.model(), options);
  scene.PlaceCar(0.0, 0.0, 0.0);
  // An L: the 8 m x 8 m square at (2..10, 2..10) minus its top-right 4 m x 4 m quarter, plus a
  // strip under the car.
  Region l_shape;
  l_shape.vertices_m = {{2, 2}, {10, 2}, {10, 6}, {6, 6}, {6, 10}, {2, 10}};
  l_shape.fill = {0.0f, 1.0f, 0.0f, 1.0f};
  Region under_car;
  under_car.vertices_m = {{-3, -0.5}, {3, -0.5}, {3, 0.5}, {-3, 0.5}};
  under_car.fill = {0.0f, 1.0f, 0.0f, 1.0f};
  Overlay overlay;
  overlay.regions = {l_shape, under_car};
  const Image& image = renderer.Render(scene.data(), overlay);

  auto pixel_at = [&](double x, double y) {
    const auto p = renderer.ProjectToPixel({x, y, 0.02});
    EXPECT_TRUE(p);
    return image.at(static_cast<int>(p->x()), static_cast<int>(p->y()));
  };
  auto filled = [&](double x, double y) {
    const std::uint8_t* p = pixel_at(x, y);
    return IsFill(p[0], p[1], p[2]);
  };
  EXPECT_TRUE(filled(4, 4));
  EXPECT_TRUE(filled(8, 4));
  EXPECT_TRUE(filled(4, 8));
  EXPECT_FALSE(filled(8, 8));   // the notch
  EXPECT_FALSE(filled(12, 4));  // outside
  // The car's roof (z = 1) hides the strip beneath it; the strip shows beyond the car's ends.
  const std::uint8_t* roof = pixel_at(0.0, 0.0);
  EXPECT_TRUE(testing::IsRed(roof[0], roof[1], roof[2]));
  const std::uint8_t* bonnet = pixel_at(1.5, 0.0);  // still over the strip: the car is 4 m long
  EXPECT_TRUE(testing::IsRed(bonnet[0], bonnet[1], bonnet[2]));
  EXPECT_TRUE(filled(2.6, 0.0));
  // The area of the L is 48 m^2; at 30 m with a 45 degree field of view a metre is ~6.4 px.
  const double px_per_m = 0.5 * kHeight / std::tan(M_PI / 8.0) / (30.0 - 0.02);
  const Blob fill = FindPixels(image, IsFill);
  const double strip_visible_m2 = 2 * 1.0 * 1.0;  // 1 m of strip on each side of the car
  EXPECT_NEAR(fill.count, (48.0 + strip_visible_m2) * px_per_m * px_per_m, 0.08 * 50.0 * px_per_m * px_per_m);
}

// A green square turned 0.3 rad, seen from above: its edges cross pixels. Anti-aliased (kReview
// supersamples, kFull multisamples), the pixels along them take colours between the fill and the
// ground; in kFast each pixel is one or the other.
TEST(RendererTest, ReviewAndFullFramesAreAntiAliasedUnlikeFast) {
  TestScene scene(testing::CarOnPlaneXml());
  scene.PlaceCar(-15.0, -10.0, 0.0);  // out of the way
  Region square;
  const Pose2 centre{0.0, 0.0, 0.3};
  for (const auto& [x, y] : {std::pair{-4.0, -4.0}, {4.0, -4.0}, {4.0, 4.0}, {-4.0, 4.0}}) {
    square.vertices_m.push_back(centre.Transform(x, y));
  }
  square.fill = {0.0f, 1.0f, 0.0f, 1.0f};
  Overlay overlay;
  overlay.regions = {square};
  // Greenness g - (r + b) / 2: about 255 inside the fill, about 0 on the grey ground.
  auto partly_green = [](std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    const double greenness = g - 0.5 * (r + b);
    return greenness > 20.0 && greenness < 235.0;
  };
  // Partly green pixels as a fraction of the square's perimeter in pixels (4 sqrt(area), ~300).
  auto edge_fraction = [&](Quality quality) {
    RenderOptions options = SmallOptions(CameraSpec::Kind::kOverview, quality);
    options.camera.overview = {{-8.0, -8.0}, {8.0, 8.0}};
    Renderer renderer(scene.model(), options);
    const Image& image = renderer.Render(scene.data(), overlay);
    const int inside = FindPixels(image, IsFill).count;
    EXPECT_GT(inside, 4000) << ToString(quality);  // 64 m^2 at ~9.5 px/m
    return FindPixels(image, partly_green).count / (4.0 * std::sqrt(inside));
  };
  EXPECT_LT(edge_fraction(Quality::kFast), 0.03);
  EXPECT_GT(edge_fraction(Quality::kReview), 0.5);
  EXPECT_GT(edge_fraction(Quality::kFull), 0.5);
}

// The ground's checker texture shows in every quality: two grey tones, each over a good part of a
// patch of ground seen from above.
TEST(RendererTest, TheGroundIsTexturedInEveryQuality) {
  TestScene scene(testing::CarOnPlaneXml());
  scene.PlaceCar(-30.0, 0.0, 0.0);  // out of the view
  for (Quality quality : {Quality::kFull, Quality::kReview, Quality::kFast}) {
    SCOPED_TRACE(ToString(quality));
    RenderOptions options = SmallOptions(CameraSpec::Kind::kOverview, quality);
    options.camera.overview = {{-10.0, -10.0}, {10.0, 10.0}};
    Renderer renderer(scene.model(), options);
    const Image& image = renderer.Render(scene.data(), {});
    // The checker's squares are 2 m (texrepeat 50 over 200 m, 2 x 2 squares a tile): many in view.
    std::vector<int> grey;
    for (int y = 20; y < kHeight - 20; ++y) {
      for (int x = 40; x < kWidth - 40; ++x) {
        const std::uint8_t* p = image.at(x, y);
        grey.push_back((p[0] + p[1] + p[2]) / 3);
      }
    }
    std::sort(grey.begin(), grey.end());
    const int dark = grey[grey.size() / 5], light = grey[4 * grey.size() / 5];
    EXPECT_GT(light - dark, 10);  // the two tones differ by 0.1 of full scale before lighting
  }
}

TEST(RendererTest, PictureInPictureShowsTheSecondCameraInTheTopRightInset) {
  TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options = SmallOptions(CameraSpec::Kind::kChase);
  options.layout = Layout::kPictureInPicture;
  options.second_camera.kind = CameraSpec::Kind::kTop;
  options.second_camera.body = "car";
  options.second_camera.top_height_m = 25.0;
  Renderer renderer(scene.model(), options);
  scene.PlaceCar(0.0, 0.0, 0.0);
  Overlay overlay;
  PointSet set = BoundaryPoints({{0.0, -6.0}}, BoundarySide::kLeft);  // beside the car: not in the chase view
  set.radius_m = 0.8;
  overlay.points.push_back(set);
  const Image& image = renderer.Render(scene.data(), overlay);
  const auto projected = renderer.ProjectToPixel({0.0, -6.0, set.z_m}, 1);
  ASSERT_TRUE(projected);
  const int inset_left = static_cast<int>(kWidth * (1.0 - options.inset_fraction)) - 4;
  const int inset_bottom = static_cast<int>(kHeight * options.inset_fraction) + 4;
  EXPECT_GT(projected->x(), inset_left);
  EXPECT_LT(projected->y(), inset_bottom);
  const Blob blob = FindPixels(image, testing::IsMagenta);
  ASSERT_GT(blob.count, 3);
  EXPECT_NEAR(blob.centroid.x(), projected->x(), 1.0);
  EXPECT_NEAR(blob.centroid.y(), projected->y(), 1.0);
  EXPECT_FALSE(renderer.ProjectToPixel({0.0, 0.0, 0.0}, 2));  // no third view
}

TEST(RendererTest, SideBySideSplitsTheFrameBetweenTheTwoCameras) {
  TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options = SmallOptions(CameraSpec::Kind::kChase);
  options.layout = Layout::kSideBySide;
  options.second_camera.kind = CameraSpec::Kind::kTop;
  options.second_camera.body = "car";
  Renderer renderer(scene.model(), options);
  scene.PlaceCar(0.0, 0.0, 0.0);
  Overlay overlay;
  PointSet set = BoundaryPoints({{0.0, -5.0}}, BoundarySide::kLeft);  // beside the car: only the top view
  set.radius_m = 0.8;
  overlay.points.push_back(set);
  const Image& image = renderer.Render(scene.data(), overlay);
  const auto in_top = renderer.ProjectToPixel({0.0, -5.0, set.z_m}, 1);
  ASSERT_TRUE(in_top);
  EXPECT_GT(in_top->x(), kWidth / 2);
  const Blob blob = FindPixels(image, testing::IsMagenta);
  ASSERT_GT(blob.count, 3);
  EXPECT_NEAR(blob.centroid.x(), in_top->x(), 1.0);
  EXPECT_NEAR(blob.centroid.y(), in_top->y(), 1.0);
  // The car: in the middle of the left half (chase) and of the right half (top).
  EXPECT_GT(FindPixels(image, testing::IsRed, 0, 0, kWidth / 2, kHeight).count, 100);
  EXPECT_GT(FindPixels(image, testing::IsRed, kWidth / 2, 0, kWidth, kHeight).count, 10);
  const auto ahead = renderer.ProjectToPixel({10.0, 0.0, 0.0}, 0);
  ASSERT_TRUE(ahead);
  EXPECT_NEAR(ahead->x(), kWidth / 4.0, 1.0);
}

TEST(RendererTest, ShortOfSceneRoomItDropsOverlayGeomsAndSaysHowMany) {
  TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options = SmallOptions(CameraSpec::Kind::kTop);
  options.max_overlay_geoms = 0;
  Renderer renderer(scene.model(), options);
  Overlay overlay;
  std::vector<Vec2> many;
  for (int i = 0; i < 2000; ++i) many.push_back({0.01 * i, 0.0});
  overlay.points.push_back(BoundaryPoints(many, BoundarySide::kRight));
  renderer.Render(scene.data(), overlay);
  EXPECT_GT(renderer.dropped_geoms(), 1000);
  EXPECT_LE(renderer.dropped_geoms(), 2000);
}

TEST(RendererTest, RefusesBadOptionsNamingTheField) {
  TestScene scene(testing::CarOnPlaneXml());
  RenderOptions options = SmallOptions(CameraSpec::Kind::kChase);
  options.width = 0;
  try {
    Renderer renderer(scene.model(), options);
    FAIL() << "width 0 accepted";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("RenderOptions::width = 0"));
  }
  options = SmallOptions(CameraSpec::Kind::kChase);
  options.camera.body = "truck";
  try {
    Renderer renderer(scene.model(), options);
    FAIL() << "unknown body accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "render.camera.body");
    EXPECT_THAT(e.message(), HasSubstr("'truck'"));
  }
  options = SmallOptions(CameraSpec::Kind::kOverview);
  options.camera.overview = {{0.0, 0.0}, {0.0, 5.0}};
  EXPECT_THROW(Renderer(scene.model(), options), InputError);
}

TEST(RenderOptionsTest, ParsesSizesAndCameras) {
  int w = 0, h = 0;
  ParseSize("640x360", "--size", &w, &h);
  EXPECT_EQ(w, 640);
  EXPECT_EQ(h, 360);
  for (const char* bad : {"640", "640x", "x360", "640x360x2", "0x360", "-640x360", "640 x360", "99999x10"}) {
    EXPECT_THROW(ParseSize(bad, "--size", &w, &h), InputError) << bad;
  }
  EXPECT_EQ(ParseCameraKind("top", "--camera"), CameraSpec::Kind::kTop);
  for (Quality q : {Quality::kFull, Quality::kReview, Quality::kFast}) {
    EXPECT_EQ(ParseQuality(ToString(q), "--quality"), q);
  }
  try {
    ParseQuality("ultra", "--quality");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--quality");
    EXPECT_THAT(e.message(), HasSubstr("fast, review, full"));
  }
  try {
    ParseCameraKind("drone", "--camera");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "--camera");
    EXPECT_THAT(e.message(), HasSubstr("chase, top, overview"));
  }
}

// Rendering reads the simulation and never steers it: a sliding, spinning box integrates to the
// same bits whether or not every third step is rendered.
TEST(RendererTest, RenderingDoesNotChangeTheSimulation) {
  auto run = [](bool render) {
    TestScene scene(testing::CarOnPlaneXml());
    std::unique_ptr<Renderer> renderer;
    if (render) renderer = std::make_unique<Renderer>(scene.model(), SmallOptions(CameraSpec::Kind::kChase));
    mjData* d = scene.data();
    d->qvel[0] = 4.0;
    d->qvel[5] = 1.5;
    std::vector<mjtNum> trajectory;
    for (int step = 0; step < 300; ++step) {
      mj_step(scene.model(), d);
      if (renderer && step % 3 == 0) renderer->Render(d, {});
      trajectory.insert(trajectory.end(), d->qpos, d->qpos + scene.model()->nq);
      trajectory.insert(trajectory.end(), d->qvel, d->qvel + scene.model()->nv);
    }
    return trajectory;
  };
  const std::vector<mjtNum> without = run(false);
  const std::vector<mjtNum> with = run(true);
  ASSERT_EQ(without.size(), with.size());
  EXPECT_EQ(std::memcmp(without.data(), with.data(), without.size() * sizeof(mjtNum)), 0);
  EXPECT_GT(std::abs(without[without.size() - 13]), 0.5);  // the box did move
}

}  // namespace
}  // namespace autopath::render
