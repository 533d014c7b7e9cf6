#pragma once
// Open differential between the left and right tandem drive tendons (sprockets), with a lock.
//
// Open: the output (transmission side) speed is the mean of the two sprocket speeds and each side
// gets half the output torque, whatever the speeds. Lock: a FrictionElement between the left and
// right sprockets (large capacity), torque +T on the right, -T on the left for T = K phi + C
// (w_l - w_r). Its stiffness/damping are sized for the antisymmetric inertia J_l J_r/(J_l + J_r)
// (~70 kg m^2), explicit-stable at 2 ms (see models/params/transmission.xml). Released, the
// element has zero capacity and follows the relative angle, so re-locking starts from zero torque.
#include "core/params.h"
#include "powertrain/friction_element.h"

namespace gs {

struct DifferentialParams {
  double lock_capacity_Nm = 1e5;
  double lock_stiffness_Nm_per_rad = 5e5;
  double lock_damping_Nms_per_rad = 1e4;
  static DifferentialParams from(const ParamSet& ps) {
    DifferentialParams p;
    p.lock_capacity_Nm = ps.get("differential.lock_capacity_Nm");
    p.lock_stiffness_Nm_per_rad = ps.get("differential.lock_stiffness_Nm_per_rad");
    p.lock_damping_Nms_per_rad = ps.get("differential.lock_damping_Nms_per_rad");
    return p;
  }
};

struct SprocketTorques {
  double left_Nm = 0, right_Nm = 0;
};

class Differential {
 public:
  explicit Differential(const DifferentialParams& p)
      : p_(p), lock_(p.lock_stiffness_Nm_per_rad, p.lock_damping_Nms_per_rad) {}
  void reset() { lock_.reset(); }

  static double outputSpeed(double left_radps, double right_radps) {
    return 0.5 * (left_radps + right_radps);
  }
  // Splits the output torque and adds the lock torque (one step of the lock element).
  SprocketTorques split(double output_torque_Nm, double left_radps, double right_radps,
                        bool locked, double dt_s) {
    const double t_lock =
        lock_.step(left_radps - right_radps, locked ? p_.lock_capacity_Nm : 0.0, dt_s);
    last_lock_Nm_ = t_lock;
    return SprocketTorques{0.5 * output_torque_Nm - t_lock, 0.5 * output_torque_Nm + t_lock};
  }
  double lockTorqueNm() const { return last_lock_Nm_; }
  bool lockSlipping() const { return lock_.slipping(); }
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(lock_, last_lock_Nm_);
  }

 private:
  DifferentialParams p_;
  FrictionElement lock_;
  double last_lock_Nm_ = 0;
};

}  // namespace gs
