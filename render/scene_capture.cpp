#include "render/scene_capture.h"

#include "render/render_model.h"

namespace gs::render {

SceneCapture::SceneCapture(const mjModel* renderModel, const std::string& camera)
    : m_(renderModel), rig_(renderModel, camera), cues_(renderModel), ids_(renderModel) {
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
}

void SceneCapture::displaySlip(const Signals& s, double out[kWheels]) const {
  render::displaySlip(s, ids_.tyre_radius_m, out);
}

void SceneCapture::capture(const mjData* d, const double slip[6], double blade_force_N, double dt,
                           mjvScene* scn, const mjvOption* opt) {
  rig_.update(m_, d, dt, &cam_);
  // mjv_updateScene takes a mutable mjData but only reads it (positions, contacts, lights).
  mjv_updateScene(m_, const_cast<mjData*>(d), opt ? opt : &opt_, nullptr, &cam_, mjCAT_ALL, scn);
  cues_.apply(m_, d, slip, blade_force_N, scn);
  centreShadowsOn(scn, machinePose(ids_, d).centre);
}

}  // namespace gs::render
