#pragma once
// The hydrostatic front-drive circuit: the components of this folder connected in one of the two
// configurations, with the line pressures integrated implicitly (thesis eq. 3.20-3.21, 4.11).
// No MuJoCo here: the binding (binding/hydrostatic_drive.cpp) feeds wheel and pump speeds in and takes the
// wheel torques and the pump's shaft torque out, and keeps CircuitState in mjData::userdata.
//
// Nodes (each a lumped line volume V with C = V / B):
//   single_pump_divider: PA (pump port A = divider inlet), ML / MR (divider outlets = motor A
//     ports), B (pump port B and both motor B ports), C (charge gallery).
//   dual_pump_pto: A1, B1 (pump 1 <-> left motor), A2, B2 (pump 2 <-> right motor), C (shared).
// Around each pump: two cross-port reliefs (A->B, B->A), two make-up checks (C->A, C->B), a
// flushing valve on A/B; a charge pump per main pump into C, and the charge relief C->tank.
//
// Time step (backward Euler in the pressures and in the speed of any motor whose hub clutch is
// open): with the wheel speeds of this step held (MuJoCo steps the wheels explicitly with the
// torque computed from the new pressures), solve
//   C_k (p_k - p_k0) / dt = sum of flows into k (p),      J_m (w - w0)/dt = T_motor(p, w) + T_clutch
// by Newton's method with exact Jacobians and residual backtracking. Every valve keeps its full
// stiffness (relief 150 L/min per 10 bar: C/k = 0.6 ms < dt): the implicit step is stable for any
// dt. No node goes below the cavitation floor: a node that would is pinned at the floor and the
// vapour volume it needs is booked as cavitation inflow, so volume stays conserved.
// Actuators (swashplate, motor displacement, flushing shuttle, clutch pressure) move first, from
// the pressures of the previous step (first-order lags with time constants >> dt).
#include <cstddef>

#include "core/params.h"
#include "hydrostatic/charge_pump.h"
#include "hydrostatic/check_valve.h"
#include "hydrostatic/control_block.h"
#include "hydrostatic/divider_valve.h"
#include "hydrostatic/drive_command.h"
#include "hydrostatic/flushing_valve.h"
#include "hydrostatic/hub_gearbox.h"
#include "hydrostatic/orifice.h"
#include "hydrostatic/relief_valve.h"
#include "hydrostatic/variable_pump.h"
#include "hydrostatic/wheel_motor.h"

