#pragma once
// Stick-slip friction element between two shafts (clutch, service brake, differential lock).
//
// State: the elastic wind-up angle phi [rad]. While it sticks the element is a spring-damper,
//   T = K phi + C dw,     dw = w_a - w_b (relative speed),
// and T acts on shaft b (shaft a gets -T). |T| is limited to the capacity; when the limit binds
// the element slips and phi is reset so that K phi + C dw = +-capacity, i.e. the torque is
// continuous at the stick/slip transitions and sticking resumes as soon as the spring-damper
// torque falls back under the capacity.
//
// Why a spring and not a velocity constraint or Coulomb friction: a spring holds a static load
// at exactly zero relative velocity (equilibrium K phi = load, dw = 0), so a braked machine has
// no creep; a speed-proportional or smoothed-Coulomb brake always creeps at load/C or at the
// smoothing speed. The stiffness and damping are chosen from the smallest inertia J the element
// acts on so that an explicit step (MuJoCo's) stays stable: w0 dt = sqrt(K/J) dt < 0.3 and
// C dt/J < 0.5 (explicit damping decays by 1 - C dt/J per step; it must not overshoot zero).
// The static deflection load/K is elastic, recovered when the load goes away, and is not creep.
//
// Time stepping matches MuJoCo's semi-implicit Euler (q += dt * v_new): call advance() with the
// relative speed at the start of the step (= end of the previous one), then torque().
namespace gs {

class FrictionElement {
 public:
  FrictionElement() = default;
  FrictionElement(double stiffness_Nm_per_rad, double damping_Nms_per_rad)
      : k_(stiffness_Nm_per_rad), c_(damping_Nms_per_rad) {}

  void reset(double windup_rad = 0.0) {
    phi_ = windup_rad;
    slipping_ = false;
  }
  // Accumulates the relative rotation of the step that just ended.
  void advance(double rel_speed_radps, double dt_s) { phi_ += rel_speed_radps * dt_s; }
  // Spring-damper torque if it sticks (no state change).
  double stickTorque(double rel_speed_radps) const { return k_ * phi_ + c_ * rel_speed_radps; }
  // Torque transmitted at this relative speed, limited to +-capacity (capacity >= 0); on the
  // limit it slips and phi is reset onto the limit.
  double torque(double rel_speed_radps, double capacity_Nm);
  // advance() then torque(): one step of an element between two explicitly stepped shafts.
  double step(double rel_speed_radps, double capacity_Nm, double dt_s) {
    advance(rel_speed_radps, dt_s);
    return torque(rel_speed_radps, capacity_Nm);
  }

  double windupRad() const { return phi_; }
  bool slipping() const { return slipping_; }
  double stiffness() const { return k_; }
  double damping() const { return c_; }
  // The evolving state (core/archive.h); the stiffness and damping come from the parameters.
  template <class Ar>
  void visit(Ar& ar) {
    ar(phi_, slipping_);
  }

 private:
  double k_ = 0, c_ = 0;
  double phi_ = 0;
  bool slipping_ = false;
};

}  // namespace gs
