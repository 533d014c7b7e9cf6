#include "hydrostatic/ecu/ecu_params.h"

#include <cstdio>
#include <string>

#include "core/input_error.h"

namespace gs::ecu {

namespace {

[[noreturn]] void fail(const ParamSet& ps, const std::string& name, const std::string& what) {
  const auto it = ps.all().find(name);
  const std::string file = it != ps.all().end() ? it->second.file : "ecu parameters";
  const int line = it != ps.all().end() ? it->second.line : 0;
  throw InputError(file, line, "parameter " + name + " " + what);
}

template <int N>
void table(const ParamSet& ps, const std::string& name, double (&out)[N]) {
  const std::vector<double>& v = ps.vec(name);
  if (static_cast<int>(v.size()) != N)
    fail(ps, name, "needs " + std::to_string(N) + " values (got " + std::to_string(v.size()) + ")");
  for (int i = 0; i < N; ++i) out[i] = v[i];
}

}  // namespace

EcuParams loadEcuParams(const ParamSet& ps, PumpCircuit circuit) {
  EcuParams p;
  auto get = [&](const char* n) { return ps.get(std::string("ecu.") + n); };
#define GS_ECU_SCALAR(field) p.field = get(#field)
  GS_ECU_SCALAR(pump_max_displacement_cc);
  GS_ECU_SCALAR(pump_volumetric_efficiency);
  GS_ECU_SCALAR(motor_max_displacement_cc);
  GS_ECU_SCALAR(motor_min_displacement_cc);
  GS_ECU_SCALAR(motor_volumetric_efficiency);
  GS_ECU_SCALAR(pump_leakage_lpm_per_bar);
  GS_ECU_SCALAR(motor_leakage_lpm_per_bar);
  GS_ECU_SCALAR(front_torque_efficiency);
  GS_ECU_SCALAR(front_friction_torque_Nm);
  GS_ECU_SCALAR(divider_loss_a_bar);
  GS_ECU_SCALAR(divider_loss_b_bar_per_lpm);
  GS_ECU_SCALAR(divider_loss_c_bar_per_lpm2);
  GS_ECU_SCALAR(hub_ratio);
  GS_ECU_SCALAR(driveline_efficiency);
  GS_ECU_SCALAR(wheel_radius_m);
  GS_ECU_SCALAR(bulk_modulus_Pa);
  GS_ECU_SCALAR(line_volume_m3);
  GS_ECU_SCALAR(max_pressure_bar);
  GS_ECU_SCALAR(max_hydraulic_power_kW);
  GS_ECU_SCALAR(engine_reference_torque_Nm);
  GS_ECU_SCALAR(pump_hydromechanical_efficiency);
  GS_ECU_SCALAR(pump_drag_torque_Nm);
  GS_ECU_SCALAR(machine_mass_kg);
  GS_ECU_SCALAR(cg_height_m);
  GS_ECU_SCALAR(wheelbase_m);
  GS_ECU_SCALAR(draft_height_m);
  GS_ECU_SCALAR(rolling_resistance);
  GS_ECU_SCALAR(front_torque_share);
  GS_ECU_SCALAR(share_min);
  GS_ECU_SCALAR(share_max);
  GS_ECU_SCALAR(share_filter_time_s);
  GS_ECU_SCALAR(front_lead);
  GS_ECU_SCALAR(slip_band);
  GS_ECU_SCALAR(slip_cut_width);
  GS_ECU_SCALAR(slip_recovery_time_s);
  GS_ECU_SCALAR(torque_error_gain_per_s);
  GS_ECU_SCALAR(torque_rate_filter_time_s);
  GS_ECU_SCALAR(eec1_torque_resolution_pct);
  GS_ECU_SCALAR(torque_average_time_s);
  GS_ECU_SCALAR(brake_standstill_kmh);
  GS_ECU_SCALAR(torque_loop_damping);
  GS_ECU_SCALAR(torque_integral_gain_per_s);
  GS_ECU_SCALAR(torque_integral_limit);
  GS_ECU_SCALAR(motor_flow_margin);
  GS_ECU_SCALAR(motor_ramp_per_s);
  GS_ECU_SCALAR(motor_displacement_rate_cc_per_s);
  GS_ECU_SCALAR(min_engine_speed_rpm);
  GS_ECU_SCALAR(max_speed_kmh);
  GS_ECU_SCALAR(speed_hysteresis_kmh);
  GS_ECU_SCALAR(decel_filter_time_s);
  GS_ECU_SCALAR(decel_on_mps2);
  GS_ECU_SCALAR(decel_off_mps2);
  GS_ECU_SCALAR(decel_max_engine_torque_pct);
  GS_ECU_SCALAR(direction_change_time_s);
  GS_ECU_SCALAR(reversal_speed_kmh);
  GS_ECU_SCALAR(swash_zero_band);
  GS_ECU_SCALAR(shift_timeout_s);
  GS_ECU_SCALAR(skid_on_ratio);
  GS_ECU_SCALAR(skid_off_ratio);
  GS_ECU_SCALAR(skid_release_time_s);
  GS_ECU_SCALAR(skid_speed_floor_rpm);
  GS_ECU_SCALAR(sync_gain_per_s);
  GS_ECU_SCALAR(sync_filter_time_s);
  GS_ECU_SCALAR(pump_time_constant_s);
  GS_ECU_SCALAR(sync_band_rpm);
  GS_ECU_SCALAR(sync_band_ratio);
  GS_ECU_SCALAR(sync_hold_s);
  GS_ECU_SCALAR(sync_lead);
  GS_ECU_SCALAR(clutch_fill_time_s);
  GS_ECU_SCALAR(clutch_release_time_s);
  GS_ECU_SCALAR(torque_ramp_time_s);
  GS_ECU_SCALAR(release_ramp_time_s);
  GS_ECU_SCALAR(release_torque_Nm);
  GS_ECU_SCALAR(release_timeout_s);
  GS_ECU_SCALAR(decel_debounce_s);
  GS_ECU_SCALAR(creep_max_speed_kmh);
  GS_ECU_SCALAR(creep_motor_cmd);
  GS_ECU_SCALAR(creep_speed_gain);
  GS_ECU_SCALAR(pressure_cutoff_band_bar);
  // issue 25: turns, creep, traction
  GS_ECU_SCALAR(articulation_rate_filter_time_s);
  GS_ECU_SCALAR(skid_on_time_s);
  GS_ECU_SCALAR(skid_blank_time_s);
  GS_ECU_SCALAR(skid_min_speed_rpm);
  GS_ECU_SCALAR(creep_accel_mps2);
  GS_ECU_SCALAR(creep_slip_max);
  GS_ECU_SCALAR(creep_slip_floor_kmh);
  GS_ECU_SCALAR(pressure_cutoff_rate_time_s);
  GS_ECU_SCALAR(lug_speed_rpm);
  GS_ECU_SCALAR(lug_droop_rpm);
  GS_ECU_SCALAR(lug_band_rpm);
  GS_ECU_SCALAR(engine_idle_speed_rpm);
  GS_ECU_SCALAR(engine_speed_per_pedal_pct_rpm);
  // issue 25: direction and shifts
  GS_ECU_SCALAR(sync_rollback_limit_rpm);
  // issue 25: power circulation at take-up ends and shifts
  GS_ECU_SCALAR(engine_inertia_kgm2);
  GS_ECU_SCALAR(engine_accel_filter_time_s);
  GS_ECU_SCALAR(torque_landing_time_s);
  GS_ECU_SCALAR(torque_landing_lead_s);
  GS_ECU_SCALAR(pump_lead_filter_time_s);
  GS_ECU_SCALAR(rear_torque_lead_s);
  GS_ECU_SCALAR(takeup_slip_band_rpm);
  GS_ECU_SCALAR(rear_torque_rate_filter_time_s);
#undef GS_ECU_SCALAR
  p.geometry.articulation_to_rear_axle_m = get("articulation_to_rear_axle_m");
  p.geometry.articulation_to_front_axle_m = get("articulation_to_front_axle_m");
  p.geometry.front_track_m = get("front_track_m");
  const double retard = get("hydrostatic_retarding");
  if (retard != 0 && retard != 1) fail(ps, "ecu.hydrostatic_retarding", "must be 0 or 1 (got " + std::to_string(retard) + ")");
  p.hydrostatic_retarding = retard == 1;
  if (circuit == PumpCircuit::DualPump) {
    // One pump per motor, each commanded on its own (one loop each), and no divider valve
    // between the pumps and the motors.
    p.pump_loops = 2;
    p.divider_loss_a_bar = p.divider_loss_b_bar_per_lpm = p.divider_loss_c_bar_per_lpm2 = 0;
  } else {
    p.pump_loops = 1;
  }
  table(ps, "ecu.rear_ratio_forward", p.rear_ratio_forward);
  table(ps, "ecu.rear_ratio_reverse", p.rear_ratio_reverse);
  table(ps, "ecu.motor_cmd_forward", p.motor_cmd_forward);
  table(ps, "ecu.motor_cmd_reverse", p.motor_cmd_reverse);

  // Cross-checks the XML ranges cannot express; the error names the line a user wrote (the
  // override of either parameter), not the models file's declaration.
  auto num = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", x);
    return std::string(b);
  };
  auto cross = [&](const char* a, const char* b, const std::string& what, double va, double vb) {
    crossParamError(ps, {a, b}, "parameter " + std::string(a) + " " + what + " (got " + num(va) + " and " + num(vb) + ")");
  };
  if (p.motor_min_displacement_cc > p.motor_max_displacement_cc)
    cross("ecu.motor_min_displacement_cc", "ecu.motor_max_displacement_cc", "exceeds ecu.motor_max_displacement_cc",
          p.motor_min_displacement_cc, p.motor_max_displacement_cc);
  if (p.skid_off_ratio > p.skid_on_ratio)
    cross("ecu.skid_off_ratio", "ecu.skid_on_ratio", "exceeds ecu.skid_on_ratio (no hysteresis)", p.skid_off_ratio, p.skid_on_ratio);
  if (p.decel_off_mps2 > p.decel_on_mps2)
    cross("ecu.decel_off_mps2", "ecu.decel_on_mps2", "exceeds ecu.decel_on_mps2 (no hysteresis)", p.decel_off_mps2, p.decel_on_mps2);
  if (p.share_min >= p.share_max) cross("ecu.share_min", "ecu.share_max", "must be below ecu.share_max", p.share_min, p.share_max);
  if (p.front_torque_share < p.share_min || p.front_torque_share > p.share_max)
    crossParamError(ps, {"ecu.front_torque_share", "ecu.share_min", "ecu.share_max"},
                    "parameter ecu.front_torque_share must lie within ecu.share_min .. ecu.share_max (got " + num(p.front_torque_share) + ", expected " +
                        num(p.share_min) + " .. " + num(p.share_max) + ")");
  if (p.speed_hysteresis_kmh >= p.max_speed_kmh)
    cross("ecu.speed_hysteresis_kmh", "ecu.max_speed_kmh", "must be below ecu.max_speed_kmh", p.speed_hysteresis_kmh, p.max_speed_kmh);
  return p;
}

}  // namespace gs::ecu
