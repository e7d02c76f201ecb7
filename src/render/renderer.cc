#include "render/renderer.h"

#define GL_GLEXT_PROTOTYPES 1  // the framebuffer-object calls, which libOSMesa exports
#include <GL/osmesa.h>
// osmesa.h brings GL/gl.h.
#include <GL/glext.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/input_error.h"
#include "plant/mujoco_errors.h"

namespace autopath::render {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;
// Scene room for what mjv_updateScene adds besides the model's geoms and sites (decor such as
// frames, lights, contacts if enabled), per body and in all.
constexpr int kDecorGeomsPerBody = 4;
constexpr int kDecorGeomsExtra = 200;
constexpr int kFullShadowSize = 4096;  // MuJoCo's default; 2048 shows acne on thin geoms (lane paint)
constexpr double kChaseNear_m = 1.0;  // the chase camera is 12 m behind the car, in the open
constexpr double kFar_m = 2000.0;
// MuJoCo draws the skybox as depth-tested geometry well inside the far plane: a far plane only a
// little beyond the ground (seen: ground at 120 m, far plane 170 m) hides the ground behind the sky.
constexpr double kSkyboxClearance = 4.0;
constexpr double kLineThickness_m = 0.02;
constexpr double kPlaneGridQuads = 20.0;  // grid lines across a plane's half size  // boxes of polylines: at most this thick

// What each quality level draws (render_options.h says why).
struct QualitySettings {
  int samples = 0;           // multisampling of MuJoCo's offscreen buffer; llvmpipe has 4 or none
  double supersample = 1.0;  // the scene is drawn at this many times the frame's width and height
  bool shadows = false, reflections = false, haze = false;
  bool trilinear = true;  // textures sampled between mip levels (MuJoCo's choice), else from one
};

QualitySettings SettingsFor(Quality quality) {
  switch (quality) {
    case Quality::kFull: return {4, 1.0, true, true, true, true};
    case Quality::kReview: return {0, 1.5, false, false, false, false};
    case Quality::kFast: return {0, 1.0, false, false, false, false};
  }
  throw std::logic_error("render: unknown quality");
}

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};

int FontScaleFor(int height) {
  if (height >= 1000) return mjFONTSCALE_200;
  if (height >= 600) return mjFONTSCALE_150;
  return mjFONTSCALE_100;
}

void SetColor(float out[4], const Rgba& c) {
  out[0] = c.r;
  out[1] = c.g;
  out[2] = c.b;
  out[3] = c.a;
}

// One camera of the layout: its spec, the body it follows, its viewport and what the last frame
// used (MuJoCo's mono camera, the clip planes), from which the projection is rebuilt. `rect` is in
// the pixels the scene is drawn in, `frame_rect` in the frame's (the same unless supersampled).
struct View {
  CameraSpec spec;
  int body_id = -1;
  mjrRect rect{0, 0, 0, 0};
  mjrRect frame_rect{0, 0, 0, 0};
  mjvGLCamera gl{};
  bool rendered = false;

  // Column-major 4x4 matrices as glLoadMatrixd takes them, the same MuJoCo's mjr_render builds:
  // glFrustum with the horizontal extent matched to the viewport's aspect, then a look-at.
  Eigen::Matrix4d Projection() const {
    const double n = gl.frustum_near, f = gl.frustum_far;
    const double t = gl.frustum_top, b = gl.frustum_bottom;
    const double half_width = 0.5 * rect.width / rect.height * (t - b);
    const double l = gl.frustum_center - half_width, r = gl.frustum_center + half_width;
    Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
    p(0, 0) = 2.0 * n / (r - l);
    p(0, 2) = (r + l) / (r - l);
    p(1, 1) = 2.0 * n / (t - b);
    p(1, 2) = (t + b) / (t - b);
    p(2, 2) = -(f + n) / (f - n);
    p(2, 3) = -2.0 * f * n / (f - n);
    p(3, 2) = -1.0;
    return p;
  }
  Eigen::Matrix4d ModelView() const {
    const Eigen::Vector3d pos(gl.pos[0], gl.pos[1], gl.pos[2]);
    const Eigen::Vector3d fwd = Eigen::Vector3d(gl.forward[0], gl.forward[1], gl.forward[2]).normalized();
    const Eigen::Vector3d up(gl.up[0], gl.up[1], gl.up[2]);
    const Eigen::Vector3d side = fwd.cross(up).normalized();
    const Eigen::Vector3d true_up = side.cross(fwd);
    Eigen::Matrix4d v = Eigen::Matrix4d::Identity();
    v.block<1, 3>(0, 0) = side.transpose();
    v.block<1, 3>(1, 0) = true_up.transpose();
    v.block<1, 3>(2, 0) = -fwd.transpose();
    v.block<3, 1>(0, 3) = -v.block<3, 3>(0, 0) * pos;
    return v;
  }
};

}  // namespace

