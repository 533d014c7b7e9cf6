// Reading the SPEC (src/sizing/README.md).
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/files.h"
#include "core/input_error.h"
#include "core/params.h"
#include "core/xml_util.h"
#include "scenario/scenario.h"
#include "sizing/sizing.h"
#include "sizing/xml_read.h"

namespace gs::sizing {

namespace {

using tinyxml2::XMLElement;

const auto fmt = shortNumber;

// "55 35.5 17.4": displacements, each in (0, hi].
std::vector<double> numberList(const XMLElement* e, const char* attr, const std::string& file, double hi) {
  std::vector<double> out;
  std::istringstream is(e->Attribute(attr));
  std::string w;
  while (is >> w) {
    char* end = nullptr;
    const double x = std::strtod(w.c_str(), &end);
    if (end == w.c_str() || *end != '\0' || !std::isfinite(x) || x <= 0 || x > hi * (1 + 1e-12))
      throw InputError(file, e->GetLineNum(), std::string("bad ") + attr + " entry (got \"" + w +
                                                  "\", expected displacements in cc, each > 0 and <= motor_cc " + fmt(hi) + ")");
    out.push_back(x);
  }
  if (out.empty()) throw InputError(file, e->GetLineNum(), std::string(attr) + " is empty (expected displacements in cc)");
  return out;
}

void readAxles(Spec& s, const std::vector<const XMLElement*>& axles, const XMLElement* veh,
               const XMLElement* drv) {
  const std::string& path = s.file;
  if (axles.empty()) {
    // Legacy form: one driven front axle carrying front_axle_share, the rest of the weight on a
    // non-driven rear; wheelbase_m places them (front b = L (1 - share) ahead of the CG).
    s.front_axle_share = requiredNumber(veh, "front_axle_share", path, 0.05, 0.95);
    s.motors = integerAttr(drv, "motors", path, 1, 64, 2);
    const double L = xml::number(veh, "wheelbase_m", path, 0.3, 30, 0);
    if (s.cg_height_m > 0 && L == 0)
      throw InputError(path, s.line_vehicle, "cg_height_m needs wheelbase_m (or <axle> elements with x_m) for the weight transfer");
    s.axles.push_back({"front", s.front_axle_share, s.motors, s.mu, L * (1 - s.front_axle_share), s.line_vehicle});
    s.axles.push_back({"rest", 1 - s.front_axle_share, 0, s.mu, -L * s.front_axle_share, s.line_vehicle});
    return;
  }
  s.axles_given = true;
  for (const char* a : {"front_axle_share", "wheelbase_m"})
    if (xml::hasAttr(veh, a))
      throw InputError(path, s.line_vehicle, std::string(a) + " is given by the <axle> elements (got both, expected one of them)");
  if (xml::hasAttr(drv, "motors"))
    throw InputError(path, s.line_drive, "motors is given per <axle> (got motors in <drive> and <axle> elements, expected one of them)");
  std::map<std::string, int> names;
  double share = 0;
  s.motors = 0;
  for (const XMLElement* e : axles) {
    xml::allowOnly(e, {"name", "load_share", "motors", "mu", "x_m"}, path);
    Axle a;
    a.line = e->GetLineNum();
    a.name = xml::required(e, "name", path);
    if (a.name.empty() || a.name.find_first_of("<>&\"' ") != std::string::npos)
      throw InputError(path, a.line, "bad axle name (got \"" + a.name + "\", expected a plain word)");
    if (!names.emplace(a.name, a.line).second)
      throw InputError(path, a.line, "axle \"" + a.name + "\" given twice (first at line " + std::to_string(names[a.name]) + ")");
    a.load_share = requiredNumber(e, "load_share", path, 0, 1);
    a.motors = integerAttr(e, "motors", path, 0, 64, 0);
    a.mu = xml::number(e, "mu", path, 0.01, 2, s.mu);
    if (std::isnan(a.mu) && a.motors > 0)
      throw InputError(path, a.line, "missing attribute mu of driven <axle> \"" + a.name + "\" (or mu / surface in <requirements>)");
    if (s.cg_height_m > 0) xml::required(e, "x_m", path);
    a.x_m = xml::number(e, "x_m", path, -100, 100, 0);
    share += a.load_share;
    s.motors += a.motors;
    s.axles.push_back(a);
  }
  if (std::fabs(share - 1) > 0.005)
    throw InputError(path, s.axles.back().line, "axle load shares do not add up to 1 (got " + fmt(share) + ", expected 1 +- 0.005)");
  if (s.motors == 0)
    throw InputError(path, s.axles.front().line, "no driven axle (got motors 0 on every <axle>, expected motors >= 1 on at least one)");
  if (s.motors > 64)
    throw InputError(path, s.axles.back().line, "too many motors (got " + std::to_string(s.motors) + ", expected <= 64 in all)");
  // The driven axles' load share stands for the front share (the simulator's grader drives its
  // front axle hydrostatically; -o writes it as vehicle.front_axle_share).
  for (const Axle& a : s.axles)
    if (a.motors > 0) s.front_axle_share += a.load_share;
}

void readComponents(Spec& s, const XMLElement* c) {
  const std::string& path = s.file;
  xml::allowOnly(c, {"pump_cc", "pump_stroke_limit", "motor_cc", "motor_torque_Nm", "motor_min_cc", "motor_settings_cc",
                     "pump_max_speed_rpm", "motor_max_speed_rpm", "motor_max_speed_reduced_rpm",
                     "pump_leakage_lpm_per_bar", "motor_leakage_lpm_per_bar"}, path);
  s.components_given = true;
  s.line_components = c->GetLineNum();
  s.pump_cc = requiredNumber(c, "pump_cc", path, 0.1, 10000);
  s.pump_stroke_limit = xml::number(c, "pump_stroke_limit", path, 0.01, 1, 1);
  const bool cc = xml::hasAttr(c, "motor_cc"), torque = xml::hasAttr(c, "motor_torque_Nm");
  if (cc == torque)
    throw InputError(path, s.line_components, std::string("give the motor as motor_cc or motor_torque_Nm (got ") +
                                                  (cc ? "both" : "neither") + ", expected one of them)");
  if (cc) {
    s.motor_cc = xml::number(c, "motor_cc", path, 0.1, 100000, 0);
  } else {
    // Data-sheet output torque at max_dp_bar: V = 20 pi T / (dp eta_hm) (eq. 2.27 inverted).
    s.motor_from_torque = true;
    s.motor_torque_Nm = xml::number(c, "motor_torque_Nm", path, 0.1, 1e6, 0);
    s.motor_cc = dpForTorqueBar(s.motor_torque_Nm / s.eta_motor_hm, 1) / s.max_dp_bar;
  }
  s.motor_min_cc = xml::number(c, "motor_min_cc", path, 0.01, s.motor_cc, s.motor_cc);
  if (xml::hasAttr(c, "motor_settings_cc")) s.motor_settings_cc = numberList(c, "motor_settings_cc", path, s.motor_cc);
  s.pump_max_speed_rpm = xml::number(c, "pump_max_speed_rpm", path, 100, 30000, 0);
  s.motor_max_speed_rpm = xml::number(c, "motor_max_speed_rpm", path, 10, 30000, 0);
  s.motor_max_speed_reduced_rpm = xml::number(c, "motor_max_speed_reduced_rpm", path, 10, 30000, s.motor_max_speed_rpm);
  s.pump_leakage_lpm_per_bar = xml::number(c, "pump_leakage_lpm_per_bar", path, 0, 100, -1);
  s.motor_leakage_lpm_per_bar = xml::number(c, "motor_leakage_lpm_per_bar", path, 0, 100, -1);
  // Given leakage coefficients (eq. 2.14, q_leak = C dp) set the volumetric efficiencies at max_dp
  // (full pump flow), and the laminar leakage model then reproduces exactly these coefficients.
  if (s.pump_leakage_lpm_per_bar >= 0 || s.motor_leakage_lpm_per_bar >= 0) {
    const double ideal = s.pump_cc * s.pump_stroke_limit * s.pump_speed_rpm / 1000.0;  // l/min per pump (eq. 2.8, eta 1)
    if (s.pump_leakage_lpm_per_bar >= 0) s.eta_pump_vol = 1 - s.pump_leakage_lpm_per_bar * s.max_dp_bar / ideal;
    const double Qin = s.pumps * ideal * s.eta_pump_vol / s.motors;
    if (s.motor_leakage_lpm_per_bar >= 0) s.eta_motor_vol = 1 - s.motor_leakage_lpm_per_bar * s.max_dp_bar / Qin;
    for (double eta : {s.eta_pump_vol, s.eta_motor_vol})
      if (!(eta >= 0.5))
        throw InputError(path, s.line_components, "leakage too large for the flow (got volumetric efficiency " + fmt(eta) +
                                                      " at max_dp_bar, expected >= 0.5)");
    s.laminar_leakage = true;
  }
}

}  // namespace

Spec loadSpec(const std::string& path, const std::string& modelsDir) {
  ParamSet def;
  def.loadFile(modelsDir + "/catalogue/sizing_defaults.xml");

  Spec s;
  s.file = path;
  tinyxml2::XMLDocument doc;
  const XMLElement* root = xml::loadRoot(doc, path, "sizing");
  s.line_root = root->GetLineNum();
  xml::allowOnly(root, {"name"}, path);
  s.name = xml::required(root, "name", path);
  if (s.name.empty() || s.name.find_first_of("<>&\"'") != std::string::npos)
    throw InputError(path, s.line_root, "bad sizing name (got \"" + s.name + "\", expected a plain non-empty name)");

  const XMLElement *veh = nullptr, *req = nullptr, *drv = nullptr, *eff = nullptr, *cat = nullptr, *comp = nullptr;
  std::vector<const XMLElement*> axles;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    if (e->FirstChildElement())
      throw InputError(path, e->FirstChildElement()->GetLineNum(),
                       "unknown element (got <" + std::string(e->FirstChildElement()->Name()) +
                           "> inside <" + n + ">, expected no children)");
    if (n == "axle") {
      if (axles.size() >= 16) throw InputError(path, e->GetLineNum(), "too many <axle> elements (expected <= 16)");
      axles.push_back(e);
      continue;
    }
    const XMLElement** slot = n == "vehicle" ? &veh : n == "requirements" ? &req
                            : n == "drive" ? &drv : n == "efficiencies" ? &eff
                            : n == "catalogue" ? &cat : n == "components" ? &comp : nullptr;
    if (!slot)
      throw InputError(path, e->GetLineNum(), "unknown element (got <" + n +
                                                  ">, expected vehicle, axle, requirements, drive, efficiencies, components or catalogue)");
    if (*slot)
      throw InputError(path, e->GetLineNum(), "<" + n + "> given twice (first at line " +
                                                  std::to_string((*slot)->GetLineNum()) + ", expected once)");
    *slot = e;
  }
  for (auto [e, n] : {std::pair{veh, "vehicle"}, {req, "requirements"}, {drv, "drive"}})
    if (!e) throw InputError(path, s.line_root, std::string("missing element <") + n + "> in <sizing>");

