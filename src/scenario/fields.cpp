#include "scenario/fields.h"

#include "core/suggest.h"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/input_error.h"

namespace gs {

namespace {

std::string fmtNum(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

Mode parseMode(const std::string& v, const std::string& file, int line) {
  if (v == "park") return Mode::Park;
  if (v == "work") return Mode::Work;
  if (v == "travel") return Mode::Travel;
  if (v == "creep") return Mode::Creep;
  throw InputError(file, line, "unknown mode (got \"" + v + "\", expected park, work, travel or creep)");
}

// A custom surface's number: the surface turns custom, keeping its other numbers; the left
// surface is both tracks' until a right one is given.
void setSurfaceNumber(TerrainSpec& t, bool right, double SurfaceRef::*field, double x) {
  SurfaceRef& s = right ? t.right : t.left;
  s.name = "custom";
  s.*field = x;
  if (right) t.split = true;
  else if (!t.split) t.right = t.left;
}

using S = const std::string&;

}  // namespace

double parseRanged(S what, S v, S file, int line, double lo, double hi) {
  const double x = parseNumber(v, file, line, what);
  if (x < lo || x > hi) {
    std::ostringstream os;
    os << what << " out of range (got " << v << ", expected " << lo << " .. " << hi << ")";
    throw InputError(file, line, os.str());
  }
  return x;
}

int parseRangedInt(S what, S v, S file, int line, int lo, int hi) {
  const double x = parseNumber(v, file, line, what);
  if (x != std::floor(x) || x < lo || x > hi) {
    std::ostringstream os;
    os << what << " out of range (got " << v << ", expected an integer " << lo << " .. " << hi << ")";
    throw InputError(file, line, os.str());
  }
  return static_cast<int>(x);
}

const std::vector<ScheduleChannel>& scheduleChannels() {
#define NUM(name, lo, hi, field) \
  {name, [](OperatorInputs& o, S v, S f, int l, S w) { o.field = parseRanged(w, v, f, l, lo, hi); }}
#define FLAG(name, field) \
  {name, [](OperatorInputs& o, S v, S f, int l, S w) { o.field = parseRangedInt(w, v, f, l, 0, 1) == 1; }}
  static const std::vector<ScheduleChannel> ch = {
      NUM("throttle", 0, 100, throttle_pct),
      NUM("brake", 0, 100, brake_pct),
      NUM("inching", 0, 100, inching_pct),
      NUM("steer_deg", -kArticulationMaxDeg, kArticulationMaxDeg, steer_deg),
      NUM("blade_force_N", 0, 5e5, blade_force_N),
      {"gear", [](OperatorInputs& o, S v, S f, int l, S w) { o.gear = parseGear(v, f, l, w); }},
      FLAG("awd", awd),
      {"mode", [](OperatorInputs& o, S v, S f, int l, S) { o.mode = parseMode(v, f, l); }},
      {"direction",
       [](OperatorInputs& o, S v, S f, int l, S w) {
         const int dir = parseRangedInt(w, v, f, l, -1, 1);
         if (dir == 0) throw InputError(f, l, "direction must be 1 or -1 (got 0)");
         o.direction = dir;
       }},
      FLAG("diff_lock", diff_lock),
      {"divider_pos", [](OperatorInputs& o, S v, S f, int l, S w) { o.divider_pos = parseRangedInt(w, v, f, l, 0, 2); }},
      NUM("pump_cmd_pct", -100, 100, pump_cmd_pct),
      NUM("motor_cmd_pct", 0, 100, motor_cmd_pct),
      NUM("front_load_Nm", 0, 1e5, front_load_Nm),
      NUM("load_speed_kmh", 0, 40, load_speed_kmh),
      FLAG("hill_start", hill_start),
      NUM("wheel_steer_deg", -kWheelSteerMaxDeg, kWheelSteerMaxDeg, wheel_steer_deg),
      NUM("lean_deg", -kLeanMaxDeg, kLeanMaxDeg, lean_deg),
  };
#undef NUM
#undef FLAG
  return ch;
}

const ScheduleChannel* findScheduleChannel(const std::string& name) {
  for (const ScheduleChannel& c : scheduleChannels())
    if (name == c.name) return &c;
  return nullptr;
}

const std::vector<ScenarioField>& scenarioFields() {
#define NUM(name, lo, hi, field) \
  {name, [](Scenario& sc, S v, S f, int l, S w) { sc.field = parseRanged(w, v, f, l, lo, hi); }}
#define SURFACE_NUM(name, right, field, range)                                                  \
  {name, [](Scenario& sc, S v, S f, int l, S w) {                                                 \
     setSurfaceNumber(sc.terrain, right, &SurfaceRef::field, parseRanged(w, v, f, l, range.lo, range.hi)); \
   }}
  static const std::vector<ScenarioField> fields = {
      {"terrain.type",
       [](Scenario& sc, S v, S f, int l, S) {
         TerrainType& t = sc.terrain.type;
         if (v == "flat") t = TerrainType::Flat;
         else if (v == "slope") t = TerrainType::Slope;
         else if (v == "ramp") t = TerrainType::Ramp;
         else if (v == "platform") t = TerrainType::Platform;
         else if (v == "profile") t = TerrainType::Profile;
         else throw InputError(f, l, "unknown terrain type (got \"" + v + "\", expected flat, slope, ramp, profile or platform)");
       }},
      NUM("terrain.grade_percent", -kMaxGradePercent, kMaxGradePercent, terrain.grade_percent),
      NUM("terrain.flat_m", 0, 1e4, terrain.flat_m),
      NUM("terrain.slope_m", 1, 1e4, terrain.slope_m),
      NUM("terrain.top_m", 1, 1e4, terrain.top_m),
      {"terrain.surface",
       [](Scenario& sc, S v, S f, int l, S) {
         TerrainSpec& t = sc.terrain;
         t.left = surfaceFromParams(sc.params, v, f, l);
         if (!t.split) t.right = t.left;
       }},
      {"terrain.surface_right",
       [](Scenario& sc, S v, S f, int l, S) {
         sc.terrain.right = surfaceFromParams(sc.params, v, f, l);
         sc.terrain.split = true;
       }},
      SURFACE_NUM("terrain.friction", false, mu, kFrictionRange),
      SURFACE_NUM("terrain.rolling_resistance", false, rolling_resistance, kRollingResistanceRange),
      SURFACE_NUM("terrain.friction_right", true, mu, kFrictionRange),
      SURFACE_NUM("terrain.rolling_resistance_right", true, rolling_resistance, kRollingResistanceRange),
      NUM("initial.heading_deg", -180, 180, initial.heading_deg),
      NUM("duration", 1e-3, 1e6, duration_s),
      NUM("timestep", 1e-4, 0.005, timestep_s),
      // Not below the timestep either: checkConsistency (the parser checks it as it reads).
      NUM("output_dt", 1e-4, 10.0, output_dt_s),
      {"hydraulics.config",
       [](Scenario& sc, S v, S f, int l, S) {
         if (v == "none") sc.hydraulics = HydraulicsConfig::None;
         else if (v == "single_pump_divider") sc.hydraulics = HydraulicsConfig::SinglePumpDivider;
         else if (v == "dual_pump_pto") sc.hydraulics = HydraulicsConfig::DualPumpPto;
         else throw InputError(f, l, "unknown hydraulics config (got \"" + v + "\", expected single_pump_divider, dual_pump_pto or none" +
                                         didYouMean(v, {"single_pump_divider", "dual_pump_pto", "none"}) + ")");
       }},
      {"hydraulics.control",
       [](Scenario& sc, S v, S f, int l, S) {
         if (v == "ecu") sc.hydraulics_control = HydraulicsControl::Ecu;
         else if (v == "manual") sc.hydraulics_control = HydraulicsControl::Manual;
         else throw InputError(f, l, "unknown hydraulics control (got \"" + v + "\", expected ecu or manual)");
       }},
  };
#undef NUM
#undef SURFACE_NUM
  return fields;
}

const ScenarioField* findScenarioField(const std::string& name) {
  for (const ScenarioField& c : scenarioFields())
    if (name == c.name) return &c;
  return nullptr;
}

void checkGrade(const TerrainSpec& t, const std::string& file, int line) {
  if ((t.type == TerrainType::Flat || t.type == TerrainType::Platform) && t.grade_percent != 0)
    throw InputError(file, line, std::string("grade_percent needs type slope or ramp (got type ") +
                                     toString(t.type) + ")");
}

void checkName(const std::string& name, const std::string& extra, const std::string& file, int line) {
  bool bad = name.empty() || name.find("..") != std::string::npos || name.find_first_of("/\\ \t\"'" + extra) != std::string::npos;
  for (unsigned char c : name) bad = bad || c < 0x20 || c == 0x7f;
  if (bad)
    throw InputError(file, line, "name must be a non-empty word without spaces, control bytes, quotes, slashes or \"..\"" +
                                     std::string(extra.empty() ? "" : " or \"" + extra + "\"") + " (got \"" + name + "\")");
}

void checkTimeMultiples(const Scenario& sc, const std::string& file, int line) {
  const double dt = sc.timestep_s;
  auto check = [&](const char* what, double x) {
    const double k = x / dt, n = std::round(k);
    if (n >= 1 && std::fabs(k - n) <= 1e-9 * n) return;
    const double below = std::max(1.0, std::floor(k + 1e-9)) * dt, above = std::ceil(k - 1e-9) * dt;
    throw InputError(file, line, std::string(what) + " is not a whole multiple of the timestep (got " + fmtNum(x) +
                                     " with timestep " + fmtNum(dt) + ", expected e.g. " + fmtNum(below) +
                                     (above != below ? " or " + fmtNum(above) : std::string()) + ")");
  };
  check("duration", sc.duration_s);
  check("output_dt", sc.output_dt_s);
}

void checkConsistency(const Scenario& sc, const std::string& file, int line, bool rowsWithinDuration) {
  checkGrade(sc.terrain, file, line);
  if (sc.output_dt_s < sc.timestep_s)
    throw InputError(file, line, "output_dt shorter than the timestep (got " + fmtNum(sc.output_dt_s) +
                                     ", expected >= " + fmtNum(sc.timestep_s) + ")");
  checkTimeMultiples(sc, file, line);
  for (const ScheduleRow& r : sc.schedule.rows()) {
    if (rowsWithinDuration && r.t_s > sc.duration_s)
      throw InputError(file, line, "a schedule row lies past the duration (got t=" + fmtNum(r.t_s) +
                                       ", expected <= " + fmtNum(sc.duration_s) + ")");
    checkDraftChannels(r.in, file, line);
  }
}

}  // namespace gs
