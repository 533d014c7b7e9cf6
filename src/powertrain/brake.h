#pragma once
// Service brake, one per braked wheel: a FrictionElement between the wheel and the body that
// carries its axle. Capacity = brake_pct/100 * brake.max_torque_per_wheel_Nm.
//
// Sizing: 100 % must hold 16 t on a 30 % grade with the 4 rear wheels braked:
// 16000 * 9.81 * sin(atan 0.3) * 0.66 m / 4 = 7.4 kNm per wheel; default 15 kNm (2x).
// Stiffness/damping: explicit-stable at 2 ms on the lightest inertia a brake can act on, the
// 65 kg m^2 wheel alone: w0 dt = sqrt(1e6/65) * 0.002 = 0.25 < 0.3 and C dt/J = 1e4 * 0.002/65 =
// 0.31 < 0.5; with the chained partner (140 kg m^2, or two brakes on it: 2K, 2C on 140 = K, C on
// 70) the margins only improve. A static load L holds at zero speed with deflection L/K (7.4 kNm
// -> 7.4 mrad, 4.9 mm at the tyre), no creep.
//
// Apply the returned torque on the wheel's own hinge joint (not a tendon), so its reaction goes
// into the bogie/axle that holds the brake; pass that joint's velocity.
#include "core/params.h"
#include "powertrain/friction_element.h"

namespace gs {

struct BrakeParams {
  double max_torque_per_wheel_Nm = 15000;
  double stiffness_Nm_per_rad = 1e6;
  double damping_Nms_per_rad = 1e4;
  static BrakeParams from(const ParamSet& ps);
};

class ServiceBrake {
 public:
  explicit ServiceBrake(const BrakeParams& p)
      : p_(p), e_(p.stiffness_Nm_per_rad, p.damping_Nms_per_rad) {}
  void reset() { e_.reset(); }
  double capacityNm(double brake_pct) const;
  // Torque on the wheel [Nm] (opposes the wheel's rotation relative to its axle holder).
  double torque(double wheel_speed_radps, double brake_pct, double dt_s);
  bool slipping() const { return e_.slipping(); }
  double windupRad() const { return e_.windupRad(); }
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(e_);
  }

 private:
  BrakeParams p_;
  FrictionElement e_;
};

}  // namespace gs