#if defined(__SANITIZE_ADDRESS__)
// Mesa 22.3's OSMesa keeps the framebuffer OSMesaMakeCurrent makes for each context's buffer after the
// context is destroyed (about 100 bytes a renderer, all allocated inside libOSMesa): not ours to free,
// so LeakSanitizer is told to ignore allocations made there. Only in sanitizer builds.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif

struct Renderer::Impl {
  RenderOptions options;
  QualitySettings quality;
  int draw_width = 0, draw_height = 0;           // the scene's pixels: the frame's times supersample
  std::unique_ptr<mjModel, ModelDeleter> model;  // the renderer's own copy
  OSMesaContext osmesa = nullptr;
  std::vector<unsigned char> osmesa_buffer;  // the context's default framebuffer, unused by MuJoCo's
  mjrContext con;
  mjvScene scn;
  mjvOption opt;
  std::vector<View> views;
  GLuint frame_fbo = 0, frame_rbo = 0;   // supersampled: the frame-sized buffer filtered into
  std::vector<unsigned char> bottom_up;  // the read-back rows, bottom first
  Image frame;
  int dropped = 0;
  bool context_made = false;
  bool scene_made = false;

  ~Impl() {
    if (osmesa != nullptr) {
      OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, options.width, options.height);
    }
    if (frame_fbo != 0) glDeleteFramebuffers(1, &frame_fbo);
    if (frame_rbo != 0) glDeleteRenderbuffers(1, &frame_rbo);
    if (scene_made) mjv_freeScene(&scn);
    if (context_made) mjr_freeContext(&con);
    if (osmesa != nullptr) OSMesaDestroyContext(osmesa);
  }

  void MakeContext();
  void MakeFrameBuffer();
  void MakeScene();
  void DrawText(const Overlay& overlay);
  void ReadFrame();

  void MakeCurrent() {
    if (OSMesaGetCurrentContext() != osmesa &&
        !OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, options.width, options.height)) {
      throw std::runtime_error("render: OSMesaMakeCurrent failed");
    }
  }

  // The free camera of `view` for the state `d`, and the clip planes that suit it: the nearer the
  // near plane, the worse the depth resolution far away (24 bits), and lane paint lies 1 cm above the
  // asphalt.
  mjvCamera CameraFor(const View& view, const mjData* d, double* znear_m, double* zfar_m) const {
    mjvCamera cam;
    mjv_defaultFreeCamera(model.get(), &cam);
    cam.type = mjCAMERA_FREE;
    const CameraSpec& s = view.spec;
    Eigen::Vector3d body = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    if (view.body_id >= 0) {
      const mjtNum* p = d->xpos + 3 * view.body_id;
      const mjtNum* r = d->xmat + 9 * view.body_id;  // row-major; column 0 is the body's x axis
      body = Eigen::Vector3d(p[0], p[1], p[2]);
      yaw = std::atan2(r[3], r[0]);
    }
    switch (s.kind) {
      case CameraSpec::Kind::kChase: {
        cam.lookat[0] = body.x() + s.chase_lookahead_m * std::cos(yaw);
        cam.lookat[1] = body.y() + s.chase_lookahead_m * std::sin(yaw);
        cam.lookat[2] = s.chase_height_m;
        cam.distance = s.chase_distance_m;
        cam.azimuth = yaw * kRadToDeg;
        cam.elevation = -s.chase_elevation_deg;
        *znear_m = kChaseNear_m;
        *zfar_m = kFar_m;
        break;
      }
      case CameraSpec::Kind::kTop: {
        cam.lookat[0] = body.x();
        cam.lookat[1] = body.y();
        cam.lookat[2] = 0.0;
        cam.distance = s.top_height_m;
        cam.azimuth = 90.0;  // image up is north (+y), right is east (+x)
        cam.elevation = -90.0;
        *znear_m = 0.25 * s.top_height_m;
        *zfar_m = kSkyboxClearance * s.top_height_m;
        break;
      }
      case CameraSpec::Kind::kOverview: {
        const Vec2 centre = 0.5 * (s.overview.min_m + s.overview.max_m);
        const Vec2 half = 0.5 * s.overview_margin * (s.overview.max_m - s.overview.min_m);
        const double tan_half = std::tan(0.5 * options.fovy_deg / kRadToDeg);
        const double aspect = static_cast<double>(view.rect.width) / view.rect.height;
        const double distance = std::max(half.y() / tan_half, half.x() / (tan_half * aspect));
        cam.lookat[0] = centre.x();
        cam.lookat[1] = centre.y();
        cam.lookat[2] = 0.0;
        cam.distance = distance;
        cam.azimuth = 90.0;
        cam.elevation = -90.0;
        *znear_m = 0.25 * distance;
        *zfar_m = kSkyboxClearance * distance;
        break;
      }
    }
    return cam;
  }

  void SetClipPlanes(double znear_m, double zfar_m) {
    const double extent = model->stat.extent > 0 ? model->stat.extent : 1.0;
    model->vis.map.znear = static_cast<float>(znear_m / extent);
    model->vis.map.zfar = static_cast<float>(zfar_m / extent);
  }

  mjvGeom* NextGeom() {
    if (scn.ngeom >= scn.maxgeom) {
      ++dropped;
      return nullptr;
    }
    return &scn.geoms[scn.ngeom++];
  }

  void AddGeom(int type, const Eigen::Vector3d& size, const Eigen::Vector3d& pos, double yaw, const Rgba& color,
               float emission) {
    mjvGeom* g = NextGeom();
    if (g == nullptr) return;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const mjtNum size3[3] = {size.x(), size.y(), size.z()};
    const mjtNum pos3[3] = {pos.x(), pos.y(), pos.z()};
    const mjtNum mat[9] = {c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0};
    float rgba[4];
    SetColor(rgba, color);
    mjv_initGeom(g, type, size3, pos3, mat, rgba);
    g->category = mjCAT_DECOR;
    g->objtype = mjOBJ_UNKNOWN;
    g->objid = -1;
    g->segid = -1;
    g->emission = emission;
    g->specular = 0.1f;
    g->shininess = 0.1f;
    g->reflectance = 0.0f;
    g->transparent = color.a < 1.0f;
  }

  void AddPolyline(const Polyline& line, float emission) {
    const double thickness = std::min(kLineThickness_m, std::max(line.z_m, 1e-3));
    const double z = line.z_m - 0.5 * thickness;
    const double half_w = 0.5 * line.width_m;
    for (const std::vector<Vec2>& piece : DrawnPieces(line)) {
      const size_t n = piece.size();
      for (size_t j = 0; j + 1 < n; ++j) {
        const Vec2 a = piece[j], b = piece[j + 1];
        const Vec2 dir = (b - a).normalized();
        // Interior joints overlap by half a width so bends show no notch.
        const double ext_a = j > 0 ? half_w : 0.0, ext_b = j + 2 < n ? half_w : 0.0;
        const Vec2 from = a - ext_a * dir, to = b + ext_b * dir;
        const Vec2 mid = 0.5 * (from + to);
        AddGeom(mjGEOM_BOX, {0.5 * (to - from).norm(), half_w, 0.5 * thickness}, {mid.x(), mid.y(), z},
                std::atan2(dir.y(), dir.x()), line.color, emission);
      }
    }
  }

  void AddOverlayGeoms(const Overlay& overlay) {
    for (const Polyline& line : overlay.polylines) AddPolyline(line, 0.35f);
    for (const Region& region : overlay.regions) {
      if (region.outline_width_m <= 0.0) continue;
      Polyline edge;
      edge.points_m = region.vertices_m;
      edge.closed = true;
      edge.color = region.outline;
      edge.width_m = region.outline_width_m;
      edge.z_m = region.z_m + 0.005;
      AddPolyline(edge, 0.35f);
    }
    for (const PointSet& set : overlay.points) {
      for (const Vec2& p : set.points_m) {
        AddGeom(mjGEOM_SPHERE, Eigen::Vector3d::Constant(set.radius_m), {p.x(), p.y(), set.z_m}, 0.0, set.color,
                0.3f);
      }
    }
  }

  // Filled regions for one view, after mjr_render into the same (still bound) framebuffer, with the
  // scene's depth: a region is hidden behind the car but shows over the ground.
  void DrawRegions(const std::vector<Region>& regions, const View& view) {
    bool any = false;
    for (const Region& r : regions) any = any || (r.fill.a > 0.0f && r.vertices_m.size() >= 3);
    if (!any) return;
    glViewport(view.rect.left, view.rect.bottom, view.rect.width, view.rect.height);
    glEnable(GL_SCISSOR_TEST);
    glScissor(view.rect.left, view.rect.bottom, view.rect.width, view.rect.height);
    glMatrixMode(GL_PROJECTION);
    const Eigen::Matrix4d projection = view.Projection();
    glLoadMatrixd(projection.data());
    glMatrixMode(GL_MODELVIEW);
    const Eigen::Matrix4d model_view = view.ModelView();
    glLoadMatrixd(model_view.data());
    glDisable(GL_LIGHTING);
    glDisable(GL_TEXTURE_2D);
    glDisable(GL_CULL_FACE);
    glDisable(GL_FOG);
    for (int i = 0; i < 6; ++i) glDisable(GL_CLIP_PLANE0 + i);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    // No slope term: at the chase camera's grazing angles it would pull the asphalt over the paint
    // 1 cm above it. The heights keep regions apart (asphalt 5 mm over the ground, paint 15 mm);
    // the units term only settles exact ties.
    glPolygonOffset(0.0f, -2.0f);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    auto fan = [](const Region& r) {
      glBegin(GL_TRIANGLE_FAN);
      for (const Vec2& v : r.vertices_m) glVertex3d(v.x(), v.y(), r.z_m);
      glEnd();
    };
    bool stencil_cleared = false;
    for (const Region& r : regions) {
      if (!(r.fill.a > 0.0f) || r.vertices_m.size() < 3) continue;
      const std::vector<std::array<Vec2, 3>> cover = CoverTriangles(r);
      glColor4f(r.fill.r, r.fill.g, r.fill.b, r.fill.a);
      if (!cover.empty()) {
        // Each pixel covered once: one blended pass.
        glDisable(GL_STENCIL_TEST);
        glBegin(GL_TRIANGLES);
        for (const auto& t : cover) {
          for (const Vec2& p : t) glVertex3d(p.x(), p.y(), r.z_m);
        }
        glEnd();
        continue;
      }
      // Any other polygon, by the even-odd rule. Pass 1: every fan triangle over a pixel flips its
      // stencil; odd coverage is inside.
      if (!stencil_cleared) {
        glClearStencil(0);
        glClear(GL_STENCIL_BUFFER_BIT);  // within the scissor: this view only
        stencil_cleared = true;
      }
      glEnable(GL_STENCIL_TEST);
      glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
      glStencilFunc(GL_ALWAYS, 0, 0xff);
      glStencilOp(GL_KEEP, GL_KEEP, GL_INVERT);
      fan(r);
      // Pass 2: colour the inside once and clear the stencil behind it.
      glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
      glStencilFunc(GL_NOTEQUAL, 0, 0xff);
      glStencilOp(GL_ZERO, GL_ZERO, GL_ZERO);
      fan(r);
    }
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glDepthMask(GL_TRUE);
    glDisable(GL_SCISSOR_TEST);
  }
};

