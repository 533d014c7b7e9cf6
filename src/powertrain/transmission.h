#pragma once
// Powershift transmission 6F/3R with differential and tandem reduction lumped into one total
// ratio per gear (thesis eq. 3.4), an efficiency applied in the direction of power flow
// (eq. 3.5), and the thesis' shift timer: while shifting the gear is open (no torque).
//
// Gear numbers: 1..N forward, -1..-M reverse, 0 neutral. The signed ratio i maps output to input
// speed, w_in = i * w_out, so reverse ratios are negative.
//
// Efficiency: output torque T_out = i eta T_in when the engine drives the wheels and
// T_out = i T_in / eta when the wheels drive the engine (overrun), i.e. T_in = T_out h / i with
// h = 1/eta or eta. h is blended linearly over +-efficiency_blend_power_W of output power so the
// engine-side torque does not chatter when the output speed changes sign at standstill.
#include <vector>

#include "core/params.h"

namespace gs {

struct TransmissionParams {
  std::vector<double> ratio_forward;  // total ratios F1..FN (> 0)
  std::vector<double> ratio_reverse;  // total ratio magnitudes R1..RM (> 0)
  double shift_time_s = 0.4;
  double efficiency = 0.88;
  double efficiency_blend_power_W = 500;
  static TransmissionParams from(const ParamSet& ps);
};

class Transmission {
 public:
  explicit Transmission(const TransmissionParams& p) : p_(p) {}
  const TransmissionParams& params() const { return p_; }

  // Starts with this gear engaged (no shift).
  void reset(int gear);
  // Follows the gear command: a change to a gear opens the transmission for shift_time_s, then
  // engages the new gear; a change to neutral opens it at once. A command that changes during a
  // shift restarts the timer. Throws std::invalid_argument on a gear outside -M..N.
  void update(int gear_cmd, double dt_s);

  int engagedGear() const { return engaged_; }  // 0 in neutral and while shifting
  bool shifting() const { return shifting_; }
  double ratio() const { return ratioOf(engaged_); }  // signed; 0 when open
  double ratioOf(int gear) const;                     // signed total ratio; 0 for neutral
  int forwardGears() const { return static_cast<int>(p_.ratio_forward.size()); }
  int reverseGears() const { return static_cast<int>(p_.ratio_reverse.size()); }

  // h in T_in = T_out h / i for an output power T_out * w_out [W] (1/eta driving, eta overrun).
  double inputTorqueFactor(double output_power_W) const;
  template <class Ar>
  void visit(Ar& ar) {  // the evolving state (core/archive.h)
    ar(engaged_, target_, shifting_, elapsed_s_);
  }

 private:
  TransmissionParams p_;
  int engaged_ = 0, target_ = 0;
  bool shifting_ = false;
  double elapsed_s_ = 0;
};

}  // namespace gs
