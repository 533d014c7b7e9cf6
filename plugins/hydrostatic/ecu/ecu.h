#pragma once
// AWD controller core (the machine's ECU), written as the embedded software is (thesis sec. 4.2:
// it ran in C on the machine's controller card): fixed-size parameters and state of plain
// numbers, and one pure step function from the inputs of this cycle to the commands. The step
// allocates nothing, throws nothing and knows nothing of MuJoCo or of the circuit model; the
// parameters are loaded once, outside the step (ecu_params.h).
//
//   EcuParams p = loadEcuParams(paramSet);   // once
//   EcuState  s{};                           // zero state = power-on
//   every cycle: EcuOutput o = ecuStep(p, s, in, dt);
//
// Control law (README.md in this folder; thesis 4.1.3-4.1.4, eq. 4.3-4.26 as the inner loop):
//   rear wheel torque   T_r = (T_ind - T_friction - T_pump) g eta_d     (EEC1, EEC3, own pump)
//   desired front torque T* = T_r s / (1 - s), s = the front axle's share of the normal load,
//                             estimated from the static share, grade, draft and acceleration:
//                             equal adhesion utilisation (traction / normal) front and rear
//   slip limiter        T* x (1 - (s_rel - band) / width), s_rel = front / expected - 1
//   pump displacement   u = u_ff + u_fb + i per loop (eq. 4.26); u_ff = the flow the motors draw
//                       at their measured speed plus leakage; the expected speed w_M* (rear
//                       wheels' CCVS1 speed x turn geometry, turn_geometry.h) sets Sync and the
//                       slip limiter
//   engagement          Sync (clutches open, pump at the synchronous flow) -> Engage (clutches
//                       close) -> Ramp (torque 0 -> T*) -> Active; Release (torque to 0, then
//                       clutches open) on the way out.
#include <cstdint>

#include "hydrostatic/ecu/j1939.h"
#include "hydrostatic/ecu/turn_geometry.h"

