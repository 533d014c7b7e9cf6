// The forward sizing (thesis 2.2): requirements -> theoretical sizes -> catalogue units (or the
// theoretical unit where the catalogue falls short) -> performance, limits and margins. The
// formulas are in formulas.cpp, the catalogue in catalogue.cpp, the performance in performance.cpp.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.h"
#include "sizing/sizing.h"

namespace gs::sizing {

namespace {

const auto fmt = shortNumber;

std::string pct(double x) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << 100 * x << " %";
  return os.str();
}

// The traction to size for: the resistances (eq. 2.6) or the given traction, capped by adhesion.
void requiredTraction(const Spec& s, Result& r) {
  const std::string& file = s.file;
  const double g = s.gravity_mps2;
  // eq. 2.6: rolling + climbing + acceleration (whole machine); the hydrostatic drive's share.
  r.grade_rad = std::atan(s.grade_percent / 100.0);
  r.F_rolling_N = s.rolling_resistance * s.mass_kg * g * std::cos(r.grade_rad);
  r.F_climbing_N = s.mass_kg * g * std::sin(r.grade_rad);
  r.F_acceleration_N = s.mass_kg * s.acceleration_mps2;
  r.F_required_N = r.F_rolling_N + r.F_climbing_N + r.F_acceleration_N;
  r.F_front_required_N = s.traction_given ? s.traction_N : s.traction_share * r.F_required_N;
  if (!(r.F_front_required_N > 0))
    throw InputError(file, s.line_requirements,
                     "required traction is zero (got grade 0, rolling_resistance 0, acceleration_mps2 0, expected traction_N or a resistance > 0)");
  // Traction limit: mu x load of every driven axle, on the grade, with the weight transfer.
  const std::vector<double> N = axleLoadsN(s, r.grade_rad, s.acceleration_mps2);
  for (std::size_t j = 0; j < s.axles.size(); ++j)
    if (s.axles[j].motors > 0) {
      r.front_axle_load_N += N[j];
      r.F_adhesion_N += s.axles[j].mu * N[j];
    }
  r.adhesion_binding = r.F_adhesion_N < r.F_front_required_N;
  r.F_design_N = std::min(r.F_front_required_N, r.F_adhesion_N);
  if (!(r.F_design_N > 0))
    throw InputError(file, s.line_vehicle, "the driven axles carry no load on the grade (got 0 N, expected > 0: lower cg_height_m or the grade)");
  if (r.adhesion_binding)
    r.warnings.push_back("driven-axle adhesion (mu x axle load = " + fmt(std::round(r.F_adhesion_N)) +
                         " N) is below the required traction (" +
                         fmt(std::round(r.F_front_required_N)) +
                         " N): the drive is sized to the adhesion limit");
}

// Efficiencies, corner power, conversion range and the configuration it asks for.
void configuration(const Spec& s, Result& r) {
  // eq. 2.1, Table 2.1, eq. 2.2
  r.eta_t = s.eta_pump_vol * s.eta_pump_hm * s.eta_motor_vol * s.eta_motor_hm;
  r.eta_g = s.eta_hub;
  const double v = s.max_speed_kmh, F = r.F_design_N;
  r.corner_power_kW = v * F / kKmhNToKw;
  r.R = conversionRange(v, F, r.eta_t, r.eta_g, s.power_regulation_kW);
  r.variable_motor = r.R > kConversionRangePumpOnly;
  if (r.variable_motor) {
    r.configuration = "variable pump + variable motor (R > 3)";
    r.R_pump = r.R_motor = std::sqrt(r.R);
  } else {
    r.configuration = "variable pump + fixed-displacement motor (R <= 3)";
    r.R_pump = std::max(r.R, 1.0);
    r.R_motor = 1.0;
  }
  if (r.R < 1)
    r.warnings.push_back("conversion range R = " + fmt(r.R) +
                         " < 1: the power regulation covers full traction at full speed; the power limit never acts");
}

// Theoretical displacements and the motor speed at v_max.
void theoreticalSizes(const Spec& s, Result& r) {
  const double v = s.max_speed_kmh, F = r.F_design_N;
  // eq. 2.5, 2.3, 2.4 (eq. 2.3's R_pump is, strictly, the range the motors cover below full pump
  // flow; the thesis' even split makes it equal to R_motor). Eq. 2.3 is the total over the pumps.
  r.engine_speed_rpm = s.pump_speed_rpm / s.pto_ratio;
  r.n_motor_max_rpm = motorSpeedRpm(v, s.hub_ratio, s.wheel_radius_m);
  r.n_motor_max_rpm_thesis = 2.65 * v * s.hub_ratio / s.wheel_radius_m;
  r.V_pump_req_cc = pumpDisplacementCc(v, F, s.max_dp_bar, s.pump_speed_rpm, r.eta_t, r.eta_g, r.R_motor) / s.pumps;
  r.V_pump_req_cc_thesis = r.V_pump_req_cc * 170.0 / kDisplacementConst;
  r.V_motor_total_req_cc = motorDisplacementCc(v, F, s.max_dp_bar, r.n_motor_max_rpm, s.eta_motor_hm, r.eta_g);
  r.V_motor_total_req_cc_thesis = 170.0 * v * F /
      (s.max_dp_bar * r.n_motor_max_rpm_thesis * s.eta_motor_hm * r.eta_g);
  r.V_motor_req_cc = r.V_motor_total_req_cc / s.motors;
}

// The catalogue units: the motor first (a fixed motor's flow may need a larger pump).
void chooseUnits(const Spec& s, Result& r, const std::vector<CatalogueUnit>& pumps,
                 const std::vector<CatalogueUnit>& motors) {
  r.motor = chooseUnit(s, r, motors, r.V_motor_req_cc, r.n_motor_max_rpm, r.variable_motor, "motor", r.motor_from_catalogue);
  // A fixed motor larger than eq. 2.4 asks for takes more flow at v_max than eq. 2.3 provides: the
  // pump must deliver it (eq. 2.8 backwards, both volumetric efficiencies).
  r.V_pump_flow_cc = s.motors * r.motor.size_cc * r.n_motor_max_rpm /
                     (s.eta_motor_vol * s.eta_pump_vol * s.pump_speed_rpm * s.pumps);
  const double pumpNeed = r.variable_motor ? r.V_pump_req_cc : std::max(r.V_pump_req_cc, r.V_pump_flow_cc);
  r.pump = chooseUnit(s, r, pumps, pumpNeed, s.pump_speed_rpm, false, "pump", r.pump_from_catalogue);
}

// Vg min of a variable motor, and the pump stroke cap where full flow overshoots v_max.
void minimumDisplacementAndStroke(const Spec& s, Result& r) {
  const double v = s.max_speed_kmh;
  // Full pump flow (eq. 2.8, both volumetric efficiencies) reaches v_max.
  const double motorFlowCc = s.pumps * flowLpm(r.pump.size_cc, s.pump_speed_rpm, s.eta_pump_vol) *
                             s.eta_motor_vol * kCcRpmToLpm / s.motors;  // cc*rpm per motor
  const double Vm = r.motor.size_cc;
  if (r.variable_motor) {
    r.V_motor_min_cc = motorFlowCc / r.n_motor_max_rpm;
    if (r.V_motor_min_cc > Vm) {
      r.V_motor_min_cc = Vm;
      r.warnings.push_back("the pump's full flow drives the motors above max_speed_kmh even at Vg max: limit the pump stroke");
    }
    if (r.V_motor_min_cc < r.motor.min_displacement_fraction * Vm * (1 - 1e-9))
      r.shortfalls.push_back("max_speed_kmh needs the motor below its minimum displacement (Vg min " +
                             fmt(r.V_motor_min_cc) + " cc, " + r.motor.series + " " + fmt(Vm) +
                             " cc goes down to " + fmt(r.motor.min_displacement_fraction * Vm) + " cc)");
  } else {
    r.V_motor_min_cc = Vm;
  }
  // A pump larger than the flow at v_max needs (the next catalogue size, or a fixed motor's flow)
  // is capped at the stroke that gives v_max.
  const double vReached = vehicleSpeedKmh(motorFlowCc / r.V_motor_min_cc, s.hub_ratio, s.wheel_radius_m);
  if (vReached > v * 1.005) {
    r.pump_stroke_limit = v / vReached;
    r.warnings.push_back("full pump stroke gives " + fmt(std::round(vReached * 100) / 100) +
                         " km/h, above max_speed_kmh: cap the pump stroke at " + pct(r.pump_stroke_limit) +
                         " (stroke limiter or ECU); the performance below is with the cap");
  }
}

// Limits and margins of the chosen units.
void limitsAndMargins(const Spec& s, Result& r) {
  const double Vm = r.motor.size_cc;
  const double motorLimit = r.variable_motor ? r.motor.max_speed_reduced_rpm : r.motor.max_speed_rpm;
  r.pump_speed_margin = 1 - s.pump_speed_rpm / r.pump.max_speed_rpm;
  r.motor_speed_margin = 1 - r.n_motor_at_vmax_rpm / motorLimit;
  if (r.motor_speed_margin < -1e-9)
    r.shortfalls.push_back("motor speed at the maximum speed " + fmt(std::round(r.n_motor_at_vmax_rpm)) +
                           " rpm is above the limit of " + r.motor.series + " " + fmt(Vm) + " cc (" +
                           fmt(motorLimit) + " rpm; lower hub_ratio or pump size)");
  r.motor_speed_vgmax_margin = 1 - std::min(r.n_motor_at_full_stroke_rpm, r.n_motor_at_vmax_rpm) / r.motor.max_speed_rpm;
  if (r.motor_speed_vgmax_margin < 0)
    r.warnings.push_back("at full pump flow the motors exceed their Vg max speed limit (" +
                         fmt(r.motor.max_speed_rpm) + " rpm) before de-stroking: the controller must reduce motor displacement first");
  r.pump_pressure_margin = 1 - s.max_dp_bar / r.pump.nominal_pressure_bar;
  r.motor_pressure_margin = 1 - s.max_dp_bar / r.motor.nominal_pressure_bar;
  if (r.pump_pressure_margin < 0 || r.motor_pressure_margin < 0)
    r.warnings.push_back("max_dp_bar above the nominal pressure: peak (intermittent) duty only");
  r.traction_margin = r.F_max_N / r.F_design_N - 1;
  r.adhesion_use = r.F_max_N / r.F_adhesion_N;
  if (r.adhesion_use > 1)
    r.warnings.push_back("at max_dp_bar the chosen motors exceed the driven axles' adhesion by " + pct(r.adhesion_use - 1) +
                         ": the AWD controller must limit torque or the wheels spin");
  for (const std::string& sf : r.shortfalls) r.warnings.push_back("catalogue shortfall: " + sf);
}

}  // namespace

Result size(const Spec& s, const std::vector<CatalogueUnit>& pumps,
            const std::vector<CatalogueUnit>& motors) {
  Result r;
  requiredTraction(s, r);
  configuration(s, r);
  theoreticalSizes(s, r);
  chooseUnits(s, r, pumps, motors);
  minimumDisplacementAndStroke(s, r);
  performance(s, r);
  limitsAndMargins(s, r);
  return r;
}

}  // namespace gs::sizing
