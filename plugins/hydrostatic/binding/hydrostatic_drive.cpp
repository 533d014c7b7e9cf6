// The hydrostatic front drive on the machine: the MuJoCo adapter of the circuit and its AWD
// controller (the FrontDrive seam, src/sim/front_drive.h). Shaped like a MuJoCo plugin: named
// parameters (models/params/hydraulics.xml), a declared state size (reserved by the host as
// <size nuserdata>), bound to the model by the names of the front wheel joints and drive
// actuators; reset / compute per mjData, the state in d->userdata (so mj_copyData copies it and
// mj_resetData clears it; all-zero = start afresh). Registered by ../register.cpp.
#include "hydrostatic/binding/hydrostatic_drive.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "core/input_error.h"
#include "hydrostatic/binding/ecu_link.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/circuit.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "hydrostatic/hydro_units.h"
#include "sim/model_ids.h"

namespace gs {

namespace {

using namespace hyd;

constexpr double kW = 1e-3;      // W -> kW
// A cycle that starts within this fraction of a step of the step's end runs in the next step:
// far below any step, far above the rounding of a sum of a million steps.
constexpr double kCycleMarginOfStep = 1e-6;

int need(const mjModel* m, mjtObj type, const char* name) {
  return gs::need(m, type, name, "models/grader.xml", "the hydrostatic front drive");
}

class HydrostaticDrive : public FrontDrive {
 public:
  HydrostaticDrive(Layout layout, HydraulicsControl control, const mjModel* m, const ParamSet& p)
      : circuit_(layout, CircuitParams::from(p)), control_(control) {
    if (control_ == HydraulicsControl::Ecu) {
      ecuParams_ = ecu::loadEcuParams(p, layout == Layout::DualPumpPto ? ecu::PumpCircuit::DualPump
                                                                        : ecu::PumpCircuit::SinglePumpDivider);
      // The ECU's pump displacement is per engine revolution (through the PTO gear).
      ecuParams_.pump_max_displacement_cc *= p.get("pump.pto_ratio");
      link_.engine_reference_torque_Nm = ecuParams_.engine_reference_torque_Nm;
      link_.brake_switch_pct = p.get("ecu_link.brake_switch_pct");
      link_.ccvs1_wheel_radius_m = p.get("ecu_link.ccvs1_wheel_radius_m");
      link_.cycle_s = p.get("ecu_link.cycle_s");
      link_.steer_sensor_resolution_deg = p.get("ecu_link.steer_sensor_resolution_deg");
    }
    dof_[0] = m->jnt_dofadr[need(m, mjOBJ_JOINT, "wheel_fl")];
    dof_[1] = m->jnt_dofadr[need(m, mjOBJ_JOINT, "wheel_fr")];
    act_[0] = need(m, mjOBJ_ACTUATOR, "drive_fl");
    act_[1] = need(m, mjOBJ_ACTUATOR, "drive_fr");
    if (m->nuserdata < kFrontDriveDoubles)
      throw InputError("models/grader.xml", 0,
                       "the model reserves too little userdata for the hydrostatic drive (got " +
                           std::to_string(m->nuserdata) + ", expected " + std::to_string(kFrontDriveDoubles) + ")");
    motorMaxRpm_ = p.get("motor.max_speed_rpm");
    pumpMaxRpm_ = p.get("pump.max_speed_rpm");
    maxPressureBar_ = p.get("pump.max_pressure_bar");
    const double pos = p.get("divider.position_manual");
    if (pos != 1 && pos != 2) {
      const Param& d = p.all().at("divider.position_manual");
      throw InputError(d.file, d.line, "divider.position_manual must be 1 or 2 (got " + std::to_string(pos) + ")");
    }
  }

  void reset(const mjModel*, mjData* d) override {
    CircuitState s{};
    circuit_.initialize(s);
    store(d, s);
    std::memset(d->userdata + kEcuLinkOffset, 0, sizeof(mjtNum) * kEcuLinkDoubles);  // ECU power-on
  }

