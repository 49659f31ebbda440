// OSMesa offscreen rendering (docs/envs.md, "Rendering and video"): libmujoco 2.2.2 links no GL library and
// resolves its GL entry points at run time, so we only create and bind a context before mjr_makeContext.
// Speed settings: shadow map 1024, no multisampling (shadows and multisampling dominate the
// software-rendering cost).
#include "render.hpp"

#include <algorithm>
#include <cstring>

#ifdef FINERL_HAVE_OSMESA
#include <GL/osmesa.h>
#endif

namespace finerl {

MujocoRenderer::~MujocoRenderer() {
  release();
}

void MujocoRenderer::release() {
#ifdef FINERL_HAVE_OSMESA
  if (ready_) {
    OSMesaMakeCurrent(ctx_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_);
    mjr_freeContext(&con_);
    mjv_freeScene(&scn_);
    ready_ = false;
  }
  if (ctx_) {
    OSMesaDestroyContext(ctx_);
    ctx_ = nullptr;
  }
#endif
}

bool MujocoRenderer::setup(mjModel* m, int width, int height) {
#ifdef FINERL_HAVE_OSMESA
  release();
  ctx_ = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!ctx_) return false;
  gl_buffer_.assign(static_cast<size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(ctx_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width, height)) return false;
  // Rendering-only model fields: the offscreen buffer size and quality (no effect on the physics).
  m->vis.global.offwidth = width;
  m->vis.global.offheight = height;
  m->vis.quality.shadowsize = 1024;
  m->vis.quality.offsamples = 0;
  mjv_defaultScene(&scn_);
  mjv_makeScene(m, &scn_, 1000);
  mjr_defaultContext(&con_);
  mjr_makeContext(m, &con_, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
  const int track = mj_name2id(m, mjOBJ_CAMERA, "track");
  if (track >= 0) {
    cam_.type = mjCAMERA_FIXED;
    cam_.fixedcamid = track;
  } else {
    cam_.type = mjCAMERA_TRACKING;
    cam_.trackbodyid = m->nbody > 1 ? 1 : 0;
    cam_.distance = 3.0 * m->stat.extent;
    cam_.elevation = -15.0;
    cam_.azimuth = 90.0;
  }
  width_ = width;
  height_ = height;
  ready_ = true;
  return true;
#else
  (void)m, (void)width, (void)height;
  return false;
#endif
}

bool MujocoRenderer::render(mjModel* m, mjData* d, int width, int height, Frame& out) {
#ifdef FINERL_HAVE_OSMESA
  if (width <= 0 || height <= 0) return false;
  if (!ready_ || width != width_ || height != height_) {
    if (!setup(m, width, height)) return false;
  } else if (!OSMesaMakeCurrent(ctx_, gl_buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    return false;
  }
  const mjrRect viewport = mjr_maxViewport(&con_);
  if (viewport.width != width || viewport.height != height) return false;  // GL limits smaller than requested
  mjv_updateScene(m, d, &opt_, nullptr, &cam_, mjCAT_ALL, &scn_);
  mjr_render(viewport, &scn_, &con_);
  const size_t row = static_cast<size_t>(width) * 3;
  bottom_up_.resize(row * height);
  mjr_readPixels(bottom_up_.data(), nullptr, viewport, &con_);
  out.width = width;
  out.height = height;
  out.rgb.resize(row * height);
  for (int y = 0; y < height; ++y)  // GL rows are bottom-up; Frame rows top to bottom
    std::memcpy(out.rgb.data() + row * y, bottom_up_.data() + row * (height - 1 - y), row);
  return true;
#else
  (void)m, (void)d, (void)width, (void)height, (void)out;
  return false;
#endif
}

}  // namespace finerl
