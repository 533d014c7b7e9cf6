#pragma once
// Camera modes for videos. Built-in modes follow the machine (chase: behind, 40 deg off the right
// rear, its elevation tilted with the ground so a slope looks level; chase_level: the same with
// a fixed elevation, so the horizon stays level and a grade shows as the ground tilting; front: ahead, off the left front, the moldboard in view; side: the right side in
// profile; top: plan view, world-aligned; wheel: close on the front-left wheel); any other
// name must be a camera in the model (track_side, track_iso, track_front), used as it is.
// Smoothing runs on video time (one update per frame), so a video is the same whatever the
// physics step, and the same every run.
#include <mujoco/mujoco.h>

#include <string>

#include "render/machine_pose.h"

namespace gs::render {

class CameraRig {
 public:
  // Throws FlagError("--camera", ...) when the name is neither a mode nor a model camera.
  CameraRig(const mjModel* m, const std::string& mode);
  // Places `cam` for a frame `dt` seconds of video after the previous one (dt = 0: first frame).
  void update(const mjModel* m, const mjData* d, double dt, mjvCamera* cam);

 private:
  enum class Mode { Chase, ChaseLevel, Front, Side, Top, Wheel, Fixed };
  Mode mode_;
  int fixedId_ = -1;
  MachineIds ids_;
  bool started_ = false;
  double heading_ = 0, pitch_ = 0, lookZ_ = 0;  // low-passed pose [rad, rad, m]
};

}  // namespace gs::render
