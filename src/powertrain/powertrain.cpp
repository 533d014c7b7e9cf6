#include "powertrain/powertrain.h"

#include <cmath>
#include <stdexcept>

#include "core/units.h"

namespace gs {

PowertrainParams PowertrainParams::from(const ParamSet& ps) {
  PowertrainParams p;
  p.throttle = ThrottleParams::from(ps);
  p.engine = EngineParams::from(ps);
  p.transmission = TransmissionParams::from(ps);
  p.governor = GovernorParams::from(ps, p.transmission.ratio_forward.size());
  p.clutch = ClutchParams::from(ps);
  p.differential = DifferentialParams::from(ps);
  return p;
}

Powertrain::Powertrain(const PowertrainParams& p)
    : p_(p),
      engine_(p.engine),
      governor_(p.governor),
      transmission_(p.transmission),
      clutch_(p.clutch),
      differential_(p.differential) {
  reset(p.throttle.idle_speed_rpm);
}

void Powertrain::reset(double engine_speed_rpm, int engaged_gear) {
  engine_.reset(engine_speed_rpm * kRadpsPerRpm);
  governor_.reset(engine_.frictionTorqueNm(engine_.speedRadps()));
  transmission_.reset(engaged_gear);
  clutch_.reset();
  differential_.reset();
}

PowertrainOutput Powertrain::step(const PowertrainInput& in) {
  if (!(in.dt_s > 0.0) || !std::isfinite(in.dt_s))
    throw std::invalid_argument("Powertrain::step: dt_s must be finite and > 0");
  for (double v : {in.throttle_pct, in.inching_pct, in.sprocket_speed_left_radps,
                   in.sprocket_speed_right_radps, in.pump_load_torque_Nm})
    if (!std::isfinite(v)) throw std::invalid_argument("Powertrain::step: non-finite input");
  const double dt = in.dt_s;

  transmission_.update(in.gear_cmd, dt);
  const int gear = transmission_.engagedGear();
  const double ratio = transmission_.ratio();

  const double desired_rpm = desiredEngineSpeedRpm(p_.throttle, in.throttle_pct);
  const double w_d = desired_rpm * kRadpsPerRpm;
  const double w_out =
      Differential::outputSpeed(in.sprocket_speed_left_radps, in.sprocket_speed_right_radps);
  const double w_e = engine_.speedRadps();
  const double t_max = engine_.maxTorqueNm(w_e);
  const double t_fric = engine_.frictionTorqueNm(w_e);

  const ClampedAffine drive = governor_.torqueLaw(gear, w_d, t_max);
  ClampedAffine load{};
  if (ratio != 0.0) {
    load = clutch_.begin(transmission_, ratio, w_e, w_out, clutch_.capacityNm(in.inching_pct), dt);
  } else {
    clutch_.open();
  }
  const bool was_stalled = engine_.stalled();
  const double w_new = engine_.advance(dt, drive, load, in.pump_load_torque_Nm);
  const double t_out = ratio != 0.0 ? clutch_.finish(w_new) : 0.0;
  if (!was_stalled) governor_.update(gear, w_d, w_new, t_max, dt);

  const SprocketTorques st = differential_.split(t_out, in.sprocket_speed_left_radps,
                                                 in.sprocket_speed_right_radps, in.diff_lock, dt);
  PowertrainOutput out;
  out.sprocket_torque_left_Nm = st.left_Nm;
  out.sprocket_torque_right_Nm = st.right_Nm;
  out.engine_speed_rpm = w_new * kRpmPerRadps;
  out.engine_torque_Nm = was_stalled ? 0.0 : drive.at(w_new);
  out.friction_torque_Nm = t_fric;
  out.engine_net_torque_Nm = out.engine_torque_Nm - t_fric;
  out.clutch_torque_Nm = load.at(w_new);
  out.desired_speed_rpm = desired_rpm;
  out.ratio = ratio;
  out.gear_engaged = gear;
  out.shifting = transmission_.shifting();
  out.clutch_slipping = ratio != 0.0 && clutch_.slipping();
  out.output_torque_Nm = t_out;
  out.diff_lock_torque_Nm = differential_.lockTorqueNm();
  out.engine_stalled = engine_.stalled();
  return out;
}

}  // namespace gs
