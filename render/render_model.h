#pragma once
// The model as the renderer wants it: a private copy of the visual model (every geom of the
// MJCF; Simulation::compileVisualModel), never stepped but posed from the simulation's qpos (the
// same layout), with the visual settings a video needs. The scene files size the view for a
// 400 m ground, which would put the near clip plane 4 m from the camera and spread the shadow map
// over 800 m; here both are set for a machine seen from metres away.
#include <mujoco/mujoco.h>

#include "render/video_settings.h"

namespace gs::render {

// Caller owns the copy (mj_deleteModel).
mjModel* makeRenderModel(const mjModel* m, int width, int height, Quality quality);

// Directional lights cast shadows from a box centred on their position: keep that box on the
// machine as it drives (the light's direction, hence the lighting, is unchanged).
void centreShadowsOn(mjvScene* scn, const double centre[3]);

}  // namespace gs::render
