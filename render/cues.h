#pragma once
// Visible cues drawn into the 3-D scene: tyres glow from black to red as they slip, and the
// blade load turns the moldboard orange and shows as an arrow pushing back on it, its length and
// colour rising with the draft force.
#include <mujoco/mujoco.h>

#include "render/machine_pose.h"
#include "sim/signals.h"

namespace gs::render {

struct Rgb {
  float r, g, b;
};

// HUD colour of a slip value: green (rolling) -> yellow (15 %) -> red (30 % and more); grey
// for NaN (no meaningful slip).
Rgb slipColour(double slip);

// The slip to show per wheel: the tyre model's slip, or NaN near standstill (both the wheel's
// surface speed and the vehicle speed under 0.3 m/s), where the slip ratio is a ratio of two
// creeping speeds and flickers between -100 % and +100 % without meaning.
void displaySlip(const Signals& s, double tyre_radius_m, double out[kWheels]);
// 0 (no slip worth showing, below 5 %) .. 1 (30 % and more): how far the tyre is tinted red.
double slipTint(double slip);

class SceneCues {
 public:
  explicit SceneCues(const mjModel* m);
  // Call after mjv_updateScene: tints the tyre geoms already in `scn` and appends the blade arrow.
  void apply(const mjModel* m, const mjData* d, const double slip[6], double blade_force_N,
             mjvScene* scn) const;

 private:
  MachineIds ids_;
  int tyreMat_, sidewallMat_;
};

}  // namespace gs::render
