#pragma once
// Diesel engine: speed as its own state, J dw/dt = T_gov - T_friction - T_clutch - T_pump.
//
// Friction is thesis eq. 3.3, Tf = ((we - 800)/350 + 7) * 12 Nm (we in rpm), odd in speed and
// faded smoothly (smoothstep) to zero below engine.friction_fade_speed_rpm so a stopped engine
// stays stopped. The governor torque is limited by the indicated max-torque curve (a table).
//
// Integration is backward Euler in the engine speed, and exact for the piecewise-linear torques
// the powertrain hands in: the governor torque clamp(Kp (wd - w) + I, 0, Tmax) and the clutch
// torque clamp(c0 + c1 w, -cap, cap), both functions of the new speed w. The residual
//   R(w) = J (w - w0)/dt - drive(w) + Tf(w0) + load(w) + T_pump
// is continuous and strictly increasing (slope >= J/dt), so its root is found exactly by checking
// the clamp breakpoints. This keeps the stiff parts (governor P gain 143 Nm s/rad and the clutch
// damping reflected to the engine, C_out/i^2 up to ~240 Nm s/rad in F6, on J = 1.2 kg m^2)
// unconditionally stable at any step; friction (slope <= 5.4 Nm s/rad) stays explicit.
#include <vector>

#include "core/params.h"

namespace gs {

struct EngineParams {
  double inertia_kgm2 = 1.2;
  std::vector<double> max_torque_curve_rpm, max_torque_curve_Nm;  // indicated torque limit
  double friction_ref_speed_rpm = 800, friction_speed_scale_rpm = 350, friction_offset = 7,
         friction_gain_Nm = 12, friction_fade_speed_rpm = 100;
  double stall_speed_rpm = 300;
  static EngineParams from(const ParamSet& ps);
};

// f(w) = clamp(a + b w, lo, hi): a torque as a piecewise-linear function of the new speed.
struct ClampedAffine {
  double a = 0, b = 0, lo = 0, hi = 0;
  double at(double w) const;
  bool active(double w) const;  // inside the clamp (slope b applies)
};

// Linear interpolation in a table, clamped to the end values outside it.
double interpolateTable(const std::vector<double>& x, const std::vector<double>& y, double xq);

class Engine {
 public:
  explicit Engine(const EngineParams& p) : p_(p) {}
  void reset(double speed_radps);

  double speedRadps() const { return w_; }
  bool stalled() const { return stalled_; }
  const EngineParams& params() const { return p_; }

  double frictionTorqueNm(double speed_radps) const;  // eq. 3.3, odd, faded to 0 at standstill
  double maxTorqueNm(double speed_radps) const;       // indicated max-torque curve

  // Backward-Euler step. drive: governor torque (slope <= 0); load: clutch torque on the engine
  // (slope >= 0). Returns the new speed. Latches the stall below stall_speed_rpm.
  double advance(double dt_s, const ClampedAffine& drive, const ClampedAffine& load,
                 double pump_load_torque_Nm);

  // Root of the monotone piecewise-linear residual described above (exposed for tests).
  static double solveImplicit(double inertia, double w0, double dt, double t_const,
                              const ClampedAffine& drive, const ClampedAffine& load);
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(w_, stalled_);
  }

 private:
  EngineParams p_;
  double w_ = 0;
  bool stalled_ = false;
};

}  // namespace gs
