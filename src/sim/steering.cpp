// Ackermann steering of the front axle in the articulated frame (steering.h).
#include "sim/steering.h"

#include <cmath>

#include "sim/model_ids.h"

namespace gs {

SteerGeometry SteerGeometry::fromModel(const mjModel* m, const std::string& file) {
  const int site = need(m, mjOBJ_SITE, "tandem_centre", file, "the steering");
  const int art = need(m, mjOBJ_JOINT, "articulation", file, "the steering");
  const int sl = need(m, mjOBJ_JOINT, "steer_fl", file, "the steering");
  const int sr = need(m, mjOBJ_JOINT, "steer_fr", file, "the steering");
  mjData* d = mj_makeData(m);  // qpos0: the machine straight, at the model's own pose
  mj_kinematics(m, d);
  const mjtNum* o = d->site_xpos + 3 * site;
  const mjtNum* p = d->xanchor + 3 * art;
  const mjtNum* l = d->xanchor + 3 * sl;
  const mjtNum* r = d->xanchor + 3 * sr;
  SteerGeometry g;
  g.articulation_to_rear_axle_m = p[0] - o[0];  // x forward at the rest pose
  g.articulation_to_front_axle_m = 0.5 * (l[0] + r[0]) - p[0];
  g.kingpin_half_track_m = 0.5 * (l[1] - r[1]);
  mj_deleteData(d);
  return g;
}

WheelAngles ackermannAngles(const SteerGeometry& g, double gam, double del) {
  const double k = std::sin(gam + del) / (g.articulation_to_rear_axle_m + g.articulation_to_front_axle_m * std::cos(gam));
  const double h = g.kingpin_half_track_m;
  // atan2 keeps the sign of sin d and stays finite through cos d - y k = 0 (a wheel across).
  WheelAngles w;
  w.left_rad = std::atan2(std::sin(del), std::cos(del) - h * k);
  w.right_rad = std::atan2(std::sin(del), std::cos(del) + h * k);
  return w;
}

double meanSteerRad(double l, double r) {
  const double tl = std::tan(l), tr = std::tan(r);
  if (tl * tr <= 0) return 0.5 * (l + r);
  return std::atan(2 * tl * tr / (tl + tr));
}

double rearAxleTurnRadius_m(const SteerGeometry& g, double gam, double del) {
  const double ar = g.articulation_to_rear_axle_m, af = g.articulation_to_front_axle_m;
  return af * std::sin(gam) + (ar + af * std::cos(gam)) / std::tan(gam + del);
}

}  // namespace gs