namespace {

// The viewports of the layout in a w x h buffer, in OpenGL's convention (origin bottom left).
std::vector<mjrRect> LayoutRects(const RenderOptions& options, int w, int h) {
  std::vector<mjrRect> rects(options.layout == Layout::kSingle ? 1 : 2);
  switch (options.layout) {
    case Layout::kSingle:
      rects[0] = {0, 0, w, h};
      break;
    case Layout::kPictureInPicture: {
      rects[0] = {0, 0, w, h};
      const int iw = std::max(8, static_cast<int>(options.inset_fraction * w));
      const int ih = std::max(8, static_cast<int>(options.inset_fraction * h));
      const int margin = std::max(2, h / 60);
      rects[1] = {w - iw - margin, h - ih - margin, iw, ih};
      break;
    }
    case Layout::kSideBySide:
      rects[0] = {0, 0, w / 2, h};
      rects[1] = {w / 2, 0, w - w / 2, h};
      break;
  }
  return rects;
}

// The cameras of the layout, their viewports in the drawn scene (draw_w x draw_h) and in the frame.
std::vector<View> LayoutViews(const mjModel* model, const RenderOptions& options, int draw_w, int draw_h) {
  std::vector<CameraSpec> specs = {options.camera};
  if (options.layout != Layout::kSingle) specs.push_back(options.second_camera);
  std::vector<View> views;
  for (size_t i = 0; i < specs.size(); ++i) {
    View view;
    view.spec = specs[i];
    if (view.spec.kind != CameraSpec::Kind::kOverview) {
      view.body_id = mj_name2id(model, mjOBJ_BODY, view.spec.body.c_str());
      if (view.body_id < 0) {
        throw InputError("", 0, i == 0 ? "render.camera.body" : "render.second_camera.body",
                         "the model has no body named '" + view.spec.body + "'");
      }
    }
    views.push_back(view);
  }
  const std::vector<mjrRect> drawn = LayoutRects(options, draw_w, draw_h);
  const std::vector<mjrRect> frame = LayoutRects(options, options.width, options.height);
  for (size_t i = 0; i < views.size(); ++i) {
    views[i].rect = drawn[i];
    views[i].frame_rect = frame[i];
  }
  return views;
}

// The renderer's own copy of the model, with the offscreen size, field of view and quality asked for.
std::unique_ptr<mjModel, ModelDeleter> RenderModel(const mjModel* model, const RenderOptions& options, int draw_w,
                                                   int draw_h) {
  std::unique_ptr<mjModel, ModelDeleter> copy(mj_copyModel(nullptr, model));
  if (!copy) throw std::runtime_error("render: mj_copyModel failed");
  mjModel* rm = copy.get();
  rm->vis.global.offwidth = draw_w;
  rm->vis.global.offheight = draw_h;
  rm->vis.global.fovy = static_cast<float>(options.fovy_deg);
  rm->vis.quality.offsamples = SettingsFor(options.quality).samples;
  rm->vis.quality.shadowsize = kFullShadowSize;
  // MuJoCo draws a plane as a grid of size[2]-spaced quads (up to hundreds a side), lit per vertex:
  // with only directional lights a coarse grid looks the same and costs a third less a frame.
  bool all_directional = true;
  for (int l = 0; l < rm->nlight; ++l) all_directional = all_directional && rm->light_directional[l];
  for (int g = 0; g < rm->ngeom && all_directional; ++g) {
    if (rm->geom_type[g] != mjGEOM_PLANE) continue;
    mjtNum* size = rm->geom_size + 3 * g;
    size[2] = std::max(size[2], std::max(size[0], size[1]) / kPlaneGridQuads);
  }
  return copy;
}

}  // namespace

