// Offscreen rendering of a MuJoCo scene on the CPU: OSMesa (Mesa's llvmpipe) gives the OpenGL
// context, MuJoCo's own renderer draws into its offscreen framebuffer, and the overlay is added on
// top (shared/DEPENDENCIES.md, trap 5, for the call order).
//
// The renderer works on its own copy of the model (mj_copyModel), so it can size the offscreen
// buffer to the requested frame (vis.global.offwidth/offheight), choose multisampling and set the
// clip planes per camera without touching the simulation's model. It only reads the mjData it is
// handed (mjv_updateScene takes a non-const pointer but changes no state; tests check that a run
// with video gives the same trajectory as one without).
//
// Overlay primitives: polylines and points are mjvGeom user geoms appended to the mjvScene after
// mjv_updateScene (flat boxes and spheres, lit and depth-tested like the model's geoms); filled
// regions are drawn after mjr_render with fixed-function OpenGL into the same framebuffer, using
// the same camera and depth buffer. Bands (lanes, corridors) and convex polygons (the sensor cone)
// go as triangles covering each pixel once (CoverTriangles), in one blended pass; any other polygon
// is filled by the even-odd rule without triangulating it: a stencil pass with GL_INVERT over its
// fan, then a blended pass over the marked pixels. The text block is mjr_overlay in the frame's
// top-left corner.
//
// Quality (render_options.h): kFull multisamples MuJoCo's offscreen buffer; kReview draws the scene
// into a buffer 1.5 times the frame's width and height and filters it down into a frame-sized one
// (glBlitFramebuffer, GL_LINEAR), on which the text is then drawn at the frame's own font size, so
// that it stays as sharp as in the other qualities; ProjectToPixel maps the one onto the other.
//
// Speed on llvmpipe (tests/render/render_bench.cc): the renderer coarsens its copy's plane grids
// when every light is directional (same look), and in kReview and kFast samples textures from one
// mip level instead of trilinearly. What costs, measured at 1280x720 on the demo road, each factor
// against its neighbour in the same run (2 cores, loaded; CPU time a frame, rendering only):
//   kFull 4x multisampling           x3 the frame (llvmpipe depth-tests, blends, writes each sample);
//                                    its resolve in mjr_readPixels about 20 ms of wall time
//   kFull shadows                    ~25% (a 4096^2 depth pass and a second lit pass of every geom);
//                                    a 1024^2 map saves only ~7%
//   kFull reflections                ~20% (the scene again, mirrored, where the floor shows)
//   skybox                           ~10%; haze ~1%
//   trilinear against one mip level  ~15% of kReview (10 ms at 1920x1080)
//   kReview's 1.5x supersampling     x2.3 of kFast's drawing, plus ~8 ms for the filter blit
//   read-back (glReadPixels), flip   ~1 ms; the encoder's RGB to YUV conversion (sws_scale) 1.8 ms
//   LP_NUM_THREADS (0, 1, 2, 4)      no difference in CPU time or, on the loaded machine, in wall
//                                    time (llvmpipe takes one thread a core by default)
//   GALLIUM_DRIVER=softpipe          8x llvmpipe's CPU time; llvmpipe is what Debian 12's
//                                    libOSMesa (Mesa 22.3, linked to LLVM 15) picks by default
// So kFull stays several times kReview: its multisampling alone triples an aliased frame.
//
// Not thread-safe; one Renderer per thread. Several Renderers may live in one thread: each makes
// its OSMesa context current before drawing.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "render/image.h"
#include "render/overlay.h"
#include "render/render_options.h"

namespace autopath::render {

class Renderer {
 public:
  // Throws InputError (key "render...") for invalid options or a camera body the model does not
  // have; std::runtime_error if OSMesa or MuJoCo's renderer cannot be set up.
  Renderer(const mjModel* model, const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Renders `data` (a state of the model given to the constructor) with `overlay`. The returned
  // image stays valid until the next Render.
  const Image& Render(mjData* data, const Overlay& overlay);

  // Where `world_m` appears in view `view` (0: options.camera, 1: options.second_camera) of the last
  // Render: x from the frame's left edge, y from its top edge, in pixels (pixel (i, j) covers
  // [i, i+1) x [j, j+1)). nullopt before the first Render, for an unknown view, or for a point not
  // in front of the camera.
  std::optional<Eigen::Vector2d> ProjectToPixel(const Eigen::Vector3d& world_m, int view = 0) const;

  // Overlay primitives left out of the last frame because the scene was full (max_overlay_geoms).
  int dropped_geoms() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace autopath::render
