#include "render/cues.h"

#include <algorithm>
#include <cmath>

namespace gs::render {

namespace {

// Blade arrow scale: 1 m per 20 kN, up to 4 m; full red at 80 kN (about the traction a 16 t
// machine has on clay loam, mu 0.55), where the blade would stall it.
constexpr double kArrowMPerN = 1.0 / 20e3, kArrowMaxM = 4.0, kBladeRedN = 80e3, kBladeMinN = 500;
constexpr float kSlipRed[3] = {1.0f, 0.12f, 0.04f};

}  // namespace

double slipTint(double slip) { return std::clamp((std::fabs(slip) - 0.05) / 0.25, 0.0, 1.0); }

Rgb slipColour(double slip) {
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
    if (g.objtype != mjOBJ_GEOM || (g.matid != tyreMat_ && g.matid != sidewallMat_)) continue;
    const int body = m->geom_bodyid[g.objid];
    for (int w = 0; w < 6; ++w) {
      if (body != ids_.wheel[w]) continue;
      const float k = float(slipTint(slip[w]));
      for (int c = 0; c < 3; ++c) g.rgba[c] += k * (kSlipRed[c] - g.rgba[c]);
      g.emission = std::max(g.emission, 0.5f * k);
    }
  }
  // Blade load: an arrow ending on the moldboard, pointing the way the soil pushes it (back along
  // the front frame's axis, as the vehicle binding applies it).
  if (blade_force_N < kBladeMinN || scn->ngeom >= scn->maxgeom) return;
  const mjtNum* R = d->xmat + 9 * ids_.front_frame;
  const mjtNum* edge = d->site_xpos + 3 * ids_.blade_site;
  const double len = std::min(kArrowMaxM, 0.5 + blade_force_N * kArrowMPerN);
  const double k = std::min(1.0, blade_force_N / kBladeRedN);
  mjtNum tip[3], tail[3];
  for (int c = 0; c < 3; ++c) {
    tip[c] = edge[c] + (c == 2 ? 0.35 : 0.0) + 0.25 * R[3 * c];  // just in front of the blade face
    tail[c] = tip[c] + len * R[3 * c];
  }
  const float rgba[4] = {1.0f, float(0.85 - 0.75 * k), 0.1f, 1.0f};
  mjvGeom* g = scn->geoms + scn->ngeom++;
  mjv_initGeom(g, mjGEOM_ARROW, nullptr, nullptr, nullptr, rgba);
  mjv_makeConnector(g, mjGEOM_ARROW, 0.09 + 0.08 * k, tail[0], tail[1], tail[2], tip[0], tip[1], tip[2]);
  g->category = mjCAT_DECOR;
  g->emission = 0.4f;
  g->objtype = mjOBJ_UNKNOWN;
  g->objid = -1;
}

}  // namespace gs::render
