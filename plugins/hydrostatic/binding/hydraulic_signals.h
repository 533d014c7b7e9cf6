#pragma once
// What the hydrostatic front drive reports each step: the host's part (FrontDriveSignals: the
// CSV contract columns and the energy ledger) and its own detail, which the host logs from the
// column table below (registered in plugins/hydrostatic/register.cpp), after its own columns.
#include <vector>

#include "sim/drive_registry.h"
#include "sim/signals.h"

namespace gs {

struct HydraulicSignals : FrontDriveSignals {
  double pump_torque_Nm = 0;  // load on the engine shaft
  // Per-component detail (plugins/hydrostatic/README.md).
  double pressure_a_bar = 0, pressure_b_bar = 0;            // pump 1 ports
  double pressure_motor_left_bar = 0, pressure_motor_right_bar = 0;  // motor A ports
  double pressure_charge_bar = 0, clutch_pressure_bar = 0;
  double motor_speed_left_rpm = 0, motor_speed_right_rpm = 0;
  double motor_torque_left_Nm = 0, motor_torque_right_Nm = 0;  // motor shaft output
  double wheel_torque_left_Nm = 0, wheel_torque_right_Nm = 0;  // after the hub gear
  double pump_flow_ideal_lpm = 0, leakage_flow_lpm = 0, charge_flow_lpm = 0, charge_relief_flow_lpm = 0;
  double makeup_flow_lpm = 0, divider_flow_left_lpm = 0, divider_flow_right_lpm = 0;  // cavitation: the host's part
  int divider_position = 0;
  // The AWD controller's view (ECU control only): state code (ecu::AwdState: 0 off, 1 standby,
  // 2 active, 3 creep, 4 fault, 5 sync, 6 engage, 7 ramp, 8 release), its load share estimate,
  // its rear wheel torque estimate, the front's speed relative to the expected one.
  int awd_state = 0;
  double ecu_load_share = 0, ecu_rear_torque_Nm = 0, ecu_slip_relative = 0;
};

// The drive's own columns, in file order (what register.cpp registers).
std::vector<DriveColumn> hydraulicColumns();
// Hands a step's report to the host: its part into `out`, the columns into `detail`.
void publish(const HydraulicSignals& h, FrontDriveSignals& out, double* detail);
// The report of a logged step, back from the host's signals (tests, tools, replays).
HydraulicSignals hydraulicSignals(const Signals& s);

}  // namespace gs
