#pragma once
// Everything the logger writes for one sample; filled once per step by the vehicle binding and
// the front-drive plugin.
// SI units except where the name says otherwise (rpm, km/h, bar, cc, L/min, kW, %).
#include <array>

#include "scenario/schedule.h"

namespace gs {

enum Wheel { FL = 0, FR, RL_F, RL_B, RR_F, RR_B, kWheels };
// Their names, in enum order, as the model's bodies and joints and the CSV's columns end.
constexpr const char* kWheelNames[kWheels] = {"fl", "fr", "rl_f", "rl_b", "rr_f", "rr_b"};
inline bool isFront(int w) { return w == FL || w == FR; }

// What the front drive reports each step that the host itself uses (front_drive.h): the drive
// columns of the CSV contract (README "Outputs", docs/design.md section 4), which the logger
// writes among its own, and the power flows the energy ledger integrates into summary.json.
// Zero when the configuration is none. The drive's own detail is not here: it goes into
// Signals::drive_detail, in the order of the column table its plugin registers.
struct FrontDriveSignals {
  bool awd_active = false;
  double pump_displacement_cc = 0, motor_displacement_left_cc = 0, motor_displacement_right_cc = 0;
  double pressure_high_bar = 0, pressure_low_bar = 0;
  double front_torque_desired_Nm = 0, front_torque_actual_Nm = 0;
  bool diff_lock = false;
  double pump_flow_lpm = 0, relief_flow_lpm = 0, flushing_flow_lpm = 0;
  double hydraulic_power_in_kW = 0, hydraulic_power_out_kW = 0;
  // Energy ledger (sim/energy_ledger.h): shaft powers, the rate stored in the lines, the losses.
  double pump_shaft_power_kW = 0, motor_shaft_power_kW = 0, stored_power_kW = 0;
  double loss_leakage_kW = 0, loss_relief_kW = 0, loss_charge_relief_kW = 0, loss_makeup_kW = 0;
  double loss_flushing_kW = 0, loss_divider_kW = 0, loss_friction_kW = 0, loss_hub_kW = 0;
  // Ground truth for the run monitor (sim/event_monitor.h): what the drive's physics did, not
  // what its controller believes. Left, right.
  double wheel_torque_Nm[2] = {};     // at the front wheels, after the hub gears
  double wheel_joint_speed_radps[2] = {};  // each front wheel on its axle, the speed that torque acted at
  double motor_speed_rpm[2] = {};     // drive side of each hub clutch (motor shaft), signed
  double hub_ratio = 0;               // motor speed / wheel speed with the clutch locked
  double clutch_capacity_Nm[2] = {};  // hub clutch torque capacity, wheel side; 0 = open
  bool clutch_locked[2] = {};
  double cavitation_flow_lpm = 0;     // what the low side lacks
  double pressure_limit_bar = 0;      // the drive's own pressure limit (controller cut-off); 0 = none
  int controller_state = 0;           // the drive's controller state (its plugin names them)
  unsigned controller_reasons = 0;    //   and why it is not driving (bits, named by the plugin)
  // Stated validity of the drive's component models, checked by the monitor (out_of_range).
  struct RangeCheck {
    const char* what = nullptr;  // component and quantity, with its unit
    double value = 0, max = 0;
  };
  static constexpr int kMaxRangeChecks = 6;
  RangeCheck range[kMaxRangeChecks];
  int range_checks = 0;
};

// Every field, for checkpoints (core/archive.h): listed once, beside the fields.
template <class Ar>
void visit(Ar& ar, FrontDriveSignals::RangeCheck& x) {
  ar(x.what, x.value, x.max);
}
template <class Ar>
void visit(Ar& ar, FrontDriveSignals& x) {
  ar(x.awd_active, x.pump_displacement_cc, x.motor_displacement_left_cc, x.motor_displacement_right_cc,
     x.pressure_high_bar, x.pressure_low_bar, x.front_torque_desired_Nm, x.front_torque_actual_Nm, x.diff_lock,
     x.pump_flow_lpm, x.relief_flow_lpm, x.flushing_flow_lpm, x.hydraulic_power_in_kW, x.hydraulic_power_out_kW);
  ar(x.pump_shaft_power_kW, x.motor_shaft_power_kW, x.stored_power_kW, x.loss_leakage_kW, x.loss_relief_kW,
     x.loss_charge_relief_kW, x.loss_makeup_kW, x.loss_flushing_kW, x.loss_divider_kW, x.loss_friction_kW,
     x.loss_hub_kW);
  ar(x.wheel_torque_Nm, x.wheel_joint_speed_radps, x.motor_speed_rpm, x.hub_ratio, x.clutch_capacity_Nm,
     x.clutch_locked, x.cavitation_flow_lpm, x.pressure_limit_bar, x.controller_state, x.controller_reasons,
     x.range, x.range_checks);
}

// Room for a drive plugin's own columns (its DriveColumn table, drive_registry.h).
constexpr int kMaxDriveColumns = 48;

struct Signals {
  double t_s = 0;
  OperatorInputs in;
  int gear_engaged = 0;
  bool shifting = false, clutch_slipping = false;
  double engine_speed_rpm = 0, engine_desired_rpm = 0, engine_torque_Nm = 0, engine_friction_Nm = 0;
  double clutch_torque_Nm = 0, pump_load_torque_Nm = 0;
  double sprocket_torque_left_Nm = 0, sprocket_torque_right_Nm = 0;
  double sprocket_speed_left_radps = 0, sprocket_speed_right_radps = 0;  // the chains' speed the torque acted at
  double vehicle_speed_kmh = 0;
  double fuel_rate_lph = 0;               // from the BSFC map (powertrain/fuel_map.h)
  double draft_demand_N = 0;              // blade_force_N, or the load car's demand
  double draft_force_N = 0;               // the draft acting, + against forward motion
  double draft_power_kW = 0;              // drawbar power: draft x blade speed (>= 0)
  double wheel_speed_rpm[kWheels] = {};   // absolute spin about the axle
  double normal_N[kWheels] = {};
  double traction_N[kWheels] = {};        // longitudinal ground force on the tyre, + forward
  double lateral_N[kWheels] = {};
  double slip[kWheels] = {};
  double brake_torque_Nm[kWheels] = {};
  FrontDriveSignals hyd;  // filled by the front-drive plugin; zero when the configuration is none
  std::array<double, kMaxDriveColumns> drive_detail{};  // the plugin's own columns, in its table's order
  double x_m = 0, y_m = 0, z_m = 0, pitch_deg = 0, heading_deg = 0;
  double articulation_deg = 0;
  // Front-wheel steering (issue 28): each knuckle's Ackermann command and actual angle (+ = left,
  // relative to the front frame), the actual mean (bicycle) steer the steer sensor reads
  // (sim/steering.h), and each wheel's actual lean (+ = top to the left).
  double steer_cmd_deg[2] = {}, steer_deg[2] = {}, wheel_steer_deg = 0, lean_deg[2] = {};
};

template <class Ar>
void visit(Ar& ar, Signals& x) {
  ar(x.t_s, x.in, x.gear_engaged, x.shifting, x.clutch_slipping, x.engine_speed_rpm, x.engine_desired_rpm,
     x.engine_torque_Nm, x.engine_friction_Nm, x.clutch_torque_Nm, x.pump_load_torque_Nm);
  ar(x.sprocket_torque_left_Nm, x.sprocket_torque_right_Nm, x.sprocket_speed_left_radps, x.sprocket_speed_right_radps,
     x.vehicle_speed_kmh, x.fuel_rate_lph, x.draft_demand_N, x.draft_force_N, x.draft_power_kW);
  ar(x.wheel_speed_rpm, x.normal_N, x.traction_N, x.lateral_N, x.slip, x.brake_torque_Nm, x.hyd, x.drive_detail);
  ar(x.x_m, x.y_m, x.z_m, x.pitch_deg, x.heading_deg, x.articulation_deg);
  ar(x.steer_cmd_deg, x.steer_deg, x.wheel_steer_deg, x.lean_deg);
}

}  // namespace gs
