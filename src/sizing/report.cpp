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

}  // namespace

std::string textReport(const Spec& s, const Result& r) {
  std::ostringstream os;
  os << "Hydrostatic AWD drive sizing: " << s.name << "  (thesis 2.2; " << s.file << ")\n\n";
  os << "INPUTS\n";
  row(os, "vehicle mass", f("%.0f", s.mass_kg), "kg");
  row(os, "front axle load share", f("%.3f", s.front_axle_share), "-");
  row(os, "wheel (rolling) radius", f("%.3f", s.wheel_radius_m), "m");
  row(os, "required maximum speed", f("%.2f", s.max_speed_kmh), "km/h");
  if (s.traction_given) row(os, "required front traction (given)", f("%.0f", s.traction_N), "N");
  row(os, "grade", f("%.1f", s.grade_percent), "%");
  row(os, "rolling resistance", f("%.3f", s.rolling_resistance), "-", s.surface.empty() ? "" : "(" + s.surface + ")");
  row(os, "acceleration", f("%.2f", s.acceleration_mps2), "m/s2");
  row(os, "front tyre-ground friction mu", f("%.2f", s.mu), "-", s.surface.empty() ? "" : "(" + s.surface + ")");
  row(os, "power regulation (pump input)", f("%.1f", s.power_regulation_kW), "kW");
  row(os, "pump speed", f("%.0f", s.pump_speed_rpm), "rpm", "PTO ratio " + f("%.3g", s.pto_ratio) +
                                                              " -> engine " + f("%.0f", r.engine_speed_rpm) + " rpm");
  row(os, "maximum pressure difference", f("%.0f", s.max_dp_bar), "bar");
  row(os, "hub (planetary) ratio", f("%.2f", s.hub_ratio), "-");
  row(os, "number of wheel motors", f("%.0f", s.motors), "-");
  row(os, "pump eta_vol / eta_hm", f("%.3f", s.eta_pump_vol) + " / " + f("%.3f", s.eta_pump_hm), "-");
  row(os, "motor eta_vol / eta_hm", f("%.3f", s.eta_motor_vol) + " / " + f("%.3f", s.eta_motor_hm), "-");
  row(os, "hub efficiency eta_g", f("%.3f", s.eta_hub), "-");

  os << "\nREQUIRED TRACTION (eq 2.6)\n";
  row(os, "rolling  m g f cos(a)", f("%.0f", r.F_rolling_N), "N");
  row(os, "climbing m g sin(a)", f("%.0f", r.F_climbing_N), "N");
  row(os, "acceleration m a", f("%.0f", r.F_acceleration_N), "N");
  row(os, "required traction, whole machine", f("%.0f", r.F_required_N), "N");
  row(os, "front drive share of it", f("%.0f", r.F_front_required_N), "N",
      s.traction_given ? "(traction_N given)" : "(traction_share " + f("%.3f", s.traction_share) + ")");
  row(os, "front axle load", f("%.0f", r.front_axle_load_N), "N");
  row(os, "front traction limit mu x axle load", f("%.0f", r.F_adhesion_N), "N");
  row(os, "design traction F_max", f("%.0f", r.F_design_N), "N",
      r.adhesion_binding ? "<- front adhesion is BINDING" : "(requirement; adhesion not binding)");

  os << "\nCONFIGURATION (eq 2.1, Table 2.1, eq 2.2)\n";
  row(os, "overall efficiency eta_t", f("%.4f", r.eta_t), "-", "pump vol*hm * motor vol*hm");
  row(os, "output corner power F_max v_max/3600", f("%.1f", r.corner_power_kW), "kW");
  row(os, "conversion range R", f("%.3f", r.R), "-", "eq 2.1");
  row(os, "configuration", "", "", r.configuration);
  row(os, "R_pump / R_motor", f("%.3f", r.R_pump) + " / " + f("%.3f", r.R_motor), "-", "eq 2.2");

  os << "\nTHEORETICAL SIZES (exact constants; thesis-rounded value in brackets)\n";
  row(os, "motor speed at v_max (eq 2.5)", f("%.0f", r.n_motor_max_rpm), "rpm", "[" + f("%.0f", r.n_motor_max_rpm_thesis) + " with 2.65]");
  row(os, "pump displacement (eq 2.3)", f("%.1f", r.V_pump_req_cc), "cc", "[" + f("%.1f", r.V_pump_req_cc_thesis) + " with 170]");
  row(os, "motor displacement, all motors (eq 2.4)", f("%.1f", r.V_motor_total_req_cc), "cc",
      "[" + f("%.1f", r.V_motor_total_req_cc_thesis) + " with 170 and 2.65]");
  row(os, "motor displacement, each", f("%.1f", r.V_motor_req_cc), "cc");
  if (!r.variable_motor)
    row(os, "pump for the chosen fixed motor's flow", f("%.1f", r.V_pump_flow_cc), "cc", "(eq 2.8 at v_max)");

  os << "\nCHOSEN UNITS (smallest catalogue size that meets displacement, speed and pressure)\n";
  row(os, "pump " + r.pump.series, f("%.0f", r.pump.size_cc), "cc",
      "max " + f("%.0f", r.pump.max_speed_rpm) + " rpm, " + f("%.0f", r.pump.nominal_pressure_bar) + "/" +
          f("%.0f", r.pump.max_pressure_bar) + " bar");
  row(os, "motor " + r.motor.series, f("%.0f", r.motor.size_cc), "cc",
      "x " + std::to_string(s.motors) + "; max " + f("%.0f", r.motor.max_speed_rpm) + " rpm (" +
          f("%.0f", r.motor.max_speed_reduced_rpm) + " reduced), " + f("%.0f", r.motor.nominal_pressure_bar) +
          "/" + f("%.0f", r.motor.max_pressure_bar) + " bar");
  row(os, "motor minimum displacement setting", f("%.1f", r.V_motor_min_cc), "cc",
      r.variable_motor ? "full pump flow -> v_max" : "(fixed motor)");

  os << "\nPERFORMANCE OF THE CHOSEN DESIGN\n";
  row(os, "pump flow at full stroke (eq 2.8)", f("%.1f", r.Q_pump_max_lpm), "l/min", "per motor " + f("%.1f", r.Q_motor_lpm));
  row(os, "pump corner power dp_max Q/600 (eq 2.7)", f("%.1f", r.pump_corner_power_kW), "kW");
  row(os, "pump input torque at dp_max", f("%.0f", r.pump_input_torque_Nm), "Nm");
  row(os, "motor torque at dp_max (eq 2.27)", f("%.0f", r.motor_torque_theoretical_Nm), "Nm", "x eta_hm = " + f("%.0f", r.motor_torque_Nm) + " Nm");
  row(os, "wheel torque, each", f("%.0f", r.wheel_torque_Nm), "Nm");
  row(os, "maximum traction (all motors, dp_max)", f("%.0f", r.F_max_N), "N");
  row(os, "maximum speed (Vg min, full flow)", f("%.2f", r.v_max_kmh), "km/h");
  row(os, "speed at full pump stroke, motors Vg max", f("%.2f", r.v_full_stroke_kmh), "km/h");
  row(os, "power at the wheels eta_t eta_g P", f("%.1f", r.output_power_kW), "kW");
  row(os, "corner point of the characteristic", f("%.2f", r.v_corner_kmh), "km/h", "at " + f("%.0f", r.F_max_N) + " N");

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
  row(os, "traction vs front adhesion", f("%.0f", r.F_max_N), "N", f("%.0f", 100 * r.adhesion_use) + " % of mu x axle load");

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
  if (!r.warnings.empty()) {
    os << "\nWARNINGS\n";
    for (const auto& w : r.warnings) os << "  - " << w << "\n";
  }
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
      {"pump.max_displacement_cc", r.pump.size_cc, by + pumpName + " (eq 2.3 needs " + num(std::round(r.V_pump_req_cc * 10) / 10) + " cc)"},
      {"pump.max_speed_rpm", r.pump.max_speed_rpm, by + pumpName + ": " + r.pump.source},
      {"pump.pto_ratio", s.pto_ratio, by + "spec PTO ratio (pump speed / engine speed)"},
      {"pump.volumetric_efficiency", s.eta_pump_vol, by + "spec/default pump volumetric efficiency"},
      {"pump.hydromechanical_efficiency", s.eta_pump_hm, by + "spec/default pump hydromechanical efficiency"},
      {"motor.max_displacement_cc", r.motor.size_cc, by + motorName + " (eq 2.4 needs " + num(std::round(r.V_motor_req_cc * 10) / 10) + " cc each)"},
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
  std::ostringstream os;
  os << "# Traction-speed characteristic (thesis Fig 2.3) of sized design " << s.name << "\n"
     << "set terminal pngcairo noenhanced size 1000,650 font 'sans,11'\n"
     << "set output " << q(pngPath) << "\n"
     << "set datafile separator ','\n"
     << "set title " << q("Hydrostatic drive characteristic: " + s.name + " (" + f("%.0f", s.power_regulation_kW) +
                           " kW regulation, " + f("%.0f", s.max_dp_bar) + " bar)") << "\n"
     << "set xlabel 'speed [km/h]'\nset ylabel 'traction force [kN]'\nset grid\n"
     << "set key below\n"  // under the axes: never over the curves
     << "set xrange [0:" << num(r.v_max_kmh * 1.1) << "]\nset yrange [0:" << num(1.15 * std::max(r.F_max_N, r.F_adhesion_N) / 1000) << "]\n"
     << "set label 1 " << q("corner point " + f("%.1f", r.v_corner_kmh) + " km/h, " + f("%.1f", r.F_max_N / 1000) + " kN")
     << " at " << num(r.v_corner_kmh) << "," << num(r.F_max_N / 1000) << " offset 1,1\n"
     << "plot " << q(csvPath) << " using 1:($2/1000) skip 1 with lines lw 2 title 'traction (pressure / power limited)', \\\n"
     << "     '+' using (" << num(r.v_corner_kmh) << "):(" << num(r.F_max_N / 1000)
     << ") every ::0::0 with points pt 7 ps 2 title 'corner point', \\\n"
     // The adhesion and design lines can coincide: a broad translucent band under a thin dashed
     // line keeps both visible.
     << "     " << num(r.F_adhesion_N / 1000) << " with lines lw 8 lc rgb '#6000a000' title 'front adhesion limit (mu x axle load)', \\\n"
     << "     " << num(r.F_design_N / 1000) << " with lines lw 2 dt (8,6) lc rgb '#d00000' title 'design traction'\n";
  return os.str();
}

}  // namespace gs::sizing