  double compute(const mjModel*, mjData* d, const FrontDriveInput& fi, FrontDriveSignals& host,
                 double* detail) override {
    CircuitState s;
    std::memcpy(&s, d->userdata + kCircuitStateOffset, sizeof s);
    const DriveCommand cmd = control_ == HydraulicsControl::Ecu ? ecuCommand(d, s, fi) : command(*fi.in);
    CircuitInput in;
    in.dt_s = fi.dt_s;
    in.pump_speed_radps = fi.engine_speed_radps * circuit_.params().pto_ratio;
    for (int m = 0; m < 2; ++m) in.wheel_speed_radps[m] = d->qvel[dof_[m]];
    CircuitReport r;
    try {
      r = circuit_.step(s, cmd, in);
    } catch (const std::runtime_error& e) {
      throw SimulationError(d->time, e.what());
    }
    store(d, s);
    for (int m = 0; m < 2; ++m) d->ctrl[act_[m]] = r.wheel_torque_Nm[m];
    HydraulicSignals out;
    fill(r, cmd, out);
    if (control_ == HydraulicsControl::Ecu) {
      // Logged: the controller's view (README.md "Outputs").
      EcuLinkState ls;
      std::memcpy(static_cast<void*>(&ls), d->userdata + kEcuLinkOffset, sizeof ls);
      out.awd_active = ls.output.cmd.active;
      out.front_torque_desired_Nm = ls.output.cmd.front_torque_desired_Nm;
      out.awd_state = static_cast<int>(ls.output.state);
      out.ecu_load_share = ls.output.front_load_share;
      out.ecu_rear_torque_Nm = ls.output.rear_torque_Nm;
      out.ecu_slip_relative = ls.output.slip_relative;
      out.controller_state = static_cast<int>(ls.output.state);
      out.controller_reasons = ls.output.reasons;
      out.pressure_limit_bar = ecuParams_.max_pressure_bar;
    }
    fillTruth(r, in, out);
    publish(out, host, detail);
    return out.pump_torque_Nm;
  }

  const Circuit& circuit() const { return circuit_; }

 private:
  static void store(mjData* d, const CircuitState& s) { std::memcpy(d->userdata + kCircuitStateOffset, &s, sizeof s); }

  // ECU control: the controller's cycles in this step (ecu_link.h: its inputs), its commands mapped to
  // the circuit's: pump stroke -> solenoid current with the pump's own calibration (the inverse
  // of its current -> stroke map, dead band included), the same for both pumps of
  // dual_pump_pto; motor commands, F/R valve, clutch valve, divider as they are (the schedule's
  // divider_pos 1/2 overrides the divider for manual tests).
  DriveCommand ecuCommand(mjData* d, const CircuitState& s, const FrontDriveInput& fi) const {
    EcuLinkState ls;
    std::memcpy(static_cast<void*>(&ls), d->userdata + kEcuLinkOffset, sizeof ls);
    const Signals& prev = *fi.prev;
    const HydraulicSignals prevHyd = hydraulicSignals(prev);
    EcuSensors sn;
    sn.motor_speed_left_rpm = prevHyd.motor_speed_left_rpm;
    sn.motor_speed_right_rpm = prevHyd.motor_speed_right_rpm;
    const auto& t = circuit_.topology();
    for (int k = 0; k < circuit_.pumps(); ++k) {
      sn.port_a_bar[k] = s.p[t.pumpA[k]] / kPaPerBar;
      sn.port_b_bar[k] = s.p[t.pumpB[k]] / kPaPerBar;
      sn.swash_position[k] = s.stroke[k];
    }
    // The controller's own cycle (ecu_link.h): its filters, timers and J1939 rates are those of
    // its calibration at any step. The cycles starting in [0, dt) of this step run now, in order
    // (a step longer than the cycle runs several on the step's inputs: the sensors are sampled
    // once a step). The start is compared with a margin far below any step, so that the sums of
    // steps and cycles, rounded in binary, neither skip nor repeat a cycle.
    const double dt = fi.dt_s, margin = kCycleMarginOfStep * dt;
    while (ls.next_cycle_s < dt - margin) {
      ls.input = makeEcuInput(link_, *fi.in, prev, fi.engine_speed_radps * kRpmPerRadps, sn, ls.ecu.direction);
      ls.output = ecu::ecuStep(ecuParams_, ls.ecu, ls.input, link_.cycle_s);
      ls.next_cycle_s += link_.cycle_s;
    }
    ls.next_cycle_s -= dt;
    std::memcpy(d->userdata + kEcuLinkOffset, &ls, sizeof ls);
    const ecu::AwdCommand& a = ls.output.cmd;
    DriveCommand c;
    c.pump_current_mA[0] = circuit_.pump().currentForStroke(a.pump_cmd);
    c.pump_current_mA[1] = circuit_.pump().currentForStroke(a.pump_cmd_2);
    c.motor_cmd[0] = a.motor_cmd_left;
    c.motor_cmd[1] = a.motor_cmd_right;
    c.clutch_valve = a.clutch_valve;
    c.direction = a.fr_valve;
    c.divider_position = fi.in->divider_pos != 0 ? fi.in->divider_pos : a.divider_position;
    return c;
  }

