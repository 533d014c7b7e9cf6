// Steady-turn wheel-speed ratios (turn_geometry.h). No heap, no exceptions: runs in the ECU step.
#include "hydrostatic/ecu/turn_geometry.h"

#include <cmath>

namespace gs::ecu {

TurnRatios turnRatios(const TurnGeometry& g, double gam, double del) {
  TurnRatios r;
  const double th = gam + del;  // heading of the front wheels' velocity
  // Straight ahead (or a turn radius beyond ~1e6 wheelbases): every ratio is 1.
  if (std::fabs(std::sin(th)) < 1e-6) return r;
  const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m;
  const double fx = ar + af * std::cos(gam), fy = af * std::sin(gam);  // front axle centre
  const double s = fx / std::sin(th);
  const double cx = fx - s * std::sin(th), cy = fy + s * std::cos(th);  // ICR (cx = 0)
  const double Rr = std::fabs(cy);
  if (Rr < 1e-9) return r;  // ICR on the rear axle centre: no rear reference speed to scale
  // Front wheels: +-t/2 along the front axle (perpendicular to the front frame).
  const double h = 0.5 * g.front_track_m;
  const double lx = fx - h * std::sin(gam), ly = fy + h * std::cos(gam);
  const double rx = fx + h * std::sin(gam), ry = fy - h * std::cos(gam);
  r.front_centre = std::hypot(fx - cx, fy - cy) / Rr;
  r.front_left = std::hypot(lx - cx, ly - cy) / Rr;
  r.front_right = std::hypot(rx - cx, ry - cy) / Rr;
  r.front_difference = (r.front_left - r.front_right) / (0.5 * (r.front_left + r.front_right));
  return r;
}

double turnInDifference_mps(const TurnGeometry& g, double gam, double del, double gam_rate) {
  const double th = gam + del;
  const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m;
  const double den = af * std::cos(del) + ar * std::cos(th);
  if (std::fabs(den) < 1e-9) return 0;  // geometry folded onto itself: no finite answer
  const double wf_rate = gam_rate * ar * std::cos(th) / den;
  return -g.front_track_m * wf_rate * std::cos(del);
}

}  // namespace gs::ecu
