#pragma once
// The driver's controls for `grader-sim drive`: keys -> operator inputs. No window here: the
// window (drive_window.cpp) and a replayed key script (key_script.h) feed the same presses and
// releases, so a scripted run drives exactly as a person at the keyboard would. A channel the
// driver has touched overrides the schedule from then on (sim/input_override.h); the others keep
// following it, so driving a scenario without touching a key replays it.
#include <string>
#include <vector>

#include "sim/input_override.h"

namespace gs::drive {

enum class Key {
  ThrottleUp, ThrottleDown, Brake, Inching, GearUp, GearDown, Direction, SteerLeft, SteerRight,
  SteerCentre, Awd, DiffLock, Mode, BladeMore, BladeLess,
  WheelLeft, WheelRight, LeanLeft, LeanRight,  // front wheels' steer and lean (issue 28)
  Camera, Pause, Help, Quit,  // the window's own keys (not operator inputs)
  kCount
};

// One key of the keyboard: its name (in key scripts and the help), and what it does.
struct KeyName {
  const char* name;
  Key key;
};
const std::vector<KeyName>& keyNames();    // "w" ThrottleUp, "up" ThrottleUp, ...
bool keyFromName(const std::string& name, Key& out);
// The key help: keys and what they do, one line each (two columns for the overlay).
void helpColumns(std::string& keys, std::string& actions);
std::string helpText();  // the same as one text, for --help

// Rates of the held controls, per second of simulated time (a hand lever moves while its key is
// down and stays where it is left; pedals act while held).
struct ControlRates {
  double throttle_pct_per_s = 50;
  double steer_deg_per_s = 20;
  double wheel_steer_deg_per_s = 30;  // full lock (35 deg) in ~1.2 s, as a steering wheel
  double lean_deg_per_s = 20;
  double blade_N_per_s = 20e3;
};

class DriveControls {
 public:
  // `now`: the inputs the next step would use (Simulation::currentInputs), so a key moves a
  // channel from where the schedule (or the driver) left it.
  void press(Key k, const OperatorInputs& now);
  void release(Key k);
  // Advances the held levers by dt [s] of simulated time.
  void update(double dt, const OperatorInputs& now);
  const InputOverride& override() const { return o_; }
  bool held(Key k) const { return held_[static_cast<int>(k)]; }

 private:
  ControlRates rate_;
  bool held_[static_cast<int>(Key::kCount)] = {};
  InputOverride o_;
};

}  // namespace gs::drive