  // requirements (first: mu is every axle's default)
  xml::allowOnly(req, {"max_speed_kmh", "traction_N", "grade_percent", "grade_deg", "rolling_resistance",
                       "acceleration_mps2", "mu", "surface"}, path);
  s.line_requirements = req->GetLineNum();
  s.max_speed_given = xml::hasAttr(req, "max_speed_kmh");
  if (!comp) xml::required(req, "max_speed_kmh", path);
  s.max_speed_kmh = xml::number(req, "max_speed_kmh", path, 0.5, 200, 0);
  s.traction_given = xml::hasAttr(req, "traction_N");
  s.traction_N = xml::number(req, "traction_N", path, 1, 1e7, 0);
  if (xml::hasAttr(req, "grade_percent") && xml::hasAttr(req, "grade_deg"))
    throw InputError(path, s.line_requirements, "grade given twice (got grade_percent and grade_deg, expected one of them)");
  s.grade_given = xml::hasAttr(req, "grade_percent") || xml::hasAttr(req, "grade_deg");
  s.grade_percent = xml::hasAttr(req, "grade_deg")
                        ? 100 * std::tan(xml::number(req, "grade_deg", path, 0, 45, 0) * kPi / 180)
                        : xml::number(req, "grade_percent", path, 0, 100, 0);
  s.acceleration_mps2 = xml::number(req, "acceleration_mps2", path, 0, 10, 0);
  double mu = NAN, rr = NAN;
  if (xml::hasAttr(req, "surface")) {
    s.surface = req->Attribute("surface");
    const SurfaceRef sr = surfaceFromParams(loadDefaultParams(modelsDir), s.surface, path, s.line_requirements);
    mu = sr.mu;
    rr = sr.rolling_resistance;
  }
  s.mu = xml::number(req, "mu", path, 0.01, 2, mu);
  s.rolling_resistance = xml::number(req, "rolling_resistance", path, 0, 0.5, rr);
  if (std::isnan(s.mu) && axles.empty())
    throw InputError(path, s.line_requirements, "missing attribute mu of <requirements> (or a surface preset that gives it)");
  if (std::isnan(s.rolling_resistance)) {
    if (!s.traction_given || comp)
      throw InputError(path, s.line_requirements,
                       std::string("missing attribute rolling_resistance of <requirements> (needed for ") +
                           (comp ? "the gradeability" : "eq. 2.6 unless traction_N is given") + ")");
    s.rolling_resistance = 0;
  }

