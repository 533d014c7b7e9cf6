// Performance of a hydrostatic drive as built (both directions of `grader-sim size`): flows and
// speeds (eq. 2.8, 2.5), torques and traction (eq. 2.27) per driven axle and in total, adhesion with
// the weight transfer, gradeability, the speed of each motor displacement, the power corner and the
// conversion range (eq. 2.1), leakage (eq. 2.11, 2.14) and the Fig 2.3 characteristic.
#include <algorithm>
#include <cmath>

#include "sizing/sizing.h"

namespace gs::sizing {

std::vector<double> axleLoadsN(const Spec& s, double grade_rad, double acceleration_mps2) {
  const double W = s.mass_kg * s.gravity_mps2;
  const double M = s.mass_kg * (s.gravity_mps2 * std::sin(grade_rad) + acceleration_mps2) * s.cg_height_m;
  double xbar = 0, S = 0;
  for (const Axle& a : s.axles) xbar += a.x_m / s.axles.size();
  for (const Axle& a : s.axles) S += (a.x_m - xbar) * (a.x_m - xbar);
  std::vector<double> N;
  for (const Axle& a : s.axles) {
    const double transfer = S > 0 ? M * (a.x_m - xbar) / S : 0.0;
    N.push_back(std::max(0.0, a.load_share * W * std::cos(grade_rad) - transfer));
  }
  return N;
}

double gradeabilityRad(const Spec& s, const std::function<double(double)>& F) {
  const double W = s.mass_kg * s.gravity_mps2, f = s.rolling_resistance;
  auto surplus = [&](double a) { return F(a) - W * (std::sin(a) + f * std::cos(a)); };
  // Resistance rises monotonically on [-60, 60] deg for f <= 0.5 (d/da > 0 below atan(1/f) = 63 deg).
  double lo = -kPi / 3, hi = kPi / 3;
  if (surplus(hi) >= 0) return hi;
  if (surplus(lo) < 0) return lo;
  for (int i = 0; i < 200 && hi - lo > 1e-13; ++i) {
    const double mid = 0.5 * (lo + hi);
    (surplus(mid) >= 0 ? lo : hi) = mid;
  }
  return lo;
}

namespace {

// Wheel traction of n motors of V cc at dp (eq. 2.27 x eta_hm, hub ratio x eta_g, over r).
double motorsTractionN(const Spec& s, int n, double V_cc, double dp_bar) {
  return n * motorTorqueNm(V_cc, dp_bar) * s.eta_motor_hm * s.hub_ratio * s.eta_hub / s.wheel_radius_m;
}

// Traction of every driven axle at displacement V on a grade: min(pressure, mu x load) each.
double availableTractionN(const Spec& s, double V_cc, double grade_rad) {
  const std::vector<double> N = axleLoadsN(s, grade_rad, 0);
  double F = 0;
  for (std::size_t j = 0; j < s.axles.size(); ++j)
    if (s.axles[j].motors > 0)
      F += std::min(motorsTractionN(s, s.axles[j].motors, V_cc, s.max_dp_bar), s.axles[j].mu * N[j]);
  return F;
}

}  // namespace

TractionPoint tractionAt(const Spec& s, const Result& r, double v) {
  if (v > r.v_max_kmh * (1 + 1e-9)) return {v, 0.0, 0.0, "speed"};
  double F = r.F_max_N;
  const char* lim = "pressure";
  if (v > r.v_full_stroke_kmh) {
    // Full pump flow, motors de-stroked to V(v): the pressure limit falls with the displacement.
    const double n = motorSpeedRpm(v, s.hub_ratio, s.wheel_radius_m);
    const double V = r.Q_pump_max_lpm * s.eta_motor_vol * kCcRpmToLpm / (s.motors * n);
    const double Fq = motorsTractionN(s, s.motors, V, s.max_dp_bar);
    if (Fq < F) F = Fq, lim = "flow";
  }
  if (v > 0) {
    const double Fp = kKmhNToKw * r.output_power_kW / v;
    if (Fp < F) F = Fp, lim = "power";
  }
  return {v, F, F * v / kKmhNToKw, lim};
}

void performance(const Spec& s, Result& r) {
  // A capped pump stroke acts as a smaller pump (Vp below is the displacement at the cap).
  const double Vp = r.pump.size_cc * r.pump_stroke_limit, Vm = r.motor.size_cc, Vmin = r.V_motor_min_cc;
  const double W = s.mass_kg * s.gravity_mps2;
  // Flows (eq. 2.8): all pumps together, then per motor (cc*rpm after the motor's leakage).
  r.Q_pump_max_lpm = s.pumps * flowLpm(Vp, s.pump_speed_rpm, s.eta_pump_vol);
  r.Q_motor_lpm = r.Q_pump_max_lpm / s.motors;
  const double motorFlowCc = r.Q_motor_lpm * s.eta_motor_vol * kCcRpmToLpm;
  r.n_motor_at_full_stroke_rpm = motorFlowCc / Vm;
  r.v_full_stroke_kmh = vehicleSpeedKmh(r.n_motor_at_full_stroke_rpm, s.hub_ratio, s.wheel_radius_m);
  r.n_motor_at_vmax_rpm = motorFlowCc / Vmin;
  // A motor speed limit (catalogue, or given in --check) caps the speed of a displacement.
  auto speedAt = [&](double V, double n_rpm, const char** why) {
    const double lim = V >= Vm * (1 - 1e-12) ? r.motor.max_speed_rpm : r.motor.max_speed_reduced_rpm;
    *why = "flow";
    if (lim > 0 && n_rpm > lim * (1 + 1e-12)) n_rpm = lim, *why = "motor speed";
    return vehicleSpeedKmh(n_rpm, s.hub_ratio, s.wheel_radius_m);
  };
  const char* why = nullptr;
  r.v_max_kmh = speedAt(Vmin, r.n_motor_at_vmax_rpm, &why);
  r.pump_corner_power_kW = hydraulicPowerKw(s.max_dp_bar, r.Q_pump_max_lpm);
  r.motor_torque_theoretical_Nm = motorTorqueNm(Vm, s.max_dp_bar);
  r.motor_torque_Nm = r.motor_torque_theoretical_Nm * s.eta_motor_hm;
  r.wheel_torque_Nm = r.motor_torque_Nm * s.hub_ratio * s.eta_hub;
  r.F_max_N = motorsTractionN(s, s.motors, Vm, s.max_dp_bar);
  r.output_power_kW = r.eta_t * r.eta_g * s.power_regulation_kW;
  r.v_corner_kmh = kKmhNToKw * r.output_power_kW / r.F_max_N;
  r.pump_input_torque_Nm = motorTorqueNm(Vp, s.max_dp_bar) / s.eta_pump_hm;  // each pump
  if (r.pump_corner_power_kW < s.power_regulation_kW)
    r.warnings.push_back("the pumps' corner power (" + shortNumber(r.pump_corner_power_kW) +
                         " kW) is below the power regulation: the regulation never acts");

  // eq. 2.1 applied to the drive as built: R = v_max F_max / (3600 eta_t eta_g P) = v_max / v_corner;
  // the motors cover Vg max / Vg min of it, the pump stroke the rest.
  r.R_design = conversionRange(r.v_max_kmh, r.F_max_N, r.eta_t, r.eta_g, s.power_regulation_kW);
  r.R_motor_design = Vm / Vmin;
  r.R_pump_design = r.R_design / r.R_motor_design;

  // Per driven axle: pressure limit of its motors, adhesion on level ground, gradeability alone.
  const std::vector<double> N0 = axleLoadsN(s, 0, 0);
  const std::vector<double> Nd = axleLoadsN(s, r.grade_rad, s.acceleration_mps2);
  r.axles.clear();
  double worst = 1;  // smallest adhesion / pressure-limit ratio over the axles
  for (std::size_t j = 0; j < s.axles.size(); ++j) {
    const Axle& a = s.axles[j];
    if (a.motors == 0) continue;
    AxleResult x;
    x.name = a.name;
    x.motors = a.motors;
    x.normal_N = N0[j];
    x.normal_design_N = Nd[j];
    x.pressure_limit_N = motorsTractionN(s, a.motors, Vm, s.max_dp_bar);
    x.adhesion_limit_N = a.mu * N0[j];
    x.traction_N = std::min(x.pressure_limit_N, x.adhesion_limit_N);
    x.limit = x.adhesion_limit_N < x.pressure_limit_N ? "adhesion" : "pressure";
    x.gradeability_rad = gradeabilityRad(s, [&](double g) {
      return std::min(x.pressure_limit_N, a.mu * axleLoadsN(s, g, 0)[j]);
    });
    worst = std::min(worst, x.adhesion_limit_N / x.pressure_limit_N);
    r.traction_N += x.traction_N;
    r.axles.push_back(x);
  }
  r.common_pressure_traction_N = r.F_max_N * worst;
  r.gradeability_rad = gradeabilityRad(s, [&](double g) { return availableTractionN(s, Vm, g); });
  // Shop form: % grade = 100 T i / (r W) - RR %, T i / r the traction (here also adhesion-limited).
  r.gradeability_textbook_percent = 100 * r.traction_N / W - 100 * s.rolling_resistance;

  // Leakage (eq. 2.11, 2.14): laminar, q_leak = C dp, calibrated so that the eta_vol hold at max_dp
  // with full pump flow; at lower pressure less leaks and the machine runs faster.
  if (s.laminar_leakage) {
    r.pump_leakage_lpm_per_bar = (1 - s.eta_pump_vol) * Vp * s.pump_speed_rpm / kCcRpmToLpm / s.max_dp_bar;
    r.motor_leakage_lpm_per_bar = (1 - s.eta_motor_vol) * r.Q_motor_lpm / s.max_dp_bar;
  }
  // Running light: full flow at the pressure the rolling resistance on level ground needs.
  auto lightSpeed = [&](double V, double* dp, double* etaP, double* etaM) {
    *dp = dpForTorqueBar(s.traction_share * s.rolling_resistance * W * s.wheel_radius_m /
                             (s.motors * s.hub_ratio * s.eta_hub * s.eta_motor_hm), V);
    double n = motorFlowCc / V;
    *etaP = s.eta_pump_vol, *etaM = s.eta_motor_vol;
    if (s.laminar_leakage) {
      const double ideal = Vp * s.pump_speed_rpm / kCcRpmToLpm;  // l/min per pump
      const double Qin = s.pumps * (ideal - r.pump_leakage_lpm_per_bar * *dp) / s.motors;
      *etaP = 1 - r.pump_leakage_lpm_per_bar * *dp / ideal;
      *etaM = 1 - r.motor_leakage_lpm_per_bar * *dp / Qin;
      n = (Qin - r.motor_leakage_lpm_per_bar * *dp) * kCcRpmToLpm / V;
    }
    const char* lim = nullptr;
    return speedAt(V, n, &lim);
  };
  r.v_light_kmh = lightSpeed(Vmin, &r.dp_light_bar, &r.eta_pump_vol_light, &r.eta_motor_vol_light);
  if (r.v_light_kmh > r.v_max_kmh * 1.005)
    r.warnings.push_back("running light (" + shortNumber(std::round(r.dp_light_bar)) + " bar) the leakage falls and the machine reaches " +
                         shortNumber(std::round(r.v_light_kmh * 100) / 100) + " km/h, above the " +
                         shortNumber(std::round(r.v_max_kmh * 100) / 100) + " km/h at max_dp: cap the pump stroke for an exact top speed");

  // Each motor displacement: Vg max, the settings asked for, Vg min.
  std::vector<double> Vs = {Vm, Vmin};
  Vs.insert(Vs.end(), s.motor_settings_cc.begin(), s.motor_settings_cc.end());
  std::sort(Vs.begin(), Vs.end(), [](double a, double b) { return a > b; });
  Vs.erase(std::unique(Vs.begin(), Vs.end(), [](double a, double b) { return std::fabs(a - b) < 1e-9; }), Vs.end());
  r.settings.clear();
  for (double V : Vs) {
    if (V < Vmin * (1 - 1e-12)) continue;  // settings below Vg min are not reachable
    SettingResult x;
    x.motor_cc = V;
    x.max_speed_kmh = speedAt(V, motorFlowCc / V, &x.speed_limit);
    double dp, ep, em;
    x.light_speed_kmh = lightSpeed(V, &dp, &ep, &em);
    x.traction_N = availableTractionN(s, V, 0);
    x.traction_at_max_speed_N = std::min(x.traction_N, kKmhNToKw * r.output_power_kW / x.max_speed_kmh);
    x.gradeability_rad = gradeabilityRad(s, [&](double g) { return availableTractionN(s, V, g); });
    r.settings.push_back(x);
  }

  // Fig 2.3 characteristic: even speed steps plus the corner and full-stroke points.
  std::vector<double> speeds;
  for (int i = 0; i <= s.table_points; ++i) speeds.push_back(r.v_max_kmh * i / s.table_points);
  for (double x : {r.v_corner_kmh, r.v_full_stroke_kmh})
    if (x > 0 && x < r.v_max_kmh) speeds.push_back(x);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end(),
                           [](double a, double b) { return std::fabs(a - b) < 1e-9; }),
               speeds.end());
  r.characteristic.clear();
  for (double x : speeds) r.characteristic.push_back(tractionAt(s, r, x));
}