// The OSMesa context and MuJoCo's offscreen rendering context on it, checked to be what was asked for.
void Renderer::Impl::MakeContext() {
  // RGBA, 24-bit depth, 8-bit stencil (the region fill needs it), 8-bit accumulation.
  osmesa = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (osmesa == nullptr) throw std::runtime_error("render: OSMesaCreateContextExt failed");
  osmesa_buffer.assign(static_cast<size_t>(options.width) * options.height * 4, 0);
  if (!OSMesaMakeCurrent(osmesa, osmesa_buffer.data(), GL_UNSIGNED_BYTE, options.width, options.height)) {
    throw std::runtime_error("render: OSMesaMakeCurrent failed");
  }
  const int w = draw_width, h = draw_height;
  mjr_defaultContext(&con);
  // The text is drawn on the frame, after any supersampled scene is filtered down to it.
  mjr_makeContext(model.get(), &con, FontScaleFor(options.height));
  context_made = true;
  mjr_setBuffer(mjFB_OFFSCREEN, &con);
  if (con.currentBuffer != mjFB_OFFSCREEN || con.offWidth < w || con.offHeight < h) {
    throw std::runtime_error("render: MuJoCo's offscreen buffer is " + std::to_string(con.offWidth) + "x" +
                             std::to_string(con.offHeight) + ", not the " + std::to_string(w) + "x" +
                             std::to_string(h) + " asked for");
  }
  if (!quality.trilinear) {
    // MuJoCo samples textures trilinearly; on llvmpipe that is most of a textured ground's cost
    // (seen: 42 ms a 1280x720 frame against 19 ms with one mip level sampled bilinearly).
    for (int t = 0; t < con.ntexture; ++t) {
      const bool cube = con.textureType[t] == mjTEXTURE_SKYBOX;
      glBindTexture(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, con.texture[t]);
      glTexParameteri(cube ? GL_TEXTURE_CUBE_MAP : GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                      cube ? GL_LINEAR : GL_LINEAR_MIPMAP_NEAREST);
    }
  }
  GLint stencil_bits = 0;
  glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
  if (stencil_bits < 1) throw std::runtime_error("render: the offscreen framebuffer has no stencil");
  if (quality.supersample > 1.0) MakeFrameBuffer();
}

