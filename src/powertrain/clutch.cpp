#include "powertrain/clutch.h"

#include <algorithm>
#include <cmath>

#include "core/units.h"

namespace gs {

ClutchParams ClutchParams::from(const ParamSet& ps) {
  ClutchParams p;
  p.capacity_Nm = ps.get("clutch.capacity_Nm");
  p.stiffness_out_Nm_per_rad = ps.get("driveline.stiffness_out_Nm_per_rad");
  p.damping_out_Nms_per_rad = ps.get("driveline.damping_out_Nms_per_rad");
  p.engage_time_s = ps.get("clutch.engage_time_s");
  p.antistall_low_rpm = ps.get("clutch.antistall_low_rpm");
  p.antistall_high_rpm = ps.get("clutch.antistall_high_rpm");
  return p;
}

void Clutch::reset() {
  e_.reset();
  engaged_ = false;
  last_dt_s_ = 0;
}

double Clutch::capacityNm(double inching_pct) const {
  return p_.capacity_Nm * (1.0 - std::clamp(inching_pct, 0.0, 100.0) / 100.0);
}

void Clutch::open() {
  e_.reset();
  engaged_ = false;
}

ClampedAffine Clutch::begin(const Transmission& tr, double ratio, double engine_speed_radps,
                            double output_speed_radps, double capacity_in_Nm, double dt_s) {
  if (engaged_) {
    // Relative rotation of the step that just ended (engine speed already the end-of-step one).
    e_.advance(engine_speed_radps / ratio - output_speed_radps, last_dt_s_);
  } else {
    e_.reset();  // engaging: starts without wind-up
    engaged_ = true;
    since_engage_s_ = 0;
  }
  since_engage_s_ += dt_s;
  last_dt_s_ = dt_s;
  ratio_ = ratio;
  w_out_ = output_speed_radps;
  // Direction of power flow from the explicit estimate of the output torque.
  const double t_est = e_.stickTorque(engine_speed_radps / ratio - output_speed_radps);
  const double h = tr.inputTorqueFactor(t_est * output_speed_radps);
  const double ramp = p_.engage_time_s > 0 ? std::min(1.0, since_engage_s_ / p_.engage_time_s) : 1.0;
  const double rpm = engine_speed_radps * kRpmPerRadps;
  const double x = std::clamp((rpm - p_.antistall_low_rpm) / (p_.antistall_high_rpm - p_.antistall_low_rpm), 0.0, 1.0);
  const double antistall = x * x * (3.0 - 2.0 * x);
  const double cap_in = std::max(capacity_in_Nm, 0.0) * ramp * antistall;
  cap_out_ = cap_in * std::abs(ratio) / h;
  // T_in(w) = (h/i) clamp(K phi + C (w/i - w_out), +-cap_out) = clamp(a + b w, +-cap_in).
  const double g = h / ratio;
  const double k = e_.stiffness(), c = e_.damping();
  return ClampedAffine{g * (k * e_.windupRad() - c * output_speed_radps), g * c / ratio, -cap_in,
                       cap_in};
}

double Clutch::finish(double new_engine_speed_radps) {
  return e_.torque(new_engine_speed_radps / ratio_ - w_out_, cap_out_);
}

}  // namespace gs
