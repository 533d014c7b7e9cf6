// FXAA (render/fxaa.h) against exact pixel coverage: a half-plane edge point-sampled at pixel
// centres is the aliased image; the same edge's area coverage per pixel (16 x 16 sub-samples)
// is the ideal anti-aliased one. No GL context: runs under the sanitizers too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "render/fxaa.h"

namespace {

constexpr int W = 96, H = 96;

// White where y < slope * (x - W/2) + H/2 (an edge through the centre), black elsewhere.
bool inside(double x, double y, double slope) { return y < slope * (x - W / 2.0) + H / 2.0 + 0.37; }

struct Edge {
  std::vector<uint8_t> aliased, ideal;
};

Edge makeEdge(double slope) {
  Edge e{std::vector<uint8_t>(W * H * 3), std::vector<uint8_t>(W * H * 3)};
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      int cover = 0;
      for (int sy = 0; sy < 16; ++sy)
        for (int sx = 0; sx < 16; ++sx) cover += inside(x + (sx + 0.5) / 16, y + (sy + 0.5) / 16, slope);
      const uint8_t a = inside(x + 0.5, y + 0.5, slope) ? 255 : 0;
      const uint8_t c = uint8_t(std::lround(255.0 * cover / 256));
      for (int k = 0; k < 3; ++k) e.aliased[3 * (y * W + x) + k] = a, e.ideal[3 * (y * W + x) + k] = c;
    }
  return e;
}

// RMS difference to the ideal image over pixels the edge crosses (ideal strictly between black
// and white) and their neighbours, away from the border the filter leaves alone.
double rmsError(const std::vector<uint8_t>& img, const std::vector<uint8_t>& ideal) {
  double s = 0;
  int n = 0;
  for (int y = 2; y < H - 2; ++y)
    for (int x = 2; x < W - 2; ++x) {
      bool near = false;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const uint8_t v = ideal[3 * ((y + dy) * W + x + dx)];
          near = near || (v > 0 && v < 255);
        }
      if (!near) continue;
      const double d = (img[3 * (y * W + x)] - ideal[3 * (y * W + x)]) / 255.0;
      s += d * d;
      ++n;
    }
  return std::sqrt(s / n);
}

}  // namespace

// Shallow and steep edges (both orientations of the edge search): FXAA brings the image at least
// 40 % closer to exact coverage (measured: 53-68 %). FXAA is a heuristic (one neighbour blended
// per pixel, staircase ends searched within 22 px), not an area integral, so it cannot reach the
// exact image; 40 % leaves margin under the weakest slope and still fails a filter that finds
// edges but blends them the wrong way (0 %) or only blurs (the sub-pixel term alone: 15-36 %).
// At 45 deg the staircase has one-pixel steps and only the sub-pixel term acts: not made worse.
TEST(Fxaa, SmoothsEdgesTowardsExactCoverage) {
  gs::render::Fxaa f;
  for (double slope : {0.12, 0.3, 0.55, 1.9, 3.3, -0.3, -4.0}) {
    const Edge e = makeEdge(slope);
    std::vector<uint8_t> out(e.aliased.size());
    f.apply(e.aliased.data(), out.data(), W, H);
    const double before = rmsError(e.aliased, e.ideal), after = rmsError(out, e.ideal);
    std::printf("slope %5.2f: RMS error to exact coverage %.4f -> %.4f (%.0f %% less)\n", slope, before, after,
                100 * (1 - after / before));
    EXPECT_LT(after, 0.60 * before) << "slope " << slope;
  }
  const Edge diag = makeEdge(1.0);
  std::vector<uint8_t> out(diag.aliased.size());
  f.apply(diag.aliased.data(), out.data(), W, H);
  EXPECT_LE(rmsError(out, diag.ideal), rmsError(diag.aliased, diag.ideal));
}

// A flat image and one with only gentle gradients (sky, lit ground) pass through unchanged.
TEST(Fxaa, LeavesSmoothImagesAlone) {
  std::vector<uint8_t> img(W * H * 3), out(img.size());
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      for (int k = 0; k < 3; ++k) img[3 * (y * W + x) + k] = uint8_t(60 + x + y / 2 + 10 * k);
  gs::render::Fxaa f;
  f.apply(img.data(), out.data(), W, H);
  EXPECT_EQ(img, out);
}
