#pragma once
// Energy ledger of a run, integrated every step (rectangle rule at the step): fuel, engine work,
// hydraulic energy in and out, the losses of each hydrostatic component, heat, drawbar work.
// Written into summary.json (and so available as sweep outputs). Units in the key names.
#include <nlohmann/json.hpp>

#include "sim/signals.h"

namespace gs {

class EnergyLedger {
 public:
  EnergyLedger(double fuel_density_kg_per_l, double fuel_lhv_J_per_kg)
      : rho_(fuel_density_kg_per_l), lhv_(fuel_lhv_J_per_kg) {}
  void add(const Signals& s, double dt_s);
  // distance_m: path length of the run (for l/km); duration_s for the mean rates.
  nlohmann::json json(double distance_m, double duration_s) const;
  template <class Ar>
  void visit(Ar& ar) {  // the integrals, for checkpoints (core/archive.h)
    ar(fuel_l_, engine_kJ_, friction_kJ_, hyd_in_kJ_, hyd_out_kJ_, pump_shaft_kJ_, motor_shaft_kJ_, stored_kJ_,
       drawbar_kJ_, loss_kJ_, hyd_supplied_kJ_, hyd_delivered_kJ_);
  }

 private:
  double rho_, lhv_;
  double fuel_l_ = 0, engine_kJ_ = 0, friction_kJ_ = 0, hyd_in_kJ_ = 0, hyd_out_kJ_ = 0;
  double pump_shaft_kJ_ = 0, motor_shaft_kJ_ = 0, stored_kJ_ = 0, drawbar_kJ_ = 0;
  double loss_kJ_[8] = {};
  // Hydraulic energy by the way it flows, each step: supplied to the lines (the pump driving, or
  // the motors pumping when the wheels drive them) and delivered from them (the motors driving,
  // or the pump motoring back into the engine).
  double hyd_supplied_kJ_ = 0, hyd_delivered_kJ_ = 0;
};

}  // namespace gs
