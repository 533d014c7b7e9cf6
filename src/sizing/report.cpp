#include "sizing/report.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace gs::sizing {

namespace {

std::string f(const char* format, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, format, v);
  return buf;
}

// One row of the sheet: label, value, unit, note.
void row(std::ostringstream& os, const std::string& label, const std::string& value,
         const std::string& unit, const std::string& note = "") {
  char buf[256];
  std::snprintf(buf, sizeof buf, "  %-42s %13s %-6s %s\n", label.c_str(), value.c_str(), unit.c_str(),
                note.c_str());
  os << buf;
}

std::string pct(double x) { return f("%+.1f", 100 * x); }

std::string xmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '&': o += "&amp;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

std::string num(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

// A unit's displacement as its catalogue writes it (35.5 stays 35.5); a theoretical or given size
// to 0.1 cc.
std::string cc(const CatalogueUnit& u) { return u.series == "theoretical" ? f("%.1f", u.size_cc) : num(u.size_cc); }

double pctOf(double rad) { return 100 * std::tan(rad); }
double degOf(double rad) { return rad * 180 / kPi; }
std::string grade(double rad) { return f("%.1f", pctOf(rad)) + " % / " + f("%.2f", degOf(rad)) + " deg"; }

void inputsCommon(std::ostringstream& os, const Spec& s, const Result& r) {
  row(os, "vehicle mass", f("%.0f", s.mass_kg), "kg");
  row(os, "wheel (rolling) radius", f("%.3f", s.wheel_radius_m), "m");
  for (const Axle& a : s.axles) {
    std::string note = a.motors > 0 ? std::to_string(a.motors) + " motor(s), mu " + f("%.2f", a.mu) : "not driven";
    if (s.cg_height_m > 0) note += ", x " + f("%.2f", a.x_m) + " m";
    row(os, "axle " + a.name + " load share", f("%.3f", a.load_share), "-", note);
  }
  if (s.cg_height_m > 0) row(os, "CG height (weight transfer)", f("%.2f", s.cg_height_m), "m");
  row(os, "rolling resistance", f("%.3f", s.rolling_resistance), "-", s.surface.empty() ? "" : "(" + s.surface + ")");
  row(os, "power regulation (pump input)", f("%.1f", s.power_regulation_kW), "kW");
  row(os, "pump speed", f("%.0f", s.pump_speed_rpm), "rpm", "PTO ratio " + f("%.3g", s.pto_ratio) +
                                                              " -> engine " + f("%.0f", r.engine_speed_rpm) + " rpm");
  row(os, "pumps", std::to_string(s.pumps), "-", s.pumps > 1 ? "(one loop per pump, " + std::to_string(s.motors / s.pumps) + " motor(s) each)" : "");
  row(os, "maximum pressure difference", f("%.0f", s.max_dp_bar), "bar");
  row(os, "hub (planetary) ratio", f("%.2f", s.hub_ratio), "-");
  row(os, "number of wheel motors", std::to_string(s.motors), "-");
  row(os, "pump eta_vol / eta_hm", f("%.3f", s.eta_pump_vol) + " / " + f("%.3f", s.eta_pump_hm), "-");
  row(os, "motor eta_vol / eta_hm", f("%.3f", s.eta_motor_vol) + " / " + f("%.3f", s.eta_motor_hm), "-");
  row(os, "hub efficiency eta_g", f("%.3f", s.eta_hub), "-");
  row(os, "leakage", s.laminar_leakage ? "laminar" : "constant", "", s.laminar_leakage ? "(eq. 2.14, eta_vol at max_dp)" : "(eq. 2.8)");
}

// The drive as built: tractive effort per axle, gradeability, speed per displacement, corner.
void performanceSections(std::ostringstream& os, const Spec& s, const Result& r) {
  os << "\nTRACTIVE EFFORT PER DRIVEN AXLE (eq. 2.27 x eta_hm, x i eta_g / r; mu x level-ground load)\n";
  os << "    axle        motors   load N   pressure N   adhesion N  available N  limit      gradeability alone\n";
  for (const AxleResult& a : r.axles) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "    %-10s %7d %8.0f %12.0f %12.0f %12.0f  %-9s  %s\n", a.name.c_str(), a.motors,
                  a.normal_N, a.pressure_limit_N, a.adhesion_limit_N, a.traction_N, a.limit, grade(a.gradeability_rad).c_str());
    os << buf;
  }
  row(os, "maximum tractive effort, all driven axles", f("%.0f", r.traction_N), "N", "pressure limit " + f("%.0f", r.F_max_N) + " N");
  if (r.axles.size() > 1)
    row(os, "... with one common pressure (no divider)", f("%.0f", r.common_pressure_traction_N), "N", "the first axle to slip caps the pressure");
  os << "\nGRADEABILITY ON THE HYDROSTATIC DRIVE ALONE (steady speed, m g (sin a + f cos a), " << (s.cg_height_m > 0 ? "weight transfer" : "static axle loads") << ")\n";
  row(os, "gradeability, all driven axles", f("%.1f", pctOf(r.gradeability_rad)), "%", f("%.2f", degOf(r.gradeability_rad)) + " deg");
  row(os, "shop form 100 F/W - 100 f (small angle)", f("%.1f", r.gradeability_textbook_percent), "%");

  os << "\nSPEED PER MOTOR DISPLACEMENT (full pump flow, eq. 2.8 and 2.5)\n";
  os << "    motor cc   max km/h  limit        light km/h   traction N  at max km/h N   gradeability\n";
  for (const SettingResult& x : r.settings) {
    char buf[256];
    std::snprintf(buf, sizeof buf, "    %8s %10.2f  %-12s %10.2f %12.0f %14.0f   %s\n", num(std::round(x.motor_cc * 100) / 100).c_str(),
                  x.max_speed_kmh, x.speed_limit, x.light_speed_kmh, x.traction_N, x.traction_at_max_speed_N,
                  grade(x.gradeability_rad).c_str());
    os << buf;
  }

  os << "\nPOWER CORNER AND CONVERSION RANGE (eq. 2.7, 2.1)\n";
  row(os, "pump flow, all pumps (eq. 2.8)", f("%.1f", r.Q_pump_max_lpm), "l/min", "per motor " + f("%.1f", r.Q_motor_lpm));
  row(os, "pump corner power dp_max Q/600 (eq. 2.7)", f("%.1f", r.pump_corner_power_kW), "kW");
  row(os, "pump input torque at dp_max, each", f("%.0f", r.pump_input_torque_Nm), "Nm");
  row(os, "motor torque at dp_max (eq. 2.27)", f("%.0f", r.motor_torque_theoretical_Nm), "Nm", "x eta_hm = " + f("%.0f", r.motor_torque_Nm) + " Nm");
  row(os, "wheel torque, each", f("%.0f", r.wheel_torque_Nm), "Nm");
  row(os, "power at the wheels eta_t eta_g P", f("%.1f", r.output_power_kW), "kW");
  row(os, "corner point of the characteristic", f("%.2f", r.v_corner_kmh), "km/h", "at " + f("%.0f", r.F_max_N) + " N");
  row(os, "speed at full pump stroke, motors Vg max", f("%.2f", r.v_full_stroke_kmh), "km/h");
  row(os, "maximum speed (Vg min, full flow, max_dp)", f("%.2f", r.v_max_kmh), "km/h");
  row(os, "conversion range v_max / v_corner (eq. 2.1)", f("%.3f", r.R_design), "-",
      "motor Vg max/Vg min " + f("%.3f", r.R_motor_design) + " x pump " + f("%.3f", r.R_pump_design));
  if (s.laminar_leakage) {
    row(os, "leakage coefficient, each pump / motor", f("%.4f", r.pump_leakage_lpm_per_bar) + " / " + f("%.4f", r.motor_leakage_lpm_per_bar),
        "l/min/bar", "(eq. 2.11, 2.14)");
    row(os, "running light: pressure at Vg min", f("%.0f", r.dp_light_bar), "bar",
        "eta_vol pump " + f("%.4f", r.eta_pump_vol_light) + ", motor " + f("%.4f", r.eta_motor_vol_light));
    row(os, "running light: maximum speed", f("%.2f", r.v_light_kmh), "km/h");
  }
}

