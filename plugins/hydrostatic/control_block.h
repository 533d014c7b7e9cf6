#pragma once
// Hydraulic control block (thesis sec. 2.3.5, Fig 2.11): the forward/reverse solenoid valves
// select the line that is to carry the high pressure (the commanded direction: A forward, B
// reverse) and pass its pressure through the ball valve to the clutch valve; with neither
// energised the ball (shuttle) valve takes the higher of the two. The clutch valve (the AWD
// command) connects that supply to the hub clutches; the clutch pressure follows it through a
// first-order fill lag and vents to zero when the valve closes.
#include "core/params.h"

namespace gs::hyd {

class ControlBlock {
 public:
  explicit ControlBlock(double fill_time_constant_s) : tau_(fill_time_constant_s) {}
  // Supply pressure for the clutch valve: direction +1 / -1 / 0 (F, R, none).
  static double supplyPa(int direction, double p_a, double p_b);
  // New clutch pressure after dt.
  double advanceClutch(double p_clutch, bool clutch_valve, double supply_Pa, double dt_s) const;

 private:
  double tau_;
};

}  // namespace gs::hyd
