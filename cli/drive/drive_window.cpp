#include "cli/drive/drive_window.h"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <deque>
#include <memory>

#include "core/input_error.h"
#include "core/stop_signal.h"
#include "cli/drive/png_writer.h"
#include "render/flag_error.h"
#include "render/hud.h"
#include "render/render_model.h"
#include "render/scene_capture.h"
#include "sim/runner.h"
#include "sim/scene_builder.h"
#include "sim/simulation.h"

namespace gs::drive {

namespace {

constexpr double kFrameS = 1.0 / 30;  // one frame; at speed 0 also the simulated time per frame
constexpr int kMaxGeom = 2000;
// The C key cycles these: the video's built-in cameras and the model's own (render/camera.h).
const char* const kCameras[] = {"chase", "chase_level", "front", "side", "top", "wheel", "track_side", "track_iso", "track_front"};
constexpr int kNumCameras = sizeof kCameras / sizeof kCameras[0];

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

int glfwKey(const char* name) {
  static const struct {
    const char* name;
    int code;
  } t[] = {{"up", GLFW_KEY_UP},       {"down", GLFW_KEY_DOWN},   {"left", GLFW_KEY_LEFT},
           {"right", GLFW_KEY_RIGHT}, {"space", GLFW_KEY_SPACE}, {"escape", GLFW_KEY_ESCAPE},
           {"f1", GLFW_KEY_F1}};
  for (const auto& k : t)
    if (!std::strcmp(name, k.name)) return k.code;
  return GLFW_KEY_A + (name[0] - 'a');  // the single letters
}

// Key presses from the keyboard, queued by GLFW's callback and taken by the loop.
struct LiveKeys {
  std::deque<KeyEvent> q;
};

void onKey(GLFWwindow* w, int code, int, int action, int) {
  if (action == GLFW_REPEAT) return;
  auto* live = static_cast<LiveKeys*>(glfwGetWindowUserPointer(w));
  for (const KeyName& k : keyNames())
    if (glfwKey(k.name) == code) {
      live->q.push_back({0.0, k.key, action == GLFW_PRESS});
      return;
    }
}

std::string glfwError() {
  const char* d = nullptr;
  glfwGetError(&d);
  return d ? d : "unknown GLFW error";
}

// GLFW and one window with its GL context current on this thread.
class Window {
 public:
  Window(int w, int h, const std::string& title) {
    if (!glfwInit())
      throw render::FlagError("drive", "cannot open a window (" + glfwError() +
                                           "; run it on a desktop, or headless under xvfb-run)");
    glfwWindowHint(GLFW_SAMPLES, 0);  // llvmpipe rasterizes every sample (render_model.cpp)
    glfwWindowHint(GLFW_DOUBLEBUFFER, GLFW_TRUE);
    win_ = glfwCreateWindow(w, h, title.c_str(), nullptr, nullptr);
    if (!win_) {
      const std::string e = glfwError();
      glfwTerminate();
      throw render::FlagError("drive", "cannot open a window (" + e + ")");
    }
    glfwMakeContextCurrent(win_);
    glfwSwapInterval(1);
  }
  ~Window() {
    glfwDestroyWindow(win_);
    glfwTerminate();
  }
  GLFWwindow* get() const { return win_; }

