#pragma once
// Turns a captured scene into an RGB image: MuJoCo's renderer on a headless GL context, with the
// quality preset's shadows, reflections and anti-aliasing (FXAA), and the HUD drawn on top.
// Everything here runs on the thread that constructed the renderer (the GL context's thread).
#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "render/fxaa.h"
#include "render/gl_context.h"
#include "render/hud.h"
#include "render/video_settings.h"

namespace gs::render {

class FrameRenderer {
 public:
  // Creates the GL context (current on this thread) and uploads the model's meshes and textures.
  // m: the visual model (Simulation::compileVisualModel) or a render model made from it.
  FrameRenderer(const mjModel* m, int width, int height, Quality quality);
  ~FrameRenderer();
  FrameRenderer(const FrameRenderer&) = delete;
  FrameRenderer& operator=(const FrameRenderer&) = delete;

  // Renders `scn` (+ the HUD unless hud is null) and returns width*height*3 bytes, rows top-down.
  const std::vector<unsigned char>& render(mjvScene* scn, const HudData* hud);

  // The renderer's model copy: fill scenes for render() with mjv_updateScene on this model.
  const mjModel* model() const { return model_; }
  int width() const { return w_; }
  int height() const { return h_; }
  std::string glName() const { return gl_->name(); }

 private:
  void drawHudScaled(mjrRect vp, const HudData& hud);  // frames under 720 lines (see the .cpp)

  std::unique_ptr<GlContext> gl_;
  mjModel* model_ = nullptr;  // makeRenderModel() copy; never stepped
  mjrContext con_;
  int w_, h_;
  int k_;  // HUD drawing scale (1 at >= 720 lines)
  QualityPreset preset_;
  std::vector<unsigned char> raw_, image_, aa_, big_;
  Fxaa fxaa_;
};

}  // namespace gs::render
