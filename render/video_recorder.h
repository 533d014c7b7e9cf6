#pragma once
// The video recorder: a StepObserver that captures a frame whenever the simulation passes the
// next frame's video time (k / fps, to the nearest physics step) and renders and encodes it on
// render threads, so physics and rendering overlap. Capturing copies the scene (mjv_updateScene)
// and the HUD values; the simulation is only read, so the physics and the CSV are the same with
// and without a video. Frames are rendered by one or more workers, each with its own GL context,
// and written to ffmpeg strictly in order.
#include <atomic>
#include <condition_variable>
#include <exception>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <deque>
#include <vector>

#include "render/hud.h"
#include "render/scene_capture.h"
#include "render/video_encoder.h"
#include "render/video_settings.h"
#include "sim/runner.h"

namespace gs::render {

class FrameRenderer;

struct RecorderOptions {
  VideoSettings video;
  std::string title;      // shown top right (scenario name)
  bool progress = false;  // progress bar on stderr (when it is a terminal)
  bool threaded = true;   // render on worker threads (false: inline on the physics thread)
  int workers = 2;        // render threads when threaded; llvmpipe renders most of a frame on
                          // the calling thread, so two contexts on two cores beat one
};

class VideoRecorder : public StepObserver {
 public:
  // Opens the output (throws FlagError("--video") when it cannot be written) and starts ffmpeg.
  VideoRecorder(const std::string& path, const RecorderOptions& opt);
  ~VideoRecorder() override;

  void begin(const Simulation& sim) override;
  void onStep(const Simulation& sim) override;
  void end(const Simulation& sim, bool complete) override;  // complete: finish the MP4, else delete it

  long framesWritten() const { return written_; }
  std::string glName() const { return glName_; }

 private:
  struct Slot;
  void capture(const Simulation& sim);
  void renderLoop();
  void renderSlot(FrameRenderer& r, Slot& s);
  void stopThread();
  void rethrowRenderError(double t);
  void progressBar(bool final);

  RecorderOptions opt_;
  VideoEncoder encoder_;
  mjModel* model_ = nullptr;  // makeRenderModel() of the visual model, for the captures (physics thread)
  std::unique_ptr<SceneCapture> capture_;
  long nextFrame_ = 0, totalFrames_ = 0;
  double halfStep_ = 0;

  std::vector<std::unique_ptr<Slot>> slots_;
  std::deque<Slot*> free_, ready_;
  std::mutex mu_;
  std::condition_variable cv_;
  bool stop_ = false;
  std::vector<std::thread> threads_;
  long nextWrite_ = 0;  // frame index the encoder takes next (workers finish out of order)
  std::exception_ptr renderError_;
  std::atomic<long> written_{0};
  std::string glName_;
  std::unique_ptr<FrameRenderer> inlineRenderer_;
  double wallStart_ = 0;
};

}  // namespace gs::render
