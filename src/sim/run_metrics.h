#pragma once
// The figures of one run, accumulated once as it steps: the ones summary.json reports (extremes,
// path, displacement, rollback, climbed) and the per-run metrics a sweep adds to them (means and
// maxima over every step, front/rear synchronisation, drawbar pull, the load car's steady state).
#include <nlohmann/json.hpp>

#include "scenario/scenario.h"
#include "sim/signals.h"

namespace gs {

class Simulation;

class RunMetrics {
 public:
  // Every step after the machine settled.
  void step(const Simulation& sim);
  // Every output sample (timeseries.csv's rows, the one at t = 0 first): the extremes and the
  // path are taken at the rate the CSV shows them.
  void sample(const Signals& s);
  // summary.json's figures of the run that ended with signals `s`, into `j`.
  void summary(const Scenario& sc, const Signals& s, nlohmann::json& j) const;
  // The per-run metrics (sweep.csv's mean_*, max_slip_*, sync_error, ... columns).
  nlohmann::json metrics() const;
  template <class Ar>
  void visit(Ar& ar) {  // the accumulators, for checkpoints (core/archive.h)
    ar(sampled_, max_speed_kmh_, max_pressure_bar_, max_engine_rpm_, min_engine_rpm_, x0_, z0_, path_m_, last_x_,
       last_y_, max_x_, max_z_, min_x_, n_);
    ar(sum_speed_, sum_trac_f_, sum_trac_r_, sum_slip_f_, sum_slip_r_, sum_sync_err_, n_sync_, max_demand_, max_draft_,
       max_slip_r_, max_slip_f_, pull_moving_, steady_from_s_, n_steady_, st_draft_, st_speed_, st_slip_f_, st_slip_r_);
  }

 private:
  // At the output rate.
  bool sampled_ = false;
  double max_speed_kmh_ = 0, max_pressure_bar_ = 0, max_engine_rpm_ = 0, min_engine_rpm_ = 1e9;
  double x0_ = 0, z0_ = 0, path_m_ = 0, last_x_ = 0, last_y_ = 0, max_x_ = -1e9, max_z_ = -1e9;
  // Every step.
  double min_x_ = 1e9;  // rollback
  double n_ = 0;
  double sum_speed_ = 0, sum_trac_f_ = 0, sum_trac_r_ = 0, sum_slip_f_ = 0, sum_slip_r_ = 0;
  double sum_sync_err_ = 0, n_sync_ = 0;
  double max_demand_ = 0, max_draft_ = 0, max_slip_r_ = 0, max_slip_f_ = 0, pull_moving_ = 0;
  // Steady state: means over the last loadcar.steady_window_s of the run (a load-car point).
  double steady_from_s_ = -1, n_steady_ = 0, st_draft_ = 0, st_speed_ = 0, st_slip_f_ = 0, st_slip_r_ = 0;
};

}  // namespace gs
