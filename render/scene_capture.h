#pragma once
// One frame's 3-D scene, captured from the live simulation: the full visual model posed from the
// physics' positions (its own mjData: qpos copied, kinematics only), the camera placed for this
// frame, MuJoCo's geoms copied into an mjvScene (mjv_updateScene), the slip and blade cues added
// and the shadow box moved onto the machine. Runs on the physics thread; needs no GL context.
#include <mujoco/mujoco.h>

#include <string>

#include "render/camera.h"
#include "render/cues.h"

namespace gs::render {

class SceneCapture {
 public:
  // renderModel: from makeRenderModel() of the visual model (Simulation::compileVisualModel; the
  // clip planes are read from it). Throws FlagError for an unknown camera.
  SceneCapture(const mjModel* renderModel, const std::string& camera);
  ~SceneCapture();
  SceneCapture(const SceneCapture&) = delete;
  SceneCapture& operator=(const SceneCapture&) = delete;

  // dt: video time since the previous frame (0 for the first). `opt` null: MuJoCo's defaults.
  // Per-wheel slip as the cues and the HUD show it (see displaySlip).
  void displaySlip(const Signals& s, double out[kWheels]) const;

  // qpos: the physics model's positions the frame shows (Simulation::posedQpos(); the same layout).
  void capture(const mjtNum* qpos, const double slip[6], double blade_force_N, double dt, mjvScene* scn,
               const mjvOption* opt = nullptr);

 private:
  const mjModel* m_;
  mjData* d_;  // the visual model's pose; only positions are computed
  CameraRig rig_;
  SceneCues cues_;
  MachineIds ids_;
  mjvOption opt_;
  mjvCamera cam_;
};

}  // namespace gs::render
