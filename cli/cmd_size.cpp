// grader-sim size SPEC.xml [-o DESIGN.xml] [--plot FILE.png] [--json] [--check]: hydrostatic drive
// sizing (thesis 2.2, src/sizing/README.md). Prints the sizing sheet (--check: the performance of
// the components the SPEC gives); -o writes the sized design as a
// parameter file a scenario includes with <params file="DESIGN.xml"/>; --plot writes the Fig 2.3
// traction-speed characteristic (FILE.png via gnuplot, plus FILE.csv and FILE.gp next to it).
// Everything is computed before anything is written; files appear only when all of them could be
// written (temporary names, renamed at the end).
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "cli/commands.h"
#include "core/input_error.h"
#include "render/gnuplot.h"
#include "scenario/scenario.h"
#include "sizing/report.h"
#include "sizing/sizing.h"

namespace gs::cli {

namespace {

struct SizeArgs {
  std::string spec, out, plot;
  bool json = false, check = false;
};

// Exit code of a sizing whose catalogue has no fitting unit: the sheet (theoretical sizes) and any
// files are complete, but the design is not buildable from the catalogue (README exit codes).
constexpr int kExitCatalogueShortfall = 4;

// NaN (a margin or comparison that does not apply) as null.
nlohmann::json num(double x) { return std::isnan(x) ? nlohmann::json(nullptr) : nlohmann::json(x); }

nlohmann::json unitJson(const sizing::CatalogueUnit& u) {
  return {{"series", u.series}, {"size_cc", u.size_cc}, {"max_speed_rpm", u.max_speed_rpm},
          {"max_speed_reduced_rpm", u.max_speed_reduced_rpm}, {"nominal_pressure_bar", u.nominal_pressure_bar},
          {"max_pressure_bar", u.max_pressure_bar}, {"source", u.source}};
}

nlohmann::json resultJson(const sizing::Spec& s, const sizing::Result& r) {
  using nlohmann::json;
  json j;
  j["name"] = s.name;
  j["spec"] = s.file;
  j["mode"] = r.check_mode ? "check" : "size";
  j["inputs"] = {{"mass_kg", s.mass_kg}, {"front_axle_share", s.front_axle_share},
                 {"wheel_radius_m", s.wheel_radius_m}, {"max_speed_kmh", s.max_speed_kmh},
                 {"traction_N", s.traction_given ? json(s.traction_N) : json(nullptr)},
                 {"grade_percent", s.grade_percent}, {"rolling_resistance", s.rolling_resistance},
                 {"acceleration_mps2", s.acceleration_mps2}, {"mu", s.mu}, {"surface", s.surface},
                 {"power_regulation_kW", s.power_regulation_kW}, {"pump_speed_rpm", s.pump_speed_rpm},
                 {"pto_ratio", s.pto_ratio}, {"max_dp_bar", s.max_dp_bar}, {"hub_ratio", s.hub_ratio},
                 {"motors", s.motors}, {"traction_share", s.traction_share},
                 {"pump_volumetric_efficiency", s.eta_pump_vol}, {"pump_hydromechanical_efficiency", s.eta_pump_hm},
                 {"motor_volumetric_efficiency", s.eta_motor_vol}, {"motor_hydromechanical_efficiency", s.eta_motor_hm},
                 {"hub_efficiency", s.eta_hub}, {"gravity_mps2", s.gravity_mps2},
                 {"grade_deg", std::atan(s.grade_percent / 100) * 180 / kPi}, {"cg_height_m", s.cg_height_m},
                 {"pumps", s.pumps}, {"leakage", s.laminar_leakage ? "laminar" : "constant"}};
  json axles = json::array();
  for (const auto& a : s.axles)
    axles.push_back({{"name", a.name}, {"load_share", a.load_share}, {"motors", a.motors},
                     {"mu", a.motors > 0 ? json(a.mu) : json(nullptr)}, {"x_m", a.x_m}});
  j["inputs"]["axles"] = axles;
  if (s.components_given)
    j["inputs"]["components"] = {{"pump_cc", s.pump_cc}, {"motor_cc", s.motor_cc}, {"motor_min_cc", s.motor_min_cc},
                                 {"motor_torque_Nm", s.motor_from_torque ? json(s.motor_torque_Nm) : json(nullptr)},
                                 {"motor_settings_cc", s.motor_settings_cc}};
  if (!r.check_mode) {
    j["traction"] = {{"rolling_N", r.F_rolling_N}, {"climbing_N", r.F_climbing_N},
                     {"acceleration_N", r.F_acceleration_N}, {"required_N", r.F_required_N},
                     {"front_required_N", r.F_front_required_N}, {"front_axle_load_N", r.front_axle_load_N},
                     {"adhesion_limit_N", r.F_adhesion_N}, {"adhesion_binding", r.adhesion_binding},
                     {"design_N", r.F_design_N}};
    j["configuration"] = {{"eta_t", r.eta_t}, {"eta_g", r.eta_g}, {"corner_power_kW", r.corner_power_kW},
                          {"conversion_range", r.R}, {"variable_motor", r.variable_motor},
                          {"description", r.configuration}, {"R_pump", r.R_pump}, {"R_motor", r.R_motor}};
    j["theoretical"] = {{"motor_speed_at_vmax_rpm", r.n_motor_max_rpm},
                        {"motor_speed_at_vmax_rpm_thesis_2_65", r.n_motor_max_rpm_thesis},
                        {"pump_displacement_cc", r.V_pump_req_cc},
                        {"pump_displacement_cc_thesis_170", r.V_pump_req_cc_thesis},
                        {"pump_displacement_for_fixed_motor_flow_cc", r.V_pump_flow_cc},
                        {"motor_displacement_total_cc", r.V_motor_total_req_cc},
                        {"motor_displacement_total_cc_thesis", r.V_motor_total_req_cc_thesis},
                        {"motor_displacement_each_cc", r.V_motor_req_cc},
                        {"engine_speed_rpm", r.engine_speed_rpm}};
    j["chosen"] = {{"pump", unitJson(r.pump)}, {"motor", unitJson(r.motor)}, {"pumps", s.pumps},
                   {"pump_from_catalogue", r.pump_from_catalogue}, {"motor_from_catalogue", r.motor_from_catalogue},
                   {"pump_stroke_limit", r.pump_stroke_limit}, {"motor_min_displacement_cc", r.V_motor_min_cc}};
    j["shortfalls"] = r.shortfalls;
    j["catalogue_ok"] = r.shortfalls.empty();
  } else {
    j["against_requirements"] = {{"speed", num(r.speed_vs_required)}, {"gradeability", num(r.grade_vs_required)},
                                 {"traction", num(r.traction_vs_required)}};
  }
  j["performance"] = {{"pump_flow_lpm", r.Q_pump_max_lpm}, {"motor_flow_lpm", r.Q_motor_lpm},
                      {"pump_corner_power_kW", r.pump_corner_power_kW},
                      {"pump_input_torque_Nm", r.pump_input_torque_Nm},
                      {"motor_torque_theoretical_Nm", r.motor_torque_theoretical_Nm},
                      {"motor_torque_Nm", r.motor_torque_Nm}, {"wheel_torque_Nm", r.wheel_torque_Nm},
                      {"max_traction_N", r.F_max_N}, {"max_speed_kmh", r.v_max_kmh},
                      {"full_stroke_speed_kmh", r.v_full_stroke_kmh}, {"corner_speed_kmh", r.v_corner_kmh},
                      {"output_power_kW", r.output_power_kW}};
  j["margins"] = {{"pump_speed", num(r.pump_speed_margin)}, {"motor_speed", num(r.motor_speed_margin)},
                  {"motor_speed_at_vg_max", num(r.motor_speed_vgmax_margin)},
                  {"pump_pressure", num(r.pump_pressure_margin)}, {"motor_pressure", num(r.motor_pressure_margin)},
                  {"traction", num(r.traction_margin)}, {"adhesion_use", num(r.adhesion_use)},
                  {"motor_speed_at_vmax_rpm", r.n_motor_at_vmax_rpm}};
  json ax = json::array();
  for (const auto& a : r.axles)
    ax.push_back({{"name", a.name}, {"motors", a.motors}, {"normal_load_N", a.normal_N},
                  {"normal_load_design_N", a.normal_design_N}, {"pressure_limit_N", a.pressure_limit_N},
                  {"adhesion_limit_N", a.adhesion_limit_N}, {"tractive_effort_N", a.traction_N}, {"limit", a.limit},
                  {"gradeability_percent", 100 * std::tan(a.gradeability_rad)},
                  {"gradeability_deg", a.gradeability_rad * 180 / kPi}});
  json st = json::array();
  for (const auto& x : r.settings)
    st.push_back({{"motor_cc", x.motor_cc}, {"max_speed_kmh", x.max_speed_kmh}, {"speed_limit", x.speed_limit},
                  {"light_speed_kmh", x.light_speed_kmh}, {"tractive_effort_N", x.traction_N},
                  {"tractive_effort_at_max_speed_N", x.traction_at_max_speed_N},
                  {"gradeability_percent", 100 * std::tan(x.gradeability_rad)},
                  {"gradeability_deg", x.gradeability_rad * 180 / kPi}});
  j["drive"] = {{"axles", ax},
                {"tractive_effort_N", r.traction_N},
                {"tractive_effort_common_pressure_N", r.common_pressure_traction_N},
                {"gradeability_percent", 100 * std::tan(r.gradeability_rad)},
                {"gradeability_deg", r.gradeability_rad * 180 / kPi},
                {"gradeability_textbook_percent", r.gradeability_textbook_percent},
                {"settings", st},
                {"power_corner", {{"speed_kmh", r.v_corner_kmh}, {"tractive_effort_N", r.F_max_N},
                                  {"pump_corner_power_kW", r.pump_corner_power_kW},
                                  {"output_power_kW", r.output_power_kW}}},
                {"conversion_range", {{"total", r.R_design}, {"motor", r.R_motor_design}, {"pump", r.R_pump_design}}},
                {"leakage", {{"model", s.laminar_leakage ? "laminar" : "constant"},
                             {"pump_lpm_per_bar", r.pump_leakage_lpm_per_bar},
                             {"motor_lpm_per_bar", r.motor_leakage_lpm_per_bar},
                             {"light_pressure_bar", r.dp_light_bar}, {"light_speed_kmh", r.v_light_kmh},
                             {"pump_volumetric_light", r.eta_pump_vol_light},
                             {"motor_volumetric_light", r.eta_motor_vol_light}}}};
  json ch = json::array();
  for (const auto& p : r.characteristic)
    ch.push_back({{"speed_kmh", p.speed_kmh}, {"traction_N", p.traction_N}, {"power_kW", p.power_kW}, {"limit", p.limit}});
  j["characteristic"] = ch;
  j["warnings"] = r.warnings;
  if (!r.check_mode) {
    json params = json::object();
    for (const auto& p : sizing::designParams(s, r)) params[p.name] = p.value;
    j["design_params"] = params;
  }
  return j;
}

// Files written under temporary names and renamed only when everything succeeded.
class Staged {
 public:
  ~Staged() {
    if (!committed_)
      for (const auto& [tmp, fin] : files_) std::remove(tmp.c_str());
  }
  std::string add(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    std::ofstream o(tmp, std::ios::binary);
    files_.push_back({tmp, path});
    // Not opened: a bad path (exit 2). Opened but not written whole (disk full): exit 5.
    if (!o) throw InputError(path, 0, "cannot write file (got " + path + ", expected a writable path)");
    errno = 0;
    o << text;
    o.close();
    if (!o) throw OutputError(path, "cannot write the output file", errno ? errno : EIO);
    return tmp;
  }
  // A temporary file someone else writes (gnuplot's PNG): removed on failure, renamed on commit.
  void adopt(const std::string& tmp, const std::string& path) { files_.push_back({tmp, path}); }
  void commit() {
    for (const auto& [tmp, fin] : files_)
      if (std::rename(tmp.c_str(), fin.c_str()) != 0) throw OutputError(fin, "cannot write the output file", errno);
    committed_ = true;
  }

