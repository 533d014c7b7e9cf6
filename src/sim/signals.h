#pragma once
// Everything the logger writes for one sample; filled once per step by the vehicle binding.
// SI units except where the name says otherwise (rpm, km/h, bar, cc, L/min, kW, %).
#include <array>

#include "scenario/schedule.h"

namespace gs {

enum Wheel { FL = 0, FR, RL_F, RL_B, RR_F, RR_B, kWheels };
inline bool isFront(int w) { return w == FL || w == FR; }

// What the hydrostatic front drive reports each step (docs/design.md section 4 columns).
struct HydraulicSignals {
  bool awd_active = false;
  double pump_displacement_cc = 0, motor_displacement_left_cc = 0, motor_displacement_right_cc = 0;
  double pressure_high_bar = 0, pressure_low_bar = 0;
  double front_torque_desired_Nm = 0, front_torque_actual_Nm = 0;
  bool diff_lock = false;
  double pump_flow_lpm = 0, relief_flow_lpm = 0, flushing_flow_lpm = 0;
  double hydraulic_power_in_kW = 0, hydraulic_power_out_kW = 0;
  double pump_torque_Nm = 0;  // load on the engine shaft
  // Per-component detail (plugins/hydrostatic/README.md); appended to the CSV after the contract.
  double pressure_a_bar = 0, pressure_b_bar = 0;            // pump 1 ports
  double pressure_motor_left_bar = 0, pressure_motor_right_bar = 0;  // motor A ports
  double pressure_charge_bar = 0, clutch_pressure_bar = 0;
  double motor_speed_left_rpm = 0, motor_speed_right_rpm = 0;
  double motor_torque_left_Nm = 0, motor_torque_right_Nm = 0;  // motor shaft output
  double wheel_torque_left_Nm = 0, wheel_torque_right_Nm = 0;  // after the hub gear
  double pump_flow_ideal_lpm = 0, leakage_flow_lpm = 0, charge_flow_lpm = 0, charge_relief_flow_lpm = 0;
  double makeup_flow_lpm = 0, divider_flow_left_lpm = 0, divider_flow_right_lpm = 0, cavitation_flow_lpm = 0;
  double pump_shaft_power_kW = 0, motor_shaft_power_kW = 0;
  double loss_leakage_kW = 0, loss_relief_kW = 0, loss_charge_relief_kW = 0, loss_makeup_kW = 0;
  double loss_flushing_kW = 0, loss_divider_kW = 0, loss_friction_kW = 0, loss_hub_kW = 0;
  double stored_power_kW = 0;
  int divider_position = 0;
  int newton_iterations = 0;
  // The AWD controller's view (ECU control only): state code (ecu::AwdState: 0 off, 1 standby,
  // 2 active, 3 creep, 4 fault, 5 sync, 6 engage, 7 ramp, 8 release), its load share estimate,
  // its rear wheel torque estimate, the front's speed relative to the expected one.
  int awd_state = 0;
  double ecu_load_share = 0, ecu_rear_torque_Nm = 0, ecu_slip_relative = 0;
};

struct Signals {
  double t_s = 0;
  OperatorInputs in;
  int gear_engaged = 0;
  bool shifting = false, clutch_slipping = false;
  double engine_speed_rpm = 0, engine_desired_rpm = 0, engine_torque_Nm = 0, engine_friction_Nm = 0;
  double clutch_torque_Nm = 0, pump_load_torque_Nm = 0;
  double sprocket_torque_left_Nm = 0, sprocket_torque_right_Nm = 0;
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
  HydraulicSignals hyd;  // filled by the front-drive plugin; zero when the configuration is none
  double x_m = 0, y_m = 0, z_m = 0, pitch_deg = 0, heading_deg = 0;
  double articulation_deg = 0;
};

}  // namespace gs