void characteristicSection(std::ostringstream& os, const Result& r) {
  os << "\nTRACTION-SPEED CHARACTERISTIC (Fig 2.3, at the power regulation)\n";
  os << "    speed km/h   traction N   power kW   limit\n";
  const std::size_t n = r.characteristic.size();
  const std::size_t step = n > 16 ? (n + 13) / 14 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    const TractionPoint& p = r.characteristic[i];
    const bool corner = std::fabs(p.speed_kmh - r.v_corner_kmh) < 1e-9;
    if (i % step != 0 && i + 1 != n && !corner) continue;
    char buf[128];
    std::snprintf(buf, sizeof buf, "    %10.2f %12.0f %10.1f   %s%s\n", p.speed_kmh, p.traction_N, p.power_kW,
                  p.limit, corner ? "   <- corner point" : "");
    os << buf;
  }
  if (!r.shortfalls.empty()) {
    os << "\nCATALOGUE SHORTFALL (the theoretical unit is used above; no catalogue unit fits)\n";
    for (const auto& w : r.shortfalls) os << "  - " << w << "\n";
  }
  if (!r.warnings.empty()) {
    os << "\nWARNINGS\n";
    for (const auto& w : r.warnings) os << "  - " << w << "\n";
  }
}

std::string checkReport(const Spec& s, const Result& r) {
  std::ostringstream os;
  os << "Hydrostatic drive check: " << s.name << "  (reverse sizing, thesis 2.2; " << s.file << ")\n\n";
  os << "INPUTS: THE GIVEN DRIVE\n";
  inputsCommon(os, s, r);
  row(os, "pump displacement, each", num(s.pump_cc), "cc",
      (s.pump_stroke_limit < 1 ? "stroke capped at " + f("%.1f", 100 * s.pump_stroke_limit) + " %; " : std::string()) +
          (s.pump_max_speed_rpm > 0 ? "max " + f("%.0f", s.pump_max_speed_rpm) + " rpm" : ""));
  row(os, "motor displacement Vg max, each", s.motor_from_torque ? f("%.2f", s.motor_cc) : num(s.motor_cc), "cc",
      s.motor_from_torque ? "from " + num(s.motor_torque_Nm) + " Nm at max_dp (eq. 2.27 / eta_hm)" : "");
  row(os, "motor displacement Vg min", num(std::round(s.motor_min_cc * 100) / 100), "cc", r.configuration);
  performanceSections(os, s, r);
  if (s.max_speed_given || s.grade_given || s.traction_given) {
    os << "\nAGAINST THE REQUIREMENTS (positive = met with margin)\n";
    if (s.max_speed_given) row(os, "maximum speed vs required " + f("%.2f", s.max_speed_kmh) + " km/h", f("%.2f", r.v_max_kmh), "km/h", pct(r.speed_vs_required) + " %");
    if (s.grade_given && s.grade_percent > 0)
      row(os, "gradeability vs required " + f("%.1f", s.grade_percent) + " %", f("%.1f", pctOf(r.gradeability_rad)), "%", pct(r.grade_vs_required) + " %");
    if (s.traction_given) row(os, "tractive effort vs required " + f("%.0f", s.traction_N) + " N", f("%.0f", r.traction_N), "N", pct(r.traction_vs_required) + " %");
  }
  if (s.pump_max_speed_rpm > 0 || s.motor_max_speed_rpm > 0) {
    os << "\nLIMITS AND MARGINS (positive = inside the limit)\n";
    if (s.pump_max_speed_rpm > 0) row(os, "pump speed", f("%.0f", s.pump_speed_rpm), "rpm", pct(r.pump_speed_margin) + " % vs " + f("%.0f", s.pump_max_speed_rpm));
    if (s.motor_max_speed_rpm > 0)
      row(os, "motor speed at v_max (flow)", f("%.0f", r.n_motor_at_vmax_rpm), "rpm", pct(r.motor_speed_margin) + " % vs " + f("%.0f", r.motor.max_speed_reduced_rpm));
  }
  characteristicSection(os, r);
  return os.str();
}

}  // namespace

