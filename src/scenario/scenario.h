#pragma once
// A scenario file (docs/design.md section 4): terrain, hydraulic configuration, parameter overrides and
// the operator's input schedule. Parsing is strict: any unknown element, attribute or bad value is
// an InputError naming file and line.
#include <memory>
#include <string>
#include <vector>

#include "core/params.h"
#include "scenario/road_profile.h"
#include "scenario/schedule.h"

namespace gs {

enum class TerrainType { Flat, Slope, Ramp, Platform, Profile };

struct SurfaceRef {
  std::string name;          // preset name, or "custom" when numbers were given
  double mu = 0, rolling_resistance = 0, slip_peak = 0, slide_ratio = 0;
};

// A rigid block on the terrain (a bump, a kerb), top face at height_m above the terrain under it.
struct Obstacle {
  double x_m = 0, y_m = 0, length_m = 1, width_m = 1, height_m = 0.1;
};

struct TerrainSpec {
  TerrainType type = TerrainType::Flat;
  double grade_percent = 0;      // slope and ramp; terrain rises along +x
  double flat_m = 20;            // ramp: flat run before the slope starts (from the tandem centre)
  double slope_m = 30;           // ramp: horizontal length of the slope
  double top_m = 50;             // ramp: flat top after the slope, then down at the same grade
  SurfaceRef left;               // the surface (left wheel track when split)
  SurfaceRef right;              // right wheel track (same as left unless split-mu)
  bool split = false;
  std::vector<Obstacle> obstacles;
  std::vector<ProfilePoint> points;  // profile: the road's (x, z) points, sorted by x
  // Ramp and profile: the smoothed road (road_profile.h), built by buildRoadProfile from the
  // fields above and terrain.vertical_curve_radius_m; null for the other types.
  std::shared_ptr<const RoadProfile> road;
};

// (Re)builds t.road from t's fields (a sweep may have changed them since parsing). Throws
// InputError(file, line of the offending point) for a profile the terrain cannot hold.
void buildRoadProfile(TerrainSpec& t, const ParamSet& p, const std::string& file);

// Where the machine starts: heading of its forward axis from +x [deg], on the terrain at x = 0.
struct InitialState {
  double heading_deg = 0;
};

enum class HydraulicsConfig { None, SinglePumpDivider, DualPumpPto };
// ecu: the AWD controller commands pump and motors; manual: the schedule does (pump_cmd_pct,
// motor_cmd_pct), as on the thesis' platform rig.
enum class HydraulicsControl { Ecu, Manual };
const char* toString(HydraulicsConfig c);
const char* toString(TerrainType t);

struct Scenario {
  std::string file;              // path it was read from
  std::string name;
  double duration_s = 0;
  double timestep_s = 0.002;
  double output_dt_s = 0.01;
  TerrainSpec terrain;
  InitialState initial;
  HydraulicsConfig hydraulics = HydraulicsConfig::None;
  HydraulicsControl hydraulics_control = HydraulicsControl::Ecu;
  ParamSet params;               // defaults from models/params plus the scenario's overrides
  Schedule schedule;
  std::vector<std::string> settings;  // command-line what-ifs applied after the file (NAME=VALUE)
};

// Reads and validates a scenario. `modelsDir` holds params/*.xml (defaults) and grader.xml.
Scenario loadScenario(const std::string& path, const std::string& modelsDir);
// The same on already loaded defaults (loadDefaultParams).
Scenario loadScenario(const std::string& path, const ParamSet& defaults);
// The same from XML text in memory; `label` names it in messages ("<string>"); a relative
// <params file> is read from the working directory.
Scenario scenarioFromString(const std::string& text, const std::string& label, const ParamSet& defaults);
// The defaults alone (for `grader-sim params` without a scenario).
ParamSet loadDefaultParams(const std::string& modelsDir);
// A schedule state may demand a fixed draft (blade_force_N) or a load car (load_speed_kmh), not
// both; InputError naming file:line otherwise.
void checkDraftChannels(const OperatorInputs& in, const std::string& file, int line);
// A gear as a number (-3..6: sign = direction, 0 neutral) or as the HUD writes it (F1..F6, N,
// R1..R3, any case); `what` names the attribute in the error.
int parseGear(const std::string& v, const std::string& file, int line, const std::string& what);
// Resolves a surface preset by name from the parameter set; InputError if unknown.
SurfaceRef surfaceFromParams(const ParamSet& p, const std::string& name, const std::string& file,
                             int line);

}  // namespace gs
