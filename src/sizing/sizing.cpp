#include "sizing/sizing.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "core/input_error.h"
#include "core/params.h"
#include "core/xml_util.h"
#include "scenario/scenario.h"

namespace gs::sizing {

// ---------------------------------------------------------------------------------- formulas

double conversionRange(double v_max_kmh, double F_max_N, double eta_t, double eta_g, double P_kW) {
  return v_max_kmh * F_max_N / (kKmhNToKw * eta_t * eta_g * P_kW);
}

double pumpDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_pump_rpm,
                          double eta_t, double eta_g, double R_pump) {
  return kDisplacementConst * v_max_kmh * F_max_N /
         (dp_bar * n_pump_rpm * eta_t * eta_g * R_pump);
}

double motorDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_motor_rpm,
                           double eta_hm, double eta_g) {
  return kDisplacementConst * v_max_kmh * F_max_N / (dp_bar * n_motor_rpm * eta_hm * eta_g);
}

double motorSpeedRpm(double v_kmh, double hub_ratio, double r_w_m) {
  return kMotorSpeedConst * v_kmh * hub_ratio / r_w_m;
}

double vehicleSpeedKmh(double n_motor_rpm, double hub_ratio, double r_w_m) {
  return n_motor_rpm * r_w_m / (kMotorSpeedConst * hub_ratio);
}

double flowLpm(double V_cc, double n_rpm, double eta_vol) { return V_cc * n_rpm * eta_vol / kCcRpmToLpm; }

double hydraulicPowerKw(double dp_bar, double Q_lpm) { return dp_bar * Q_lpm / kBarLpmToKw; }

double motorTorqueNm(double V_cc, double dp_bar) { return V_cc * dp_bar / kTorqueDenom; }

double dpForTorqueBar(double T_Nm, double V_cc) { return T_Nm * kTorqueDenom / V_cc; }

// --------------------------------------------------------------------------------- catalogue

namespace {

using tinyxml2::XMLElement;

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

std::string dirOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? "." : path.substr(0, slash);
}

// A numeric attribute that must be present, in [lo, hi].
double requiredNumber(const XMLElement* e, const char* attr, const std::string& file, double lo,
                      double hi) {
  xml::required(e, attr, file);
  return xml::number(e, attr, file, lo, hi, 0);
}

int integerAttr(const XMLElement* e, const char* attr, const std::string& file, int lo, int hi,
                int def) {
  if (!xml::hasAttr(e, attr)) return def;
  const double x = xml::number(e, attr, file, lo, hi, def);
  if (x != std::floor(x))
    throw InputError(file, e->GetLineNum(),
                     std::string(attr) + " must be a whole number (got " + e->Attribute(attr) +
                         ", expected an integer " + std::to_string(lo) + " .. " +
                         std::to_string(hi) + ")");
  return static_cast<int>(x);
}

}  // namespace

std::vector<CatalogueUnit> loadCatalogue(const std::string& path, const std::string& kind) {
  tinyxml2::XMLDocument doc;
  const XMLElement* root = xml::loadRoot(doc, path, kind.c_str());
  xml::allowOnly(root, {}, path);
  const bool motors = kind == "motors";
  std::vector<CatalogueUnit> out;
  for (const XMLElement* s = root->FirstChildElement(); s; s = s->NextSiblingElement()) {
    xml::expectName(s, "series", path);
    xml::allowOnly(s, {"name", "source"}, path);
    const std::string series = xml::required(s, "name", path);
    xml::required(s, "source", path);
    std::map<double, int> sizes;  // size -> line, within this series
    for (const XMLElement* e = s->FirstChildElement(); e; e = e->NextSiblingElement()) {
      xml::expectName(e, "unit", path);
      if (motors)
        xml::allowOnly(e, {"size_cc", "max_speed_rpm", "max_speed_reduced_rpm",
                           "min_displacement_fraction", "nominal_pressure_bar", "max_pressure_bar",
                           "source"}, path);
      else
        xml::allowOnly(e, {"size_cc", "max_speed_rpm", "nominal_pressure_bar", "max_pressure_bar",
                           "source"}, path);
      CatalogueUnit u;
      u.series = series;
      u.file = path;
      u.line = e->GetLineNum();
      u.source = xml::required(e, "source", path);
      u.size_cc = requiredNumber(e, "size_cc", path, 1, 10000);
      if (!sizes.emplace(u.size_cc, u.line).second)
        throw InputError(path, u.line, "duplicate unit size " + std::string(e->Attribute("size_cc")) + " cc in series " +
                                           series + " (first at line " + std::to_string(sizes[u.size_cc]) + ")");
      u.max_speed_rpm = requiredNumber(e, "max_speed_rpm", path, 100, 30000);
      u.max_speed_reduced_rpm =
          motors ? requiredNumber(e, "max_speed_reduced_rpm", path, u.max_speed_rpm, 30000)
                 : u.max_speed_rpm;
      u.min_displacement_fraction =
          motors ? requiredNumber(e, "min_displacement_fraction", path, 0, 1) : 0;
      u.nominal_pressure_bar = requiredNumber(e, "nominal_pressure_bar", path, 10, 1000);
      u.max_pressure_bar = requiredNumber(e, "max_pressure_bar", path, u.nominal_pressure_bar, 1000);
      out.push_back(u);
    }
  }
  if (out.empty()) throw InputError(path, root->GetLineNum(), "catalogue is empty (expected <series> with <unit> entries)");
  std::stable_sort(out.begin(), out.end(),
                   [](const CatalogueUnit& a, const CatalogueUnit& b) { return a.size_cc < b.size_cc; });
  return out;
}

