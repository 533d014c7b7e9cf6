#pragma once
// A headless OpenGL context for MuJoCo's renderer. OSMesa (software, llvmpipe) needs no display
// and no GPU, so it works on every build machine and in CI; it is the default and the fallback.
// The context is current on the thread that created it: create it on the thread that renders.
#include <memory>
#include <string>

namespace gs::render {

class GlContext {
 public:
  virtual ~GlContext() = default;
  virtual std::string name() const = 0;  // "osmesa (llvmpipe ...)", for logs and reports
  // Makes this context current on the calling thread again (another renderer on the same thread
  // may have made its own current since).
  virtual void makeCurrent() = 0;
};

// Creates an OSMesa context and makes it current on the calling thread; throws std::runtime_error
// when OSMesa is unusable (the message says why).
std::unique_ptr<GlContext> makeOsMesaContext();

}  // namespace gs::render