std::string textReport(const Spec& s, const Result& r) {
  if (r.check_mode) return checkReport(s, r);
  std::ostringstream os;
  os << "Hydrostatic AWD drive sizing: " << s.name << "  (thesis 2.2; " << s.file << ")\n\n";
  os << "INPUTS\n";
  inputsCommon(os, s, r);
  row(os, "required maximum speed", f("%.2f", s.max_speed_kmh), "km/h");
  if (s.traction_given) row(os, "required traction (given)", f("%.0f", s.traction_N), "N");
  row(os, "grade", f("%.1f", s.grade_percent), "%", f("%.2f", degOf(r.grade_rad)) + " deg");
  row(os, "acceleration", f("%.2f", s.acceleration_mps2), "m/s2");

  os << "\nREQUIRED TRACTION (eq. 2.6)\n";
  row(os, "rolling  m g f cos(a)", f("%.0f", r.F_rolling_N), "N");
  row(os, "climbing m g sin(a)", f("%.0f", r.F_climbing_N), "N");
  row(os, "acceleration m a", f("%.0f", r.F_acceleration_N), "N");
  row(os, "required traction, whole machine", f("%.0f", r.F_required_N), "N");
  row(os, "hydrostatic drive's share of it", f("%.0f", r.F_front_required_N), "N",
      s.traction_given ? "(traction_N given)" : "(traction_share " + f("%.3f", s.traction_share) + ")");
  row(os, "driven axles' load on the grade", f("%.0f", r.front_axle_load_N), "N", s.cg_height_m > 0 ? "(with weight transfer)" : "(static shares)");
  row(os, "traction limit sum mu x axle load", f("%.0f", r.F_adhesion_N), "N");
  row(os, "design traction F_max", f("%.0f", r.F_design_N), "N",
      r.adhesion_binding ? "<- adhesion is BINDING" : "(requirement; adhesion not binding)");

  os << "\nCONFIGURATION (eq. 2.1, Table 2.1, eq. 2.2)\n";
  row(os, "overall efficiency eta_t", f("%.4f", r.eta_t), "-", "pump vol*hm * motor vol*hm");
  row(os, "output corner power F_max v_max/3600", f("%.1f", r.corner_power_kW), "kW");
  row(os, "conversion range R", f("%.3f", r.R), "-", "eq. 2.1");
  row(os, "configuration", "", "", r.configuration);
  row(os, "R_pump / R_motor", f("%.3f", r.R_pump) + " / " + f("%.3f", r.R_motor), "-", "eq. 2.2");

  os << "\nTHEORETICAL SIZES (exact constants; thesis-rounded value in brackets; always shown)\n";
  row(os, "motor speed at v_max (eq. 2.5)", f("%.0f", r.n_motor_max_rpm), "rpm", "[" + f("%.0f", r.n_motor_max_rpm_thesis) + " with 2.65]");
  row(os, std::string("pump displacement (eq. 2.3)") + (s.pumps > 1 ? ", each pump" : ""), f("%.1f", r.V_pump_req_cc), "cc",
      "[" + f("%.1f", r.V_pump_req_cc_thesis) + " with 170]");
  row(os, "motor displacement, all motors (eq. 2.4)", f("%.1f", r.V_motor_total_req_cc), "cc",
      "[" + f("%.1f", r.V_motor_total_req_cc_thesis) + " with 170 and 2.65]");
  row(os, "motor displacement, each", f("%.1f", r.V_motor_req_cc), "cc");
  if (!r.variable_motor)
    row(os, "pump for the chosen fixed motor's flow", f("%.1f", r.V_pump_flow_cc), "cc", "(eq. 2.8 at v_max)");

  os << "\nCHOSEN UNITS (smallest catalogue size that meets displacement, speed and pressure)\n";
  row(os, "pump " + r.pump.series, cc(r.pump), "cc",
      (s.pumps > 1 ? "x " + std::to_string(s.pumps) + "; " : "") + "max " + f("%.0f", r.pump.max_speed_rpm) + " rpm, " +
          f("%.0f", r.pump.nominal_pressure_bar) + "/" + f("%.0f", r.pump.max_pressure_bar) + " bar" +
          (r.pump_from_catalogue ? "" : "  <- NOT IN THE CATALOGUE"));
  row(os, "motor " + r.motor.series, cc(r.motor), "cc",
      "x " + std::to_string(s.motors) + "; max " + f("%.0f", r.motor.max_speed_rpm) + " rpm (" +
          f("%.0f", r.motor.max_speed_reduced_rpm) + " reduced), " + f("%.0f", r.motor.nominal_pressure_bar) +
          "/" + f("%.0f", r.motor.max_pressure_bar) + " bar" + (r.motor_from_catalogue ? "" : "  <- NOT IN THE CATALOGUE"));
  row(os, "motor minimum displacement setting", f("%.1f", r.V_motor_min_cc), "cc",
      r.variable_motor ? "full pump flow -> v_max" : "(fixed motor)");
  if (r.pump_stroke_limit < 1) row(os, "pump stroke cap for max_speed_kmh", f("%.1f", 100 * r.pump_stroke_limit), "%");

  os << "\nPERFORMANCE OF THE CHOSEN DESIGN";
  performanceSections(os, s, r);

  os << "\nLIMITS AND MARGINS (positive = inside the limit)\n";
  row(os, "pump speed", f("%.0f", s.pump_speed_rpm), "rpm", pct(r.pump_speed_margin) + " % vs " + f("%.0f", r.pump.max_speed_rpm));
  row(os, "motor speed at v_max", f("%.0f", r.n_motor_at_vmax_rpm), "rpm",
      pct(r.motor_speed_margin) + " % vs " +
          f("%.0f", r.variable_motor ? r.motor.max_speed_reduced_rpm : r.motor.max_speed_rpm));
  row(os, "motor speed at Vg max", f("%.0f", std::min(r.n_motor_at_full_stroke_rpm, r.n_motor_at_vmax_rpm)), "rpm",
      pct(r.motor_speed_vgmax_margin) + " % vs " + f("%.0f", r.motor.max_speed_rpm));
  row(os, "pressure vs pump nominal", f("%.0f", s.max_dp_bar), "bar", pct(r.pump_pressure_margin) + " % vs " + f("%.0f", r.pump.nominal_pressure_bar));
  row(os, "pressure vs motor nominal", f("%.0f", s.max_dp_bar), "bar", pct(r.motor_pressure_margin) + " % vs " + f("%.0f", r.motor.nominal_pressure_bar));
  row(os, "traction vs design traction", f("%.0f", r.F_max_N), "N", pct(r.traction_margin) + " %");
  row(os, "traction vs driven-axle adhesion", f("%.0f", r.F_max_N), "N", f("%.0f", 100 * r.adhesion_use) + " % of mu x axle load");
  characteristicSection(os, r);
  os << "\nCheck it (size --check) with: <components pump_cc=\"" << num(r.pump.size_cc)
     << (r.pump_stroke_limit < 1 ? "\" pump_stroke_limit=\"" + num(std::round(r.pump_stroke_limit * 1e4) / 1e4) : std::string())
     << "\" motor_cc=\"" << num(r.motor.size_cc)
     << "\" motor_min_cc=\"" << num(std::round(r.V_motor_min_cc * 100) / 100) << "\"/>\n";
  return os.str();
}

