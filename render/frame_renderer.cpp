#include "render/frame_renderer.h"


#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "render/render_model.h"

namespace gs::render {

namespace {

// MuJoCo's font scales come in steps of 50 %; 100 % at 720p keeps the HUD to a third of the
// frame height, and it grows with the frame so the layout is the same at every size.
int fontScaleFor(int height) {
  const int s = int(100.0 * height / 720.0 / 50.0 + 0.5) * 50;
  return std::clamp(s, 50, 300);
}

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, int width, int height, Quality quality)
    : gl_(makeOsMesaContext()), w_(width), h_(height), preset_(presetFor(quality)),
      raw_(size_t(width) * height * 3), image_(raw_.size()), aa_(preset_.fxaa ? raw_.size() : 0) {
  // The offscreen buffer size and shadow settings are read from the model when
  // the context is made; a private copy keeps the simulation's model untouched.
  model_ = makeRenderModel(m, width, height, quality);
  mjr_defaultContext(&con_);
  mjr_makeContext(model_, &con_, fontScaleFor(height));
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < width || con_.offHeight < height) {
    mjr_freeContext(&con_);
    mj_deleteModel(model_);
    throw std::runtime_error("render: the offscreen framebuffer is not available");
  }
}

FrameRenderer::~FrameRenderer() {
  mjr_freeContext(&con_);
  mj_deleteModel(model_);
}

const std::vector<unsigned char>& FrameRenderer::render(mjvScene* scn, const HudData* hud) {
  const mjrRect vp = {0, 0, w_, h_};
  gl_->makeCurrent();
  scn->flags[mjRND_SHADOW] = preset_.shadows;
  scn->flags[mjRND_REFLECTION] = preset_.reflections;
  scn->flags[mjRND_SKYBOX] = 1;
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  mjr_render(vp, scn, &con_);
  if (preset_.fxaa) {
    // Anti-alias the scene alone and put it back, so the HUD's text stays crisp.
    mjr_readPixels(raw_.data(), nullptr, vp, &con_);
    fxaa_.apply(raw_.data(), aa_.data(), w_, h_);
    mjr_drawPixels(aa_.data(), nullptr, vp, &con_);
  }
  if (hud) drawHud(&con_, vp, *hud);
  mjr_readPixels(raw_.data(), nullptr, vp, &con_);
  // OpenGL rows come out bottom-up; images and video want them top-down.
  const size_t row = size_t(w_) * 3;
  for (int y = 0; y < h_; ++y) std::memcpy(&image_[y * row], &raw_[(h_ - 1 - y) * row], row);
  return image_;
}

}  // namespace gs::render
