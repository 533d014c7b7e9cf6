#pragma once
// Shared helpers for the rendering tests: tiny scenarios written inline, pixel statistics, and
// a per-test scratch directory (ctest runs tests in parallel).
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../common/temp_files.h"
#include "scenario/scenario.h"

namespace gs::test {



// A fresh directory for this test.
inline std::string scratchDir() {
  const std::string d = ::testing::TempDir() + "render_" + testTag();
  std::system(("rm -rf '" + d + "' && mkdir -p '" + d + "'").c_str());
  return d;
}

// One second on flat ground in F3 at 60 % throttle: the machine moves off, so frames differ.
inline std::string scenarioXml(double duration = 1.0, double timestep = 0.002, const std::string& extra = "") {
  std::ostringstream s;
  s << "<scenario name=\"render_test\" duration=\"" << duration << "\" timestep=\"" << timestep
    << "\" output_dt=\"0.01\">\n  <terrain type=\"flat\" surface=\"dry_clay_loam\"/>\n"
    << "  <hydraulics config=\"none\"/>\n" << extra
    << "  <schedule><at t=\"0\" gear=\"3\" throttle=\"60\"/></schedule>\n</scenario>\n";
  return s.str();
}

inline std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

inline Scenario scenario(const std::string& dir, double duration = 1.0, double timestep = 0.002) {
  return loadScenario(writeFile(dir + "/scenario.xml", scenarioXml(duration, timestep)), GRADER_SIM_MODELS_DIR);
}

// Output of a shell command (ffprobe).
inline std::string shell(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[256];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

struct PixelStats {
  double mean = 0, stddev = 0;
  double yellowFraction = 0;  // machine paint (models/grader.xml "paint")
  double redFraction = 0;     // the slip tint
};

inline PixelStats pixelStats(const std::vector<unsigned char>& rgb) {
  PixelStats s;
  const size_t n = rgb.size() / 3;
  double sum = 0, sum2 = 0;
  size_t yellow = 0, red = 0;
  for (size_t i = 0; i < n; ++i) {
    const int r = rgb[3 * i], g = rgb[3 * i + 1], b = rgb[3 * i + 2];
    const double l = (r + g + b) / 3.0;
    sum += l;
    sum2 += l * l;
    if (r > 150 && g > 100 && b < 90 && r - b > 100) ++yellow;
    if (r > 120 && g < 70 && b < 60) ++red;
  }
  s.mean = sum / n;
  s.stddev = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  s.yellowFraction = double(yellow) / n;
  s.redFraction = double(red) / n;
  return s;
}

inline double meanAbsDiff(const std::vector<unsigned char>& a, const std::vector<unsigned char>& b) {
  double d = 0;
  for (size_t i = 0; i < a.size(); ++i) d += std::abs(int(a[i]) - int(b[i]));
  return d / a.size();
}

// Writes a binary PPM for eyeballing a failing frame (GRADER_SIM_DUMP_FRAMES=1).
inline void dumpFrame(const std::string& name, const std::vector<unsigned char>& rgb, int w, int h) {
  if (!std::getenv("GRADER_SIM_DUMP_FRAMES")) return;
  std::ofstream f(::testing::TempDir() + name + ".ppm", std::ios::binary);
  f << "P6\n" << w << " " << h << "\n255\n";
  f.write(reinterpret_cast<const char*>(rgb.data()), rgb.size());
}

}  // namespace gs::test
