#pragma once
// Clutch / inching between the engine and the transmission input.
//
// The clutch is a FrictionElement whose stiffness and damping are defined on the OUTPUT (sprocket)
// side of the gear train: the wheels are stepped explicitly by MuJoCo with the torque computed at
// the start of the step, so what must be bounded is the stiffness the wheels see, and that must
// not grow with ratio^2 in low gears. The wind-up is phi = q_engine/i - q_out, its torque
// T_out = K_out phi + C_out (w_e/i - w_out) goes to the differential, and the engine feels
// T_in = T_out h / i (h from the transmission efficiency, see transmission.h).
//
// Capacity (engine side) = clutch.capacity_Nm * (1 - inching/100), zero in neutral or while
// shifting; on the output side that is capacity * |i| / h, so the clutch slips at the same engine
// torque whatever the gear.
//
// Modulation, as a powershift transmission's control valve does it: after each engagement the
// capacity ramps from 0 to full over clutch.engage_time_s, and an anti-stall factor (smoothstep of
// engine speed between clutch.antistall_low_rpm and clutch.antistall_high_rpm) lowers it while
// the engine is lugged down, so a launch in a high gear or blocked wheels slip the clutch instead
// of stalling the engine (the capacity, 1800 Nm, is well above the engine's ~840 Nm).
#include "core/params.h"
#include "powertrain/engine.h"
#include "powertrain/friction_element.h"
#include "powertrain/transmission.h"

namespace gs {

struct ClutchParams {
  double capacity_Nm = 1800;               // engine side, fully closed
  double stiffness_out_Nm_per_rad = 1.5e6;  // driveline coupling, output side
  double damping_out_Nms_per_rad = 4e4;
  double engage_time_s = 0.8;
  double antistall_low_rpm = 500, antistall_high_rpm = 700;
  static ClutchParams from(const ParamSet& ps);
};

class Clutch {
 public:
  explicit Clutch(const ClutchParams& p)
      : p_(p), e_(p.stiffness_out_Nm_per_rad, p.damping_out_Nms_per_rad) {}
  void reset();

  // Engine-side capacity for an inching pedal in % (0 = closed, 100 = open).
  double capacityNm(double inching_pct) const;

  // Gear open (neutral or shifting): no torque; the wind-up is released.
  void open();
  // Starts a step with the gear engaged at signed ratio i: advances the wind-up with the speeds
  // at the start of the step and returns the engine-side clutch torque as a function of the new
  // engine speed (for the engine's implicit step).
  ClampedAffine begin(const Transmission& tr, double ratio, double engine_speed_radps,
                      double output_speed_radps, double capacity_in_Nm, double dt_s);
  // Ends the step at the new engine speed: returns the output-side torque (to the differential)
  // and sets the slip state; phi is reset onto the capacity when it slips.
  double finish(double new_engine_speed_radps);

  bool slipping() const { return engaged_ && e_.slipping(); }
  double windupRad() const { return e_.windupRad(); }
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(e_, engaged_, last_dt_s_, since_engage_s_, ratio_, w_out_, cap_out_);
  }

 private:
  ClutchParams p_;
  FrictionElement e_;
  bool engaged_ = false;
  double last_dt_s_ = 0;
  double since_engage_s_ = 0;
  // per-step
  double ratio_ = 0, w_out_ = 0, cap_out_ = 0;
};

}  // namespace gs
