#pragma once
// Shared helpers of the ECU tests: the default calibration from models/params/ecu.xml, and a
// machine described in engineering units that is turned into the ECU's inputs (J1939 frames
// through the codec, sensors as they are).
#include <string>

#include "core/params.h"
#include "core/units.h"
#include "hydrostatic/ecu/ecu.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "hydrostatic/ecu/j1939.h"

namespace gs::ecu::test {

inline const EcuParams& defaultParams() {
  static const EcuParams p = [] {
    ParamSet ps;
    ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/ecu.xml");
    return loadEcuParams(ps);
  }();
  return p;
}

using gs::kPi;  // core/units.h

// The machine as the sensors and the other controllers see it.
struct Machine {
  double engine_rpm = 1800;
  double torque_pct = 50;         // actual engine % torque (SPN 513)
  double demand_pct = 50;         // driver's demand % torque (SPN 512)
  int selected_gear = 3, current_gear = 3;
  bool park = false;
  double speed_kmh = 5;           // CCVS1 wheel-based speed
  bool speed_available = true;
  bool brake = false;
  double pedal_pct = 30;          // EEC2 accelerator pedal
  bool awd_button = true;
  Mode mode = Mode::WorkTravel;
  int lever = 1;
  // Front motor speeds; negative = the speed Sync aims at for speed_kmh straight ahead (aimRpm:
  // sync_lead above the wheels rolling at the rear's speed), the default, so the engagement
  // completes; once engaged the front then runs sync_lead ahead, inside the slip limiter's band.
  double nL_rpm = -1, nR_rpm = -1;
  // The way the motors turn (dual-channel sensors, signed): +1 forward, -1 reverse, 0 = the
  // direction of the selected gear, else of the lever (a machine driving the way it is asked).
  int travel = 0;
  double p_high_bar = 0, p_low_bar = 0;
  double swash = 0;
  double p2_high_bar = 0, p2_low_bar = 0, swash2 = 0;  // second loop (pump_loops 2)
  double articulation_deg = 0, wheel_steer_deg = 0, inclination_deg = 0;
  bool eec1_present = true;
  bool eec3_present = true;
  double friction_pct = 0;  // EEC3 nominal friction % torque (SPN 514)
};

// Motor speed [rpm] at which the front wheels roll at `kmh` (v / r x N_F).
inline double syncRpm(const EcuParams& p, double kmh) {
  return kmh / 3.6 / p.wheel_radius_m * p.hub_ratio * 60 / (2 * kPi);
}
// Motor speed [rpm] Sync aims at (README state table): the wheels' expected speed with the
// rolling-radius lead, x (1 + sync_lead), so the clutches bite driving, never braking. The
// controller closes them only at or above the wheels' speed, so a machine whose motors turn
// exactly at syncRpm sits on that edge (the CCVS1 count may round the reference either way).
inline double aimRpm(const EcuParams& p, double kmh) {
  return (1 + p.front_lead) * (1 + p.sync_lead) * syncRpm(p, kmh);
}

inline EcuInput inputs(const Machine& m) {
  using namespace j1939;
  EcuInput in;
  if (m.eec1_present)
    in.eec1 = encode(Eec1{valid(m.demand_pct), valid(m.torque_pct), valid(m.engine_rpm)});
  in.eec2 = encode(Eec2{valid(m.pedal_pct)});
  if (m.eec3_present) in.eec3 = encode(Eec3{valid(m.friction_pct)});
  in.etc2 = encode(Etc2{m.park ? parkGear() : gear(m.selected_gear),
                        m.park ? parkGear() : gear(m.current_gear)});
  Ccvs1 c;
  c.wheel_speed_kmh = m.speed_available ? valid(m.speed_kmh) : Value{};
  c.parking_brake = Switch::Off;
  c.brake = m.brake ? Switch::On : Switch::Off;
  in.ccvs1 = encode(c);
  in.awd_button = m.awd_button;
  in.mode = m.mode;
  in.direction = m.lever;
  const double n_sync = aimRpm(defaultParams(), m.speed_kmh);
  // The sensors are dual-channel (signed, + = forward): a machine driving in reverse turns its
  // motors backwards; the magnitudes above are along the drive direction.
  const int sense = m.travel != 0 ? m.travel : m.selected_gear != 0 ? (m.selected_gear > 0 ? 1 : -1) : (m.lever < 0 ? -1 : 1);
  in.motor_speed_left_rpm = sense * (m.nL_rpm < 0 ? n_sync : m.nL_rpm);
  in.motor_speed_right_rpm = sense * (m.nR_rpm < 0 ? n_sync : m.nR_rpm);
  in.pump_pressure_high_bar = m.p_high_bar;
  in.pump_pressure_low_bar = m.p_low_bar;
  in.swash_position = m.swash;
  in.pump2_pressure_high_bar = m.p2_high_bar;
  in.pump2_pressure_low_bar = m.p2_low_bar;
  in.swash2_position = m.swash2;
  in.articulation_deg = m.articulation_deg;
  in.wheel_steer_deg = m.wheel_steer_deg;
  in.inclination_deg = m.inclination_deg;
  return in;
}

// Steps the ECU for `seconds` with the same machine; returns the last output.
inline EcuOutput run(const EcuParams& p, EcuState& s, const Machine& m, double seconds,
                     double dt = 0.002) {
  const EcuInput in = inputs(m);
  EcuOutput o;
  const int n = static_cast<int>(seconds / dt + 0.5);
  for (int i = 0; i < n; ++i) o = ecuStep(p, s, in, dt);
  return o;
}

// Steps the ECU with the same machine until it reports `state` (at most max_s); returns the time
// taken, or -1 if it never did. *out gets the output of the last step.
inline double runUntil(const EcuParams& p, EcuState& s, const Machine& m, AwdState state,
                       double max_s, EcuOutput* out = nullptr, double dt = 0.002) {
  const EcuInput in = inputs(m);
  const int n = static_cast<int>(max_s / dt + 0.5);
  for (int i = 1; i <= n; ++i) {
    const EcuOutput o = ecuStep(p, s, in, dt);
    if (out) *out = o;
    if (o.state == state) return i * dt;
  }
  return -1;
}

}  // namespace gs::ecu::test
