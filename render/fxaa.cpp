#include "render/fxaa.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace gs::render {

namespace {

// FXAA 3.11 "PC quality 12" settings: an edge needs a local contrast above
// max(kEdgeMin, kEdge * local max luma); kSubpix is the share of the sub-pixel blend.
constexpr float kEdge = 0.166f, kEdgeMin = 0.0833f, kSubpix = 0.75f;
// Search steps along the edge in pixels, growing as in 3.11's quality-12 preset (the last, 8 px,
// is its guess past the searched span): 22.5 px each way at most.
constexpr float kSteps[] = {1.0f, 1.5f, 2.0f, 2.0f, 2.0f, 2.0f, 4.0f, 8.0f};
constexpr int kNumSteps = sizeof(kSteps) / sizeof(kSteps[0]);

}  // namespace

void Fxaa::apply(const uint8_t* in, uint8_t* out, int w, int h) {
  const size_t n = size_t(w) * h;
  luma_.resize(n);
  // Perceived brightness (Rec. 601 weights), 0..1.
  for (size_t i = 0; i < n; ++i)
    luma_[i] = (0.299f * in[3 * i] + 0.587f * in[3 * i + 1] + 0.114f * in[3 * i + 2]) * (1.0f / 255.0f);
  std::memcpy(out, in, n * 3);
  const float* L = luma_.data();
  if (w < 3 || h < 3) return;
  auto lum = [&](float x, float y) {  // bilinear luma, clamped inside the image
    x = std::clamp(x, 0.0f, float(w - 1) - 1e-3f);
    y = std::clamp(y, 0.0f, float(h - 1) - 1e-3f);
    const int x0 = int(x), y0 = int(y);
    const float fx = x - x0, fy = y - y0;
    const float* p = L + size_t(y0) * w + x0;
    const float a = p[0] + fx * (p[1] - p[0]), b = p[w] + fx * (p[w + 1] - p[w]);
    return a + fy * (b - a);
  };

  for (int y = 1; y < h - 1; ++y) {
    for (int x = 1; x < w - 1; ++x) {
      const size_t i = size_t(y) * w + x;
      const float lM = L[i], lN = L[i - w], lS = L[i + w], lW = L[i - 1], lE = L[i + 1];
      const float lo = std::min({lM, lN, lS, lW, lE}), hi = std::max({lM, lN, lS, lW, lE});
      const float range = hi - lo;
      if (range < std::max(kEdgeMin, hi * kEdge)) continue;  // no edge here: keep the pixel
      const float lNW = L[i - w - 1], lNE = L[i - w + 1], lSW = L[i + w - 1], lSE = L[i + w + 1];

      // Sub-pixel aliasing: how far the centre stands out of its 3x3 low-pass.
      const float lowpass = (2.0f * (lN + lS + lW + lE) + lNW + lNE + lSW + lSE) / 12.0f;
      float sub = std::clamp(std::fabs(lowpass - lM) / range, 0.0f, 1.0f);
      sub = (-2.0f * sub + 3.0f) * sub * sub;
      const float subBlend = sub * sub * kSubpix;

      // Edge orientation: a horizontal edge (running along x) shows as second differences down
      // the columns; a vertical one along the rows.
      const float edgeH = std::fabs(lNW + lSW - 2 * lW) + 2 * std::fabs(lN + lS - 2 * lM) + std::fabs(lNE + lSE - 2 * lE);
      const float edgeV = std::fabs(lNW + lNE - 2 * lN) + 2 * std::fabs(lW + lE - 2 * lM) + std::fabs(lSW + lSE - 2 * lS);
      const bool horizontal = edgeH >= edgeV;  // the edge runs along x: blend across y
      // Which side of the pixel the edge is on: the neighbour with the larger luma step.
      float l1 = horizontal ? lN : lW, l2 = horizontal ? lS : lE;
      const float g1 = std::fabs(l1 - lM), g2 = std::fabs(l2 - lM);
      float stepLen = 1.0f;  // towards the chosen neighbour, in pixels (sign: -1 = N / W)
      float lPair, grad;
      if (g1 >= g2) {
        stepLen = -1.0f;
        lPair = 0.5f * (l1 + lM);
        grad = g1;
      } else {
        lPair = 0.5f * (l2 + lM);
        grad = g2;
      }
      grad *= 0.25f;
      // Start on the edge itself (half a pixel across), walk both ways along it.
      float px = float(x), py = float(y);
      if (horizontal) py += 0.5f * stepLen;
      else px += 0.5f * stepLen;
      const float dx = horizontal ? 1.0f : 0.0f, dy = horizontal ? 0.0f : 1.0f;
      float nx = px - dx, ny = py - dy, qx = px + dx, qy = py + dy;
      float endN = lum(nx, ny) - lPair, endP = lum(qx, qy) - lPair;
      bool doneN = std::fabs(endN) >= grad, doneP = std::fabs(endP) >= grad;
      for (int s = 1; s < kNumSteps && !(doneN && doneP); ++s) {
        if (!doneN) {
          nx -= dx * kSteps[s];
          ny -= dy * kSteps[s];
          endN = lum(nx, ny) - lPair;
          doneN = std::fabs(endN) >= grad;
        }
        if (!doneP) {
          qx += dx * kSteps[s];
          qy += dy * kSteps[s];
          endP = lum(qx, qy) - lPair;
          doneP = std::fabs(endP) >= grad;
        }
      }
      const float distN = horizontal ? float(x) - nx : float(y) - ny;
      const float distP = horizontal ? qx - float(x) : qy - float(y);
      const bool nearerN = distN < distP;
      const float dist = std::min(distN, distP), span = distN + distP;
      // Blend only if the nearer end bends towards this pixel's side of the edge.
      const bool centreBelow = lM - lPair < 0.0f;
      const bool good = ((nearerN ? endN : endP) < 0.0f) != centreBelow;
      const float edgeBlend = good ? 0.5f - dist / span : 0.0f;
      const float blend = std::max(edgeBlend, subBlend);
      if (blend <= 0.0f) continue;

      // Sample the colour `blend` pixels across the edge (bilinear between the pixel and its
      // neighbour on that side = a linear mix of the two).
      const size_t j = horizontal ? (stepLen < 0 ? i - w : i + w) : (stepLen < 0 ? i - 1 : i + 1);
      for (int c = 0; c < 3; ++c) {
        const float v = in[3 * i + c] + blend * (float(in[3 * j + c]) - float(in[3 * i + c]));
        out[3 * i + c] = uint8_t(std::lround(std::clamp(v, 0.0f, 255.0f)));
      }
    }
  }
}

}  // namespace gs::render
