#include "render/video_recorder.h"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "core/progress.h"
#include "core/input_error.h"
#include "render/frame_renderer.h"
#include "render/render_model.h"
#include "sim/scene_builder.h"
#include "sim/simulation.h"

namespace gs::render {

namespace {

// Frames in flight beyond one per worker: absorb the jitter of ffmpeg's own work without making
// the physics wait.
constexpr int kSpareSlots = 2;
constexpr int kMaxGeom = 2000;

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

struct VideoRecorder::Slot {
  mjvScene scn;
  HudData hud;
  long index = 0;  // frame number
  explicit Slot(const mjModel* m) {
    mjv_defaultScene(&scn);
    mjv_makeScene(m, &scn, kMaxGeom);
  }
  ~Slot() { mjv_freeScene(&scn); }
};

VideoRecorder::VideoRecorder(const std::string& path, const RecorderOptions& opt)
    : opt_(opt), encoder_(path, opt.video.width, opt.video.height, opt.video.fps, opt.video.quality) {
}

VideoRecorder::~VideoRecorder() {
  stopThread();
  slots_.clear();
  if (model_) mj_deleteModel(model_);
  // encoder_'s destructor deletes the temporary file unless end(complete) finished it.
}

void VideoRecorder::begin(const Simulation& sim) {
  const VideoSettings& v = opt_.video;
  mjModel* visual = sim.compileVisualModel();
  model_ = makeRenderModel(visual, v.width, v.height, v.quality);
  mj_deleteModel(visual);
  capture_ = std::make_unique<SceneCapture>(model_, v.camera);
  totalFrames_ = std::max(1L, std::lround(sim.scenario().duration_s * opt_.video.fps));
  halfStep_ = 0.5 * model_->opt.timestep;
  const int workers = opt_.threaded ? std::max(1, opt_.workers) : 0;
  for (int i = 0; i < workers + kSpareSlots; ++i) {
    slots_.push_back(std::make_unique<Slot>(model_));
    free_.push_back(slots_.back().get());
  }
  wallStart_ = wallNow();
  if (opt_.threaded) {
    // One llvmpipe thread per context: the workers already keep the cores busy, and more
    // rasterizer threads than cores only add switching. A user's own setting wins.
    if (workers > 1) setenv("LP_NUM_THREADS", "1", 0);
    for (int i = 0; i < workers; ++i) threads_.emplace_back(&VideoRecorder::renderLoop, this);
  } else {
    try {
      inlineRenderer_ = std::make_unique<FrameRenderer>(model_, opt_.video.width, opt_.video.height,
                                                        opt_.video.quality);
      glName_ = inlineRenderer_->glName();
    } catch (const std::exception& e) {
      throw SimulationError(sim.time(), std::string("video: ") + e.what());
    }
  }
  capture(sim);  // frame 0: the settled machine at t = 0
}

void VideoRecorder::onStep(const Simulation& sim) {
  // Frame k shows the state at the physics step nearest to its video time k / fps.
  while (nextFrame_ < totalFrames_ && sim.time() >= nextFrame_ / opt_.video.fps - halfStep_) capture(sim);
}

void VideoRecorder::capture(const Simulation& sim) {
  Slot* s = nullptr;
  {
    std::unique_lock<std::mutex> lk(mu_);
    cv_.wait(lk, [&] { return !free_.empty() || renderError_ || !opt_.threaded; });
    if (renderError_) {
      lk.unlock();
      rethrowRenderError(sim.time());
    }
    s = free_.front();
    free_.pop_front();
  }
  const Signals& sig = sim.signals();
  double slip[kWheels];
  capture_->displaySlip(sig, slip);
  capture_->capture(sim.posedQpos(), slip, sig.in.blade_force_N, nextFrame_ == 0 ? 0.0 : 1.0 / opt_.video.fps, &s->scn);
  s->hud = hudData(sig, slip, opt_.title);
  s->hud.grade_pct = 100 * std::tan(terrainPitch(sim.scenario().terrain, sig.x_m));
  s->hud.event = sim.monitor().current(sim.time());
  s->index = nextFrame_++;
  if (opt_.threaded) {
    {
      std::lock_guard<std::mutex> lk(mu_);
      ready_.push_back(s);
    }
    cv_.notify_all();
  } else {
    try {
      renderSlot(*inlineRenderer_, *s);
    } catch (const std::exception& e) {
      free_.push_back(s);
      throw SimulationError(sim.time(), std::string("video: ") + e.what());
    }
    free_.push_back(s);
  }
  if (opt_.progress && nextFrame_ % 10 == 0) progressBar(false);
}

void VideoRecorder::renderSlot(FrameRenderer& r, Slot& s) {
  const std::vector<unsigned char>& image = r.render(&s.scn, &s.hud);
  if (opt_.threaded) {
    // Wait for this frame's turn: the encoder takes frames in video order.
    std::unique_lock<std::mutex> lk(mu_);
    cv_.wait(lk, [&] { return nextWrite_ == s.index || renderError_; });
    if (renderError_) return;
  }
  encoder_.write(image.data());
  ++written_;
  if (opt_.threaded) {
    std::lock_guard<std::mutex> lk(mu_);
    ++nextWrite_;
  }
}

void VideoRecorder::renderLoop() {
  try {
    // The GL context lives on this thread: it is created, used and destroyed here.
    FrameRenderer r(model_, opt_.video.width, opt_.video.height, opt_.video.quality);
    {
      std::lock_guard<std::mutex> lk(mu_);
      glName_ = r.glName();
    }
    for (;;) {
      Slot* s = nullptr;
      {
        std::unique_lock<std::mutex> lk(mu_);
        cv_.wait(lk, [&] { return !ready_.empty() || stop_; });
        if (ready_.empty()) break;  // stop_ and nothing left to draw
        s = ready_.front();
        ready_.pop_front();
      }
      renderSlot(r, *s);
      {
        std::lock_guard<std::mutex> lk(mu_);
        free_.push_back(s);
      }
      cv_.notify_all();
    }
  } catch (...) {
    std::lock_guard<std::mutex> lk(mu_);
    if (!renderError_) renderError_ = std::current_exception();
  }
  cv_.notify_all();
}

void VideoRecorder::rethrowRenderError(double t) {
  try {
    std::rethrow_exception(renderError_);
  } catch (const std::exception& e) {
    throw SimulationError(t, std::string("video: ") + e.what());
  }
}

void VideoRecorder::stopThread() {
  if (threads_.empty()) return;
  {
    std::lock_guard<std::mutex> lk(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

void VideoRecorder::end(const Simulation& sim, bool complete) {
  stopThread();  // draws what is queued, then returns
  inlineRenderer_.reset();
  if (opt_.progress) progressBar(true);
  if (!complete) {
    encoder_.abort();
    return;
  }
  if (renderError_) {
    encoder_.abort();
    rethrowRenderError(sim.time());
  }
  try {
    encoder_.finish();
  } catch (const std::exception& e) {
    throw SimulationError(sim.time(), e.what());
  }
}

void VideoRecorder::progressBar(bool final) {
  if (!isatty(STDERR_FILENO)) return;
  if (final) {
    clearProgress();
    return;
  }
  const long done = written_;
  const double el = wallNow() - wallStart_;
  const double fps = el > 0 ? done / el : 0;
  const double frac = double(done) / totalFrames_;
  char detail[64];
  std::snprintf(detail, sizeof detail, "frame %ld/%ld  %5.1f fps", done, totalFrames_, fps);
  drawProgress(frac, fps > 0 ? (totalFrames_ - done) / fps : -1.0, detail);
}

}  // namespace gs::render