// -------------------------------------------------------------------------------------- SPEC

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

  const XMLElement *veh = nullptr, *req = nullptr, *drv = nullptr, *eff = nullptr, *cat = nullptr;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    const XMLElement** slot = n == "vehicle" ? &veh : n == "requirements" ? &req
                            : n == "drive" ? &drv : n == "efficiencies" ? &eff
                            : n == "catalogue" ? &cat : nullptr;
    if (!slot)
      throw InputError(path, e->GetLineNum(), "unknown element (got <" + n +
                                                  ">, expected vehicle, requirements, drive, efficiencies or catalogue)");
    if (*slot)
      throw InputError(path, e->GetLineNum(), "<" + n + "> given twice (first at line " +
                                                  std::to_string((*slot)->GetLineNum()) + ", expected once)");
    if (e->FirstChildElement())
      throw InputError(path, e->FirstChildElement()->GetLineNum(),
                       "unknown element (got <" + std::string(e->FirstChildElement()->Name()) +
                           "> inside <" + n + ">, expected no children)");
    *slot = e;
  }
  for (auto [e, n] : {std::pair{veh, "vehicle"}, {req, "requirements"}, {drv, "drive"}})
    if (!e) throw InputError(path, s.line_root, std::string("missing element <") + n + "> in <sizing>");

  // vehicle
  xml::allowOnly(veh, {"mass_kg", "front_axle_share", "wheel_radius_m"}, path);
  s.line_vehicle = veh->GetLineNum();
  s.mass_kg = requiredNumber(veh, "mass_kg", path, 500, 200000);
  s.front_axle_share = requiredNumber(veh, "front_axle_share", path, 0.05, 0.95);
  s.wheel_radius_m = requiredNumber(veh, "wheel_radius_m", path, 0.1, 3);

  // requirements
  xml::allowOnly(req, {"max_speed_kmh", "traction_N", "grade_percent", "rolling_resistance",
                       "acceleration_mps2", "mu", "surface"}, path);
  s.line_requirements = req->GetLineNum();
  s.max_speed_kmh = requiredNumber(req, "max_speed_kmh", path, 0.5, 100);
  s.traction_given = xml::hasAttr(req, "traction_N");
  s.traction_N = xml::number(req, "traction_N", path, 1, 1e7, 0);
  s.grade_percent = xml::number(req, "grade_percent", path, 0, 100, 0);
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
  if (std::isnan(s.mu))
    throw InputError(path, s.line_requirements, "missing attribute mu of <requirements> (or a surface preset that gives it)");
  if (std::isnan(s.rolling_resistance)) {
    if (!s.traction_given)
      throw InputError(path, s.line_requirements,
                       "missing attribute rolling_resistance of <requirements> (needed for eq 2.6 unless traction_N is given)");
    s.rolling_resistance = 0;
  }

  // drive
  xml::allowOnly(drv, {"power_regulation_kW", "pump_speed_rpm", "pto_ratio", "max_dp_bar",
                       "hub_ratio", "motors", "traction_share"}, path);
  s.line_drive = drv->GetLineNum();
  s.power_regulation_kW = requiredNumber(drv, "power_regulation_kW", path, 0.1, 2000);
  s.pump_speed_rpm = requiredNumber(drv, "pump_speed_rpm", path, 100, 10000);
  s.pto_ratio = xml::number(drv, "pto_ratio", path, 0.1, 10, def.get("sizing.pto_ratio"));
  s.max_dp_bar = requiredNumber(drv, "max_dp_bar", path, 10, 1000);
  s.hub_ratio = requiredNumber(drv, "hub_ratio", path, 1, 200);
  s.motors = integerAttr(drv, "motors", path, 1, 8, 2);
  s.traction_share_given = xml::hasAttr(drv, "traction_share");
  s.traction_share = xml::number(drv, "traction_share", path, 0.01, 1, s.front_axle_share);
  if (s.traction_share_given && s.traction_given)
    throw InputError(path, s.line_drive,
                     "traction_share applies to the eq 2.6 traction only (got traction_share with traction_N, expected one of them)");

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
                         "motor_hydromechanical", "hub"}, path);
    s.eta_pump_vol = xml::number(eff, "pump_volumetric", path, 0.5, 1, s.eta_pump_vol);
    s.eta_pump_hm = xml::number(eff, "pump_hydromechanical", path, 0.5, 1, s.eta_pump_hm);
    s.eta_motor_vol = xml::number(eff, "motor_volumetric", path, 0.5, 1, s.eta_motor_vol);
    s.eta_motor_hm = xml::number(eff, "motor_hydromechanical", path, 0.5, 1, s.eta_motor_hm);
    s.eta_hub = xml::number(eff, "hub", path, 0.5, 1, s.eta_hub);
  }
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

