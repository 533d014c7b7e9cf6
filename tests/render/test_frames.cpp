// Headless frames: not blank, the grader in view for every camera mode, the cues and the HUD
// visible, the same state giving the same pixels.
#include <gtest/gtest.h>

#include <memory>

#include "core/input_error.h"
#include "render/camera.h"
#include "render/frame_renderer.h"
#include "render/hud.h"
#include "render/scene_capture.h"
#include "render_harness.h"
#include "sim/simulation.h"

namespace {

using namespace gs;
using namespace gs::test;

constexpr int kW = 160, kH = 90;

// One settled machine and a renderer, shared by the tests of this file (OSMesa start-up and the
// texture upload are the slow part).
struct Rig {
  std::string dir = ::testing::TempDir() + "render_frames_rig";
  Scenario sc;
  std::unique_ptr<Simulation> sim;
  std::unique_ptr<render::FrameRenderer> renderer;
  mjvScene scn;
  mjvOption opt;
  Rig() {
    std::system(("mkdir -p '" + dir + "'").c_str());
    sc = scenario(dir);
    sim = std::make_unique<Simulation>(sc, GRADER_SIM_MODELS_DIR);
    sim->settle();
    for (int i = 0; i < 250; ++i) sim->step();  // 0.5 s: moving
    mjModel* visual = sim->compileVisualModel();
    renderer = std::make_unique<render::FrameRenderer>(visual, kW, kH, render::Quality::Draft);
    mj_deleteModel(visual);
    mjv_defaultScene(&scn);
    mjv_makeScene(renderer->model(), &scn, 2000);
    mjv_defaultOption(&opt);
  }
  ~Rig() { mjv_freeScene(&scn); }

  // Renders what `camera` sees; cues with the given slip/blade force; optional HUD.
  std::vector<unsigned char> frame(const std::string& camera, bool machine = true, const double* slip = nullptr,
                                   double blade_N = 0, const render::HudData* hud = nullptr) {
    render::SceneCapture capture(renderer->model(), camera);
    mjvOption o = opt;
    o.geomgroup[2] = machine;  // group 2: every visual geom of the machine
    const double zero[6] = {};
    capture.capture(sim->posedQpos(), slip ? slip : zero, blade_N, 0, &scn, &o);
    return renderer->render(&scn, hud);
  }
};

Rig& rig() {
  static Rig r;
  return r;
}

class CameraModes : public ::testing::TestWithParam<const char*> {};

TEST_P(CameraModes, FrameIsNotBlankAndShowsTheGrader) {
  const auto withMachine = rig().frame(GetParam());
  const auto empty = rig().frame(GetParam(), false);
  dumpFrame(std::string("camera_") + GetParam(), withMachine, kW, kH);
  const PixelStats a = pixelStats(withMachine), b = pixelStats(empty);
  EXPECT_GT(a.stddev, 10) << "a blank frame";
  EXPECT_GT(a.mean, 20) << "a black frame";
  EXPECT_GT(a.yellowFraction, 0.01) << "too little of the yellow machine in view";
  EXPECT_LT(b.yellowFraction, 0.002) << "yellow in the empty scene: the statistic is not the machine";
  EXPECT_GT(meanAbsDiff(withMachine, empty), 3.0) << "the machine changes too few pixels";
}

INSTANTIATE_TEST_SUITE_P(Render, CameraModes,
                         ::testing::Values("chase", "front", "side", "top", "wheel", "track_side", "track_iso",
                                           "track_front"));

TEST(Render, SameStateGivesSamePixels) {
  EXPECT_EQ(rig().frame("chase"), rig().frame("chase"));
}

TEST(Render, SlippingTyresTurnRed) {
  const double slip[6] = {0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  const auto rolling = rig().frame("wheel");
  const auto slipping = rig().frame("wheel", true, slip);
  dumpFrame("wheel_slipping", slipping, kW, kH);
  EXPECT_GT(pixelStats(slipping).redFraction, pixelStats(rolling).redFraction + 0.02);
}

TEST(Render, BladeLoadShowsAnArrow) {
  const auto none = rig().frame("wheel");
  const auto loaded = rig().frame("wheel", true, nullptr, 60e3);
  dumpFrame("blade_loaded", loaded, kW, kH);
  EXPECT_GT(meanAbsDiff(none, loaded), 0.3);
}

TEST(Render, HudIsDrawnOverTheScene) {
  const double slip[6] = {0.01, 0.02, 0.1, 0.2, 0.3, std::nan("")};
  render::HudData hud = render::hudData(rig().sim->signals(), slip, "render test");
  const auto plain = rig().frame("chase");
  const auto withHud = rig().frame("chase", true, nullptr, 0, &hud);
  dumpFrame("hud", withHud, kW, kH);
  EXPECT_GT(meanAbsDiff(plain, withHud), 3.0);
}

TEST(Render, UnknownCameraIsAFlagError) {
  try {
    render::CameraRig r(rig().sim->model(), "nosuch");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("--camera: unknown camera (got nosuch", 0), 0u) << e.what();
  }
}

TEST(Render, GearNames) {
  EXPECT_EQ(render::gearName(3), "F3");
  EXPECT_EQ(render::gearName(0), "N");
  EXPECT_EQ(render::gearName(-2), "R2");
}

}  // namespace
