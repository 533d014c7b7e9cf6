#include "hydrostatic/binding/hydraulic_signals.h"

namespace gs {

namespace {

// One detail column: its entry in the host's table and how it reads and writes the report.
struct Column {
  DriveColumn doc;
  double (*get)(const HydraulicSignals&);
  void (*set)(HydraulicSignals&, double);
};

const std::vector<Column>& columns() {
#define COL(name, field, fmt, meaning)                                      \
  {{name, fmt, meaning},                                                    \
   [](const HydraulicSignals& h) { return double(h.field); },               \
   [](HydraulicSignals& h, double v) { h.field = static_cast<decltype(h.field)>(v); }}
  static const std::vector<Column> cols = {
      COL("pressure_a_bar", pressure_a_bar, "%.6g", "pump port A pressure"),
      COL("pressure_b_bar", pressure_b_bar, "%.6g", "pump port B pressure"),
      COL("pressure_motor_left_bar", pressure_motor_left_bar, "%.6g", "left wheel-motor port pressure"),
      COL("pressure_motor_right_bar", pressure_motor_right_bar, "%.6g", "right wheel-motor port pressure"),
      COL("pressure_charge_bar", pressure_charge_bar, "%.6g", "charge circuit pressure"),
      COL("clutch_pressure_bar", clutch_pressure_bar, "%.6g", "hub clutch actuation pressure"),
      COL("motor_speed_left_rpm", motor_speed_left_rpm, "%.6g", "left wheel-motor shaft speed"),
      COL("motor_speed_right_rpm", motor_speed_right_rpm, "%.6g", "right wheel-motor shaft speed"),
      COL("motor_torque_left_Nm", motor_torque_left_Nm, "%.6g", "left wheel-motor shaft torque"),
      COL("motor_torque_right_Nm", motor_torque_right_Nm, "%.6g", "right wheel-motor shaft torque"),
      COL("wheel_torque_fl_Nm", wheel_torque_left_Nm, "%.6g", "front-left wheel torque after the hub planetary"),
      COL("wheel_torque_fr_Nm", wheel_torque_right_Nm, "%.6g", "front-right wheel torque after the hub planetary"),
      COL("pump_torque_engine_Nm", pump_torque_Nm, "%.6g", "pump torque on the engine shaft"),
      COL("pump_flow_ideal_lpm", pump_flow_ideal_lpm, "%.6g", "pump geometric flow (displacement x speed)"),
      COL("leakage_flow_lpm", leakage_flow_lpm, "%.6g", "internal leakage of pump and motors"),
      COL("charge_flow_lpm", charge_flow_lpm, "%.6g", "charge pump delivery"),
      COL("charge_relief_flow_lpm", charge_relief_flow_lpm, "%.6g", "flow over the charge relief valve"),
      COL("makeup_flow_lpm", makeup_flow_lpm, "%.6g", "make-up flow through the check valves into the low side"),
      COL("divider_flow_left_lpm", divider_flow_left_lpm, "%.6g", "flow divider output to the left motor"),
      COL("divider_flow_right_lpm", divider_flow_right_lpm, "%.6g", "flow divider output to the right motor"),
      COL("cavitation_flow_lpm", cavitation_flow_lpm, "%.6g", "flow the low side lacks (cavitation)"),
      COL("divider_position", divider_position, "%.0f", "flow divider valve position: 1 differential, 2 locked split"),
      COL("pump_shaft_power_kW", pump_shaft_power_kW, "%.6g", "mechanical power into the pump shaft"),
      COL("motor_shaft_power_kW", motor_shaft_power_kW, "%.6g", "mechanical power out of the motor shafts"),
      COL("loss_leakage_kW", loss_leakage_kW, "%.6g", "power lost to leakage"),
      COL("loss_relief_kW", loss_relief_kW, "%.6g", "power lost over the relief valves"),
      COL("loss_charge_relief_kW", loss_charge_relief_kW, "%.6g", "power lost over the charge relief valve"),
      COL("loss_makeup_kW", loss_makeup_kW, "%.6g", "power lost in the make-up checks"),
      COL("loss_flushing_kW", loss_flushing_kW, "%.6g", "power lost through the flushing valve"),
      COL("loss_divider_kW", loss_divider_kW, "%.6g", "power lost in the flow divider"),
      COL("loss_friction_kW", loss_friction_kW, "%.6g", "mechanical friction loss of pump and motors"),
      COL("loss_hub_kW", loss_hub_kW, "%.6g", "power lost in the hub planetaries"),
      COL("stored_power_kW", stored_power_kW, "%.6g", "rate of energy stored in the line compressibility"),
      // The AWD controller's view (plugins/hydrostatic/ecu/README.md); 0 without the ECU.
      COL("awd_state", awd_state, "%.0f",
          "AWD controller state: 0 off, 1 standby, 2 active, 3 creep, 4 fault, 5 sync, 6 engage, 7 ramp, 8 "
          "release (plugins/hydrostatic/ecu/README.md)"),
      COL("ecu_load_share", ecu_load_share, "%.6g",
          "the controller's estimate of the front axle's share of the normal load"),
      COL("ecu_rear_torque_Nm", ecu_rear_torque_Nm, "%.6g",
          "the controller's estimate of the rear wheels' torque (net engine torque x gear x efficiency)"),
      COL("ecu_slip_relative", ecu_slip_relative, "%.6g",
          "front motor speed over the expected (rear wheels x turn geometry), minus 1"),
  };
#undef COL
  return cols;
}

}  // namespace

std::vector<DriveColumn> hydraulicColumns() {
  std::vector<DriveColumn> out;
  for (const Column& c : columns()) out.push_back(c.doc);
  return out;
}

void publish(const HydraulicSignals& h, FrontDriveSignals& out, double* detail) {
  out = h;  // the host's part
  const std::vector<Column>& cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) detail[i] = cols[i].get(h);
}

HydraulicSignals hydraulicSignals(const Signals& s) {
  HydraulicSignals h;
  static_cast<FrontDriveSignals&>(h) = s.hyd;
  const std::vector<Column>& cols = columns();
  for (std::size_t i = 0; i < cols.size(); ++i) cols[i].set(h, s.drive_detail[i]);
  return h;
}

}  // namespace gs
