#include "sim/drive_registry.h"

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace gs {

namespace {
// Constructed on first use: registration runs during static initialisation, in any order.
std::optional<FrontDrivePlugin>& registered() {
  static std::optional<FrontDrivePlugin> p;
  return p;
}

const FrontDrivePlugin& plugin() {
  if (!registered())
    throw std::logic_error("no front-drive plugin is linked into this program (CMake target gs_machine)");
  return *registered();
}
}  // namespace

void registerFrontDrivePlugin(FrontDrivePlugin p) {
  if (registered()) throw std::logic_error(std::string("a second front-drive plugin: ") + p.name);
  if (p.columns.size() > static_cast<std::size_t>(kMaxDriveColumns))
    throw std::logic_error(std::string("front-drive plugin ") + p.name + " has more columns than kMaxDriveColumns");
  registered() = std::move(p);
}

int frontDriveStateSize(HydraulicsConfig config) {
  return config == HydraulicsConfig::None ? 0 : plugin().state_size(config);
}

std::unique_ptr<FrontDrive> makeFrontDrive(HydraulicsConfig config, const mjModel* m, const ParamSet& p,
                                           HydraulicsControl control) {
  if (config == HydraulicsConfig::None) return nullptr;
  return plugin().create(config, m, p, control);
}

const std::vector<DriveColumn>& frontDriveColumns() {
  static const std::vector<DriveColumn> none;
  return registered() ? registered()->columns : none;
}

std::string frontDriveStateName(int state) {
  if (registered() && registered()->state_name) return registered()->state_name(state);
  return "state " + std::to_string(state);
}

std::string frontDriveReasonText(unsigned reasons) {
  if (registered() && registered()->reason_text) return registered()->reason_text(reasons);
  char buf[24];
  std::snprintf(buf, sizeof buf, "reasons 0x%x", reasons);
  return buf;
}

}  // namespace gs