namespace gs::hyd {

enum class Layout { SinglePumpDivider, DualPumpPto };

constexpr int kMaxNodes = 5;
constexpr int kMaxUnknowns = kMaxNodes + 2;

// Energy ledger [J], accumulated over the run (per mjData, so copies carry it).
enum Energy {
  E_PUMP_SHAFT = 0,  // into all pump shafts (main + charge)
  E_MOTOR_SHAFT,     // out of both motor shafts (T_out w_m)
  E_LEAKAGE,         // pump, charge-pump and motor leakage (q dp)
  E_RELIEF,          // cross-port reliefs
  E_CHARGE_RELIEF,   // charge relief to tank
  E_MAKEUP,          // make-up check valves
  E_FLUSHING,        // flushing valve + orifice to tank
  E_DIVIDER,         // divider paths and balance orifice
  E_FRICTION,        // pump, charge-pump and motor friction torques
  E_STORED,          // compressibility: sum p C (p - p0) per step (the exact discrete form)
  E_CAVITATION,      // vapour inflow at the floor (a source; 0 in normal operation)
  E_HUB,             // hub gearbox loss (motor shaft -> wheel)
  kEnergyKinds
};

// The circuit's state, stored as mjtNum (double) in mjData::userdata. All-zero = not started
// (mj_resetData zeroes userdata); the first step initialises it.
struct CircuitState {
  double initialized;
  double p[kMaxNodes];            // node pressures, Pa gauge
  double stroke[2];               // pump swashplate fraction, -1..1
  double motor_disp[2];           // m^3/rad
  double motor_speed[2];          // rad/s (tracks ratio x wheel while locked)
  double locked[2];               // hub clutch locked (0/1)
  double clutch_p;                // Pa
  double flush_s[2];              // flushing shuttle position, -1..1
  double divider_lock;            // divider valve: 0 = drive (position 1) .. 1 = locked (position 2)
  double p_start[kMaxNodes];      // pressures when the ledger started
  double net_inflow_m3[kMaxNodes];
  double energy_J[kEnergyKinds];
  double steps;
};
constexpr int kStateDoubles = static_cast<int>(sizeof(CircuitState) / sizeof(double));

struct CircuitParams {
  FluidParams fluid;
  VariablePumpParams pump;
  ChargePumpParams charge;
  WheelMotorParams motor;
  HubGearboxParams hub;
  FlushingValveParams flushing;
  DividerValveParams divider;
  double pto_ratio = 1;
  double line_volume_m3 = 1.5e-3, pump_port_fraction = 0.34, charge_volume_m3 = 2e-4;
  double relief_Pa = 420e5, relief_gain = 0, makeup_crack_Pa = 0.5e5, makeup_gain = 0;
  double smoothing_Pa = 0.2e5;
  int newton_max_iterations = 30;
  double newton_tolerance_Pa = 1e-3;
  static CircuitParams from(const ParamSet& ps);
};

struct CircuitInput {
  double dt_s = 0.002;
  double pump_speed_radps = 0;        // engine speed x PTO ratio
  double wheel_speed_radps[2] = {0, 0};  // left, right
};

// Everything a step reports (SI). Flows are magnitudes summed over the valves of a kind.
struct CircuitReport {
  double p_node_Pa[kMaxNodes] = {};
  double p_high_Pa = 0, p_low_Pa = 0, p_motor_a_Pa[2] = {}, p_motor_b_Pa[2] = {}, p_charge_Pa = 0;
  double stroke = 0, pump_disp_m3_per_rad = 0;
  double pump_flow_ideal_m3ps = 0, pump_flow_m3ps = 0;  // signed (+ out of A), all pumps
  double motor_disp_m3_per_rad[2] = {}, motor_speed_radps[2] = {}, motor_torque_Nm[2] = {};
  double wheel_torque_Nm[2] = {};
  double clutch_Pa = 0;
  bool locked[2] = {false, false};
  double relief_flow = 0, flushing_flow = 0, leakage_flow = 0, charge_flow = 0,
         charge_relief_flow = 0, makeup_flow = 0, divider_flow[2] = {}, balance_flow = 0,
         cavitation_flow = 0;
  double power_W[kEnergyKinds] = {};  // this step's rates, same ledger as CircuitState::energy_J
  double pump_hydraulic_W = 0, motor_hydraulic_W = 0;
  double pump_shaft_torque_Nm = 0;   // at the pump shaft, all pumps incl. charge pumps
  int newton_iterations = 0;
  double newton_residual_Pa = 0;
};

class Circuit {
 public:
  Circuit(Layout layout, const CircuitParams& p);
  Layout layout() const { return layout_; }
  const CircuitParams& params() const { return p_; }
  int nodes() const { return kMaxNodes; }
  double capacitance(int node) const { return cap_[node]; }
  int pumps() const { return npumps_; }

  void initialize(CircuitState& s) const;
  // One step; initialises s first if needed. Throws std::runtime_error if the solve fails.
  CircuitReport step(CircuitState& s, const DriveCommand& cmd, const CircuitInput& in) const;

  const VariablePump& pump() const { return pumpModel_; }
  const WheelMotor& motor() const { return motorModel_; }
  const HubGearbox& hub() const { return hubModel_; }
  const DividerValve& divider() const { return dividerModel_; }

  // Node indices of the configuration.
  struct Topology {
    int pumpA[2], pumpB[2];
    int motorA[2], motorB[2];
    int charge;
  };
  const Topology& topology() const { return topo_; }

 private:
  // The step's parts, in order (step()).
  struct Work;
  void advanceActuators(CircuitState& s, const DriveCommand& cmd, double dt) const;
  void setUpClutches(CircuitState& s, const CircuitInput& in, Work& w) const;
  void evaluate(Work& w, bool book) const;  // flows and torques at w.x (book: the report's terms)
  double residual(const Work& w, double* R) const;
  void solve(Work& w, CircuitReport& rep) const;
  void commitPressures(CircuitState& s, Work& w, CircuitReport& rep) const;
  void motorsAndWheels(CircuitState& s, const CircuitInput& in, const Work& w, CircuitReport& rep) const;
  void summarize(const CircuitState& s, CircuitReport& rep) const;

  Layout layout_;
  CircuitParams p_;
  VariablePump pumpModel_;
  ChargePump chargeModel_;
  WheelMotor motorModel_;
  HubGearbox hubModel_;
  FlushingValve flushModel_;
  DividerValve dividerModel_;
  ControlBlock controlBlock_;
  ReliefValve relief_, chargeRelief_;
  CheckValve makeup_;
  Topology topo_{};
  int npumps_ = 1;
  double cap_[kMaxNodes] = {};
};

}  // namespace gs::hyd
