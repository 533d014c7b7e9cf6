#include "scenario/scenario.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/files.h"
#include "core/number_format.h"
#include "core/input_error.h"
#include "core/suggest.h"
#include "core/xml_util.h"
#include "scenario/fields.h"

namespace gs {

const char* toString(HydraulicsConfig c) {
  switch (c) {
    case HydraulicsConfig::None: return "none";
    case HydraulicsConfig::SinglePumpDivider: return "single_pump_divider";
    case HydraulicsConfig::DualPumpPto: return "dual_pump_pto";
  }
  return "?";
}

const char* toString(TerrainType t) {
  switch (t) {
    case TerrainType::Flat: return "flat";
    case TerrainType::Slope: return "slope";
    case TerrainType::Ramp: return "ramp";
    case TerrainType::Platform: return "platform";
    case TerrainType::Profile: return "profile";
  }
  return "?";
}

ParamSet loadDefaultParams(const std::string& modelsDir) {
  ParamSet p;
  p.loadDir(modelsDir + "/params");
  return p;
}

SurfaceRef surfaceFromParams(const ParamSet& p, const std::string& name, const std::string& file,
                             int line) {
  const std::string base = "surface." + name + ".";
  if (!p.has(base + "mu")) {
    std::string list;
    std::vector<std::string> names;
    for (const auto& kv : p.all()) {
      const std::string& k = kv.first;
      if (k.rfind("surface.", 0) == 0 && k.size() > 3 && k.compare(k.size() - 3, 3, ".mu") == 0) {
        names.push_back(k.substr(8, k.size() - 11));
        list += (list.empty() ? "" : ", ") + names.back();
      }
    }
    throw InputError(file, line, "unknown surface (got \"" + name + "\", expected one of " + list +
                                     didYouMean(name, names) + ")");
  }
  SurfaceRef s;
  s.name = name;
  s.mu = p.get(base + "mu");
  s.rolling_resistance = p.get(base + "rolling_resistance");
  s.slip_peak = p.get(base + "slip_peak");
  s.slide_ratio = p.get(base + "slide_ratio");
  return s;
}

namespace {

using tinyxml2::XMLElement;

}  // namespace

int parseGear(const std::string& v, const std::string& file, int line, const std::string& what) {
  std::string u;
  for (char c : v) u += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  if (u == "N") return 0;
  if (u.size() == 2 && (u[0] == 'F' || u[0] == 'R') && std::isdigit(static_cast<unsigned char>(u[1]))) {
    const int n = u[1] - '0', max = u[0] == 'F' ? 6 : 3;
    if (n >= 1 && n <= max) return u[0] == 'F' ? n : -n;
  }
  const bool named = !u.empty() && (u[0] == 'F' || u[0] == 'R');
  double x = NAN;
  if (!named) {
    char* end = nullptr;
    x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end || !isDecimal(v)) x = NAN;
  }
  if (!(x == std::floor(x) && x >= -3 && x <= 6))
    throw InputError(file, line, what + " out of range (got " + v + ", expected F1..F6, N, R1..R3 or an integer -3 .. 6)");
  return static_cast<int>(x);
}

void checkDraftChannels(const OperatorInputs& in, const std::string& file, int line) {
  if (in.blade_force_N > 0 && in.load_speed_kmh > 0) {
    char got[96];
    std::snprintf(got, sizeof got, "%g N and %g km/h", in.blade_force_N, in.load_speed_kmh);
    throw InputError(file, line, std::string("blade_force_N and load_speed_kmh both set (got ") + got +
                                     ", expected one of them 0: the load car regulates the draft itself)");
  }
}