 private:
  GLFWwindow* win_ = nullptr;
};

// MuJoCo's font scales come in 50 % steps; 100 % at 720p, as the video's (frame_renderer.cpp).
int fontScaleFor(int height) { return std::clamp(int(100.0 * height / 720.0 / 50.0 + 0.5) * 50, 50, 300); }

}  // namespace

nlohmann::json drive(const Scenario& sc, const std::string& modelsDir, const DriveOptions& opt) {
  Simulation sim(sc, modelsDir);  // input errors before the window opens or a file is written
  std::unique_ptr<mjModel, void (*)(mjModel*)> visual(sim.compileVisualModel(), mj_deleteModel);
  Window win(opt.width, opt.height, "grader-sim drive: " + sc.name);
  LiveKeys live;
  glfwSetWindowUserPointer(win.get(), &live);
  glfwSetKeyCallback(win.get(), onKey);

  const render::QualityPreset preset = render::presetFor(opt.quality);
  mjModel* rm = render::makeRenderModel(visual.get(), opt.width, opt.height, opt.quality);
  visual.reset();
  mjvScene scn;
  mjv_defaultScene(&scn);
  mjv_makeScene(rm, &scn, kMaxGeom);
  mjrContext con;
  mjr_defaultContext(&con);
  mjr_makeContext(rm, &con, fontScaleFor(opt.height));
  struct Cleanup {
    mjModel* m;
    mjvScene* s;
    mjrContext* c;
    ~Cleanup() {
      mjr_freeContext(c);
      mjv_freeScene(s);
      mj_deleteModel(m);
    }
  } cleanup{rm, &scn, &con};
  int cam = 0;
  while (cam < kNumCameras - 1 && opt.camera != kCameras[cam]) ++cam;
  auto capture = std::make_unique<render::SceneCapture>(rm, opt.camera);

  RunOptions ro;
  ro.out_dir = opt.out_dir;
  RunLog log(sim, ro);
  DriveControls ctl;
  const double dt = sim.model()->opt.timestep, eps = 1e-6 * dt;
  bool quit = false, paused = false, help = opt.help, shotDone = opt.screenshot.empty(), firstFrame = true;
  std::size_t nextKey = 0;
  // Real-time pacing: the simulated clock follows the wall clock from an anchor, re-anchored
  // whenever the machine falls behind, so a slow machine runs scaled rather than in bursts.
  double wall0 = 0, sim0 = 0, rateWall = 0, rateSim = 0, rtf = 0;
  std::string keysCol, actionsCol;
  helpColumns(keysCol, actionsCol);

  auto handle = [&](const KeyEvent& e) {
    if (!e.down) {
      ctl.release(e.key);
      return;
    }
    switch (e.key) {
      case Key::Quit: quit = true; break;
      case Key::Pause: paused = !paused; break;
      case Key::Help: help = !help; break;
      case Key::Camera:
        cam = (cam + 1) % kNumCameras;
        capture = std::make_unique<render::SceneCapture>(rm, kCameras[cam]);
        firstFrame = true;
        break;
      default: ctl.press(e.key, sim.currentInputs());
    }
  };

  // Ctrl-C in the terminal or SIGTERM ends the drive at the end of a step, its files written
  // with "complete": false, "terminated" (exit 128 + signal); Esc and the window's close are
  // the normal end.
  installStopHandlers();
  try {
    sim.settle();
    log.begin(sim);
    wall0 = rateWall = wallNow();
    while (!quit) {
      glfwPollEvents();
      if (glfwWindowShouldClose(win.get()) || stopRequested()) quit = true;
      while (!live.q.empty()) {
        handle(live.q.front());
        live.q.pop_front();
      }
      const double frameStart = wallNow();
      if (paused) {
        wall0 = frameStart;
        sim0 = sim.time();
      } else {
        const double target = opt.speed > 0 ? sim0 + (frameStart - wall0) * opt.speed : sim.time() + kFrameS;
        while (!quit && !paused && sim.time() < target - eps) {
          while (nextKey < opt.keys.size() && opt.keys[nextKey].t_s <= sim.time() + eps) handle(opt.keys[nextKey++]);
          if (opt.exit_at >= 0 && sim.time() >= opt.exit_at - eps) quit = true;
          if (stopRequested()) quit = true;
          if (quit || paused) break;
          ctl.update(dt, sim.currentInputs());
          sim.overrideInputs(ctl.override());
          sim.step();
          log.onStep(sim);
          if (opt.speed > 0 && wallNow() - frameStart > kFrameS) {  // behind: run scaled
            wall0 = wallNow();
            sim0 = sim.time();
            break;
          }
        }
      }
      if (opt.exit_at >= 0 && sim.time() >= opt.exit_at - eps) quit = true;

      // The real-time factor over about a second, for the title line.
      if (frameStart - rateWall > 1.0) {
        rtf = (sim.time() - rateSim) / (frameStart - rateWall);
        rateWall = frameStart;
        rateSim = sim.time();
      }
      int fw = 0, fh = 0;
      glfwGetFramebufferSize(win.get(), &fw, &fh);
      const mjrRect vp = {0, 0, fw, fh};
      const Signals& sig = sim.signals();
      double slip[kWheels];
      capture->displaySlip(sig, slip);
      capture->capture(sim.posedQpos(), slip, sig.in.blade_force_N, firstFrame ? 0.0 : kFrameS, &scn);
      firstFrame = false;
      scn.flags[mjRND_SHADOW] = preset.shadows;
      scn.flags[mjRND_REFLECTION] = preset.reflections;
      scn.flags[mjRND_SKYBOX] = 1;
      mjr_setBuffer(mjFB_WINDOW, &con);
      mjr_render(vp, &scn, &con);
      char rate[32] = "";
      if (paused) std::snprintf(rate, sizeof rate, "PAUSED");
      else if (rtf > 0) std::snprintf(rate, sizeof rate, "%.2fx real time", rtf);
      char title[160];
      std::snprintf(title, sizeof title, "%s  |  %s camera  |  %s  |  H: keys", sc.name.c_str(), kCameras[cam], rate);
      render::HudData hud = render::hudData(sig, slip, title);
      hud.grade_pct = 100 * std::tan(terrainPitch(sc.terrain, sig.x_m));  // as the video's HUD
      hud.event = sim.monitor().current(sim.time());
      render::drawHud(&con, vp, hud);
      // MuJoCo 2.2 places overlays in the corners of a rectangle only: these go in the middle
      // third, clear of the HUD's corners.
      const mjrRect middle = {fw / 3, fh / 4, fw / 3, fh * 3 / 4};
      if (help) mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, middle, keysCol.c_str(), actionsCol.c_str(), &con);
      if (paused) mjr_overlay(mjFONT_BIG, mjGRID_BOTTOMLEFT, middle, "PAUSED", "P: go on", &con);
      if (!shotDone && sim.time() >= opt.screenshot_at - eps) {
        std::vector<unsigned char> raw(size_t(fw) * fh * 3), rgb(raw.size());
        mjr_readPixels(raw.data(), nullptr, vp, &con);
        const size_t row = size_t(fw) * 3;  // GL rows are bottom-up
        for (int y = 0; y < fh; ++y) std::memcpy(&rgb[y * row], &raw[(fh - 1 - y) * row], row);
        writePng(opt.screenshot, rgb, fw, fh);
        shotDone = true;
      }
      glfwSwapBuffers(win.get());
    }
  } catch (const SimulationError& e) {
    log.fail(sim, e);
    throw;
  } catch (const OutputError& e) {
    log.outputFailed(sim, e);
    throw;
  }
  try {
    if (const int sig = stopRequested()) {
      log.terminated(sim, sig);
      throw Terminated(sig, std::string("terminated by ") + signalName(sig) + " at t=" + formatTime(sim.time()) +
                                " s: " + opt.out_dir + "/summary.json says \"complete\": false");
    }
    return log.finish(sim, sim.time());
  } catch (const OutputError& e) {
    log.outputFailed(sim, e);
    throw;
  }
}

}  // namespace gs::drive
