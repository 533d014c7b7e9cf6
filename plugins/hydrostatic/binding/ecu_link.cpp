// The AWD controller on the machine: J1939 frames and sensors from the machine's signals
// (ecu_link.h has the mapping).
#include "hydrostatic/binding/ecu_link.h"

#include <cmath>
#include <cstring>

#include "hydrostatic/circuit.h"
#include "hydrostatic/hydro_units.h"

namespace gs {

ecu::Mode ecuMode(Mode m) {
  switch (m) {
    case Mode::Park: return ecu::Mode::Park;
    case Mode::Work: return ecu::Mode::WorkTravel;
    case Mode::Travel: return ecu::Mode::Travel;
    case Mode::Creep: return ecu::Mode::Creep;
  }
  return ecu::Mode::Park;
}

int leverDirection(const OperatorInputs& in) {
  if (in.gear != 0) return in.gear > 0 ? 1 : -1;
  if (in.mode == Mode::Creep) return in.direction > 0 ? 1 : in.direction < 0 ? -1 : 0;
  return 0;
}

ecu::EcuInput makeEcuInput(const EcuLinkParams& lp, const OperatorInputs& in, const Signals& prev,
                           double engine_speed_rpm, const EcuSensors& s, int latched_direction) {
  namespace j = j1939;
  ecu::EcuInput e;
  const bool park = in.mode == Mode::Park;

  j::Eec1 eec1;
  const double pct = prev.engine_torque_Nm / lp.engine_reference_torque_Nm * 100.0;
  eec1.actual_torque_pct = j::valid(pct);
  eec1.driver_demand_torque_pct = j::valid(pct);
  eec1.engine_speed_rpm = j::valid(engine_speed_rpm);
  e.eec1 = j::encode(eec1);

  j::Eec2 eec2;
  eec2.accelerator_pedal_pct = j::valid(in.throttle_pct);
  e.eec2 = j::encode(eec2);

  j::Eec3 eec3;
  eec3.nominal_friction_pct = j::valid(prev.engine_friction_Nm / lp.engine_reference_torque_Nm * 100.0);
  e.eec3 = j::encode(eec3);

  j::Etc2 etc2;
  etc2.selected = park ? j::parkGear() : j::gear(in.gear);
  etc2.current = park ? j::parkGear() : j::gear(prev.gear_engaged);
  e.etc2 = j::encode(etc2);

  j::Ccvs1 cc;
  const double rear_rpm = 0.25 * (prev.wheel_speed_rpm[RL_F] + prev.wheel_speed_rpm[RL_B] +
                                  prev.wheel_speed_rpm[RR_F] + prev.wheel_speed_rpm[RR_B]);
  cc.wheel_speed_kmh = j::valid(std::fabs(rear_rpm) * kRadpsPerRpm * lp.ccvs1_wheel_radius_m * 3.6);
  cc.brake = in.brake_pct > lp.brake_switch_pct ? j::Switch::On : j::Switch::Off;
  cc.parking_brake = park ? j::Switch::On : j::Switch::Off;
  e.ccvs1 = j::encode(cc);

  e.awd_button = in.awd;
  e.mode = ecuMode(in.mode);
  e.direction = leverDirection(in);
  e.motor_speed_left_rpm = s.motor_speed_left_rpm;  // dual-channel sensors: signed
  e.motor_speed_right_rpm = s.motor_speed_right_rpm;
  const bool reverse = latched_direction < 0;
  e.pump_pressure_high_bar = reverse ? s.port_b_bar[0] : s.port_a_bar[0];
  e.pump_pressure_low_bar = reverse ? s.port_a_bar[0] : s.port_b_bar[0];
  e.swash_position = s.swash_position[0];
  e.pump2_pressure_high_bar = reverse ? s.port_b_bar[1] : s.port_a_bar[1];
  e.pump2_pressure_low_bar = reverse ? s.port_a_bar[1] : s.port_b_bar[1];
  e.swash2_position = s.swash_position[1];
  e.articulation_deg = prev.articulation_deg;
  // A sensor's steps (rounded to the nearest): the knuckle servos flex by up to ~0.2 deg in an
  // articulated turn; below half a step that reads as no steer (ecu.xml says why it is coarse).
  const double res = lp.steer_sensor_resolution_deg;
  e.wheel_steer_deg = res > 0 ? res * std::round(prev.wheel_steer_deg / res) : prev.wheel_steer_deg;
  e.inclination_deg = prev.pitch_deg;
  e.front_wheel_speed_left_rpm = prev.wheel_speed_rpm[FL];
  e.front_wheel_speed_right_rpm = prev.wheel_speed_rpm[FR];
  e.front_wheel_sensors = true;
  return e;
}

bool readEcuLinkState(const mjModel* m, const mjData* d, EcuLinkState* out) {
  if (m->nuserdata < kFrontDriveDoubles) return false;
  std::memcpy(static_cast<void*>(out), d->userdata + kEcuLinkOffset, sizeof *out);
  return true;
}

bool readCircuitState(const mjModel* m, const mjData* d, hyd::CircuitState* out) {
  if (m->nuserdata < kFrontDriveDoubles) return false;
  std::memcpy(static_cast<void*>(out), d->userdata + kCircuitStateOffset, sizeof *out);
  return true;
}

}  // namespace gs