  // The command seam in manual control: the schedule.
  DriveCommand command(const OperatorInputs& in) const {
    DriveCommand c;
    c.divider_position = in.divider_pos != 0 ? in.divider_pos : circuit_.params().divider.position_manual;
    if (control_ == HydraulicsControl::Manual) {
      const double stroke = in.pump_cmd_pct / 100.0;
      for (int k = 0; k < 2; ++k) {
        c.pump_current_mA[k] = circuit_.pump().currentForStroke(stroke);
        c.motor_cmd[k] = in.motor_cmd_pct / 100.0;
      }
      c.direction = stroke > 0 ? 1 : stroke < 0 ? -1 : 0;
      c.clutch_valve = in.awd;
    }
    return c;
  }

  void fill(const CircuitReport& r, const DriveCommand& cmd, HydraulicSignals& o) const {
    const double pto = circuit_.params().pto_ratio;
    o.awd_active = r.locked[0] && r.locked[1];
    o.pump_displacement_cc = m3PerRadToCc(r.pump_disp_m3_per_rad);
    o.motor_displacement_left_cc = m3PerRadToCc(r.motor_disp_m3_per_rad[0]);
    o.motor_displacement_right_cc = m3PerRadToCc(r.motor_disp_m3_per_rad[1]);
    o.pressure_high_bar = r.p_high_Pa / kPaPerBar;
    o.pressure_low_bar = r.p_low_Pa / kPaPerBar;
    o.front_torque_desired_Nm = 0;  // no torque demand in manual control (ECU: set by compute)
    o.front_torque_actual_Nm = r.wheel_torque_Nm[0] + r.wheel_torque_Nm[1];
    o.diff_lock = cmd.divider_position == 2 && circuit_.layout() == Layout::SinglePumpDivider;
    o.divider_position = circuit_.layout() == Layout::SinglePumpDivider ? cmd.divider_position : 0;
    o.pump_flow_lpm = r.pump_flow_m3ps * kLpmPerM3ps;
    o.pump_flow_ideal_lpm = r.pump_flow_ideal_m3ps * kLpmPerM3ps;
    o.relief_flow_lpm = r.relief_flow * kLpmPerM3ps;
    o.flushing_flow_lpm = r.flushing_flow * kLpmPerM3ps;
    o.hydraulic_power_in_kW = r.pump_hydraulic_W * kW;
    o.hydraulic_power_out_kW = r.motor_hydraulic_W * kW;
    o.pump_torque_Nm = r.pump_shaft_torque_Nm * pto;  // on the engine shaft (eq. 2.13 through the PTO)
    const auto& t = circuit_.topology();
    o.pressure_a_bar = r.p_node_Pa[t.pumpA[0]] / kPaPerBar;
    o.pressure_b_bar = r.p_node_Pa[t.pumpB[0]] / kPaPerBar;
    o.pressure_motor_left_bar = r.p_motor_a_Pa[0] / kPaPerBar;
    o.pressure_motor_right_bar = r.p_motor_a_Pa[1] / kPaPerBar;
    o.pressure_charge_bar = r.p_charge_Pa / kPaPerBar;
    o.clutch_pressure_bar = r.clutch_Pa / kPaPerBar;
    o.motor_speed_left_rpm = r.motor_speed_radps[0] * kRpmPerRadps;
    o.motor_speed_right_rpm = r.motor_speed_radps[1] * kRpmPerRadps;
    o.motor_torque_left_Nm = r.motor_torque_Nm[0];
    o.motor_torque_right_Nm = r.motor_torque_Nm[1];
    o.wheel_torque_left_Nm = r.wheel_torque_Nm[0];
    o.wheel_torque_right_Nm = r.wheel_torque_Nm[1];
    o.leakage_flow_lpm = r.leakage_flow * kLpmPerM3ps;
    o.charge_flow_lpm = r.charge_flow * kLpmPerM3ps;
    o.charge_relief_flow_lpm = r.charge_relief_flow * kLpmPerM3ps;
    o.makeup_flow_lpm = r.makeup_flow * kLpmPerM3ps;
    o.divider_flow_left_lpm = r.divider_flow[0] * kLpmPerM3ps;
    o.divider_flow_right_lpm = r.divider_flow[1] * kLpmPerM3ps;
    o.pump_shaft_power_kW = r.power_W[E_PUMP_SHAFT] * kW;
    o.motor_shaft_power_kW = r.power_W[E_MOTOR_SHAFT] * kW;
    o.loss_leakage_kW = r.power_W[E_LEAKAGE] * kW;
    o.loss_relief_kW = r.power_W[E_RELIEF] * kW;
    o.loss_charge_relief_kW = r.power_W[E_CHARGE_RELIEF] * kW;
    o.loss_makeup_kW = r.power_W[E_MAKEUP] * kW;
    o.loss_flushing_kW = r.power_W[E_FLUSHING] * kW;
    o.loss_divider_kW = r.power_W[E_DIVIDER] * kW;
    o.loss_friction_kW = r.power_W[E_FRICTION] * kW;
    o.loss_hub_kW = r.power_W[E_HUB] * kW;
    o.stored_power_kW = r.power_W[E_STORED] * kW;
  }

