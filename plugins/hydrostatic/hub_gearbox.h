#pragma once
// Hub planetary gearbox with the freewheel clutch (thesis sec. 2.3.3, Fig 2.9).
//
// Gear: motor speed = ratio x wheel speed; wheel torque = ratio x eta x motor torque while the
// motor drives the wheel, ratio / eta x motor torque while the wheel drives the motor (overrun),
// blended over hub.efficiency_blend_power_W so the sign change does not chatter.
// Freewheel clutch: pressurised from the control block. Its capacity rises linearly from 0 at
// hub.clutch_release_pressure_bar to hub.clutch_capacity_Nm at hub.clutch_engage_pressure_bar.
// States: locked (motor turns with the wheel) or open (motor has its own speed). An open clutch
// with capacity slips at capacity toward synchronism and locks once the motor-side slip is under
// hub.clutch_sync_radps or changes sign; it opens when its capacity goes to zero (AWD off). The
// wheel then rolls free and the motor stops under its own friction and leakage.
#include "core/params.h"

namespace gs::hyd {

struct HubGearboxParams {
  double ratio = 30, efficiency = 0.96, blend_power_W = 200;
  double clutch_capacity_Nm = 20000, engage_Pa = 15e5, release_Pa = 6e5, time_constant_s = 0.1;
  double sync_radps = 0.5;
  static HubGearboxParams from(const ParamSet& ps);
};

class HubGearbox {
 public:
  explicit HubGearbox(const HubGearboxParams& p) : p_(p) {}
  const HubGearboxParams& params() const { return p_; }
  double ratio() const { return p_.ratio; }
  // Wheel-side torque for a motor-side torque at motor speed w_m (power-flow dependent efficiency).
  double wheelTorque(double motor_torque_Nm, double motor_speed_radps) const;
  // Clutch capacity on the wheel side for a clutch pressure.
  double clutchCapacityNm(double clutch_Pa) const;

 private:
  HubGearboxParams p_;
};

}  // namespace gs::hyd
