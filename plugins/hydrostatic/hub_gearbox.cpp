#include "hydrostatic/hub_gearbox.h"

#include <algorithm>
#include <cmath>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

HubGearboxParams HubGearboxParams::from(const ParamSet& ps) {
  HubGearboxParams p;
  p.ratio = ps.get("hub.ratio");
  p.efficiency = ps.get("hub.efficiency");
  p.blend_power_W = ps.get("hub.efficiency_blend_power_W");
  p.clutch_capacity_Nm = ps.get("hub.clutch_capacity_Nm");
  p.engage_Pa = ps.get("hub.clutch_engage_pressure_bar") * kPaPerBar;
  p.release_Pa = std::min(ps.get("hub.clutch_release_pressure_bar") * kPaPerBar, p.engage_Pa - 1.0);
  p.time_constant_s = ps.get("hub.clutch_time_constant_s");
  p.sync_radps = ps.get("hub.clutch_sync_radps");
  return p;
}

double HubGearbox::wheelTorque(double t, double w) const {
  const double s = 0.5 * (1.0 + std::tanh(t * w / p_.blend_power_W));  // 1 = motor drives
  const double eta = s * p_.efficiency + (1.0 - s) / p_.efficiency;
  return p_.ratio * eta * t;
}

double HubGearbox::clutchCapacityNm(double pc) const {
  return p_.clutch_capacity_Nm * std::clamp((pc - p_.release_Pa) / (p_.engage_Pa - p_.release_Pa), 0.0, 1.0);
}

}  // namespace gs::hyd
