#include "render/machine_pose.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/model_ids.h"
#include "sim/signals.h"

namespace gs::render {

namespace {

int need(const mjModel* m, mjtObj type, const std::string& name) {
  return gs::need(m, type, name, "models/grader.xml", "the renderer");
}

}  // namespace

MachineIds::MachineIds(const mjModel* m) {
  rear_frame = need(m, mjOBJ_BODY, "rear_frame");
  front_frame = need(m, mjOBJ_BODY, "front_frame");
  moldboard = need(m, mjOBJ_BODY, "moldboard");
  blade_site = need(m, mjOBJ_SITE, "blade_edge");
  for (int w = 0; w < kWheels; ++w) wheel[w] = need(m, mjOBJ_BODY, std::string("wheel_") + kWheelNames[w]);
  tyre_radius_m = m->geom_size[3 * need(m, mjOBJ_GEOM, "tyre_fl")];
}

MachinePose machinePose(const MachineIds& ids, const mjData* d) {
  MachinePose p;
  const mjtNum* rear = d->xpos + 3 * ids.rear_frame;
  const mjtNum* fl = d->xpos + 3 * ids.wheel[0];
  const mjtNum* fr = d->xpos + 3 * ids.wheel[1];
  double v[3];
  for (int i = 0; i < 3; ++i) {
    p.front_axle[i] = 0.5 * (fl[i] + fr[i]);
    p.centre[i] = 0.5 * (rear[i] + p.front_axle[i]);
    v[i] = p.front_axle[i] - rear[i];
  }
  p.heading = std::atan2(v[1], v[0]);
  p.pitch = std::atan2(v[2], std::hypot(v[0], v[1]));
  return p;
}

}  // namespace gs::render
