#pragma once
// Smooth switching functions for the hydraulic valve laws (value and derivative together, so the
// implicit pressure solve gets exact Jacobians). No state; header-only.
#include <cmath>

namespace gs::hyd {

struct ValueSlope {
  double v = 0, dv = 0;
};

// softplus(x) = w ln(1 + e^(x/w)): -> max(x, 0) as w -> 0; slope = logistic(x/w).
inline ValueSlope softplus(double x, double w) {
  const double u = x / w;
  if (u > 35) return {x, 1.0};
  if (u < -35) return {0.0, 0.0};
  const double e = std::exp(u);
  return {w * std::log1p(e), e / (1.0 + e)};
}

// Smoothstep from 0 at x = lo to 1 at x = hi (C1), with its slope.
inline ValueSlope smoothstep(double x, double lo, double hi) {
  if (x <= lo) return {0.0, 0.0};
  if (x >= hi) return {1.0, 0.0};
  const double u = (x - lo) / (hi - lo);
  return {u * u * (3 - 2 * u), 6 * u * (1 - u) / (hi - lo)};
}

// Smooth max / min of two values over a width w (w = 0: exact), with partial slopes.
struct Smooth2 {
  double v, dx, dy;
};
inline Smooth2 smoothMax(double x, double y, double w) {
  const double h = 0.5 * (x - y), r = std::sqrt(h * h + w * w);
  const double s = r > 0 ? 0.5 * h / r : 0.0;
  return {0.5 * (x + y) + r, 0.5 + s, 0.5 - s};
}
inline Smooth2 smoothMin(double x, double y, double w) {
  const double h = 0.5 * (x - y), r = std::sqrt(h * h + w * w);
  const double s = r > 0 ? 0.5 * h / r : 0.0;
  return {0.5 * (x + y) - r, 0.5 - s, 0.5 + s};
}

// Coulomb-like friction direction of eq. 2.15: tanh(4 w / w_thresh) (the thesis prints "tan").
inline ValueSlope frictionSign(double w, double w_thresh) {
  const double t = std::tanh(4.0 * w / w_thresh);
  return {t, (1.0 - t * t) * 4.0 / w_thresh};
}

}  // namespace gs::hyd
