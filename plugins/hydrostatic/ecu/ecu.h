#pragma once
// AWD controller core (the machine's ECU), written as the embedded software is (thesis sec. 4.2:
// it ran in C on the machine's controller card): fixed-size parameters and state of plain
// numbers, and one pure step function from the inputs of this cycle to the commands. The step
// allocates nothing, throws nothing and knows nothing of MuJoCo or of the circuit model; the
// parameters are loaded once, outside the step (ecu_params.h).
//
//   EcuParams p = loadEcuParams(paramSet);   // once
//   EcuState  s{};                           // zero state = power-on (ecuReset)
//   every cycle: EcuOutput o = ecuStep(p, s, in, dt);
//
// Control law (thesis 4.1.3-4.1.4, eq. 4.3-4.26; README.md in this folder):
//   desired front wheel torque  T* = min(share * T_e * |g| * eta_d,  T(p_max),  T(P_max))
//   pump displacement           u  = u_ff + u_fb
//     u_ff = V_M w_M* / (eta_M eta_p w_e)           kinematic synchronisation, K/eta_p (4.18, 4.26)
//     u_fb = (V/B) k (T* - T) / (c V_M eta_p w_e)   feedback linearization, v/(B w_e eta_p) (4.26)
//   with w_M* = (1 + lead) v_rear / r * N_F, T = c V_M dp, c = N_F eta_f.
#include <cstdint>

#include "hydrostatic/ecu/j1939.h"