  // vehicle
  xml::allowOnly(veh, {"mass_kg", "front_axle_share", "wheel_radius_m", "cg_height_m", "wheelbase_m"}, path);
  s.line_vehicle = veh->GetLineNum();
  s.mass_kg = requiredNumber(veh, "mass_kg", path, 100, 200000);
  s.wheel_radius_m = requiredNumber(veh, "wheel_radius_m", path, 0.05, 3);
  s.cg_height_m = xml::number(veh, "cg_height_m", path, 0, 20, 0);

  // drive
  xml::allowOnly(drv, {"power_regulation_kW", "pump_speed_rpm", "pto_ratio", "max_dp_bar",
                       "hub_ratio", "motors", "pumps", "traction_share"}, path);
  s.line_drive = drv->GetLineNum();
  s.power_regulation_kW = requiredNumber(drv, "power_regulation_kW", path, 0.1, 5000);
  s.pump_speed_rpm = requiredNumber(drv, "pump_speed_rpm", path, 100, 10000);
  s.pto_ratio = xml::number(drv, "pto_ratio", path, 0.1, 10, def.get("sizing.pto_ratio"));
  s.max_dp_bar = requiredNumber(drv, "max_dp_bar", path, 10, 1000);
  s.hub_ratio = requiredNumber(drv, "hub_ratio", path, 1, 200);
  readAxles(s, axles, veh, drv);
  s.pumps = integerAttr(drv, "pumps", path, 1, 8, 1);
  if (s.motors % s.pumps != 0)
    throw InputError(path, s.line_drive, "motors do not divide among the pumps (got " + std::to_string(s.motors) +
                                             " motors on " + std::to_string(s.pumps) + " pumps, expected the same number of motors on each pump)");
  double driven = 0;
  for (const Axle& a : s.axles)
    if (a.motors > 0) driven += a.load_share;
  s.traction_share_given = xml::hasAttr(drv, "traction_share");
  s.traction_share = xml::number(drv, "traction_share", path, 0.01, 1, driven);
  if (s.traction_share_given && s.traction_given)
    throw InputError(path, s.line_drive,
                     "traction_share applies to the eq. 2.6 traction only (got traction_share with traction_N, expected one of them)");