std::vector<DesignParam> designParams(const Spec& s, const Result& r) {
  const std::string by = "grader-sim size " + s.file + " (" + s.name + "): ";
  const std::string pumpName = r.pump.series + " " + num(r.pump.size_cc);
  const std::string motorName = r.motor.series + " " + num(r.motor.size_cc);
  return {
      {"vehicle.mass_kg", s.mass_kg, by + "spec vehicle mass"},
      {"vehicle.front_axle_share", s.front_axle_share, by + "spec front axle share"},
      {"tyre.rolling_radius_m", s.wheel_radius_m, by + "spec wheel radius"},
      {"pump.max_displacement_cc", r.pump.size_cc * r.pump_stroke_limit,
       by + pumpName + (r.pump_stroke_limit < 1 ? " with its stroke limited to " + f("%.1f", 100 * r.pump_stroke_limit) + " %" : "") +
           " (eq. 2.3 needs " + num(std::round(r.V_pump_req_cc * 10) / 10) + " cc" + (s.pumps > 1 ? " each pump" : "") + ")"},
      {"pump.max_speed_rpm", r.pump.max_speed_rpm, by + pumpName + ": " + r.pump.source},
      {"pump.pto_ratio", s.pto_ratio, by + "spec PTO ratio (pump speed / engine speed)"},
      {"pump.volumetric_efficiency", s.eta_pump_vol, by + "spec/default pump volumetric efficiency"},
      {"pump.hydromechanical_efficiency", s.eta_pump_hm, by + "spec/default pump hydromechanical efficiency"},
      {"motor.max_displacement_cc", r.motor.size_cc, by + motorName + " (eq. 2.4 needs " + num(std::round(r.V_motor_req_cc * 10) / 10) + " cc each)"},
      {"motor.min_displacement_cc", std::round(r.V_motor_min_cc * 100) / 100,
       by + (r.variable_motor ? "full pump flow reaches max_speed_kmh" : "fixed motor (Table 2.1, R <= 3)")},
      {"motor.max_speed_rpm", r.variable_motor ? r.motor.max_speed_reduced_rpm : r.motor.max_speed_rpm,
       by + motorName + (r.variable_motor ? " limit at reduced displacement: " : " limit at Vg max: ") + r.motor.source},
      {"motor.volumetric_efficiency", s.eta_motor_vol, by + "spec/default motor volumetric efficiency"},
      {"motor.hydromechanical_efficiency", s.eta_motor_hm, by + "spec/default motor hydromechanical efficiency"},
      {"hub.ratio", s.hub_ratio, by + "spec hub ratio"},
      {"hub.efficiency", s.eta_hub, by + "spec/default hub efficiency"},
      {"relief.pressure_bar", s.max_dp_bar, by + "spec max_dp_bar: the relief holds the sized traction limit"},
  };
}