// ------------------------------------------------------------------------------------ sizing

namespace {

std::string pct(double x) {
  std::ostringstream os;
  os.setf(std::ios::fixed);
  os.precision(1);
  os << 100 * x << " %";
  return os.str();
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
    const double Fq = s.motors * motorTorqueNm(V, s.max_dp_bar) * s.eta_motor_hm * s.hub_ratio *
                      s.eta_hub / s.wheel_radius_m;
    if (Fq < F) F = Fq, lim = "flow";
  }
  if (v > 0) {
    const double Fp = kKmhNToKw * r.output_power_kW / v;
    if (Fp < F) F = Fp, lim = "power";
  }
  return {v, F, F * v / kKmhNToKw, lim};
}

Result size(const Spec& s, const std::vector<CatalogueUnit>& pumps,
            const std::vector<CatalogueUnit>& motors) {
  Result r;
  const std::string& file = s.file;
  const double g = s.gravity_mps2;

  // eq 2.6: rolling + climbing + acceleration (whole machine); the front drive's share of it.
  r.grade_rad = std::atan(s.grade_percent / 100.0);
  r.F_rolling_N = s.rolling_resistance * s.mass_kg * g * std::cos(r.grade_rad);
  r.F_climbing_N = s.mass_kg * g * std::sin(r.grade_rad);
  r.F_acceleration_N = s.mass_kg * s.acceleration_mps2;
  r.F_required_N = r.F_rolling_N + r.F_climbing_N + r.F_acceleration_N;
  r.F_front_required_N = s.traction_given ? s.traction_N : s.traction_share * r.F_required_N;
  if (!(r.F_front_required_N > 0))
    throw InputError(file, s.line_requirements,
                     "required traction is zero (got grade_percent 0, rolling_resistance 0, acceleration_mps2 0, expected traction_N or a resistance > 0)");
  r.front_axle_load_N = s.front_axle_share * s.mass_kg * g * std::cos(r.grade_rad);
  r.F_adhesion_N = s.mu * r.front_axle_load_N;
  r.adhesion_binding = r.F_adhesion_N < r.F_front_required_N;
  r.F_design_N = std::min(r.F_front_required_N, r.F_adhesion_N);
  if (r.adhesion_binding)
    r.warnings.push_back("front axle adhesion (mu x axle load = " + fmt(std::round(r.F_adhesion_N)) +
                         " N) is below the required front traction (" +
                         fmt(std::round(r.F_front_required_N)) +
                         " N): the drive is sized to the adhesion limit");

  // eq 2.1, Table 2.1, eq 2.2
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

  // eq 2.5, 2.3, 2.4 (eq 2.3's R_pump is, strictly, the range the motors cover below full pump
  // flow; the thesis' even split makes it equal to R_motor).
  r.engine_speed_rpm = s.pump_speed_rpm / s.pto_ratio;
  r.n_motor_max_rpm = motorSpeedRpm(v, s.hub_ratio, s.wheel_radius_m);
  r.n_motor_max_rpm_thesis = 2.65 * v * s.hub_ratio / s.wheel_radius_m;
  r.V_pump_req_cc = pumpDisplacementCc(v, F, s.max_dp_bar, s.pump_speed_rpm, r.eta_t, r.eta_g, r.R_motor);
  r.V_pump_req_cc_thesis = r.V_pump_req_cc * 170.0 / kDisplacementConst;
  r.V_motor_total_req_cc = motorDisplacementCc(v, F, s.max_dp_bar, r.n_motor_max_rpm, s.eta_motor_hm, r.eta_g);
  r.V_motor_total_req_cc_thesis = 170.0 * v * F /
      (s.max_dp_bar * r.n_motor_max_rpm_thesis * s.eta_motor_hm * r.eta_g);
  r.V_motor_req_cc = r.V_motor_total_req_cc / s.motors;

  // Catalogue choice: the smallest size not below the requirement that meets speed and pressure.
  auto pick = [&](const std::vector<CatalogueUnit>& units, double need_cc, double speed_rpm,
                  bool reduced, const char* what, int line) {
    const CatalogueUnit* bySize = nullptr;
    for (const CatalogueUnit& u : units) {
      if (u.size_cc < need_cc * (1 - 1e-9)) continue;
      if (!bySize) bySize = &u;
      if (u.max_pressure_bar < s.max_dp_bar) continue;
      if ((reduced ? u.max_speed_reduced_rpm : u.max_speed_rpm) < speed_rpm) continue;
      return u;
    }
    if (!bySize)
      throw InputError(file, line, std::string("no ") + what + " in the catalogue is large enough (got " +
                                       fmt(need_cc) + " cc needed, expected <= " +
                                       fmt(units.back().size_cc) + " cc, the largest in " +
                                       (std::string(what) == "pump" ? s.pumps_file : s.motors_file) + ")");
    if (bySize->max_pressure_bar < s.max_dp_bar)
      throw InputError(file, s.line_drive, std::string("max_dp_bar above the ") + what +
                                               "s' peak pressure (got " + fmt(s.max_dp_bar) +
                                               ", expected <= " + fmt(bySize->max_pressure_bar) +
                                               " for " + bySize->series + ")");
    throw InputError(file, line, std::string(what) + " speed above the limit of every " + what +
                                     " large enough (got " + fmt(std::round(speed_rpm)) +
                                     " rpm, expected <= " +
                                     fmt(reduced ? bySize->max_speed_reduced_rpm : bySize->max_speed_rpm) +
                                     " rpm of " + bySize->series + " " + fmt(bySize->size_cc) +
                                     (std::string(what) == "motor" ? "; lower hub_ratio or max_speed_kmh)"
                                                                   : "; lower pump_speed_rpm or pto_ratio)"));
  };
  r.motor = pick(motors, r.V_motor_req_cc, r.n_motor_max_rpm, r.variable_motor, "motor", s.line_drive);
  // A fixed motor larger than eq 2.4 asks for takes more flow at v_max than eq 2.3 provides: the
  // pump must deliver it (eq 2.8 backwards, both volumetric efficiencies).
  r.V_pump_flow_cc = s.motors * r.motor.size_cc * r.n_motor_max_rpm /
                     (s.eta_motor_vol * s.eta_pump_vol * s.pump_speed_rpm);
  const double pumpNeed = r.variable_motor ? r.V_pump_req_cc : std::max(r.V_pump_req_cc, r.V_pump_flow_cc);
  r.pump = pick(pumps, pumpNeed, s.pump_speed_rpm, false, "pump", s.line_drive);

  // Performance of the chosen units.
  const double Vm = r.motor.size_cc;
  r.Q_pump_max_lpm = flowLpm(r.pump.size_cc, s.pump_speed_rpm, s.eta_pump_vol);
  const double motorFlowCc = r.Q_pump_max_lpm * s.eta_motor_vol * kCcRpmToLpm / s.motors;  // cc*rpm per motor
  r.n_motor_at_full_stroke_rpm = motorFlowCc / Vm;
  r.v_full_stroke_kmh = vehicleSpeedKmh(r.n_motor_at_full_stroke_rpm, s.hub_ratio, s.wheel_radius_m);
  if (r.variable_motor) {
    r.V_motor_min_cc = motorFlowCc / r.n_motor_max_rpm;
    if (r.V_motor_min_cc > Vm) {
      r.V_motor_min_cc = Vm;
      r.warnings.push_back("the pump's full flow drives the motors above max_speed_kmh even at Vg max: limit the pump stroke");
    }
    if (r.V_motor_min_cc < r.motor.min_displacement_fraction * Vm * (1 - 1e-9))
      throw InputError(file, s.line_requirements,
                       "max_speed_kmh needs the motor below its minimum displacement (got Vg min " +
                           fmt(r.V_motor_min_cc) + " cc, expected >= " +
                           fmt(r.motor.min_displacement_fraction * Vm) + " cc of " + r.motor.series +
                           " " + fmt(Vm) + ")");
  } else {
    r.V_motor_min_cc = Vm;
  }
  const double vReached = vehicleSpeedKmh(motorFlowCc / r.V_motor_min_cc, s.hub_ratio, s.wheel_radius_m);
  if (vReached > v * 1.005)
    r.warnings.push_back("full pump stroke gives " + fmt(std::round(vReached * 100) / 100) +
                         " km/h, above max_speed_kmh: cap the pump stroke (stroke limiter or ECU)");
  r.n_motor_at_vmax_rpm = motorFlowCc / r.V_motor_min_cc;
  r.v_max_kmh = vehicleSpeedKmh(r.n_motor_at_vmax_rpm, s.hub_ratio, s.wheel_radius_m);
  r.Q_motor_lpm = r.Q_pump_max_lpm / s.motors;
  r.pump_corner_power_kW = hydraulicPowerKw(s.max_dp_bar, r.Q_pump_max_lpm);
  r.motor_torque_theoretical_Nm = motorTorqueNm(Vm, s.max_dp_bar);
  r.motor_torque_Nm = r.motor_torque_theoretical_Nm * s.eta_motor_hm;
  r.wheel_torque_Nm = r.motor_torque_Nm * s.hub_ratio * s.eta_hub;
  r.F_max_N = s.motors * r.wheel_torque_Nm / s.wheel_radius_m;
  r.output_power_kW = r.eta_t * r.eta_g * s.power_regulation_kW;
  r.v_corner_kmh = kKmhNToKw * r.output_power_kW / r.F_max_N;
  r.pump_input_torque_Nm = motorTorqueNm(r.pump.size_cc, s.max_dp_bar) / s.eta_pump_hm;

  // Limits and margins.
  const double motorLimit = r.variable_motor ? r.motor.max_speed_reduced_rpm : r.motor.max_speed_rpm;
  r.pump_speed_margin = 1 - s.pump_speed_rpm / r.pump.max_speed_rpm;
  r.motor_speed_margin = 1 - r.n_motor_at_vmax_rpm / motorLimit;
  if (r.motor_speed_margin < 0)
    throw InputError(file, s.line_requirements,
                     "motor speed at the maximum speed above the motor's limit (got " +
                         fmt(std::round(r.n_motor_at_vmax_rpm)) + " rpm, expected <= " + fmt(motorLimit) +
                         " rpm of " + r.motor.series + " " + fmt(Vm) + "; lower hub_ratio or pump size)");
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
    r.warnings.push_back("at max_dp_bar the chosen motors exceed front adhesion by " + pct(r.adhesion_use - 1) +
                         ": the AWD controller must limit torque or the front wheels spin");
  if (r.pump_corner_power_kW < s.power_regulation_kW)
    r.warnings.push_back("the pump's corner power (" + fmt(r.pump_corner_power_kW) +
                         " kW) is below the power regulation: the regulation never acts");

  // Fig 2.3 characteristic: even speed steps plus the corner and full-stroke points.
  std::vector<double> speeds;
  for (int i = 0; i <= s.table_points; ++i) speeds.push_back(r.v_max_kmh * i / s.table_points);
  for (double x : {r.v_corner_kmh, r.v_full_stroke_kmh})
    if (x > 0 && x < r.v_max_kmh) speeds.push_back(x);
  std::sort(speeds.begin(), speeds.end());
  speeds.erase(std::unique(speeds.begin(), speeds.end(),
                           [](double a, double b) { return std::fabs(a - b) < 1e-9; }),
               speeds.end());
  for (double x : speeds) r.characteristic.push_back(tractionAt(s, r, x));
  return r;
}

}  // namespace gs::sizing
