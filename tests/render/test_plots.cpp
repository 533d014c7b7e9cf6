// --plots: every figure is a real PNG of the right size with something drawn in it.
#include <gtest/gtest.h>

#include "render/plots.h"
#include "render_harness.h"
#include "sim/runner.h"

namespace {

using namespace gs;
using namespace gs::test;

// Width and height from a PNG's IHDR chunk; 0 when the file is not a PNG.
std::pair<int, int> pngSize(const std::string& bytes) {
  static const std::string sig = "\x89PNG\r\n\x1a\n";
  if (bytes.size() < 24 || bytes.compare(0, 8, sig) != 0) return {0, 0};
  auto be32 = [&](size_t o) {
    return int((unsigned char)bytes[o] << 24 | (unsigned char)bytes[o + 1] << 16 |
               (unsigned char)bytes[o + 2] << 8 | (unsigned char)bytes[o + 3]);
  };
  return {be32(16), be32(20)};
}

TEST(Plots, EveryFigureIsANonTrivialPng) {
  const std::string dir = scratchDir();
  RunOptions opt;
  opt.out_dir = dir + "/out";
  runScenario(scenario(dir, 1.0), GRADER_SIM_MODELS_DIR, opt);
  const auto res = render::writePlots(opt.out_dir + "/timeseries.csv", opt.out_dir, "render_test");
  const auto& files = res.files;
  ASSERT_EQ(files.size(), 7u);
  for (const std::string& f : files) {
    const std::string png = readAll(f);
    const auto [w, h] = pngSize(png);
    EXPECT_EQ(w, 1200) << f;
    EXPECT_GE(h, 600) << f;
    // An empty 1200x600 canvas compresses to ~4 kB; axes, labels, keys and curves (even flat
    // ones: the hydraulic columns are zero without the plugin) make it several times larger.
    EXPECT_GT(png.size(), 12000u) << f;
  }
  EXPECT_TRUE(exists(opt.out_dir + "/plots/vehicle_speed.png"));
  EXPECT_TRUE(exists(opt.out_dir + "/plots/front_torque.png"));
}

TEST(Plots, MissingColumnIsAnErrorAndLeavesNothing) {
  const std::string dir = scratchDir();
  writeFile(dir + "/timeseries.csv", "t_s,vehicle_speed_kmh\n0,0\n1,1\n");
  EXPECT_THROW(render::writePlots(dir + "/timeseries.csv", dir, "x"), std::runtime_error);
  EXPECT_FALSE(exists(dir + "/plots"));
}

}  // namespace
