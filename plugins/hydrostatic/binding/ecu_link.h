#pragma once
// The AWD controller (plugins/hydrostatic/ecu) on the machine: what the other controllers would
// put on the CAN bus for it (J1939 EEC1, EEC2, ETC2, CCVS1), its own sensors on the circuit, and
// the state it keeps per mjData (in d->userdata after the circuit's state, so mj_copyData copies
// it and mj_resetData powers it on again: all-zero bytes = EcuState{} = power-on).
//
// The controller runs on its own cycle, ecu_link.cycle_s, not on the step (hydrostatic_drive.cpp):
// every cycle that starts within a step runs at its start, on the inputs below; a step in which
// none starts keeps the last cycle's commands. At the default step (= the cycle) it is one cycle
// per step.
// Signal mapping (per cycle):
//   EEC1  engine speed        = engine speed at the start of this step
//         actual % torque     = engine (indicated, governor) torque of the previous step /
//                               ecu.engine_reference_torque_Nm x 100; driver's demand % = the same
//   EEC2  accelerator pedal   = throttle of this step
//   EEC3  nominal friction %  = engine friction torque of the previous step / reference x 100
//   ETC2  selected gear       = gear lever of this step; current gear = the gear engaged after
//                               the previous step (0 while shifting); both park in mode park
//   CCVS1 wheel-based speed   = |mean spin of the four rear wheels| x ecu_link.ccvs1_wheel_radius_m
//                               of the previous step (km/h, no sign), as the transmission ECU
//                               computes it from its output shaft: it carries the rear tyres' slip;
//         brake switch        = on while brake_pct > ecu_link.brake_switch_pct; parking brake
//                               switch = on in mode park
//   lever direction           = sign of the selected gear, or the schedule's `direction` while
//                               the gear is neutral (creep)
//   motor speed sensors       = circuit motor shaft speeds of the previous step (rpm, signed:
//                               dual-channel sensors, + = turning the wheel forward)
//   front wheel speed sensors = spin of the front wheels of the previous step (rpm, signed; on
//                               the hubs' wheel side, so they see the wheels with the clutches open)
//   pump pressures            = ports A / B of each pump after the previous step, swapped while the
//                               latched direction is reverse (high = the driving port)
//   swash positions           = each pump's actual stroke after the previous step (-1..1)
//   articulation sensor       = articulation angle of the previous step
//   wheel steer sensor        = the front wheels' actual mean (bicycle) steer of the previous
//                               step, relative to the front frame, + = left (sim/steering.h: the
//                               Ackermann inverse of the two knuckles' angles), in steps of
//                               ecu_link.steer_sensor_resolution_deg: the angle turn_geometry.h's d
//   inclinometer              = pitch of the rear frame of the previous step
#include <mujoco/mujoco.h>

#include <type_traits>

#include "hydrostatic/circuit.h"
#include "hydrostatic/ecu/ecu.h"
#include "sim/signals.h"

namespace gs {

// What the link keeps per mjData: the controller's state and, for logs and replays, the inputs
// and outputs of its last cycle; and when its next cycle starts, counted from the start of the
// next step (0 at power-on: the first step runs one).
struct EcuLinkState {
  ecu::EcuState ecu;
  ecu::EcuInput input;
  ecu::EcuOutput output;
  double next_cycle_s = 0;
};
static_assert(std::is_trivially_copyable_v<EcuLinkState>, "kept in d->userdata by memcpy");
constexpr int kEcuLinkDoubles = static_cast<int>((sizeof(EcuLinkState) + sizeof(mjtNum) - 1) / sizeof(mjtNum));

// d->userdata of a model with a hydrostatic drive: the circuit's state from here, then the
// controller link's (the one place this layout is written down).
constexpr int kCircuitStateOffset = 0;
constexpr int kEcuLinkOffset = kCircuitStateOffset + hyd::kStateDoubles;
constexpr int kFrontDriveDoubles = kEcuLinkOffset + kEcuLinkDoubles;

struct EcuLinkParams {
  double engine_reference_torque_Nm = 0;  // = ecu.engine_reference_torque_Nm (the engine's EC1)
  double brake_switch_pct = 0;            // ecu_link.brake_switch_pct
  double ccvs1_wheel_radius_m = 0;        // ecu_link.ccvs1_wheel_radius_m
  double cycle_s = 0;                     // ecu_link.cycle_s
  double steer_sensor_resolution_deg = 0; // ecu_link.steer_sensor_resolution_deg (0: unquantised)
};

// The circuit's sensors as the controller reads them (previous step).
struct EcuSensors {
  double motor_speed_left_rpm = 0, motor_speed_right_rpm = 0;
  double port_a_bar[2] = {0, 0}, port_b_bar[2] = {0, 0};  // per pump (pump 2: dual_pump_pto)
  double swash_position[2] = {0, 0};
};

ecu::Mode ecuMode(Mode m);
// The lever direction the controller sees: sign of the gear, else the schedule's direction in
// creep, else 0.
int leverDirection(const OperatorInputs& in);
// One cycle's inputs. `latched_direction` (the controller's, before the cycle) decides which port
// is "high".
ecu::EcuInput makeEcuInput(const EcuLinkParams& lp, const OperatorInputs& in, const Signals& prev,
                           double engine_speed_rpm, const EcuSensors& sensors, int latched_direction);

// The link's state in d->userdata of a model with an ECU-controlled hydrostatic drive; false
// when the model has none (configuration none, or too little userdata).
bool readEcuLinkState(const mjModel* m, const mjData* d, EcuLinkState* out);
// The circuit's state (pressures, ledgers) in d->userdata; false when the model has no drive.
bool readCircuitState(const mjModel* m, const mjData* d, hyd::CircuitState* out);

}  // namespace gs
