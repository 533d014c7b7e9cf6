#include "sim/energy_ledger.h"

#include <cmath>

#include "core/units.h"

namespace gs {

namespace {
const char* kLossNames[8] = {"leakage", "relief", "charge_relief", "makeup",
                             "flushing", "divider", "friction", "hub"};
}

void EnergyLedger::add(const Signals& s, double dt) {
  const double w = s.engine_speed_rpm * kRadpsPerRpm;
  fuel_l_ += s.fuel_rate_lph * dt / 3600;
  engine_kJ_ += (s.engine_torque_Nm - s.engine_friction_Nm) * w / 1000 * dt;  // brake work
  friction_kJ_ += s.engine_friction_Nm * w / 1000 * dt;
  const FrontDriveSignals& h = s.hyd;
  hyd_in_kJ_ += h.hydraulic_power_in_kW * dt;
  hyd_out_kJ_ += h.hydraulic_power_out_kW * dt;
  const double in = h.hydraulic_power_in_kW, out = h.hydraulic_power_out_kW;
  hyd_supplied_kJ_ += (std::fmax(in, 0.0) + std::fmax(-out, 0.0)) * dt;
  hyd_delivered_kJ_ += (std::fmax(out, 0.0) + std::fmax(-in, 0.0)) * dt;
  pump_shaft_kJ_ += h.pump_shaft_power_kW * dt;
  motor_shaft_kJ_ += h.motor_shaft_power_kW * dt;
  stored_kJ_ += h.stored_power_kW * dt;
  const double loss[8] = {h.loss_leakage_kW, h.loss_relief_kW, h.loss_charge_relief_kW, h.loss_makeup_kW,
                          h.loss_flushing_kW, h.loss_divider_kW, h.loss_friction_kW, h.loss_hub_kW};
  for (int k = 0; k < 8; ++k) loss_kJ_[k] += loss[k] * dt;
  drawbar_kJ_ += s.draft_power_kW * dt;
}

nlohmann::json EnergyLedger::json(double distance_m, double duration_s) const {
  nlohmann::json j;
  double hydLoss = 0;
  for (int k = 0; k < 8; ++k) {
    j[std::string("loss_") + kLossNames[k] + "_kJ"] = loss_kJ_[k];
    hydLoss += loss_kJ_[k];
  }
  const double fuelKJ = fuel_l_ * rho_ * lhv_ / 1000;
  j["fuel_l"] = fuel_l_;
  j["fuel_energy_kJ"] = fuelKJ;
  j["fuel_rate_mean_lph"] = duration_s > 0 ? fuel_l_ / (duration_s / 3600) : 0.0;
  // Per km travelled and per kN km of drawbar work (1 kN km = 1 MJ); 0 where there is none.
  j["fuel_per_km_l"] = distance_m > 0.1 ? fuel_l_ / (distance_m / 1000) : 0.0;
  j["fuel_per_drawbar_work_l_per_kNkm"] = drawbar_kJ_ > 1.0 ? fuel_l_ / (drawbar_kJ_ / 1000) : 0.0;
  j["engine_work_kJ"] = engine_kJ_;
  j["engine_energy_kJ"] = engine_kJ_;  // its name in sweep files written before the ledger
  j["engine_friction_kJ"] = friction_kJ_;
  j["engine_heat_kJ"] = fuelKJ - engine_kJ_;  // fuel energy not delivered at the flywheel
  j["mean_engine_power_kW"] = duration_s > 0 ? engine_kJ_ / duration_s : 0.0;
  j["hydraulic_energy_in_kJ"] = hyd_in_kJ_;
  j["hydraulic_energy_out_kJ"] = hyd_out_kJ_;
  // Delivered over supplied, whichever way the power flows (motor Q dp / pump Q dp while the pump
  // drives, pump Q dp / motor Q dp while the wheels drive back): the net out / in read 0 (or
  // nonsense) once power flowed back. Equal to out / in in a run that never flows back; 0 in a
  // run with no hydraulic energy at all.
  j["hydraulic_efficiency"] = hyd_supplied_kJ_ > 1e-9 ? hyd_delivered_kJ_ / hyd_supplied_kJ_ : 0.0;
  j["hydraulic_energy_supplied_kJ"] = hyd_supplied_kJ_;
  j["hydraulic_energy_delivered_kJ"] = hyd_delivered_kJ_;
  j["pump_shaft_energy_kJ"] = pump_shaft_kJ_;
  j["motor_shaft_energy_kJ"] = motor_shaft_kJ_;
  j["hydraulic_stored_kJ"] = stored_kJ_;
  // Every loss of the front drive ends as heat (in the oil; the hub's in the hub gear).
  j["heat_kJ"] = hydLoss;
  j["drawbar_work_kJ"] = drawbar_kJ_;
  return j;
}

}  // namespace gs
