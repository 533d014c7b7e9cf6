#pragma once
// Draft at the blade (or drawbar) as a reaction, and the load car that regulates it (no MuJoCo).
//
// The draft is a resistance: the ground (or the load car) only pulls back on a machine that moves.
//   F = F_demand * tanh(v / v_reg)              (positive F acts against +v)
// so |F| <= F_demand, F v >= 0 (it never feeds power into the machine) and F = 0 at standstill: a
// stalled machine is held, never pushed backwards. v_reg (blade.draft_reg_speed_mps) is the
// regularisation speed of the tanh, the smooth stand-in for Coulomb's sign(v): at v = v_reg the
// draft is 76 % of the demand, at 3 v_reg 99.5 %. It is applied explicitly, a damper of slope
// F_demand / v_reg near v = 0, stable while F_demand dt / (m v_reg) < 2 (0.6 for 500 kN, 2 ms,
// 16 t, 0.1 m/s).
//
// Load car (tractor test codes, e.g. OECD Code 2 drawbar test): a braked car on the drawbar whose
// pull is regulated so that the machine travels at a set speed. PI on the speed error,
//   F_demand = clamp(kp (v - v_set) + I, 0, F_max),   dI/dt = ki (v - v_set)
// with conditional integration (anti-windup: I stops where the clamp holds). At steady state the
// machine moves at v_set and the draft is the steady drawbar pull the machine can give at the
// wheel slip that speed means.
namespace gs {

struct DraftParams {
  double reg_speed_mps = 0.1;
};

// Draft [N] against the motion for a demand >= 0 at speed v [m/s] along the pull direction.
double draftForce(double demand_N, double speed_mps, double reg_speed_mps);

struct LoadCarParams {
  double kp_N_per_mps = 4.5e4;
  double ki_N_per_m = 6.4e4;
  double max_force_N = 4e5;
};

class LoadCar {
 public:
  explicit LoadCar(const LoadCarParams& p) : p_(p) {}
  void reset() { integral_N_ = 0; }
  // Demanded draft [N] for this step; set speed and speed in m/s.
  double step(double set_speed_mps, double speed_mps, double dt_s);
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(integral_N_);
  }

 private:
  LoadCarParams p_;
  double integral_N_ = 0;
};

}  // namespace gs