// Supersampled: a frame-sized colour buffer the scene is filtered into (glBlitFramebuffer,
// GL_LINEAR) and the text drawn on. At 1.5x a frame pixel's bilinear footprint spans 2x2 scene
// pixels, so every scene pixel counts towards one to four frame pixels.
void Renderer::Impl::MakeFrameBuffer() {
  glGenRenderbuffers(1, &frame_rbo);
  glBindRenderbuffer(GL_RENDERBUFFER, frame_rbo);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, options.width, options.height);
  glGenFramebuffers(1, &frame_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, frame_fbo);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, frame_rbo);
  const GLenum status = glCheckFramebufferStatus(GL_FRAMEBUFFER);
  mjr_setBuffer(mjFB_OFFSCREEN, &con);  // binds MuJoCo's buffer again
  if (status != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("render: the frame buffer is incomplete (status " + std::to_string(status) + ")");
  }
}

// The scene, with room for the model's geoms, MuJoCo's decor and the overlay, and its flags.
void Renderer::Impl::MakeScene() {
  const mjModel* rm = model.get();
  mjv_defaultScene(&scn);
  const int model_geoms = rm->ngeom + rm->nsite + kDecorGeomsPerBody * rm->nbody + kDecorGeomsExtra;
  mjv_makeScene(rm, &scn, model_geoms + options.max_overlay_geoms);
  scene_made = true;
  scn.flags[mjRND_SHADOW] = quality.shadows;
  scn.flags[mjRND_REFLECTION] = quality.reflections;
  scn.flags[mjRND_HAZE] = quality.haze;
  scn.flags[mjRND_SKYBOX] = 1;
  mjv_defaultOption(&opt);
}

