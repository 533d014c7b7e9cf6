#pragma once
// What commands the circuit each step: the seam between the controller (the AWD ECU, ecu/, or
// the schedule in manual control; binding/hydrostatic_drive.cpp maps either) and the hydraulics.
namespace gs::hyd {

struct DriveCommand {
  double pump_current_mA[2] = {0, 0};  // signed solenoid current per pump (+ = forward solenoid)
  double motor_cmd[2] = {1, 1};        // wheel-motor displacement command, 0 = min .. 1 = max
  bool clutch_valve = false;           // energised: hub freewheel clutches pressurised
  int direction = 0;                   // F/R valves: +1 forward, -1 reverse, 0 none
  int divider_position = 1;            // differential-lock valve: 1 drive, 2 equal split
};

}  // namespace gs::hyd
