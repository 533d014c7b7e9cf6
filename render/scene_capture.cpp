#include "render/scene_capture.h"

#include "render/render_model.h"

namespace gs::render {

SceneCapture::SceneCapture(const mjModel* renderModel, const std::string& camera)
    : m_(renderModel), d_(nullptr), rig_(renderModel, camera), cues_(renderModel), ids_(renderModel) {
  d_ = mj_makeData(m_);
  mjv_defaultOption(&opt_);
  mjv_defaultCamera(&cam_);
}

SceneCapture::~SceneCapture() { mj_deleteData(d_); }

void SceneCapture::displaySlip(const Signals& s, double out[kWheels]) const {
  render::displaySlip(s, ids_.tyre_radius_m, out);
}

void SceneCapture::capture(const mjtNum* qpos, const double slip[6], double blade_force_N, double dt,
                           mjvScene* scn, const mjvOption* opt) {
  // The position stage of mj_forward as the physics ran it, less its dynamics: frames of bodies,
  // geoms and sites, subtree centres of mass (the trackcom cameras follow them), cameras, lights.
  mju_copy(d_->qpos, qpos, m_->nq);
  mj_kinematics(m_, d_);
  mj_comPos(m_, d_);
  mj_camlight(m_, d_);
  rig_.update(m_, d_, dt, &cam_);
  mjv_updateScene(m_, d_, opt ? opt : &opt_, nullptr, &cam_, mjCAT_ALL, scn);
  cues_.apply(m_, d_, slip, blade_force_N, scn);
  centreShadowsOn(scn, machinePose(ids_, d_).centre);
}

}  // namespace gs::render
