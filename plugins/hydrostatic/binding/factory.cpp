// Placeholder until the hydrostatic plugin lands: no configuration builds a front drive yet.
#include "sim/front_drive.h"

namespace gs {

int frontDriveStateSize(HydraulicsConfig) { return 0; }

std::unique_ptr<FrontDrive> makeFrontDrive(HydraulicsConfig, const mjModel*, const ParamSet&) {
  return nullptr;
}

}  // namespace gs
