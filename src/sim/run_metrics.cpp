#include "sim/run_metrics.h"

#include <algorithm>
#include <cmath>

#include "sim/simulation.h"

namespace gs {

void RunMetrics::step(const Simulation& sim) {
  const Signals& s = sim.signals();
  min_x_ = std::min(min_x_, s.x_m);
  n_ += 1;
  sum_speed_ += s.vehicle_speed_kmh;
  const double tf = s.traction_N[FL] + s.traction_N[FR];
  const double tr = s.traction_N[RL_F] + s.traction_N[RL_B] + s.traction_N[RR_F] + s.traction_N[RR_B];
  sum_trac_f_ += tf;
  sum_trac_r_ += tr;
  const double sf = 0.5 * (s.slip[FL] + s.slip[FR]);
  const double sr = 0.25 * (s.slip[RL_F] + s.slip[RL_B] + s.slip[RR_F] + s.slip[RR_B]);
  sum_slip_f_ += sf;
  sum_slip_r_ += sr;
  max_slip_f_ = std::max(max_slip_f_, std::fabs(sf));
  max_slip_r_ = std::max(max_slip_r_, std::fabs(sr));
  // Front/rear synchronisation: mean front wheel speed against mean tandem wheel speed (same
  // rolling radius), relative to the rear, while the rear turns at all.
  const double wf = 0.5 * (s.wheel_speed_rpm[FL] + s.wheel_speed_rpm[FR]);
  const double wr = 0.25 * (s.wheel_speed_rpm[RL_F] + s.wheel_speed_rpm[RL_B] + s.wheel_speed_rpm[RR_F] +
                            s.wheel_speed_rpm[RR_B]);
  if (std::fabs(wr) > 2.0) {
    sum_sync_err_ += std::fabs(wf - wr) / std::fabs(wr);
    n_sync_ += 1;
  }
  max_demand_ = std::max(max_demand_, s.in.blade_force_N);
  max_draft_ = std::max(max_draft_, s.draft_force_N);
  if (s.vehicle_speed_kmh > 0.3) pull_moving_ = std::max(pull_moving_, s.draft_force_N);
  if (steady_from_s_ < 0)
    steady_from_s_ = sim.scenario().duration_s - sim.scenario().params.get("loadcar.steady_window_s");
  if (s.t_s >= steady_from_s_) {
    n_steady_ += 1;
    st_draft_ += s.draft_force_N;
    st_speed_ += s.vehicle_speed_kmh;
    st_slip_f_ += sf;
    st_slip_r_ += sr;
  }
}

void RunMetrics::sample(const Signals& s) {
  if (!sampled_) {
    x0_ = last_x_ = s.x_m;
    last_y_ = s.y_m;
    z0_ = s.z_m;
    sampled_ = true;
  }
  max_speed_kmh_ = std::max(max_speed_kmh_, std::fabs(s.vehicle_speed_kmh));
  max_pressure_bar_ = std::max(max_pressure_bar_, s.hyd.pressure_high_bar);
  max_engine_rpm_ = std::max(max_engine_rpm_, s.engine_speed_rpm);
  min_engine_rpm_ = std::min(min_engine_rpm_, s.engine_speed_rpm);
  path_m_ += std::hypot(s.x_m - last_x_, s.y_m - last_y_);
  last_x_ = s.x_m;
  last_y_ = s.y_m;
  max_x_ = std::max(max_x_, s.x_m);
  max_z_ = std::max(max_z_, s.z_m);
}

void RunMetrics::summary(const Scenario& sc, const Signals& s, nlohmann::json& j) const {
  j["distance_m"] = path_m_;
  j["displacement_x_m"] = s.x_m - x0_;
  j["height_gained_m"] = s.z_m - z0_;
  j["max_speed_kmh"] = max_speed_kmh_;
  j["final_speed_kmh"] = s.vehicle_speed_kmh;
  j["max_pressure_bar"] = max_pressure_bar_;
  j["max_engine_speed_rpm"] = max_engine_rpm_;
  j["min_engine_speed_rpm"] = min_engine_rpm_;
  j["final_engine_speed_rpm"] = s.engine_speed_rpm;
  j["final_x_m"] = s.x_m;
  j["final_z_m"] = s.z_m;
  const double nF = s.normal_N[FL] + s.normal_N[FR];
  double nAll = 0;
  for (double n : s.normal_N) nAll += n;
  j["final_front_share"] = nAll > 0 ? nF / nAll : 0.0;
  // Rollback: how far the tandem centre went back (-x, downhill on a slope) from where it started.
  j["rollback_m"] = std::max(0.0, x0_ - min_x_);
  if (sc.terrain.type == TerrainType::Ramp) {
    // Climbed: the tandem centre reached the flat top of the ramp.
    j["climbed"] = max_x_ >= sc.terrain.flat_m + sc.terrain.slope_m;
  } else if (sc.terrain.type == TerrainType::Slope) {
    // Climbed: still moving up the slope at the end (neither stalled nor sliding back).
    j["climbed"] = (s.x_m - x0_) > 0 && s.vehicle_speed_kmh > 0.1;
  }
}

nlohmann::json RunMetrics::metrics() const {
  nlohmann::json j;
  const double k = n_ > 0 ? 1.0 / n_ : 0.0;
  j["mean_speed_kmh"] = sum_speed_ * k;
  j["mean_traction_front_N"] = sum_trac_f_ * k;
  j["mean_traction_rear_N"] = sum_trac_r_ * k;
  j["mean_traction_total_N"] = (sum_trac_f_ + sum_trac_r_) * k;
  j["mean_slip_front"] = sum_slip_f_ * k;
  j["mean_slip_rear"] = sum_slip_r_ * k;
  j["max_slip_front"] = max_slip_f_;
  j["max_slip_rear"] = max_slip_r_;
  j["sync_error"] = n_sync_ > 0 ? sum_sync_err_ / n_sync_ : 0.0;
  j["max_blade_force_N"] = max_demand_;  // the demand (schedule), as before the draft was a reaction
  j["max_draft_N"] = max_draft_;
  j["pull_moving_N"] = pull_moving_;
  const double ks = n_steady_ > 0 ? 1.0 / n_steady_ : 0.0;
  j["steady_draft_N"] = st_draft_ * ks;
  j["steady_speed_kmh"] = st_speed_ * ks;
  j["steady_slip_front"] = st_slip_f_ * ks;
  j["steady_slip_rear"] = st_slip_r_ * ks;
  return j;
}

}  // namespace gs
