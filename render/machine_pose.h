#pragma once
// Where the machine is, as the camera and the cues need it: read from mjData by body name, so the
// renderer depends only on the model's naming contract (models/grader.xml), not on the vehicle.
#include <mujoco/mujoco.h>

namespace gs::render {

struct MachineIds {
  int rear_frame = -1, front_frame = -1, moldboard = -1, blade_site = -1;
  int wheel[6] = {-1, -1, -1, -1, -1, -1};  // FL, FR, RL_F, RL_B, RR_F, RR_B (sim/signals.h order)
  double tyre_radius_m = 0;                  // of the front-left tyre's contact cylinder
  explicit MachineIds(const mjModel* m);     // throws std::runtime_error if a name is missing
};

struct MachinePose {
  double centre[3];   // midway between the tandem centre and the front axle [m]
  double front_axle[3];
  double heading;     // direction tandem centre -> front axle, about +z from +x [rad]
  double pitch;       // same vector's climb angle, + nose up [rad]
};

MachinePose machinePose(const MachineIds& ids, const mjData* d);

}  // namespace gs::render
