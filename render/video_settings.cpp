#include "render/video_settings.h"

#include <cmath>
#include <cstdlib>

#include "render/flag_error.h"

namespace gs::render {

QualityPreset presetFor(Quality q) {
  // Measured on llvmpipe at 1280x720 (bench/bench_render.cpp, render/README.md): a shadow pass
  // doubles the frame time and multisampling (any sample count) more than doubles it again, so
  // high anti-aliases with FXAA instead, and draft drops both; draft also uses fewer facets and
  // x264 "superfast" (8 instead of 12 ms of CPU per frame, files twice the size).
  if (q == Quality::Draft) return {false, false, false, 1024, 20, "superfast", 26};
  return {true, true, true, 2048, 28, "veryfast", 20};
}

namespace {

bool parseInt(const std::string& s, int& v) {
  if (s.empty() || s.size() > 6) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  v = std::atoi(s.c_str());
  return true;
}

}  // namespace

void parseSize(const std::string& text, int& width, int& height) {
  const std::string expected = "expected WxH, even numbers from 16x16 to 3840x2160, e.g. 1280x720";
  const auto x = text.find('x');
  int w = 0, h = 0;
  if (x == std::string::npos || !parseInt(text.substr(0, x), w) || !parseInt(text.substr(x + 1), h))
    throw FlagError("--size", "not a frame size (got " + text + ", " + expected + ")");
  // H.264 in yuv420p needs even sides; the upper bound keeps the offscreen buffer sane.
  if (w < 16 || h < 16 || w > 3840 || h > 2160 || w % 2 || h % 2)
    throw FlagError("--size", "frame size out of range (got " + text + ", " + expected + ")");
  width = w;
  height = h;
}

double parseFps(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v) || v < 1 || v > 120)
    throw FlagError("--fps", "frame rate out of range (got " + text + ", expected 1 to 120 frames/s)");
  return v;
}

Quality parseQuality(const std::string& text) {
  if (text == "draft") return Quality::Draft;
  if (text == "high") return Quality::High;
  throw FlagError("--quality", "unknown preset (got " + text + ", expected draft or high)");
}

const char* toString(Quality q) { return q == Quality::Draft ? "draft" : "high"; }

bool isBuiltinCamera(const std::string& name) {
  return name == "chase" || name == "chase_level" || name == "front" || name == "side" || name == "top" ||
         name == "wheel";
}

}  // namespace gs::render
