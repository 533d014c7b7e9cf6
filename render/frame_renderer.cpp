#include "render/frame_renderer.h"


#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "render/render_model.h"

namespace gs::render {

namespace {

// MuJoCo's font scales come in steps of 50 %; 100 % at 720p keeps the HUD to a quarter of the
// frame height, and it grows with the frame so the layout is the same at every size. MuJoCo 2.2.2
// has no font below 100 % (it takes 50 as 100), so a frame under 720 lines gets its HUD drawn
// `hudScale` times larger over a copy of the scene blown up by pixel repetition, then averaged
// back down: the scene's pixels come back exactly, the HUD at the frame's proportions.
int fontScaleFor(int height) {
  const int s = int(100.0 * height / 720.0 / 50.0 + 0.5) * 50;
  return std::clamp(s, 100, 300);
}

int hudScaleFor(int height) { return height >= 720 ? 1 : std::min(4, (720 + height - 1) / height); }

}  // namespace

FrameRenderer::FrameRenderer(const mjModel* m, int width, int height, Quality quality)
    : gl_(makeOsMesaContext()), w_(width), h_(height), k_(hudScaleFor(height)), preset_(presetFor(quality)),
      raw_(size_t(width) * height * 3), image_(raw_.size()), aa_(preset_.fxaa ? raw_.size() : 0),
      big_(k_ > 1 ? raw_.size() * k_ * k_ : 0) {
  // The offscreen buffer size and shadow settings are read from the model when
  // the context is made; a private copy keeps the simulation's model untouched.
  model_ = makeRenderModel(m, width * k_, height * k_, quality);
  mjr_defaultContext(&con_);
  mjr_makeContext(model_, &con_, fontScaleFor(height * k_));
  mjr_setBuffer(mjFB_OFFSCREEN, &con_);
  if (con_.currentBuffer != mjFB_OFFSCREEN || con_.offWidth < width * k_ || con_.offHeight < height * k_) {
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
  if (hud && k_ > 1) {
    drawHudScaled(vp, *hud);
  } else {
    if (hud) drawHud(&con_, vp, *hud);
    mjr_readPixels(raw_.data(), nullptr, vp, &con_);
  }
  // OpenGL rows come out bottom-up; images and video want them top-down.
  const size_t row = size_t(w_) * 3;
  for (int y = 0; y < h_; ++y) std::memcpy(&image_[y * row], &raw_[(h_ - 1 - y) * row], row);
  return image_;
}

void FrameRenderer::drawHudScaled(mjrRect vp, const HudData& hud) {
  const int k = k_, W = w_ * k, H = h_ * k;
  mjr_readPixels(raw_.data(), nullptr, vp, &con_);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) std::memcpy(&big_[(size_t(y) * W + x) * 3], &raw_[(size_t(y / k) * w_ + x / k) * 3], 3);
  const mjrRect big = {0, 0, W, H};
  mjr_drawPixels(big_.data(), nullptr, big, &con_);
  drawHud(&con_, big, hud);
  mjr_readPixels(big_.data(), nullptr, big, &con_);
  // Box filter: where no HUD was drawn, k x k equal pixels average to the scene's own pixel.
  const int n = k * k;
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x)
      for (int c = 0; c < 3; ++c) {
        int sum = 0;
        for (int dy = 0; dy < k; ++dy)
          for (int dx = 0; dx < k; ++dx) sum += big_[(size_t(y * k + dy) * W + x * k + dx) * 3 + c];
        raw_[(size_t(y) * w_ + x) * 3 + c] = static_cast<unsigned char>((sum + n / 2) / n);
      }
}

}  // namespace gs::render