namespace {

// <at>'s attributes: t and the schedule channels.
const std::vector<std::string>& atAttributes() {
  static const std::vector<std::string> a = [] {
    std::vector<std::string> v = {"t"};
    for (const ScheduleChannel& ch : scheduleChannels()) v.push_back(ch.name);
    return v;
  }();
  return a;
}

// Sets the scenario field `name` from attribute `attr` of `e`, when `e` has it.
void setField(Scenario& sc, const XMLElement* e, const char* attr, const std::string& name, const std::string& file) {
  if (const char* v = e->Attribute(attr)) findScenarioField(name)->set(sc, v, file, e->GetLineNum(), attr);
}

void parseSchedule(const XMLElement* s, const std::string& file, double duration, Schedule& out) {
  xml::allowOnly(s, {}, file);
  OperatorInputs cur;
  double lastT = 0;
  bool first = true;
  for (const XMLElement* e = s->FirstChildElement(); e; e = e->NextSiblingElement()) {
    xml::expectName(e, "at", file);
    xml::allowOnly(e, atAttributes(), file);
    const int line = e->GetLineNum();
    const double t = xml::number(e, "t", file, 0, duration, NAN);
    if (!xml::hasAttr(e, "t")) throw InputError(file, line, "missing attribute t of <at>");
    if (t < lastT)
      throw InputError(file, line, "schedule times must not decrease (got t=" + std::string(e->Attribute("t")) +
                                       " after t=" + formatTime(lastT) + ")");
    if (first && t > 0) out.add({0.0, cur});  // defaults hold until the first row
    for (const ScheduleChannel& ch : scheduleChannels())
      if (const char* v = e->Attribute(ch.name)) ch.set(cur, v, file, line, ch.name);
    checkDraftChannels(cur, file, line);
    out.add({t, cur});
    lastT = t;
    first = false;
  }
  if (first) out.add({0.0, cur});
}

SurfaceRef parseSurface(const XMLElement* e, const std::string& file, const ParamSet& p,
                        const char* nameAttr, const char* muAttr, const char* rrAttr,
                        const SurfaceRef* fallback) {
  const int line = e->GetLineNum();
  const bool named = xml::hasAttr(e, nameAttr);
  const bool numbers = xml::hasAttr(e, muAttr) || xml::hasAttr(e, rrAttr);
  if (named && numbers)
    throw InputError(file, line, std::string("give either ") + nameAttr + " or " + muAttr + "/" +
                                     rrAttr + ", not both");
  if (named) return surfaceFromParams(p, e->Attribute(nameAttr), file, line);
  if (numbers) {
    if (!xml::hasAttr(e, muAttr) || !xml::hasAttr(e, rrAttr))
      throw InputError(file, line, std::string("a custom surface needs both ") + muAttr + " and " + rrAttr);
    SurfaceRef s;
    s.name = "custom";
    s.mu = parseRanged(muAttr, e->Attribute(muAttr), file, line, kFrictionRange.lo, kFrictionRange.hi);
    s.rolling_resistance =
        parseRanged(rrAttr, e->Attribute(rrAttr), file, line, kRollingResistanceRange.lo, kRollingResistanceRange.hi);
    s.slip_peak = xml::number(e, "slip_peak", file, 0.01, 0.9, p.get("terrain.custom_slip_peak"));
    s.slide_ratio = xml::number(e, "slide_ratio", file, 0.3, 1.0, p.get("terrain.custom_slide_ratio"));
    return s;
  }
  if (fallback) return *fallback;
  return surfaceFromParams(p, "dry_clay_loam", file, line);
}

std::string numText(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// A profile point's numbers: finite, |x|, |z| within the terrain's extent, cross-slope in range.
ProfilePoint profilePoint(double x, double z, double cross, const std::string& file, int line, double extent) {
  const auto check = [&](const char* what, double v, double lim) {
    if (!std::isfinite(v) || std::fabs(v) > lim)
      throw InputError(file, line, std::string(what) + " must be a finite number within +-" + numText(lim) +
                                       " (got " + numText(v) + ")");
  };
  check("x_m", x, extent);
  check("z_m", z, extent);
  check("cross_slope_percent", cross, kMaxGradePercent);
  return ProfilePoint{x, z, cross, line};
}

// file="road.csv": a header line x_m,z_m[,cross_slope_percent], then one point a line; blank
// lines and lines starting with # are skipped. Errors name the CSV's own file and line.
void readProfileCsv(const std::string& path, std::vector<ProfilePoint>& pts, double extent) {
  std::ifstream in(path);
  std::string text, header;
  int line = 0;
  bool cross = false, seenHeader = false;
  while (std::getline(in, text)) {
    ++line;
    if (!text.empty() && text.back() == '\r') text.pop_back();
    if (text.empty() || text[0] == '#') continue;
    if (!seenHeader) {
      seenHeader = true;
      if (text != "x_m,z_m" && text != "x_m,z_m,cross_slope_percent")
        throw InputError(path, line, "expected the header x_m,z_m or x_m,z_m,cross_slope_percent (got \"" + text + "\")");
      cross = text != "x_m,z_m";
      continue;
    }
    double v[3] = {0, 0, 0};
    std::stringstream ss(text);
    std::string cell;
    int k = 0;
    while (std::getline(ss, cell, ',')) {
      if (k >= (cross ? 3 : 2)) throw InputError(path, line, "too many columns (got \"" + text + "\")");
      char* end = nullptr;
      v[k] = std::strtod(cell.c_str(), &end);
      if (cell.empty() || *end != '\0') throw InputError(path, line, "not a number (got \"" + cell + "\")");
      ++k;
    }
    if (k != (cross ? 3 : 2)) throw InputError(path, line, "too few columns (got \"" + text + "\")");
    pts.push_back(profilePoint(v[0], v[1], v[2], path, line, extent));
  }
  if (!seenHeader) throw InputError(path, 0, "empty profile file");
}

void parseProfilePoints(const XMLElement* e, const std::string& file, Scenario& sc) {
  TerrainSpec& t = sc.terrain;
  t.points.clear();
  const double extent = sc.params.get("terrain.ground_size_m");
  const bool isProfile = t.type == TerrainType::Profile;
  const XMLElement* first = e->FirstChildElement();
  if (!isProfile) {
    if (first) throw InputError(file, first->GetLineNum(), std::string("<") + first->Name() + "> needs terrain type profile");
    if (xml::hasAttr(e, "file")) throw InputError(file, e->GetLineNum(), "file needs terrain type profile");
    return;
  }
  for (const XMLElement* c = first; c; c = c->NextSiblingElement()) {
    if (std::string(c->Name()) != "point")
      throw InputError(file, c->GetLineNum(), std::string("unknown element (got <") + c->Name() + ">, expected point)");
    xml::allowOnly(c, {"x_m", "z_m", "cross_slope_percent"}, file);
    for (const char* a : {"x_m", "z_m"})
      if (!xml::hasAttr(c, a)) throw InputError(file, c->GetLineNum(), std::string("missing attribute ") + a + " of <point>");
    const double x = xml::number(c, "x_m", file, -extent, extent, 0);
    const double z = xml::number(c, "z_m", file, -extent, extent, 0);
    const double cr = xml::number(c, "cross_slope_percent", file, -kMaxGradePercent, kMaxGradePercent, 0);
    t.points.push_back(profilePoint(x, z, cr, file, c->GetLineNum(), extent));
  }
  if (const char* f = e->Attribute("file")) {
    if (first) throw InputError(file, e->GetLineNum(), "give the profile as <point>s or as file=, not both");
    const std::string full = f[0] == '/' ? std::string(f) : dirOf(file) + "/" + f;
    if (!isRegularFile(full)) throw InputError(file, e->GetLineNum(), "cannot read profile file (got \"" + std::string(f) + "\")");
    readProfileCsv(full, t.points, extent);
  }
  if (t.points.empty()) throw InputError(file, e->GetLineNum(), "a terrain profile needs <point x_m= z_m=/> elements or file=");
}

void parseTerrain(const XMLElement* e, const std::string& file, Scenario& sc) {
  xml::allowOnly(e, {"type", "grade_percent", "flat_m", "slope_m", "top_m", "surface", "friction",
                     "rolling_resistance", "slip_peak", "slide_ratio", "surface_right",
                     "friction_right", "rolling_resistance_right", "file"}, file);
  TerrainSpec& t = sc.terrain;
  const ParamSet& p = sc.params;
  for (const char* a : {"type", "grade_percent", "flat_m", "slope_m", "top_m"})
    setField(sc, e, a, std::string("terrain.") + a, file);
  checkGrade(t, file, e->GetLineNum());
  parseProfilePoints(e, file, sc);
  buildRoadProfile(t, p, file);
  t.left = parseSurface(e, file, p, "surface", "friction", "rolling_resistance", nullptr);
  t.split = xml::hasAttr(e, "surface_right") || xml::hasAttr(e, "friction_right");
  t.right = parseSurface(e, file, p, "surface_right", "friction_right", "rolling_resistance_right", &t.left);
}

}  // namespace

void buildRoadProfile(TerrainSpec& t, const ParamSet& p, const std::string& file) {
  t.road.reset();
  std::vector<ProfilePoint> pts = t.points;
  double R = p.get("terrain.vertical_curve_radius_m");
  if (t.type == TerrainType::Ramp) {
    // A ramp too short for its curves at this grade gets tighter ones (they then meet mid-slope
    // or mid-top) rather than an error: ramps predate the curves and sweeps vary their lengths.
    const double g = std::fabs(t.grade_percent) / 100;
    if (g > 0) R = std::min({R, t.slope_m / g, t.top_m / g});
    // Up the slope, along the top, down again at the same grade, then level ground.
    const double h = t.grade_percent / 100 * t.slope_m, x0 = t.flat_m, x1 = x0 + t.slope_m, x2 = x1 + t.top_m;
    pts = {{x0, 0, 0, 0}, {x1, h, 0, 0}, {x2, h, 0, 0}, {x2 + t.slope_m, 0, 0, 0}};
  } else if (t.type != TerrainType::Profile) {
    return;
  }
  t.road = std::make_shared<const RoadProfile>(std::move(pts), R, kMaxGradePercent, file);
}

Scenario loadScenario(const std::string& path, const std::string& modelsDir) {
  return loadScenario(path, loadDefaultParams(modelsDir));
}

namespace {

Scenario parseScenario(const XMLElement* root, const std::string& path, const ParamSet& defaults) {
  Scenario sc;
  sc.file = path;
  xml::allowOnly(root, {"name", "duration", "timestep", "output_dt"}, path);
  sc.name = xml::required(root, "name", path);
  checkName(sc.name, "", path, root->GetLineNum());
  if (!xml::hasAttr(root, "duration")) throw InputError(path, root->GetLineNum(), "missing attribute duration of <scenario>");
  setField(sc, root, "duration", "duration", path);
  setField(sc, root, "timestep", "timestep", path);
  // output_dt's range starts at the timestep here (the field's own range and checkConsistency's
  // output_dt >= timestep in one message); default 0.01 s.
  sc.output_dt_s = xml::number(root, "output_dt", path, sc.timestep_s, 10.0, std::max(0.01, sc.timestep_s));
  checkTimeMultiples(sc, path, root->GetLineNum());

  sc.params = defaults;
  const XMLElement* terrain = nullptr;
  const XMLElement* schedule = nullptr;
  const XMLElement* hydraulics = nullptr;
  std::map<std::string, int> paramLines;  // <param> names set in this file
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    auto once = [&](const XMLElement*& slot) {
      if (slot) throw InputError(path, e->GetLineNum(), "duplicate <" + n + "> (first at line " + std::to_string(slot->GetLineNum()) + ")");
      slot = e;
    };
    if (n == "terrain") once(terrain);
    else if (n == "schedule") once(schedule);
    else if (n == "hydraulics") once(hydraulics);
    else if (n == "obstacle") {
      xml::allowOnly(e, {"x_m", "y_m", "length_m", "width_m", "height_m"}, path);
      Obstacle o;
      o.x_m = xml::number(e, "x_m", path, -1e4, 1e4, 0);
      o.y_m = xml::number(e, "y_m", path, -1e4, 1e4, 0);
      o.length_m = xml::number(e, "length_m", path, 0.01, 1e3, o.length_m);
      o.width_m = xml::number(e, "width_m", path, 0.01, 1e3, o.width_m);
      o.height_m = xml::number(e, "height_m", path, 0.001, 0.5, o.height_m);
      sc.terrain.obstacles.push_back(o);
    } else if (n == "initial") {
      xml::allowOnly(e, {"heading_deg"}, path);
      setField(sc, e, "heading_deg", "initial.heading_deg", path);
    } else if (n == "param") {
      xml::allowOnly(e, {"name", "value"}, path);
      const std::string pn = xml::required(e, "name", path);
      if (!paramLines.emplace(pn, e->GetLineNum()).second)
        throw InputError(path, e->GetLineNum(), "parameter " + pn + " set twice (first at line " + std::to_string(paramLines[pn]) + ")");
      sc.params.set(pn, xml::required(e, "value", path), path, e->GetLineNum());
    } else if (n == "params") {
      xml::allowOnly(e, {"file"}, path);
      const std::string f = xml::required(e, "file", path);
      const std::string full = f.size() && f[0] == '/' ? f : dirOf(path) + "/" + f;
      if (!isRegularFile(full)) throw InputError(path, e->GetLineNum(), "cannot read params file (got \"" + f + "\")");
      sc.params.overrideFromFile(full);
    } else {
      throw InputError(path, e->GetLineNum(), "unknown element (got <" + n + ">, expected terrain, obstacle, initial, hydraulics, param, params or schedule)");
    }
  }
  if (terrain) {
    auto obstacles = std::move(sc.terrain.obstacles);
    parseTerrain(terrain, path, sc);
    sc.terrain.obstacles = std::move(obstacles);
  }
  else sc.terrain.left = sc.terrain.right = surfaceFromParams(sc.params, "dry_clay_loam", path, root->GetLineNum());
  if (hydraulics) {
    xml::allowOnly(hydraulics, {"config", "control"}, path);
    setField(sc, hydraulics, "control", "hydraulics.control", path);  // default ecu
    xml::required(hydraulics, "config", path);
    setField(sc, hydraulics, "config", "hydraulics.config", path);
  }
  if (schedule) parseSchedule(schedule, path, sc.duration_s, sc.schedule);
  else sc.schedule.add({0.0, OperatorInputs{}});
  return sc;
}

}  // namespace

Scenario loadScenario(const std::string& path, const ParamSet& defaults) {
  tinyxml2::XMLDocument doc;
  return parseScenario(xml::loadRoot(doc, path, "scenario"), path, defaults);
}

Scenario scenarioFromString(const std::string& text, const std::string& label, const ParamSet& defaults) {
  tinyxml2::XMLDocument doc;
  return parseScenario(xml::parseRoot(doc, text, label, "scenario"), label, defaults);
}

}  // namespace gs
