#pragma once
// Front-wheel steering of the articulated machine (issue 28): the left and right wheel angles
// from the operator's mean (bicycle) wheel steer, and back. Plan view, rear-frame axes as in
// plugins/hydrostatic/ecu/turn_geometry.h (the same convention, so the ECU's turn ratios and the
// wheels agree): the rear axle is the tandem centre, unsteered, so the instantaneous centre of
// rotation (ICR) lies on its line; the articulation pin a_r ahead of it; the front axle's kingpins
// a_f ahead of the pin along the front frame (turned by the articulation g), +-h apart sideways;
// the mean wheel steer d is relative to the front frame, + = left (+z), as the steer joints.
//
// Ackermann in the articulated frame: both front wheels' axes pass through the ICR, which the
// mean wheel fixes at s = (a_r + a_f cos g) / sin(g + d) from the axle centre (turn_geometry.h).
// In front-frame axes the ICR is at s (-sin d, cos d), so a kingpin at y_i steers by
//   tan d_i = sin d / (cos d - y_i sin(g + d) / (a_r + a_f cos g)).
// With g = 0 this is the textbook Ackermann law cot d_o - cot d_i = 2h / L (Gillespie,
// Fundamentals of Vehicle Dynamics, 1992, sec. 6 "Low-speed turning"); with g + d = 0 (crab) both
// wheels are parallel. Each knuckle has its own servo (models/grader.xml steer_fl/steer_fr), so
// the law follows the actual articulation, as a steer-by-wire valve would; a mechanical linkage
// would be exact only at g = 0. The kingpin is vertical through the wheel centre in the model
// (no kingpin offset), so the kingpin track is the wheel track; the lean tilts the kingpin, which
// the plan-view law ignores (lean <= 18 deg changes a wheel's heading by < 1 - cos 18 = 5 %).
#include <mujoco/mujoco.h>

#include <string>

namespace gs {

struct SteerGeometry {
  double articulation_to_rear_axle_m = 0;   // a_r: tandem centre -> articulation pin
  double articulation_to_front_axle_m = 0;  // a_f: pin -> midpoint of the kingpins
  double kingpin_half_track_m = 0;          // h: half the distance between the kingpins
  // Read from the compiled machine at its rest pose (qpos0): the tandem_centre site, the
  // articulation joint and the steer_fl/steer_fr joints' anchors (names as in models/grader.xml).
  static SteerGeometry fromModel(const mjModel* m, const std::string& file);
};

struct WheelAngles {
  double left_rad = 0, right_rad = 0;
};

// The Ackermann wheel angles for a mean steer `d` at articulation `g` (radians, + = left).
WheelAngles ackermannAngles(const SteerGeometry& g, double articulation_rad, double mean_steer_rad);

// The mean (bicycle) steer of two wheel angles: the Ackermann law's inverse, exact at any
// articulation (the ICR's front-frame cot d is the mean of the two wheels' cot d_i):
// tan d = 2 tan dL tan dR / (tan dL + tan dR). Where the wheels point to opposite sides (only
// near straight ahead: servo noise) it is their plain mean.
double meanSteerRad(double left_rad, double right_rad);

// Radius of the rear axle (tandem centre) path in a steady turn without tyre slip:
//   R_r = a_f sin g + (a_r + a_f cos g) cot(g + d)   (signed: + = turning left)
// (turn_geometry.h's ICR, y component). g = 0: R = (a_r + a_f) cot d, the bicycle model
// (Rajamani, Vehicle Dynamics and Control, 2nd ed. 2012, eq. 2.7 at low speed); d = 0:
// (a_f + a_r cos g) / sin g, the articulated vehicle (Corke & Ridley, IEEE T-RA 17(2), 2001).
double rearAxleTurnRadius_m(const SteerGeometry& g, double articulation_rad, double mean_steer_rad);

}  // namespace gs
