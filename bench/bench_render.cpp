// Video speed at 1280x720 on OSMesa (llvmpipe), both quality presets:
//  - BM_RenderFrame: one frame rendered and read back (no physics, no encoding);
//  - BM_VideoEndToEnd: a 4 s run with the recorder, physics + capture + render + ffmpeg, with 1
//    or 2 render threads (`grader-sim run --video` uses 2); "video_fps" is frames per wall second.
// Targets (2 cores): draft >= 30 fps; high: a 25 s, 30 fps video (750 frames) in <= 60 s wall,
// i.e. >= 12.5 fps end to end. "cpu_ms_per_frame" (all threads + ffmpeg) is the load-independent
// figure: on an idle 2-core machine wall time per frame is at best half of it.
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>

#include "render/frame_renderer.h"
#include "render/fxaa.h"
#include "render/scene_capture.h"
#include "render/video_recorder.h"
#include "scenario/scenario.h"
#include "sim/runner.h"
#include "sim/simulation.h"

namespace {

gs::Scenario videoScenario(double duration) {
  const std::string path = "/tmp/grader_sim_bench_render_scenario.xml";
  std::ofstream(path) << "<scenario name=\"bench_render\" duration=\"" << duration << R"(">
    <terrain type="flat" surface="dry_clay_loam"/>
    <schedule><at t="0" gear="3" throttle="60"/></schedule></scenario>)";
  return gs::loadScenario(path, GRADER_SIM_MODELS_DIR);
}

gs::render::Quality quality(const benchmark::State& state) {
  return state.range(0) ? gs::render::Quality::High : gs::render::Quality::Draft;
}

void BM_RenderFrame(benchmark::State& state) {
  gs::Simulation sim(videoScenario(10), GRADER_SIM_MODELS_DIR);
  sim.settle();
  while (sim.time() < 2.0) sim.step();
  mjModel* visual = sim.compileVisualModel();
  gs::render::FrameRenderer r(visual, 1280, 720, quality(state));
  mj_deleteModel(visual);
  gs::render::SceneCapture cap(r.model(), "chase");
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(r.model(), &scn, 2000);
  double slip[6];
  cap.displaySlip(sim.signals(), slip);
  const gs::render::HudData hud = gs::render::hudData(sim.signals(), slip, "bench");
  for (auto _ : state) {
    cap.capture(sim.posedQpos(), slip, 0, 1.0 / 30, &scn);
    benchmark::DoNotOptimize(r.render(&scn, &hud).data());
  }
  mjv_freeScene(&scn);
  state.counters["frames_per_s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(gs::render::toString(quality(state)));
}
BENCHMARK(BM_RenderFrame)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();

// The high preset's anti-aliasing alone (render/fxaa.h) on a rendered 1280x720 frame.
void BM_Fxaa(benchmark::State& state) {
  gs::Simulation sim(videoScenario(10), GRADER_SIM_MODELS_DIR);
  sim.settle();
  mjModel* visual = sim.compileVisualModel();
  gs::render::FrameRenderer r(visual, 1280, 720, gs::render::Quality::Draft);
  mj_deleteModel(visual);
  gs::render::SceneCapture cap(r.model(), "chase");
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(r.model(), &scn, 2000);
  const double slip[6] = {};
  cap.capture(sim.posedQpos(), slip, 0, 1.0 / 30, &scn);
  const std::vector<unsigned char> in = r.render(&scn, nullptr);
  mjv_freeScene(&scn);
  std::vector<unsigned char> out(in.size());
  gs::render::Fxaa f;
  for (auto _ : state) {
    f.apply(in.data(), out.data(), 1280, 720);
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_Fxaa)->Unit(benchmark::kMillisecond);

// CPU seconds used so far by this process and its finished children (ffmpeg): unlike wall time
// it hardly depends on what else runs on the machine.
double cpuSeconds() {
  double s = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    s += u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return s;
}

void BM_VideoEndToEnd(benchmark::State& state) {
  const gs::Scenario sc = videoScenario(4.0);
  long frames = 0;
  double wall = 0;
  const double cpu0 = cpuSeconds();
  for (auto _ : state) {
    gs::render::RecorderOptions o;
    o.video.quality = quality(state);
    o.workers = int(state.range(1));
    o.title = "bench";
    const auto t0 = std::chrono::steady_clock::now();
    {
      gs::render::VideoRecorder rec("/tmp/grader_sim_bench_render.mp4", o);
      gs::RunOptions opt;
      opt.out_dir = "/tmp/grader_sim_bench_render_out";
      opt.observers.push_back(&rec);
      gs::runScenario(sc, GRADER_SIM_MODELS_DIR, opt);
      frames += rec.framesWritten();
    }
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  std::remove("/tmp/grader_sim_bench_render.mp4");
  state.counters["cpu_ms_per_frame"] = 1e3 * (cpuSeconds() - cpu0) / frames;
  state.counters["video_fps"] = frames / wall;
  state.counters["s_per_25s_video"] = 750.0 / (frames / wall);
  state.SetLabel(std::string(gs::render::toString(quality(state))) + ", " + std::to_string(state.range(1)) +
                 " render thread(s)");
}
// Args: quality (0 draft, 1 high), render worker threads.
BENCHMARK(BM_VideoEndToEnd)->Args({0, 1})->Args({0, 2})->Args({1, 1})->Args({1, 2})
    ->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

}  // namespace
