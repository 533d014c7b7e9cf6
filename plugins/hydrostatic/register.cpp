// The plugin's one register file (MuJoCo's mjPLUGIN_LIB_INIT pattern): linking the plugin
// (CMake target gs_machine links it whole) hands the host its drive, state size and columns.
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/binding/hydrostatic_drive.h"
#include "hydrostatic/ecu/ecu.h"
#include "sim/drive_registry.h"

namespace {

const char* stateName(int s) { return gs::ecu::toString(static_cast<gs::ecu::AwdState>(s)); }

std::string reasonText(unsigned r) {
  std::string t;
  for (int b = 0; b < gs::ecu::kReasonBits; ++b)
    if (r & (1u << b)) t += (t.empty() ? "" : ", ") + std::string(gs::ecu::reasonName(1u << b));
  return t.empty() ? "none" : t;
}

[[maybe_unused]] const bool registered = [] {
  gs::registerFrontDrivePlugin({"hydrostatic", gs::hydrostaticStateSize, gs::makeHydrostaticDrive,
                                gs::hydraulicColumns(), stateName, reasonText});
  return true;
}();

}  // namespace
