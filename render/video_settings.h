#pragma once
// What a video looks like: size, frame rate, quality preset and camera. Parsed from the
// command-line strings here so the CLI and the tests share one validation.
#include <string>

namespace gs::render {

enum class Quality { Draft, High };

struct VideoSettings {
  int width = 1280, height = 720;
  double fps = 30;
  Quality quality = Quality::High;
  std::string camera = "chase";  // chase | front | side | top | wheel | a camera named in the model
};

// Render options a preset stands for. draft: no shadows, no anti-aliasing, no reflections, fast
// x264; high: shadows, reflections, FXAA anti-aliasing, better x264 settings.
struct QualityPreset {
  bool shadows, reflections;
  bool fxaa;              // FXAA post-process on the scene (render/fxaa.h), before the HUD
  int shadow_size;        // shadow-map texture side [px]
  int slices;             // facets around a cylinder / sphere (MuJoCo default 28)
  const char* x264_preset;
  int crf;
};
QualityPreset presetFor(Quality q);

// Each throws FlagError naming the flag: "--size: ... (got 12x, expected WxH ...)".
void parseSize(const std::string& text, int& width, int& height);  // "1280x720"
double parseFps(const std::string& text);
Quality parseQuality(const std::string& text);                      // draft | high
const char* toString(Quality q);

// The built-in camera modes; anything else must name a camera in the model.
bool isBuiltinCamera(const std::string& name);

}  // namespace gs::render
