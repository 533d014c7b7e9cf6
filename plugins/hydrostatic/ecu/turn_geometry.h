#pragma once
// Wheel-speed ratios of an articulated machine in a steady turn, from its geometry (rigid-body
// kinematics, no tyre slip): what the ECU expects the front motors to turn at, relative to the
// rear reference speed (CCVS1 = the rear axle centre), in a turn. Used by the feedforward (each
// loop's synchronous flow) and by the skid detection (a skid is a departure from these ratios,
// not the inner/outer difference the geometry itself makes).
//
// Geometry (plan view, rear frame axes): the rear axle (tandem centre) at the origin, unsteered,
// so the instantaneous centre of rotation (ICR) lies on its line, x = 0; the articulation pin at
// x = a_r; the front axle centre a_f ahead of the pin along the front frame, which is turned by
// the articulation angle g; the front wheels steered by d relative to the front frame, so their
// velocity points along g + d and the ICR lies on the normal to it through the front axle.
//   s = (a_r + a_f cos g) / sin(g + d)          distance front axle centre -> ICR
//   ICR = front axle centre + s (-sin(g + d), cos(g + d))
//   rear centre radius R_r = |ICR_y|, each wheel's radius = its distance to the ICR.
// With d = 0: R_r = (a_f + a_r cos g) / sin g, R_f = (a_r + a_f cos g) / sin g (the textbook
// articulated-steering result). Positive angles turn left (+z); left = +y.
namespace gs::ecu {

struct TurnGeometry {
  double articulation_to_rear_axle_m = 0;   // a_r
  double articulation_to_front_axle_m = 0;  // a_f
  double front_track_m = 0;                 // t
};

struct TurnRatios {
  double front_centre = 1;  // front axle centre speed / rear axle centre speed
  double front_left = 1, front_right = 1;  // each front wheel's speed / rear axle centre speed
  // Expected (nL - nR) / mean(nL, nR) of the front wheels: the geometry's own difference.
  double front_difference = 0;
};

TurnRatios turnRatios(const TurnGeometry& g, double articulation_rad, double wheel_steer_rad);

// The front wheels' speed difference v_L - v_R [m/s] that a changing articulation adds to the
// steady turn's (issue 25: a slow turn-in at low speed). Neither axle slips sideways, so the
// front frame's yaw rate is w_f = (v sin(g + d) + g' a_r cos(g + d)) / (a_f cos d + a_r cos(g + d))
// (rear axle centre at speed v, yaw w_r = w_f - g'; front axle centre velocity along its wheels),
// and the wheels, t apart, differ by -t w_f cos d. This returns the g' part alone: at 0.2 rad/s
// it is 0.08 m/s, 16 % of the mean at 1.8 km/h, where the steady ratio sees a skid.
double turnInDifference_mps(const TurnGeometry& g, double articulation_rad, double wheel_steer_rad,
                            double articulation_rate_radps);

}  // namespace gs::ecu