  // The run monitor's ground truth (signals.h FrontDriveSignals): the plant's own state.
  void fillTruth(const CircuitReport& r, const CircuitInput& in, HydraulicSignals& o) const {
    const HubGearbox& hub = circuit_.hub();
    o.hub_ratio = hub.ratio();
    for (int m = 0; m < 2; ++m) {
      o.wheel_torque_Nm[m] = r.wheel_torque_Nm[m];
      o.wheel_joint_speed_radps[m] = in.wheel_speed_radps[m];
      o.motor_speed_rpm[m] = r.motor_speed_radps[m] * kRpmPerRadps;
      o.clutch_capacity_Nm[m] = hub.clutchCapacityNm(r.clutch_Pa);
      o.clutch_locked[m] = r.locked[m];
    }
    o.cavitation_flow_lpm = r.cavitation_flow * kLpmPerM3ps;
    auto check = [&](const char* what, double value, double max) {
      if (o.range_checks < FrontDriveSignals::kMaxRangeChecks) o.range[o.range_checks++] = {what, value, max};
    };
    check("left wheel motor speed [rpm]", std::fabs(o.motor_speed_rpm[0]), motorMaxRpm_);
    check("right wheel motor speed [rpm]", std::fabs(o.motor_speed_rpm[1]), motorMaxRpm_);
    check("pump speed [rpm]", in.pump_speed_radps * kRpmPerRadps, pumpMaxRpm_);
    check("pump pressure [bar]", std::max(r.p_high_Pa, r.p_low_Pa) / kPaPerBar, maxPressureBar_);
  }

  Circuit circuit_;
  double motorMaxRpm_ = 0, pumpMaxRpm_ = 0, maxPressureBar_ = 0;
  HydraulicsControl control_;
  ecu::EcuParams ecuParams_{};
  EcuLinkParams link_{};
  int dof_[2] = {-1, -1}, act_[2] = {-1, -1};
};

}  // namespace

int hydrostaticStateSize(HydraulicsConfig config) {
  return config == HydraulicsConfig::None ? 0 : kFrontDriveDoubles;
}

std::unique_ptr<FrontDrive> makeHydrostaticDrive(HydraulicsConfig config, const mjModel* m, const ParamSet& p,
                                                 HydraulicsControl control) {
  switch (config) {
    case HydraulicsConfig::SinglePumpDivider:
      return std::make_unique<HydrostaticDrive>(Layout::SinglePumpDivider, control, m, p);
    case HydraulicsConfig::DualPumpPto:
      return std::make_unique<HydrostaticDrive>(Layout::DualPumpPto, control, m, p);
    case HydraulicsConfig::None:
      break;
  }
  return nullptr;  // front axle dead: the wheels freewheel
}

}  // namespace gs
