#pragma once
// The heads-up display burnt into each frame: the numbers a hydraulic-drive engineer watches
// (time, speed, gear, engine rpm, mode, terrain grade, AWD state, high-side pressure, front and
// rear torque, machine pitch), bars for throttle and blade load, and a plan-view slip map of the
// six wheels. Light text on a dark panel; laid out in units of the font height, so it keeps its
// proportions at any frame size (FrameRenderer draws it at >= 720 lines and scales it down).
#include <mujoco/mujoco.h>

#include <cmath>
#include <string>

#include "sim/signals.h"

namespace gs::render {

// What one frame's HUD shows: copied from the signals when the frame is captured, so the render
// thread never reads the live simulation.
struct HudData {
  double t_s = 0, speed_kmh = 0, throttle_pct = 0, engine_rpm = 0, pressure_high_bar = 0;
  double front_torque_Nm = 0, rear_torque_Nm = 0, blade_force_N = 0;
  double pitch_deg = 0;     // machine pitch, + nose up
  double articulation_deg = 0, wheel_steer_deg = 0, lean_deg = 0;  // actual; + = left (lean: mean of the wheels)
  double grade_pct = NAN;   // terrain grade under the machine (its fall line); NaN: not shown
  int gear = 0, gear_engaged = 0, mode = 0;
  bool shifting = false, awd_button = false, awd_active = false, diff_lock = false;
  double slip[kWheels] = {};  // displaySlip(): NaN near standstill
  std::string title;  // scenario name and camera
  std::string event;  // the run monitor's current events (EventMonitor::current); empty: none
};

HudData hudData(const Signals& s, const double slip[kWheels], const std::string& title);

// Draws the HUD over what is in the current framebuffer. Needs the GL context of `con`.
void drawHud(const mjrContext* con, mjrRect viewport, const HudData& h);

std::string gearName(int gear);  // F3, N, R1
// printf("%.*f", decimals, v) without a negative zero ("-0.00" reads as a sign that is not there).
std::string fixed(double v, int decimals);

}  // namespace gs::render
