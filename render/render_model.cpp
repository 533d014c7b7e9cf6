#include "render/render_model.h"

namespace gs::render {

namespace {

// Near / far clip planes and the half-size of the shadow box [m]. 0.1 m lets the wheel camera
// sit close; 600 m reaches the horizon of the largest ground; a 2 x 30 m shadow box holds the
// machine and its shadow at any sun angle of the scenes, at ~3 cm per texel for a 2048 map.
constexpr double kNearM = 0.1, kFarM = 600, kShadowHalfM = 30;
// Distance of a directional light's shadow camera from the point it centres on [m].
constexpr double kLightBackM = 60;

}  // namespace

mjModel* makeRenderModel(const mjModel* m, int width, int height, Quality quality) {
  const QualityPreset q = presetFor(quality);
  mjModel* r = mj_copyModel(nullptr, m);
  const double extent = r->stat.extent > 0 ? r->stat.extent : 1.0;  // the map values scale by it
  r->vis.global.offwidth = width;
  r->vis.global.offheight = height;
  // No multisampling: llvmpipe rasterizes every sample (2.2x the frame time at 2x or 4x); the
  // high preset anti-aliases with FXAA on the CPU instead (render/fxaa.h).
  r->vis.quality.offsamples = 0;
  r->vis.quality.shadowsize = q.shadow_size;
  // llvmpipe transforms and lights vertices on one thread, so triangles cost. Boxes and cylinder
  // sides need no subdivision under directional lights (MuJoCo's defaults, 4x4 quads per box face
  // and 16 stacks per cylinder, are for spotlights); measured ~20-40 % off every preset.
  r->vis.quality.numslices = q.slices;
  r->vis.quality.numstacks = 2;
  r->vis.quality.numquads = 1;
  r->vis.map.znear = float(kNearM / extent);
  r->vis.map.zfar = float(kFarM / extent);
  r->vis.map.shadowclip = float(kShadowHalfM / extent);
  return r;
}

void centreShadowsOn(mjvScene* scn, const double centre[3]) {
  for (int i = 0; i < scn->nlight; ++i) {
    mjvLight& l = scn->lights[i];
    if (!l.directional || l.headlight) continue;
    for (int c = 0; c < 3; ++c) l.pos[c] = float(centre[c] - kLightBackM * l.dir[c]);
  }
}

}  // namespace gs::render