  // efficiencies
  // Efficiency defaults: the simulator's parameters where declared, else sizing_defaults.xml.
  const ParamSet sim = loadDefaultParams(modelsDir);
  auto dflt = [&](const char* simName, const char* sizingName) {
    return sim.has(simName) ? sim.get(simName) : def.get(sizingName);
  };
  s.eta_pump_vol = dflt("pump.volumetric_efficiency", "sizing.pump_volumetric_efficiency");
  s.eta_pump_hm = dflt("pump.hydromechanical_efficiency", "sizing.pump_hydromechanical_efficiency");
  s.eta_motor_vol = dflt("motor.volumetric_efficiency", "sizing.motor_volumetric_efficiency");
  s.eta_motor_hm = dflt("motor.hydromechanical_efficiency", "sizing.motor_hydromechanical_efficiency");
  s.eta_hub = dflt("hub.efficiency", "sizing.hub_efficiency");
  if (eff) {
    xml::allowOnly(eff, {"pump_volumetric", "pump_hydromechanical", "motor_volumetric",
                         "motor_hydromechanical", "hub", "leakage"}, path);
    s.eta_pump_vol = xml::number(eff, "pump_volumetric", path, 0.5, 1, s.eta_pump_vol);
    s.eta_pump_hm = xml::number(eff, "pump_hydromechanical", path, 0.5, 1, s.eta_pump_hm);
    s.eta_motor_vol = xml::number(eff, "motor_volumetric", path, 0.5, 1, s.eta_motor_vol);
    s.eta_motor_hm = xml::number(eff, "motor_hydromechanical", path, 0.5, 1, s.eta_motor_hm);
    s.eta_hub = xml::number(eff, "hub", path, 0.5, 1, s.eta_hub);
    if (xml::hasAttr(eff, "leakage")) {
      const std::string l = eff->Attribute("leakage");
      if (l != "constant" && l != "laminar")
        throw InputError(path, eff->GetLineNum(), "bad leakage (got \"" + l + "\", expected constant or laminar)");
      s.laminar_leakage = l == "laminar";
    }
  }
  if (comp) readComponents(s, comp);
  s.gravity_mps2 = def.get("sizing.gravity_mps2");
  s.table_points = static_cast<int>(def.get("sizing.table_points"));

  // catalogue files (relative to the SPEC)
  s.pumps_file = modelsDir + "/catalogue/pumps.xml";
  s.motors_file = modelsDir + "/catalogue/motors.xml";
  if (cat) {
    xml::allowOnly(cat, {"pumps", "motors"}, path);
    auto rel = [&](const char* a, std::string& out) {
      if (!xml::hasAttr(cat, a)) return;
      const std::string f = cat->Attribute(a);
      if (f.empty()) throw InputError(path, cat->GetLineNum(), std::string(a) + " is empty (expected a file name)");
      out = f[0] == '/' ? f : dirOf(path) + "/" + f;
      if (!isRegularFile(out))
        throw InputError(path, cat->GetLineNum(), std::string("cannot read the ") + a + " catalogue (got \"" + f + "\")");
    };
    rel("pumps", s.pumps_file);
    rel("motors", s.motors_file);
  }
  return s;
}

}  // namespace gs::sizing