std::string paramsXml(const Spec& s, const Result& r) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n"
     << "<!-- Sized hydrostatic AWD design \"" << xmlEscape(s.name) << "\", written by `grader-sim size "
     << xmlEscape(s.file) << "`.\n"
     << "     Include it in a scenario: <params file=\"THIS_FILE\"/> (path relative to the scenario).\n"
     << "     Sized: max speed " << f("%.2f", r.v_max_kmh) << " km/h, max traction " << f("%.0f", r.F_max_N)
     << " N at " << f("%.0f", s.max_dp_bar) << " bar, pump speed " << f("%.0f", s.pump_speed_rpm) << " rpm. -->\n"
     << "<params>\n";
  for (const DesignParam& p : designParams(s, r))
    os << "  <param name=\"" << p.name << "\" value=\"" << num(p.value) << "\" source=\"" << xmlEscape(p.source)
       << "\"/>\n";
  os << "</params>\n";
  return os.str();
}

std::string characteristicCsv(const Result& r) {
  std::ostringstream os;
  os << "speed_kmh,traction_N,power_kW,limit\n";
  for (const TractionPoint& p : r.characteristic) {
    char buf[128];
    std::snprintf(buf, sizeof buf, "%.4f,%.2f,%.3f,%s\n", p.speed_kmh, p.traction_N, p.power_kW, p.limit);
    os << buf;
  }
  return os.str();
}

