// The plugin's one register file (MuJoCo's mjPLUGIN_LIB_INIT pattern): linking the plugin
// (CMake target gs_machine links it whole) hands the host its drive, state size and columns.
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/binding/hydrostatic_drive.h"
#include "sim/drive_registry.h"

namespace {

[[maybe_unused]] const bool registered = [] {
  gs::registerFrontDrivePlugin({"hydrostatic", gs::hydrostaticStateSize, gs::makeHydrostaticDrive,
                                gs::hydraulicColumns()});
  return true;
}();

}  // namespace
