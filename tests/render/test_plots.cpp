// --plots: every figure is a real PNG of the right size with something drawn in it.
#include <gtest/gtest.h>
#include <sys/stat.h>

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

// A run with the AWD engaged: every figure of `--plots` has something to show.
std::string driveRun(const std::string& dir) {
  std::string xml = scenarioXml(1.0);
  auto swap = [&](const std::string& a, const std::string& b) { xml.replace(xml.find(a), a.size(), b); };
  swap("config=\"none\"", "config=\"single_pump_divider\"");
  swap("throttle=\"60\"", "throttle=\"60\" awd=\"1\"");
  RunOptions opt;
  opt.out_dir = dir + "/out";
  runScenario(loadScenario(writeFile(dir + "/scenario.xml", xml), GRADER_SIM_MODELS_DIR), GRADER_SIM_MODELS_DIR, opt);
  return opt.out_dir;
}

TEST(Plots, EveryFigureIsANonTrivialPng) {
  const std::string out = driveRun(scratchDir());
  const auto res = render::writePlots(out + "/timeseries.csv", out, "render_test");
  const auto& files = res.files;
  ASSERT_EQ(files.size(), 7u);
  for (const std::string& f : files) {
    const std::string png = readAll(f);
    const auto [w, h] = pngSize(png);
    EXPECT_EQ(w, 1200) << f;
    EXPECT_GE(h, 600) << f;
    // An empty 1200x600 canvas compresses to ~4 kB; axes, labels, keys and curves make it
    // several times larger.
    EXPECT_GT(png.size(), 12000u) << f;
  }
  EXPECT_TRUE(exists(out + "/plots/vehicle_speed.png"));
  EXPECT_TRUE(exists(out + "/plots/front_torque.png"));
}

// --plots-format svg and pdf: the same figures in those formats.
TEST(Plots, SvgAndPdf) {
  const std::string out = driveRun(scratchDir());
  for (const auto& [name, magic] : {std::pair{"svg", "<svg"}, {"pdf", "%PDF"}}) {
    const auto res = render::writePlots(out + "/timeseries.csv", out, "render_test", render::plotFormat(name));
    ASSERT_EQ(res.files.size(), 7u) << name;
    for (const std::string& f : res.files) {
      EXPECT_EQ(f.substr(f.size() - 4), std::string(".") + name);
      EXPECT_NE(readAll(f).find(magic), std::string::npos) << f;
    }
  }
  EXPECT_THROW(render::plotFormat("jpg"), std::invalid_argument);
}

// Without a front drive (hydraulics none) the front's figures have nothing to show: left out, each
// with a warning, not drawn as flat zeros (and an earlier run's figure of that name goes).
TEST(Plots, NoFrontDriveLeavesTheFrontFiguresOut) {
  const std::string dir = scratchDir();
  RunOptions opt;
  opt.out_dir = dir + "/out";
  runScenario(scenario(dir, 1.0), GRADER_SIM_MODELS_DIR, opt);
  ::mkdir((opt.out_dir + "/plots").c_str(), 0755);
  writeFile(opt.out_dir + "/plots/pressures.png", "stale");
  const auto res = render::writePlots(opt.out_dir + "/timeseries.csv", opt.out_dir, "render_test");
  EXPECT_EQ(res.files.size(), 4u);
  std::string warnings;
  for (const std::string& w : res.warnings) warnings += w + "\n";
  for (const char* f : {"front_torque.png", "pressures.png", "displacements.png"}) {
    EXPECT_NE(warnings.find(f), std::string::npos) << f << ": " << warnings;
    EXPECT_FALSE(exists(opt.out_dir + "/plots/" + f)) << f;
  }
}

TEST(Plots, MissingColumnIsAnErrorAndLeavesNothing) {
  const std::string dir = scratchDir();
  writeFile(dir + "/timeseries.csv", "t_s,vehicle_speed_kmh\n0,0\n1,1\n");
  EXPECT_THROW(render::writePlots(dir + "/timeseries.csv", dir, "x"), std::runtime_error);
  EXPECT_FALSE(exists(dir + "/plots"));
}

}  // namespace