std::string gnuplotScript(const Spec& s, const Result& r, const std::string& csvPath,
                          const std::string& pngPath) {
  auto q = [](const std::string& x) {  // gnuplot single-quoted string
    std::string o = "'";
    for (char c : x) o += c == '\'' ? std::string("''") : std::string(1, c);
    return o + "'";
  };
  double adhesion = r.F_adhesion_N;  // sizing: on the design grade; check: level ground
  if (r.check_mode) {
    adhesion = 0;
    for (const AxleResult& a : r.axles) adhesion += a.adhesion_limit_N;
  }
  std::ostringstream os;
  os << "# Traction-speed characteristic (thesis Fig 2.3) of sized design " << s.name << "\n"
     << "set terminal pngcairo noenhanced size 1000,650 font 'sans,11'\n"
     << "set output " << q(pngPath) << "\n"
     << "set datafile separator ','\n"
     << "set title " << q("Hydrostatic drive characteristic: " + s.name + " (" + f("%.0f", s.power_regulation_kW) +
                           " kW regulation, " + f("%.0f", s.max_dp_bar) + " bar)") << " noenhanced\n"  // '_' in names
     << "set xlabel 'speed [km/h]'\nset ylabel 'traction force [kN]'\nset grid\n"
     << "set key below\n"  // under the axes: never over the curves
     << "set xrange [0:" << num(r.v_max_kmh * 1.1) << "]\nset yrange [0:" << num(1.15 * std::max(r.F_max_N, adhesion) / 1000) << "]\n"
     << "set label 1 " << q("corner point " + f("%.1f", r.v_corner_kmh) + " km/h, " + f("%.1f", r.F_max_N / 1000) + " kN")
     << " at " << num(r.v_corner_kmh) << "," << num(r.F_max_N / 1000) << " offset 1,1\n"
     << "plot " << q(csvPath) << " using 1:($2/1000) skip 1 with lines lw 2 title 'traction (pressure / power limited)', \\\n"
     << "     '+' using (" << num(r.v_corner_kmh) << "):(" << num(r.F_max_N / 1000)
     << ") every ::0::0 with points pt 7 ps 2 title 'corner point', \\\n"
     // The adhesion and design lines can coincide: a broad translucent band under a thin dashed
     // line keeps both visible.
     << "     " << num(adhesion / 1000) << " with lines lw 8 lc rgb '#6000a000' title 'adhesion limit (mu x driven axle load)'";
  if (!r.check_mode) os << ", \\\n     " << num(r.F_design_N / 1000) << " with lines lw 2 dt (8,6) lc rgb '#d00000' title 'design traction'";
  os << "\n";
  return os.str();
}

}  // namespace gs::sizing