namespace gs::ecu {

constexpr int kForwardGears = 6;  // transmission 6F/3R (docs/design.md 6)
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
  Sync,     // engaging: clutches open, pump at the synchronous (freewheel) flow
  Engage,   // engaging: motors in sync, hub clutches filling; torque target 0
  Ramp,     // engaged: torque target ramped from 0 to the desired torque
  Release,  // disengaging: torque target to 0 with the clutches closed, then they open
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
constexpr int kReasonBits = 12;
// The name of one reason bit ("mode", "button", ...); "?" for a bit that is not a reason.
const char* reasonName(std::uint32_t bit);

// Calibration: the controller's own copy of the plant data, in the units of models/params/ecu.xml
// (one field per ecu.* parameter, same name; values and sources live in that file only).
struct EcuParams {
  // plant knowledge
  double pump_max_displacement_cc = 0;
  double pump_volumetric_efficiency = 0;
  double motor_max_displacement_cc = 0;
  double motor_min_displacement_cc = 0;
  double motor_volumetric_efficiency = 0;
  double pump_leakage_lpm_per_bar = 0;   // leakage per bar of dp: each pump
  double motor_leakage_lpm_per_bar = 0;  //   each motor
  double front_torque_efficiency = 0;  // motor hydromechanical x hub efficiency
  double front_friction_torque_Nm = 0;  // motors' no-load friction at the wheels, both motors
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
  double pump_hydromechanical_efficiency = 0;  // the ECU's pump torque estimate (engine load)
  double pump_drag_torque_Nm = 0;              // each pump's load at zero stroke (charge pump, drag)
  int pump_loops = 1;  // 1: one pump feeds both motors; 2: one pump per motor (dual_pump_pto)
  // Machine (load share estimate, turn geometry)
  double machine_mass_kg = 0;
  double cg_height_m = 0;
  double wheelbase_m = 0;
  double draft_height_m = 0;
  double rolling_resistance = 0;
  TurnGeometry geometry;
  // AWD control law
  double front_torque_share = 0;  // static front axle load share s0 (level, at rest)
  double share_min = 0, share_max = 0;
  double share_filter_time_s = 0;
  double front_lead = 0;          // rolling-radius calibration r_rear / r_front - 1
  double slip_band = 0;
  double slip_cut_width = 0;
  double slip_recovery_time_s = 0;
  bool hydrostatic_retarding = false;
  double torque_error_gain_per_s = 0;
  double torque_rate_filter_time_s = 0;
  double eec1_torque_resolution_pct = 0;
  double torque_average_time_s = 0;
  double brake_standstill_kmh = 0;
  double torque_loop_damping = 0;
  double torque_integral_gain_per_s = 0;  // integral of the feedback (0 = the pure eq. 4.26 law)
  double torque_integral_limit = 0;       // |integral| <= this fraction of full stroke
  double motor_flow_margin = 0;           // motor displacement capped so the flow fits this x pump
  double motor_cmd_forward[kForwardGears] = {};
  double motor_cmd_reverse[kReverseGears] = {};
  double motor_ramp_per_s = 0;
  double motor_displacement_rate_cc_per_s = 0;  // the motor actuator's rate (the ECU's model)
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
  // engagement / release (bumpless)
  double sync_gain_per_s = 0;
  double sync_filter_time_s = 0;
  double pump_time_constant_s = 0;
  double sync_band_rpm = 0;
  double sync_band_ratio = 0;
  double sync_hold_s = 0;
  double sync_lead = 0;
  double clutch_fill_time_s = 0;
  double clutch_release_time_s = 0;
  double torque_ramp_time_s = 0;
  double release_ramp_time_s = 0;
  double release_torque_Nm = 0;
  double release_timeout_s = 0;
  double decel_debounce_s = 0;
  // creep mode
  double creep_max_speed_kmh = 0;
  double creep_motor_cmd = 0;
  double creep_speed_gain = 0;
  double pressure_cutoff_band_bar = 0;
  // issue 25: turns, creep, traction
  double articulation_rate_filter_time_s = 0;  // derivative filter of the articulation sensor
  double skid_on_time_s = 0;     // a skid must last this long before the divider locks
  double skid_blank_time_s = 0;  // no new lock this long after the clutches close or the lock opens
  double skid_min_speed_rpm = 0;  // the skid ratio's speed floor
  double creep_accel_mps2 = 0;   // creep: ramp of the speed reference
  double creep_slip_max = 0;     // creep: reference within this slip of the ground speed...
  double creep_slip_floor_kmh = 0;  //   ...or within this speed of it, whichever is wider
  double pressure_cutoff_rate_time_s = 0;  // creep cut-off: pressure predicted this far ahead
  // Power regulation (thesis 2.1, eq. 2.7): the front's torque gives way before the engine lugs.
  double lug_speed_rpm = 0;           // lug speed at full pedal (the peak-torque speed)
  double lug_droop_rpm = 0;           // ...at part pedal: this far below the governor's set speed
  double lug_band_rpm = 0;            // the front's torque falls to 0 over this band
  double engine_idle_speed_rpm = 0;   // the governor's set speed, eq. 3.1: idle + slope x pedal
  double engine_speed_per_pedal_pct_rpm = 0;
  // issue 25: direction and shifts
  double sync_rollback_limit_rpm = 0;  // Sync may close onto wheels rolling back slower than this (motor side)
  // issue 25: power circulation at take-up ends and shifts
  double engine_inertia_kgm2 = 0;        // the rear's torque is the engine's less what its inertia takes
  double engine_accel_filter_time_s = 0;  //   (J dw_e/dt, the engine speed's rate filtered over this)
  double torque_landing_time_s = 0;       // the torque falls no faster than T / this (no retarding),
  double torque_landing_lead_s = 0;       //   T taken this far ahead along its rate
  double pump_lead_filter_time_s = 0;     // the pump lead's rates are filtered over this
  double rear_torque_lead_s = 0;          // a falling rear torque is taken this far ahead
  double rear_torque_rate_filter_time_s = 0;  //   along its rate filtered over this
  double takeup_slip_band_rpm = 0;        // a transmission clutch slipping less than this has locked
};

// Inputs of one cycle: the latest J1939 frames and the ECU's own I/O.
struct EcuInput {
  j1939::CanFrame eec1;   // engine speed, actual and driver's demand % torque
  j1939::CanFrame eec2;   // accelerator pedal (creep)
  j1939::CanFrame eec3;   // nominal friction % torque
  j1939::CanFrame etc2;   // selected and current gear
  j1939::CanFrame ccvs1;  // wheel-based vehicle speed (from the rear axle's wheels), brake switch
  bool awd_button = false;
  Mode mode = Mode::WorkTravel;
  int direction = 0;  // F/N/R lever: +1 forward, 0 neutral, -1 reverse (creep uses it)
  // Front motor speed sensors, dual-channel (Hall, thesis 2.3.2): signed, + = the motor turning
  // the wheel forward [rpm]. With the hub clutches open they see the rotors, not the wheels.
  double motor_speed_left_rpm = 0, motor_speed_right_rpm = 0;
  // Pump port pressures, gauge: "high" = the port that drives in the selected direction (A in
  // forward, B in reverse), "low" = the other; in overrun high may be below low.
  double pump_pressure_high_bar = 0, pump_pressure_low_bar = 0;
  double swash_position = 0;  // measured, -1..1 of full stroke (sign = direction)
  // Second loop (pump_loops 2: the right motor's pump), as above.
  double pump2_pressure_high_bar = 0, pump2_pressure_low_bar = 0, swash2_position = 0;
  double articulation_deg = 0;  // articulation angle sensor, + = front frame turned left
  double wheel_steer_deg = 0;   // front wheel steer angle sensor (mean), + = left
  double inclination_deg = 0;   // frame pitch (inclinometer), + = nose up
  // issue 25: direction and shifts
  // Front wheel speed sensors on the hubs' wheel side (dual-channel, as ABS sensors: a tone ring
  // on the wheel hub), signed, + = forward [wheel rpm]: what the clutches would close onto, and,
  // with the clutches open, the machine's own rolling speed and direction.
  double front_wheel_speed_left_rpm = 0, front_wheel_speed_right_rpm = 0;
  bool front_wheel_sensors = false;  // fitted (false: an older log; Sync then aims at the rear's speed)
};

// Commands to the hydrostatic circuit (consumed by the circuit binding).
struct AwdCommand {
  bool active = false;
  double pump_cmd = 0;  // -1..1 of full stroke, sign = direction (the only pump, or the left loop's)
  double pump_cmd_2 = 0;  // the right loop's pump (pump_loops 2); = pump_cmd with one loop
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
  // Allocation (README.md "Allocation")
  double net_engine_torque_Nm = 0;   // indicated - friction - pump load
  double rear_torque_Nm = 0;         // T_r at the rear wheels
  double front_load_share = 0;       // s, filtered
  double slip_relative = 0;          // front wheels' speed / expected - 1 (clutches closed)
  double slip_factor = 1;            // slip limiter's factor on T* (x the power regulation's)
  double turn_front_ratio = 1;       // expected front centre / rear speed
  double skid_ratio = 0;             // departure of (nL - nR) / mean from the geometry's
};

// Persistent state; value-initialised = power-on = all-zero bytes (kept in mjData::userdata).
struct EcuState {
  AwdState state = AwdState::Off;
  int direction = 0;            // latched F/R (+1/-1), 0 before the first engagement
  bool dir_changing = false;
  double dir_change_s = 0;
  double motor_cmd = 0;         // ramped motor command (both motors)
  double motor_disp_cc = 0;     // model of the motors' actual displacement (0 = not started)
  double w_filt[2] = {0, 0};    // low-passed motor speed per loop (Sync) [rad/s]
  double we_filt = 0;           // low-passed engine speed (its rate for the pump lead) [rad/s]
  double slip_cut[2] = {0, 0};  // slip limiter's cut per loop, 1 - its factor (0 = no cut)
  bool net_init = false;
  double net_filt_Nm = 0;       // net engine torque averaged within the frames' resolution [Nm]
  double target_filt_Nm[2] = {0, 0};  // low-passed torque target per loop (its rate) [Nm]
  bool skid_lock = false;
  double skid_clear_s = 0;
  bool speed_init = false;
  double speed_filt_mps = 0;
  bool decel = false;
  bool overspeed = false;
  double shift_s = 0;
  double held_torque_Nm = 0;    // desired torque frozen during a shift
  double pump_int[2] = {0, 0};  // integral part of each loop's pump displacement [m^3/rad]
  double decel_s = 0;           // how long the deceleration condition has held
  double phase_s = 0;           // time in the present engagement state
  double ramp = 0;              // torque ramp 0..1 (Ramp up, Release down)
  double share = 0;             // filtered load share estimate (0 = not started)
  double release_from_Nm = 0;   // torque target when Release began (ramped down from it)
  double last_target_Nm = 0;    // the last cycle's total torque target
  bool creep_drive = false;     // the engagement under way leads to Creep (else Active)
  bool release_open = false;    // Release, second step: clutches opening, pump at freewheel
  // issue 25: turns, creep, traction
  bool art_init = false;
  double art_filt_rad = 0;      // low-passed articulation (its rate for the skid test) [rad]
  double skid_on_s = 0;         // how long the skid condition has held (divider open)
  double skid_blank_s = 0;      // time left in which no new lock is taken [s]
  double creep_ref_radps = 0;   // ramped creep motor speed reference [rad/s]
  bool dp_init = false;
  double dp_filt_Pa[2] = {0, 0};  // low-passed pump dp per loop (its rate for the cut-off) [Pa]
  double lug_cut = 0;           // power regulation's cut of the front torque (0 = none)
  // issue 25: power circulation at take-up ends and shifts
  double we_prev = 0;           // last cycle's engine speed [rad/s] (0 = not started)
  double we_accel = 0;          // its filtered rate [rad/s^2]
  bool lead_init = false;
  double speed_lead_mps = 0;    // ground speed low-passed for the pump lead's rate [m/s]
  bool est_init = false;
  double est_filt_Nm[2] = {0, 0};  // each loop's torque estimate low-passed (its rate) [Nm]
  bool slip_init = false;
  double slip_filt_radps = 0;   // transmission clutch slip, low-passed (its rate) [rad/s]
  double takeup_w = 0;          // how near the clutch is to locking, 0..1 (the take-up's end)
  bool rear_init = false;
  double rear_filt_Nm = 0;      // low-passed rear torque estimate (its rate for the lead) [Nm]
};

// One control cycle of dt seconds (dt > 0). Pure: output from (params, state, input) only.
EcuOutput ecuStep(const EcuParams& p, EcuState& s, const EcuInput& in, double dt);

}  // namespace gs::ecu