Renderer::Renderer(const mjModel* model, const RenderOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  if (model == nullptr) throw std::invalid_argument("render: no model");
  std::string error;
  if (!options.IsValid(&error)) throw InputError("", 0, "render", error);
  m.options = options;
  m.quality = SettingsFor(options.quality);
  m.draw_width = static_cast<int>(std::lround(m.quality.supersample * options.width));
  m.draw_height = static_cast<int>(std::lround(m.quality.supersample * options.height));
  m.views = LayoutViews(model, options, m.draw_width, m.draw_height);
  plant::InstallMujocoErrorHandlers();  // MuJoCo errors throw plant::MujocoError (DEPENDENCIES trap 4)
  m.model = RenderModel(model, options, m.draw_width, m.draw_height);
  m.MakeContext();
  m.MakeScene();
  m.frame.width = options.width;
  m.frame.height = options.height;
  m.frame.rgb.assign(static_cast<size_t>(options.width) * options.height * 3, 0);
  m.bottom_up.assign(m.frame.rgb.size(), 0);
}

Renderer::~Renderer() = default;

const Image& Renderer::Render(mjData* data, const Overlay& overlay) {
  Impl& m = *impl_;
  m.MakeCurrent();
  mjr_setBuffer(mjFB_OFFSCREEN, &m.con);
  m.dropped = 0;
  for (size_t i = 0; i < m.views.size(); ++i) {
    View& view = m.views[i];
    double znear = 0.0, zfar = 0.0;
    mjvCamera cam = m.CameraFor(view, data, &znear, &zfar);
    m.SetClipPlanes(znear, zfar);
    if (i == 0) {
      mjv_updateScene(m.model.get(), data, &m.opt, nullptr, &cam, mjCAT_ALL, &m.scn);
      m.AddOverlayGeoms(overlay);
    } else {
      mjv_updateCamera(m.model.get(), data, &cam, &m.scn);
    }
    view.gl = mjv_averageCamera(&m.scn.camera[0], &m.scn.camera[1]);
    view.rendered = true;
    if (i > 0 && m.options.layout == Layout::kPictureInPicture) {
      const int b = std::max(1, m.draw_height / 360);  // a white frame around the inset
      mjr_rectangle({view.rect.left - b, view.rect.bottom - b, view.rect.width + 2 * b, view.rect.height + 2 * b},
                    1.0f, 1.0f, 1.0f, 1.0f);
    }
    mjr_render(view.rect, &m.scn, &m.con);
    m.DrawRegions(overlay.regions, view);
  }
  if (m.frame_fbo != 0) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, m.con.offFBO);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, m.frame_fbo);
    glBlitFramebuffer(0, 0, m.draw_width, m.draw_height, 0, 0, m.options.width, m.options.height,
                      GL_COLOR_BUFFER_BIT, GL_LINEAR);
    glBindFramebuffer(GL_FRAMEBUFFER, m.frame_fbo);
  }
  m.DrawText(overlay);
  m.ReadFrame();
  return m.frame;
}

