#pragma once
// Where a front-drive plugin makes itself known to the host (MuJoCo's mjp_registerPlugin
// pattern): the plugin's own register file calls registerFrontDrivePlugin once, at load time,
// and the host asks the registry, never the plugin, for the drive, its state size and its columns.
// A program gets the plugin by linking it (CMake target gs_machine).
#include <memory>
#include <string>
#include <vector>

#include "core/params.h"
#include "scenario/scenario.h"
#include "sim/front_drive.h"

namespace gs {

// One of the plugin's own timeseries.csv columns, appended after the host's drive columns.
struct DriveColumn {
  const char* name;     // with its unit
  const char* fmt;      // as TimeseriesColumn::fmt
  const char* meaning;  // for docs/columns.md
};

struct FrontDrivePlugin {
  const char* name;
  // mjtNum the drive keeps in d->userdata (its state per mjData, so mj_copyData and mj_resetData
  // copy and clear it); the scene builder reserves it with <size nuserdata>.
  int (*state_size)(HydraulicsConfig config);
  // The drive for a configuration other than none. Throws InputError if the model or the
  // parameters do not fit it. `control`: ecu (the controller commands the drive) or manual.
  std::unique_ptr<FrontDrive> (*create)(HydraulicsConfig config, const mjModel* m, const ParamSet& p,
                                        HydraulicsControl control);
  std::vector<DriveColumn> columns;  // at most kMaxDriveColumns (signals.h)
  // Names of FrontDriveSignals::controller_state and controller_reasons for the run monitor's
  // awd_state events (null: numbers only).
  const char* (*state_name)(int state) = nullptr;
  std::string (*reason_text)(unsigned reasons) = nullptr;
};

// Called once by the plugin's register file; throws std::logic_error on a second plugin or too
// many columns.
void registerFrontDrivePlugin(FrontDrivePlugin plugin);

// The drive's state size for a configuration: 0 for none.
int frontDriveStateSize(HydraulicsConfig config);
// The drive for the configuration; nullptr for none (the front axle is dead: its wheels
// freewheel). std::logic_error when the program was linked without a plugin.
std::unique_ptr<FrontDrive> makeFrontDrive(HydraulicsConfig config, const mjModel* m, const ParamSet& p,
                                           HydraulicsControl control = HydraulicsControl::Ecu);
// The registered plugin's columns (empty without one).
const std::vector<DriveColumn>& frontDriveColumns();
// Its controller's state and reason names ("state 3" and "reasons 0x4" without a plugin or names).
std::string frontDriveStateName(int state);
std::string frontDriveReasonText(unsigned reasons);

}  // namespace gs