namespace gs::ecu {

constexpr int kForwardGears = 6;  // transmission 6F/3R (DESIGN.md 6)
constexpr int kReverseGears = 3;

// Machine mode selector (thesis 4.2: park, work & travel, travel) plus creep (thesis 1.2).
enum class Mode : std::uint8_t { Park, WorkTravel, Travel, Creep };

// Controller states (README.md: state table).
enum class AwdState : std::uint8_t {
  Off,      // not requested: park or travel mode, or AWD button off in work & travel
  Standby,  // requested, but suspended (see reasons): pump at zero, clutches open
  Active,   // AWD: front drive torque-controlled, rear driven by the transmission
  Creep,    // creep: transmission in neutral, front-only drive, speed from the throttle
  Fault,    // a required signal is missing or in error: everything off
};
const char* toString(AwdState s);

// Why the controller is not driving (bit set = condition present). Zero in Active/Creep.
enum Reason : std::uint32_t {
  kReasonMode = 1u << 0,             // park or travel mode
  kReasonButton = 1u << 1,           // AWD button off (work & travel)
  kReasonNeutral = 1u << 2,          // no gear engaged (or a shift that did not complete)
  kReasonPark = 1u << 3,             // transmission reports park
  kReasonBrake = 1u << 4,            // service brake switch on (CCVS1 SPN 597)
  kReasonDecel = 1u << 5,            // machine decelerating in overrun (thesis simulation 3)
  kReasonOverspeed = 1u << 6,        // above the AWD speed limit
  kReasonDirectionChange = 1u << 7,  // F/R change: pump to zero, valves switching
  kReasonEngineStopped = 1u << 8,    // engine below the minimum running speed
  kReasonGearInCreep = 1u << 9,      // creep selected with a transmission gear engaged
  kReasonNoDirection = 1u << 10,     // creep selected with the direction lever in neutral
  kReasonSignalFault = 1u << 11,     // CAN signal not available / error, or a sensor not finite
};

// Calibration: the controller's own copy of the plant data, in the units of models/params/ecu.xml
// (one field per ecu.* parameter, same name; values and sources live in that file only).
struct EcuParams {
  // plant knowledge
  double pump_max_displacement_cc = 0;
  double pump_volumetric_efficiency = 0;
  double motor_max_displacement_cc = 0;
  double motor_min_displacement_cc = 0;
  double motor_volumetric_efficiency = 0;
  double front_torque_efficiency = 0;  // motor hydromechanical x hub efficiency
  // Divider valve loss between the pump's pressure sensor and the motors, eq. 4.12
  // dp = a + b Q + c Q^2 [bar, L/min]; all zero where there is no divider (dual pumps).
  double divider_loss_a_bar = 0, divider_loss_b_bar_per_lpm = 0, divider_loss_c_bar_per_lpm2 = 0;
  double hub_ratio = 0;
  double rear_ratio_forward[kForwardGears] = {};
  double rear_ratio_reverse[kReverseGears] = {};
  double driveline_efficiency = 0;
  double wheel_radius_m = 0;
  double bulk_modulus_Pa = 0;
  double line_volume_m3 = 0;
  double max_pressure_bar = 0;
  double max_hydraulic_power_kW = 0;
  double engine_reference_torque_Nm = 0;
  // AWD control law
  double front_torque_share = 0;
  double front_lead = 0;
  double torque_error_gain_per_s = 0;
  double torque_integral_gain_per_s = 0;  // integral of the feedback (0 = the pure eq. 4.26 law)
  double torque_integral_limit = 0;       // |integral| <= this fraction of full stroke
  double motor_flow_margin = 0;           // motor displacement capped so the flow fits this x pump
  double motor_cmd_forward[kForwardGears] = {};
  double motor_cmd_reverse[kReverseGears] = {};
  double motor_ramp_per_s = 0;
  // state machine
  double min_engine_speed_rpm = 0;
  double max_speed_kmh = 0;
  double speed_hysteresis_kmh = 0;
  double decel_filter_time_s = 0;
  double decel_on_mps2 = 0;
  double decel_off_mps2 = 0;
  double decel_max_engine_torque_pct = 0;
  double direction_change_time_s = 0;
  double reversal_speed_kmh = 0;
  double swash_zero_band = 0;
  double shift_timeout_s = 0;
  // skid detection -> differential-lock valve position 2
  double skid_on_ratio = 0;
  double skid_off_ratio = 0;
  double skid_release_time_s = 0;
  double skid_speed_floor_rpm = 0;
  // creep mode
  double creep_max_speed_kmh = 0;
  double creep_motor_cmd = 0;
  double creep_speed_gain = 0;
  double pressure_cutoff_band_bar = 0;
};

// Inputs of one cycle: the latest J1939 frames and the ECU's own I/O.
struct EcuInput {
  j1939::CanFrame eec1;   // engine speed, actual and driver's demand % torque
  j1939::CanFrame eec2;   // accelerator pedal (creep)
  j1939::CanFrame etc2;   // selected and current gear
  j1939::CanFrame ccvs1;  // wheel-based (rear) vehicle speed, brake switch
  bool awd_button = false;
  Mode mode = Mode::WorkTravel;
  int direction = 0;  // F/N/R lever: +1 forward, 0 neutral, -1 reverse (creep uses it)
  double motor_speed_left_rpm = 0, motor_speed_right_rpm = 0;  // front motor speed sensors
  // Pump port pressures, gauge: "high" = the port that drives in the selected direction (A in
  // forward, B in reverse), "low" = the other; in overrun high may be below low.
  double pump_pressure_high_bar = 0, pump_pressure_low_bar = 0;
  double swash_position = 0;  // measured, -1..1 of full stroke (sign = direction)
};

// Commands to the hydrostatic circuit (consumed by the circuit binding).
struct AwdCommand {
  bool active = false;
  double pump_cmd = 0;  // -1..1 of full stroke, sign = direction
  double motor_cmd_left = 0, motor_cmd_right = 0;  // 0..1 from min to max displacement
  bool clutch_valve = false;   // hub freewheel clutches engaged
  int fr_valve = 0;            // +1 forward, -1 reverse, 0 none
  int divider_position = 1;    // 1 differential, 2 locked split
  double front_torque_desired_Nm = 0;  // total at the front wheels
};

struct EcuOutput {
  AwdCommand cmd;
  AwdState state = AwdState::Off;
  std::uint32_t reasons = 0;  // Reason bits
  bool skid = false;          // left/right front speed difference above skid_on_ratio now
  int direction = 0;          // latched drive direction
  int gear = 0;               // gear the tables were read for (selected gear)
  double engine_speed_rpm = 0, engine_torque_Nm = 0;
  double vehicle_speed_kmh = 0;  // rear reference (CCVS1, or eq. 4.14 from engine speed)
  double accel_mps2 = 0;         // filtered derivative of the reference speed
  double motor_speed_ref_rpm = 0;  // w_M* (with lead in AWD)
  double front_torque_estimate_Nm = 0;  // c V_M dp from the measured pressures
  double pump_ff = 0, pump_fb = 0;      // the parts of u, fractions of full stroke (unsigned)
  double pump_int = 0;                  //   integral part (torque_integral_gain_per_s)
};

// Persistent state; value-initialised = power-on.
struct EcuState {
  AwdState state = AwdState::Off;
  int direction = 0;            // latched F/R (+1/-1), 0 before the first engagement
  bool dir_changing = false;
  double dir_change_s = 0;
  double motor_cmd = 0;         // ramped motor command (both motors)
  bool skid_lock = false;
  double skid_clear_s = 0;
  bool speed_init = false;
  double speed_filt_mps = 0;
  bool decel = false;
  bool overspeed = false;
  double shift_s = 0;
  double held_torque_Nm = 0;    // desired torque frozen during a shift
  double pump_int = 0;          // integral part of the pump displacement [m^3/rad]
};

inline void ecuReset(EcuState& s) { s = EcuState{}; }

// One control cycle of dt seconds (dt > 0). Pure: output from (params, state, input) only.
EcuOutput ecuStep(const EcuParams& p, EcuState& s, const EcuInput& in, double dt);

}  // namespace gs::ecu
