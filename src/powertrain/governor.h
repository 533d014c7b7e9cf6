#pragma once
// Engine governor: the PI controller identified in the thesis (eq. 3.2, Fig 3.5),
//   C(s) = (Kp s + Ki)/s = (15 s + 8)/s  on the speed error in rpm, output in Nm,
// with per-gear gain tables (index 0 = neutral, 1..N = F1..FN; reverse Rk uses index k), the
// output limited to [0, max-torque curve], and conditional-integration anti-windup: the
// integrator stops while the output is saturated and the error would drive it further into
// saturation, and the integrator itself stays inside [0, Tmax] (the range of torques the engine
// can hold in steady state). State: the integrator, in Nm.
#include <vector>

#include "core/params.h"
#include "powertrain/engine.h"

namespace gs {

struct GovernorParams {
  std::vector<double> kp_Nm_per_rpm, ki_Nm_per_rpm_s;  // per gear, index 0 = neutral
  static GovernorParams from(const ParamSet& ps, size_t n_forward_gears);
};

class Governor {
 public:
  explicit Governor(const GovernorParams& p) : p_(p) {}
  void reset(double integrator_Nm) { i_ = integrator_Nm; }

  // SI gains for a gear (Nm s/rad and Nm/rad).
  double kp(int gear) const;
  double ki(int gear) const;

  // Governor torque as a function of the new engine speed w [rad/s]:
  //   clamp(Kp (wd - w) + I, 0, Tmax).
  ClampedAffine torqueLaw(int gear, double desired_radps, double tmax_Nm) const;

  // Integrates the error at the new speed (backward Euler) with anti-windup.
  void update(int gear, double desired_radps, double speed_radps, double tmax_Nm, double dt_s);
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(i_);
  }

 private:
  size_t index(int gear) const;
  GovernorParams p_;
  double i_ = 0;
};

}  // namespace gs
