#include "render/cues.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace gs::render {

namespace {

// Blade arrow scale: 0.5 m + 1 m per 25 kN, up to 3 m (it then reaches the front axle); full red
// at 80 kN (about the traction a 16 t machine has on clay loam, mu 0.55), where the blade would
// stall it.
constexpr double kArrowMPerN = 1.0 / 25e3, kArrowMaxM = 3.0, kBladeRedN = 80e3, kBladeMinN = 500;
constexpr float kSlipRed[3] = {1.0f, 0.12f, 0.04f};
constexpr double kSlipMinSpeedMps = 0.3;
constexpr float kBladeOrange[3] = {1.0f, 0.5f, 0.05f};

}  // namespace

double slipTint(double slip) {
  return std::isfinite(slip) ? std::clamp((std::fabs(slip) - 0.05) / 0.25, 0.0, 1.0) : 0.0;
}

void displaySlip(const Signals& s, double tyre_radius_m, double out[kWheels]) {
  const double v = std::fabs(s.vehicle_speed_kmh) / 3.6;
  for (int w = 0; w < kWheels; ++w) {
    const double surface = std::fabs(s.wheel_speed_rpm[w]) * kRadpsPerRpm * tyre_radius_m;
    out[w] = std::max(v, surface) < kSlipMinSpeedMps ? std::nan("") : s.slip[w];
  }
}

Rgb slipColour(double slip) {
  if (!std::isfinite(slip)) return {0.45f, 0.45f, 0.45f};
  const float k = float(std::clamp(std::fabs(slip) / 0.3, 0.0, 1.0));
  if (k < 0.5f) return {0.2f + 1.6f * k, 0.8f, 0.2f};                  // green -> yellow
  return {1.0f, 0.8f - 1.4f * (k - 0.5f), 0.2f - 0.3f * (k - 0.5f)};    // yellow -> red
}

SceneCues::SceneCues(const mjModel* m)
    : ids_(m), tyreMat_(mj_name2id(m, mjOBJ_MATERIAL, "tyre")),
      sidewallMat_(mj_name2id(m, mjOBJ_MATERIAL, "sidewall")) {}

void SceneCues::apply(const mjModel* m, const mjData* d, const double slip[6], double blade_force_N,
                      mjvScene* scn) const {
  // Tyres: the black rubber (tread, lugs, sidewall) of a slipping wheel turns red and glows a
  // little, so slip reads at a glance even in the shade.
  for (int i = 0; i < scn->ngeom; ++i) {
    mjvGeom& g = scn->geoms[i];
    if (g.objtype != mjOBJ_GEOM) continue;
    const int mat = m->geom_matid[g.objid];
    if (mat < 0 || (mat != tyreMat_ && mat != sidewallMat_)) continue;
    const int body = m->geom_bodyid[g.objid];
    for (int w = 0; w < 6; ++w) {
      if (body != ids_.wheel[w]) continue;
      const float k = float(slipTint(slip[w]));
      for (int c = 0; c < 3; ++c) g.rgba[c] += k * (kSlipRed[c] - g.rgba[c]);
      g.emission = std::max(g.emission, 0.5f * k);
    }
  }
  // Blade load: the moldboard glows orange, and an arrow ends on it pointing the way the soil
  // pushes it (back along the front frame's axis, as the vehicle binding applies it).
  if (blade_force_N < kBladeMinN) return;
  const float kb = float(std::min(1.0, blade_force_N / kBladeRedN));
  for (int i = 0; i < scn->ngeom; ++i) {
    mjvGeom& g = scn->geoms[i];
    if (g.objtype != mjOBJ_GEOM || m->geom_bodyid[g.objid] != ids_.moldboard) continue;
    for (int c = 0; c < 3; ++c) g.rgba[c] += kb * (kBladeOrange[c] - g.rgba[c]);
    g.emission = std::max(g.emission, 0.4f * kb);
  }
  if (scn->ngeom >= scn->maxgeom) return;
  const mjtNum* R = d->xmat + 9 * ids_.front_frame;
  const mjtNum* edge = d->site_xpos + 3 * ids_.blade_site;
  const double len = std::min(kArrowMaxM, 0.5 + blade_force_N * kArrowMPerN);
  const double k = std::min(1.0, blade_force_N / kBladeRedN);
  mjtNum tip[3], tail[3];
  for (int c = 0; c < 3; ++c) {
    tip[c] = edge[c] + (c == 2 ? 0.45 : 0.0) + 0.25 * R[3 * c];  // on the blade face, mid-height
    tail[c] = tip[c] + len * R[3 * c];
  }
  const float rgba[4] = {1.0f, float(0.85 - 0.75 * k), 0.1f, 1.0f};
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, mjGEOM_ARROW, 0.12 + 0.1 * k, tail[0], tail[1], tail[2], tip[0], tip[1], tip[2]);
  g->category = mjCAT_DECOR;
  g->emission = 0.4f;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
}

}  // namespace gs::render
