#pragma once
// Offscreen rendering of a MuJoCo model with OSMesa (software GL; no display, no GPU). Internal to the env
// layer.
#include <mujoco/mujoco.h>

#include <vector>

#include "finerl/env/env.hpp"

struct osmesa_context;  // OSMesaContext, from <GL/osmesa.h>

namespace finerl {

class MujocoRenderer {
 public:
  MujocoRenderer() = default;
  ~MujocoRenderer();
  MujocoRenderer(const MujocoRenderer&) = delete;
  MujocoRenderer& operator=(const MujocoRenderer&) = delete;
  // Renders the current state through the model's "track" camera (else a camera tracking body 1); rows of
  // `out` top to bottom. Returns false when no GL context can be created (finerl built without OSMesa).
  bool render(mjModel* m, mjData* d, int width, int height, Frame& out);

 private:
  bool setup(mjModel* m, int width, int height);
  void release();

  osmesa_context* ctx_ = nullptr;
  std::vector<unsigned char> gl_buffer_;  // OSMesa's default framebuffer (MuJoCo renders into its own FBO)
  std::vector<unsigned char> bottom_up_;
  mjvScene scn_{};
  mjrContext con_{};
  mjvCamera cam_{};
  mjvOption opt_{};
  bool ready_ = false;
  int width_ = 0, height_ = 0;
};

}  // namespace finerl