 private:
  std::vector<std::pair<std::string, std::string>> files_;
  bool committed_ = false;
};

std::string stem(const std::string& png) {
  const auto slash = png.find_last_of('/');
  const auto dot = png.find_last_of('.');
  return dot != std::string::npos && (slash == std::string::npos || dot > slash) ? png.substr(0, dot) : png;
}

int run(const SizeArgs& a) {
  const sizing::Spec s = sizing::loadSpec(a.spec, modelsDir());
  if (a.check && !s.components_given)
    throw InputError(s.file, s.line_root, "--check needs the drive's <components> (got none, expected <components pump_cc=.. motor_cc=../>)");
  if (!a.check && s.components_given)
    throw InputError(s.file, s.line_components, "<components> describe a given drive (got them without --check, expected `size --check`)");
  if (a.check && !a.out.empty())
    throw InputError(s.file, s.line_root, "-o writes a sized design; --check has its components given (got -o with --check, expected one of them)");
  const sizing::Result r = a.check ? sizing::check(s)
                                   : sizing::size(s, sizing::loadCatalogue(s.pumps_file, "pumps"),
                                                  sizing::loadCatalogue(s.motors_file, "motors"));

  std::vector<std::string> notes;
  Staged staged;
  if (!a.out.empty()) {
    staged.add(a.out, sizing::paramsXml(s, r));
    const ParamSet p = loadDefaultParams(modelsDir());
    std::string missing;
    for (const auto& dp : sizing::designParams(s, r))
      if (!p.has(dp.name)) missing += (missing.empty() ? "" : ", ") + dp.name;
    if (!missing.empty())
      notes.push_back("warning: not (yet) declared in models/params, so `grader-sim run` will reject " + a.out +
                      " until they are: " + missing);
  }
  if (!a.plot.empty()) {
    const std::string base = stem(a.plot);
    const std::string csv = base + ".csv", gp = base + ".gp";
    staged.add(csv, sizing::characteristicCsv(r));
    if (render::haveGnuplot()) {
      // Draw from the staged CSV into a staged PNG; the kept script names the final files.
      const std::string tag = ".tmp" + std::to_string(::getpid());
      const std::string tmpCsv = csv + tag, tmpPng = a.plot + tag, runGp = gp + ".run" + tag;
      staged.adopt(tmpPng, a.plot);
      { std::ofstream(runGp) << sizing::gnuplotScript(s, r, tmpCsv, tmpPng); }
      const std::string log = runGp + ".log";
      const std::string why = render::runGnuplot(runGp, log);
      std::remove(runGp.c_str());
      std::remove(log.c_str());
      if (!why.empty() || !std::ifstream(tmpPng)) throw std::runtime_error("gnuplot failed to draw " + a.plot);
      staged.add(gp, sizing::gnuplotScript(s, r, csv, a.plot));
      notes.push_back("wrote " + a.plot + " (data " + csv + ", script " + gp + ")");
    } else {
      staged.add(gp, sizing::gnuplotScript(s, r, csv, a.plot));
      notes.push_back("warning: gnuplot not found, " + a.plot + " not drawn; wrote the table " + csv +
                      " and the script " + gp);
    }
  }
  staged.commit();
  if (!a.out.empty()) notes.insert(notes.begin(), "wrote " + a.out + " (include it with <params file=\"...\"/>)");

  if (a.json) {
    nlohmann::json j = resultJson(s, r);
    j["design_file"] = a.out.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.out);
    j["plot_file"] = a.plot.empty() ? nlohmann::json(nullptr) : nlohmann::json(a.plot);
    std::cout << j.dump(2) << "\n";
    for (const auto& n : notes) std::cerr << n << "\n";
  } else {
    std::cout << sizing::textReport(s, r);
    if (!notes.empty()) std::cout << "\n";
    for (const auto& n : notes) std::cout << n << "\n";
  }
  if (!r.missed.empty()) {
    std::cerr << a.spec << ": requirement missed by the given drive (exit " << kExitCatalogueShortfall << "): "
              << r.missed.front() << "\n";
    return kExitCatalogueShortfall;
  }
  if (!r.shortfalls.empty()) {
    std::cerr << a.spec << ": catalogue shortfall, theoretical sizes used (exit " << kExitCatalogueShortfall << "): "
              << r.shortfalls.front() << "\n";
    return kExitCatalogueShortfall;
  }
  return 0;
}

}  // namespace

Command addSizeCommand(CLI::App& app) {
  auto a = std::make_shared<SizeArgs>();
  CLI::App* sub = app.add_subcommand("size", "hydrostatic drive sizing report (thesis 2.2)");
  sub->add_option("spec", a->spec, "sizing SPEC XML file (src/sizing/README.md)")->required();
  sub->add_option("-o,--out", a->out, "write the sized design as a parameter file for <params file=\"...\"/>");
  sub->add_option("--plot", a->plot, "draw the traction-speed characteristic into FILE.png (gnuplot; FILE.csv, FILE.gp beside it)");
  sub->add_flag("--json", a->json, "print the result as JSON instead of the report");
  sub->add_flag("--check", a->check, "reverse mode: performance of the <components> the SPEC gives (traction, gradeability, speeds)");
  return {sub, [a] { return run(*a); }};
}

}  // namespace gs::cli