// The views' names (when there are two) and the text block, on the frame.
void Renderer::Impl::DrawText(const Overlay& overlay) {
  if (views.size() > 1) {
    for (const View& view : views) {
      mjr_overlay(mjFONT_SHADOW, mjGRID_BOTTOMLEFT, view.frame_rect, ToString(view.spec.kind), nullptr, &con);
    }
  }
  if (overlay.text.empty()) return;
  std::string labels, values;
  for (const TextLine& line : overlay.text) {
    labels.append(labels.empty() ? "" : "\n").append(line.label);
    values.append(values.empty() ? "" : "\n").append(line.value);
  }
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, views[0].frame_rect, labels.c_str(), values.c_str(), &con);
}

// The frame into `frame`, top row first: from the frame buffer when supersampled, else through
// mjr_readPixels (which resolves the multisampled buffer first).
void Renderer::Impl::ReadFrame() {
  const mjrRect all{0, 0, options.width, options.height};
  if (frame_fbo != 0) {
    glReadBuffer(GL_COLOR_ATTACHMENT0);
    glReadPixels(0, 0, all.width, all.height, GL_RGB, GL_UNSIGNED_BYTE, bottom_up.data());
  } else {
    mjr_readPixels(bottom_up.data(), nullptr, all, &con);
  }
  const size_t row = static_cast<size_t>(options.width) * 3;
  for (int y = 0; y < options.height; ++y) {
    std::memcpy(frame.rgb.data() + y * row, bottom_up.data() + (options.height - 1 - y) * row, row);
  }
}

std::optional<Eigen::Vector2d> Renderer::ProjectToPixel(const Eigen::Vector3d& world_m, int view_index) const {
  if (view_index < 0 || view_index >= static_cast<int>(impl_->views.size())) return std::nullopt;
  const View& view = impl_->views[view_index];
  if (!view.rendered) return std::nullopt;
  const Eigen::Vector4d eye = view.ModelView() * world_m.homogeneous();
  if (-eye.z() <= view.gl.frustum_near) return std::nullopt;
  const Eigen::Vector4d clip = view.Projection() * eye;
  const Eigen::Vector2d ndc = clip.head<2>() / clip.w();
  // In the drawn scene's pixels, then in the frame's (the filter maps the one onto the other).
  const double x = view.rect.left + 0.5 * (ndc.x() + 1.0) * view.rect.width;
  const double y_up = view.rect.bottom + 0.5 * (ndc.y() + 1.0) * view.rect.height;
  const double sx = static_cast<double>(impl_->options.width) / impl_->draw_width;
  const double sy = static_cast<double>(impl_->options.height) / impl_->draw_height;
  return Eigen::Vector2d(sx * x, impl_->options.height - sy * y_up);
}

int Renderer::dropped_geoms() const { return impl_->dropped; }

}  // namespace autopath::render