Result check(const Spec& s) {
  Result r;
  r.check_mode = true;
  r.eta_t = s.eta_pump_vol * s.eta_pump_hm * s.eta_motor_vol * s.eta_motor_hm;
  r.eta_g = s.eta_hub;
  r.engine_speed_rpm = s.pump_speed_rpm / s.pto_ratio;
  r.grade_rad = std::atan(s.grade_percent / 100.0);
  auto given = [&](double size_cc, double speed, double reduced) {
    CatalogueUnit u;
    u.series = "given";
    u.source = "spec <components>";
    u.size_cc = size_cc;
    u.max_speed_rpm = speed;
    u.max_speed_reduced_rpm = reduced;
    return u;
  };
  r.pump = given(s.pump_cc, s.pump_max_speed_rpm, s.pump_max_speed_rpm);
  r.motor = given(s.motor_cc, s.motor_max_speed_rpm, s.motor_max_speed_reduced_rpm);
  r.V_motor_min_cc = s.motor_min_cc;
  r.pump_stroke_limit = s.pump_stroke_limit;
  r.variable_motor = s.motor_min_cc < s.motor_cc;
  r.configuration = r.variable_motor ? "variable pump + variable motor" : "variable pump + fixed-displacement motor";
  performance(s, r);

  // Table 2.1 on the built drive: R > 3 is only covered by the power regulation with a variable motor.
  if (!r.variable_motor && r.R_design > kConversionRangePumpOnly)
    r.warnings.push_back("conversion range " + shortNumber(std::round(r.R_design * 100) / 100) +
                         " > 3 with a fixed motor (Table 2.1): the power regulation covers only the pump's part of it");
  const double nan = std::nan("");
  r.speed_vs_required = s.max_speed_given ? r.v_max_kmh / s.max_speed_kmh - 1 : nan;
  r.grade_vs_required = s.grade_given && s.grade_percent > 0 ? std::tan(r.gradeability_rad) * 100 / s.grade_percent - 1 : nan;
  r.traction_vs_required = s.traction_given ? r.traction_N / s.traction_N - 1 : nan;
  // A requirement missed is a finding of the check, said as such (and `size --check` exits 4).
  auto miss = [&](double vs, const std::string& what, double got, double need, const char* unit) {
    if (!(vs < 0)) return;
    r.missed.push_back(what + " " + shortNumber(std::round(got * 10) / 10) + " " + unit + " against the " +
                       shortNumber(need) + " " + unit + " required (" + shortNumber(std::round(vs * 1000) / 10) + " %)");
    r.warnings.push_back("requirement missed: " + r.missed.back());
  };
  miss(r.speed_vs_required, "maximum speed", r.v_max_kmh, s.max_speed_kmh, "km/h");
  miss(r.grade_vs_required, "gradeability", std::tan(r.gradeability_rad) * 100, s.grade_percent, "%");
  miss(r.traction_vs_required, "traction", r.traction_N, s.traction_N, "N");
  r.pump_speed_margin = s.pump_max_speed_rpm > 0 ? 1 - s.pump_speed_rpm / s.pump_max_speed_rpm : nan;
  r.motor_speed_margin = s.motor_max_speed_reduced_rpm > 0 ? 1 - r.n_motor_at_vmax_rpm / r.motor.max_speed_reduced_rpm : nan;
  r.motor_speed_vgmax_margin = s.motor_max_speed_rpm > 0
      ? 1 - std::min(r.n_motor_at_full_stroke_rpm, r.n_motor_at_vmax_rpm) / s.motor_max_speed_rpm : nan;
  r.pump_pressure_margin = r.motor_pressure_margin = nan;
  r.traction_margin = r.adhesion_use = nan;
  if (r.pump_speed_margin < 0)
    r.warnings.push_back("pump speed " + shortNumber(s.pump_speed_rpm) + " rpm above pump_max_speed_rpm " + shortNumber(s.pump_max_speed_rpm));
  if (r.motor_speed_margin < 0)
    r.warnings.push_back("full pump flow at Vg min drives the motors at " + shortNumber(std::round(r.n_motor_at_vmax_rpm)) +
                         " rpm, above their limit: the top speed is capped by the motor speed");
  for (const AxleResult& a : r.axles)
    if (std::string(a.limit) == "adhesion")
      r.warnings.push_back("axle " + a.name + ": its motors at max_dp exceed its adhesion (" +
                           shortNumber(std::round(a.adhesion_limit_N)) + " N): it spins before the relief opens");
  return r;
}

}  // namespace gs::sizing
