#pragma once
// Visible cues drawn into the 3-D scene: tyres glow from black to red as they slip, and the
// blade load shows as an arrow pushing back on the moldboard, its length and colour rising with
// the draft force.
#include <mujoco/mujoco.h>

#include "render/machine_pose.h"

namespace gs::render {

struct Rgb {
  float r, g, b;
};

// HUD colour of a slip value: green (rolling) -> yellow (15 %) -> red (30 % and more).
Rgb slipColour(double slip);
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
