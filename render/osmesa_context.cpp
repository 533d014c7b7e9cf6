// OSMesa context: MuJoCo renders into its own offscreen framebuffer object (mjFB_OFFSCREEN), so
// the OSMesa window buffer only has to exist; it is kept tiny.
#include <GL/osmesa.h>

#include <stdexcept>
#include <vector>

#include "render/gl_context.h"

namespace gs::render {

namespace {

class OsMesaContext : public GlContext {
 public:
  OsMesaContext() : buffer_(kSide * kSide * 4) {
    // RGBA, 24-bit depth, 8-bit stencil, no accumulation buffer (as MuJoCo's record.cc).
    ctx_ = OSMesaCreateContextExt(GL_RGBA, 24, 8, 8, nullptr);
    if (!ctx_) throw std::runtime_error("OSMesa: cannot create a context");
    if (!OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide)) {
      OSMesaDestroyContext(ctx_);
      throw std::runtime_error("OSMesa: cannot make the context current");
    }
  }
  ~OsMesaContext() override { OSMesaDestroyContext(ctx_); }
  void makeCurrent() override {
    if (OSMesaGetCurrentContext() != ctx_ && !OSMesaMakeCurrent(ctx_, buffer_.data(), GL_UNSIGNED_BYTE, kSide, kSide))
      throw std::runtime_error("OSMesa: cannot make the context current");
  }
  std::string name() const override {
    const char* r = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
    return std::string("osmesa (") + (r ? r : "?") + ")";
  }

 private:
  static constexpr int kSide = 16;
  OSMesaContext ctx_ = nullptr;
  std::vector<unsigned char> buffer_;
};

}  // namespace

std::unique_ptr<GlContext> makeOsMesaContext() { return std::make_unique<OsMesaContext>(); }

}  // namespace gs::render
