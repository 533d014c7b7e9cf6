#include "sweep/sweep.h"

#include <unistd.h>
#ifdef __GLIBC__
#include <malloc.h>
#endif

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <tinyxml2.h>

#include "core/progress.h"
#include "core/input_error.h"
#include "core/suggest.h"
#include "core/xml_util.h"
#include "sim/runner.h"
#include "sim/simulation.h"

namespace gs {

namespace {

using tinyxml2::XMLElement;

std::string dirOf(const std::string& path) {
  const auto pos = path.find_last_of('/');
  return pos == std::string::npos ? "." : path.substr(0, pos);
}

std::vector<std::string> splitWords(const std::string& s) {
  std::vector<std::string> out;
  std::istringstream is(s);
  std::string w;
  while (is >> w) out.push_back(w);
  return out;
}

std::string fmtNum(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

double rangedNumber(const std::string& name, const std::string& v, const std::string& file, int line,
                    double lo, double hi) {
  const double x = parseNumber(v, file, line, name);
  if (x < lo || x > hi) {
    std::ostringstream os;
    os << name << " out of range (got " << v << ", expected " << lo << " .. " << hi << ")";
    throw InputError(file, line, os.str());
  }
  return x;
}

int rangedInt(const std::string& name, const std::string& v, const std::string& file, int line, int lo,
              int hi) {
  const double x = parseNumber(v, file, line, name);
  if (x != std::floor(x) || x < lo || x > hi) {
    std::ostringstream os;
    os << name << " out of range (got " << v << ", expected an integer " << lo << " .. " << hi << ")";
    throw InputError(file, line, os.str());
  }
  return static_cast<int>(x);
}

Mode parseModeValue(const std::string& v, const std::string& file, int line) {
  if (v == "park") return Mode::Park;
  if (v == "work") return Mode::Work;
  if (v == "travel") return Mode::Travel;
  if (v == "creep") return Mode::Creep;
  throw InputError(file, line, "unknown mode (got \"" + v + "\", expected park, work, travel or creep)");
}

// Makes a surface custom (keeping its other numbers) before one of its numbers is replaced.
void makeCustom(SurfaceRef& s) { s.name = "custom"; }

// Checks that hold across fields (the parser checks them per element).
void checkConsistency(const Scenario& sc, const std::string& file, int line) {
  const TerrainSpec& t = sc.terrain;
  if ((t.type == TerrainType::Flat || t.type == TerrainType::Platform) && t.grade_percent != 0)
    throw InputError(file, line, std::string("grade_percent needs type slope or ramp (got type ") +
                                     toString(t.type) + ")");
  if (sc.output_dt_s < sc.timestep_s)
    throw InputError(file, line, "output_dt shorter than the timestep (got " + fmtNum(sc.output_dt_s) +
                                     ", expected >= " + fmtNum(sc.timestep_s) + ")");
  for (const ScheduleRow& r : sc.schedule.rows()) {
    if (r.t_s > sc.duration_s)
      throw InputError(file, line, "a schedule row lies past the duration (got t=" + fmtNum(r.t_s) +
                                       ", expected <= " + fmtNum(sc.duration_s) + ")");
    checkDraftChannels(r.in, file, line);
  }
}

const char* kScheduleChannels =
    "throttle, brake, inching, steer_deg, blade_force_N, gear, awd, mode, direction, diff_lock, "
    "divider_pos, pump_cmd_pct, motor_cmd_pct, front_load_Nm, load_speed_kmh, hill_start";

void applySchedule(Scenario& sc, const std::string& ch, const std::string& v, const std::string& file,
                   int line) {
  const std::string full = "schedule." + ch;
  std::function<void(OperatorInputs&)> f;
  auto num = [&](double lo, double hi) { return rangedNumber(full, v, file, line, lo, hi); };
  auto in = [&](int lo, int hi) { return rangedInt(full, v, file, line, lo, hi); };
  if (ch == "throttle") { const double x = num(0, 100); f = [x](OperatorInputs& o) { o.throttle_pct = x; }; }
  else if (ch == "brake") { const double x = num(0, 100); f = [x](OperatorInputs& o) { o.brake_pct = x; }; }
  else if (ch == "inching") { const double x = num(0, 100); f = [x](OperatorInputs& o) { o.inching_pct = x; }; }
  else if (ch == "steer_deg") { const double x = num(-25, 25); f = [x](OperatorInputs& o) { o.steer_deg = x; }; }
  else if (ch == "blade_force_N") { const double x = num(0, 5e5); f = [x](OperatorInputs& o) { o.blade_force_N = x; }; }
  else if (ch == "pump_cmd_pct") { const double x = num(-100, 100); f = [x](OperatorInputs& o) { o.pump_cmd_pct = x; }; }
  else if (ch == "motor_cmd_pct") { const double x = num(0, 100); f = [x](OperatorInputs& o) { o.motor_cmd_pct = x; }; }
  else if (ch == "load_speed_kmh") { const double x = num(0, 40); f = [x](OperatorInputs& o) { o.load_speed_kmh = x; }; }
  else if (ch == "front_load_Nm") { const double x = num(0, 1e5); f = [x](OperatorInputs& o) { o.front_load_Nm = x; }; }
  else if (ch == "gear") { const int x = parseGear(v, file, line, full); f = [x](OperatorInputs& o) { o.gear = x; }; }
  else if (ch == "awd") { const bool x = in(0, 1) == 1; f = [x](OperatorInputs& o) { o.awd = x; }; }
  else if (ch == "hill_start") { const bool x = in(0, 1) == 1; f = [x](OperatorInputs& o) { o.hill_start = x; }; }
  else if (ch == "diff_lock") { const bool x = in(0, 1) == 1; f = [x](OperatorInputs& o) { o.diff_lock = x; }; }
  else if (ch == "divider_pos") { const int x = in(0, 2); f = [x](OperatorInputs& o) { o.divider_pos = x; }; }
  else if (ch == "direction") {
    const int x = in(-1, 1);
    if (x == 0) throw InputError(file, line, "direction must be 1 or -1 (got 0)");
    f = [x](OperatorInputs& o) { o.direction = x; };
  } else if (ch == "mode") { const Mode m = parseModeValue(v, file, line); f = [m](OperatorInputs& o) { o.mode = m; }; }
  else {
    std::string words = kScheduleChannels;
    std::replace(words.begin(), words.end(), ',', ' ');
    throw InputError(file, line, "unknown schedule channel (got \"" + full + "\", expected schedule. + one of " +
                                     kScheduleChannels + didYouMean(ch, splitWords(words)) + ")");
  }
  Schedule out;
  for (ScheduleRow r : sc.schedule.rows()) {
    f(r.in);
    out.add(r);
  }
  sc.schedule = out;
}

const std::vector<std::string> kSummaryColumns = {
    "grade_percent", "surface", "surface_right", "hydraulics", "terrain", "duration_s", "steps",
    "distance_m", "displacement_x_m", "height_gained_m", "max_speed_kmh", "final_speed_kmh",
    "max_pressure_bar", "max_engine_speed_rpm", "min_engine_speed_rpm", "final_engine_speed_rpm",
    "final_x_m", "final_z_m", "final_front_share", "climbed", "rollback_m",
    // energy ledger (sim/energy_ledger.h)
    "fuel_l", "fuel_energy_kJ", "fuel_rate_mean_lph", "fuel_per_km_l", "fuel_per_drawbar_work_l_per_kNkm",
    "engine_work_kJ", "engine_energy_kJ", "engine_friction_kJ", "engine_heat_kJ", "mean_engine_power_kW",
    "hydraulic_energy_in_kJ", "hydraulic_energy_out_kJ", "hydraulic_efficiency", "pump_shaft_energy_kJ",
    "motor_shaft_energy_kJ", "hydraulic_stored_kJ", "heat_kJ", "drawbar_work_kJ", "loss_leakage_kJ",
    "loss_relief_kJ", "loss_charge_relief_kJ", "loss_makeup_kJ", "loss_flushing_kJ", "loss_divider_kJ",
    "loss_friction_kJ", "loss_hub_kJ"};
const std::vector<std::string> kMetricColumns = {
    "mean_speed_kmh", "mean_traction_front_N", "mean_traction_rear_N", "mean_traction_total_N",
    "mean_slip_front", "mean_slip_rear", "max_slip_front", "max_slip_rear", "sync_error",
    "max_blade_force_N", "max_draft_N", "pull_moving_N", "steady_draft_N", "steady_speed_kmh", "steady_slip_front",
    "steady_slip_rear"};

std::string cell(const nlohmann::json& j, const std::string& key) {
  if (!j.contains(key)) return "";
  const auto& v = j[key];
  if (v.is_boolean()) return v.get<bool>() ? "1" : "0";
  if (v.is_number_integer()) return std::to_string(v.get<long long>());
  if (v.is_number()) return fmtNum(v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

std::string readBytes(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) throw InputError(path, 0, "cannot read file");
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// FNV-1a, 64 bit, as 16 hex digits: a stable fingerprint of a file's bytes (not a security hash).
std::string fnv1a64(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
  return b;
}

// Who wrote a shard: the host and, under Slurm, the job, array task and restart count (a requeued
// task keeps its job id and counts up SLURM_RESTART_COUNT).
nlohmann::json shardWriter(const std::string& csvHash) {
  char host[256] = {0};
  gethostname(host, sizeof host - 1);
  nlohmann::json w = {{"host", host}, {"sweep_csv_fnv1a64", csvHash}};
  for (const char* v : {"SLURM_JOB_ID", "SLURM_ARRAY_JOB_ID", "SLURM_ARRAY_TASK_ID", "SLURM_RESTART_COUNT"})
    if (const char* e = std::getenv(v)) {
      std::string key = v;
      std::transform(key.begin(), key.end(), key.begin(), [](unsigned char c) { return std::tolower(c); });
      w[key] = e;
    }
  return w;
}

// A string field of shard.json, or "" when it is absent or not a string (an older or edited file).
std::string field(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

std::string describeWriter(const nlohmann::json& w) {
  auto get = [&](const char* k) { return field(w, k); };
  std::string s = get("slurm_array_job_id").empty() ? (get("slurm_job_id").empty() ? "" : "job " + get("slurm_job_id"))
                                                     : "job " + get("slurm_array_job_id") + "_" + get("slurm_array_task_id");
  if (!get("slurm_restart_count").empty() && get("slurm_restart_count") != "0") s += " restart " + get("slurm_restart_count");
  return (s.empty() ? "" : s + " on ") + get("host");
}

void writeText(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream f(tmp, std::ios::binary);
    if (!f) throw InputError(path, 0, "cannot write the output file");
    f << text;
  }
  std::rename(tmp.c_str(), path.c_str());
}

std::size_t rowIndex(const std::string& row, const std::string& file, int line) {
  const auto c = row.find(',');
  const std::string s = row.substr(0, c);
  char* end = nullptr;
  const unsigned long v = std::strtoul(s.c_str(), &end, 10);
  if (s.empty() || *end) throw InputError(file, line, "bad sweep row (got \"" + s + "\", expected a run index)");
  return v;
}

class MetricsObserver : public StepObserver {
 public:
  void onStep(const Simulation& sim) override { m.add(sim); }
  RunMetrics m;
};

}  // namespace

void RunMetrics::add(const Simulation& sim) {
  const Signals& s = sim.signals();
  if (n == 0) t_first = s.t_s;
  t_last = s.t_s;
  n += 1;
  sum_speed += s.vehicle_speed_kmh;
  const double tf = s.traction_N[FL] + s.traction_N[FR];
  const double tr = s.traction_N[RL_F] + s.traction_N[RL_B] + s.traction_N[RR_F] + s.traction_N[RR_B];
  sum_trac_f += tf;
  sum_trac_r += tr;
  const double sf = 0.5 * (s.slip[FL] + s.slip[FR]);
  const double sr = 0.25 * (s.slip[RL_F] + s.slip[RL_B] + s.slip[RR_F] + s.slip[RR_B]);
  sum_slip_f += sf;
  sum_slip_r += sr;
  max_slip_f = std::max(max_slip_f, std::fabs(sf));
  max_slip_r = std::max(max_slip_r, std::fabs(sr));
  // Front/rear synchronisation: mean front wheel speed against mean tandem wheel speed (same
  // rolling radius), relative to the rear, while the rear turns at all.
  const double wf = 0.5 * (s.wheel_speed_rpm[FL] + s.wheel_speed_rpm[FR]);
  const double wr = 0.25 * (s.wheel_speed_rpm[RL_F] + s.wheel_speed_rpm[RL_B] + s.wheel_speed_rpm[RR_F] +
                            s.wheel_speed_rpm[RR_B]);
  if (std::fabs(wr) > 2.0) {
    sum_sync_err += std::fabs(wf - wr) / std::fabs(wr);
    n_sync += 1;
  }
  max_demand = std::max(max_demand, s.in.blade_force_N);
  max_draft = std::max(max_draft, s.draft_force_N);
  if (s.vehicle_speed_kmh > 0.3) pull_moving = std::max(pull_moving, s.draft_force_N);
  if (steady_from_s < 0)
    steady_from_s = sim.scenario().duration_s - sim.scenario().params.get("loadcar.steady_window_s");
  if (s.t_s >= steady_from_s) {
    n_steady += 1;
    st_draft += s.draft_force_N;
    st_speed += s.vehicle_speed_kmh;
    st_slip_f += sf;
    st_slip_r += sr;
  }
}

nlohmann::json RunMetrics::json() const {
  nlohmann::json j;
  const double k = n > 0 ? 1.0 / n : 0.0;
  j["mean_speed_kmh"] = sum_speed * k;
  j["mean_traction_front_N"] = sum_trac_f * k;
  j["mean_traction_rear_N"] = sum_trac_r * k;
  j["mean_traction_total_N"] = (sum_trac_f + sum_trac_r) * k;
  j["mean_slip_front"] = sum_slip_f * k;
  j["mean_slip_rear"] = sum_slip_r * k;
  j["max_slip_front"] = max_slip_f;
  j["max_slip_rear"] = max_slip_r;
  j["sync_error"] = n_sync > 0 ? sum_sync_err / n_sync : 0.0;
  j["max_blade_force_N"] = max_demand;  // the demand (schedule), as before the draft was a reaction
  j["max_draft_N"] = max_draft;
  j["pull_moving_N"] = pull_moving;
  const double ks = n_steady > 0 ? 1.0 / n_steady : 0.0;
  j["steady_draft_N"] = st_draft * ks;
  j["steady_speed_kmh"] = st_speed * ks;
  j["steady_slip_front"] = st_slip_f * ks;
  j["steady_slip_rear"] = st_slip_r * ks;
  return j;
}

const std::vector<std::string>& knownOutputColumns() {
  static const std::vector<std::string> all = [] {
    std::vector<std::string> v = kSummaryColumns;
    v.insert(v.end(), kMetricColumns.begin(), kMetricColumns.end());
    return v;
  }();
  return all;
}

const std::vector<std::string>& defaultOutputColumns() {
  static const std::vector<std::string> d = {"climbed", "displacement_x_m", "max_speed_kmh",
                                             "final_speed_kmh", "mean_traction_front_N",
                                             "mean_traction_rear_N", "hydraulic_efficiency"};
  return d;
}

void applySubstitution(Scenario& sc, const std::string& name, const std::string& v,
                       const std::string& file, int line) {
  auto num = [&](double lo, double hi) { return rangedNumber(name, v, file, line, lo, hi); };
  TerrainSpec& t = sc.terrain;
  if (name.rfind("param:", 0) == 0) {
    sc.params.set(name.substr(6), v, file, line);
  } else if (name.rfind("schedule.", 0) == 0) {
    applySchedule(sc, name.substr(9), v, file, line);
  } else if (name == "terrain.type") {
    if (v == "flat") t.type = TerrainType::Flat;
    else if (v == "slope") t.type = TerrainType::Slope;
    else if (v == "ramp") t.type = TerrainType::Ramp;
    else if (v == "platform") t.type = TerrainType::Platform;
    else throw InputError(file, line, "unknown terrain type (got \"" + v + "\", expected flat, slope, ramp or platform)");
  } else if (name == "terrain.grade_percent") {
    t.grade_percent = num(-100, 100);
  } else if (name == "terrain.flat_m") {
    t.flat_m = num(0, 1e4);
  } else if (name == "terrain.slope_m") {
    t.slope_m = num(1, 1e4);
  } else if (name == "terrain.top_m") {
    t.top_m = num(1, 1e4);
  } else if (name == "terrain.surface") {
    t.left = surfaceFromParams(sc.params, v, file, line);
    if (!t.split) t.right = t.left;
  } else if (name == "terrain.surface_right") {
    t.right = surfaceFromParams(sc.params, v, file, line);
    t.split = true;
  } else if (name == "terrain.friction" || name == "terrain.rolling_resistance") {
    const bool mu = name == "terrain.friction";
    const double x = mu ? num(0.01, 2.0) : num(0, 0.5);
    makeCustom(t.left);
    (mu ? t.left.mu : t.left.rolling_resistance) = x;
    if (!t.split) t.right = t.left;
  } else if (name == "terrain.friction_right" || name == "terrain.rolling_resistance_right") {
    const bool mu = name == "terrain.friction_right";
    const double x = mu ? num(0.01, 2.0) : num(0, 0.5);
    makeCustom(t.right);
    (mu ? t.right.mu : t.right.rolling_resistance) = x;
    t.split = true;
  } else if (name == "initial.heading_deg") {
    sc.initial.heading_deg = num(-180, 180);
  } else if (name == "duration") {
    sc.duration_s = num(1e-3, 1e6);
  } else if (name == "timestep") {
    sc.timestep_s = num(1e-4, 0.005);
  } else if (name == "output_dt") {
    sc.output_dt_s = num(1e-4, 10.0);
  } else if (name == "hydraulics.config") {
    if (v == "none") sc.hydraulics = HydraulicsConfig::None;
    else if (v == "single_pump_divider") sc.hydraulics = HydraulicsConfig::SinglePumpDivider;
    else if (v == "dual_pump_pto") sc.hydraulics = HydraulicsConfig::DualPumpPto;
    else throw InputError(file, line, "unknown hydraulics config (got \"" + v + "\", expected single_pump_divider, dual_pump_pto or none)");
  } else if (name == "hydraulics.control") {
    if (v == "ecu") sc.hydraulics_control = HydraulicsControl::Ecu;
    else if (v == "manual") sc.hydraulics_control = HydraulicsControl::Manual;
    else throw InputError(file, line, "unknown hydraulics control (got \"" + v + "\", expected ecu or manual)");
  } else {
    const std::vector<std::string> fields = {
        "terrain.type", "terrain.grade_percent", "terrain.flat_m", "terrain.slope_m", "terrain.top_m",
        "terrain.surface", "terrain.surface_right", "terrain.friction", "terrain.rolling_resistance",
        "terrain.friction_right", "terrain.rolling_resistance_right", "initial.heading_deg", "duration",
        "timestep", "output_dt", "hydraulics.config", "hydraulics.control"};
    throw InputError(file, line, "unknown sweep field (got \"" + name +
                                     "\", expected param:NAME, schedule.CHANNEL, terrain.{type, grade_percent, "
                                     "flat_m, slope_m, top_m, surface, surface_right, friction, rolling_resistance, "
                                     "friction_right, rolling_resistance_right}, initial.heading_deg, duration, "
                                     "timestep, output_dt, hydraulics.config or hydraulics.control" +
                                     didYouMean(name, fields) + ")");
  }
}

namespace {

void requireKnownColumn(const std::string& c, const std::string& path, int line) {
  const auto& k = knownOutputColumns();
  if (std::find(k.begin(), k.end(), c) != k.end()) return;
  std::string l;
  for (const auto& s : k) l += (l.empty() ? "" : ", ") + s;
  throw InputError(path, line, "unknown output column (got \"" + c + "\", expected one of " + l +
                                   didYouMean(c, std::vector<std::string>(k.begin(), k.end())) + ")");
}

void parseBisect(const XMLElement* e, const std::string& path, SweepSpec& sp) {
  xml::allowOnly(e, {"name", "from", "to", "resolution", "pass"}, path);
  const int line = e->GetLineNum();
  SweepBisect& b = sp.bisect;
  b.line = line;
  b.name = xml::required(e, "name", path);
  b.from = parseNumber(xml::required(e, "from", path), path, line, "from");
  b.to = parseNumber(xml::required(e, "to", path), path, line, "to");
  b.resolution = parseNumber(xml::required(e, "resolution", path), path, line, "resolution");
  if (!(b.to > b.from) || !(b.resolution > 0))
    throw InputError(path, line, "bad bisection (got from=" + fmtNum(b.from) + " to=" + fmtNum(b.to) + " resolution=" +
                                     fmtNum(b.resolution) + ", expected from < to and resolution > 0)");
  if ((b.to - b.from) / b.resolution > 1e6)
    throw InputError(path, line, "resolution too fine (got " + fmtNum(b.resolution) + ", expected >= (to - from) / 1e6)");
  for (double x : {b.from, b.to}) {  // both ends must be valid values of the field
    Scenario probe = sp.base;
    applySubstitution(probe, b.name, fmtNum(x), path, line);
  }
  b.pass_text = xml::required(e, "pass", path);
  for (const std::string& w : splitWords(b.pass_text)) {
    SweepBisect::Condition c;
    const auto op = w.find_first_of("<>");
    c.column = w.substr(0, op);
    if (op != std::string::npos) {
      c.op = w[op];
      c.value = parseNumber(w.substr(op + 1), path, line, "pass");
    }
    requireKnownColumn(c.column, path, line);
    b.pass.push_back(c);
  }
  if (b.pass.empty()) throw InputError(path, line, "empty pass (expected at least one condition, e.g. pass=\"climbed\")");
}

bool passes(const SweepBisect& b, const nlohmann::json& j) {
  for (const SweepBisect::Condition& c : b.pass) {
    if (!j.contains(c.column)) return false;
    const auto& v = j[c.column];
    const double x = v.is_boolean() ? (v.get<bool>() ? 1.0 : 0.0) : v.is_number() ? v.get<double>() : NAN;
    if (c.op == 0 ? !(x != 0 && !std::isnan(x)) : c.op == '<' ? !(x < c.value) : !(x > c.value)) return false;
  }
  return true;
}

}  // namespace

SweepSpec loadSweep(const std::string& path, const std::string& modelsDir) {
  SweepSpec sp;
  sp.file = path;
  tinyxml2::XMLDocument doc;
  const XMLElement* root = xml::loadRoot(doc, path, "sweep");
  xml::allowOnly(root, {"name", "base", "timeseries"}, path);
  sp.name = xml::required(root, "name", path);
  if (sp.name.empty() || sp.name.find_first_of("/\\ \t\",") != std::string::npos)
    throw InputError(path, root->GetLineNum(), "name must be a non-empty word without spaces, quotes, commas or slashes (got \"" + sp.name + "\")");
  const std::string base = xml::required(root, "base", path);
  sp.base_path = !base.empty() && base[0] == '/' ? base : dirOf(path) + "/" + base;
  if (xml::hasAttr(root, "timeseries"))
    sp.timeseries = rangedInt("timeseries", root->Attribute("timeseries"), path, root->GetLineNum(), 0, 1) == 1;
  if (!isRegularFile(sp.base_path))
    throw InputError(path, root->GetLineNum(), "cannot read the base scenario (got \"" + base + "\")");
  sp.base = loadScenario(sp.base_path, modelsDir);

  std::set<std::string> seenVary, seenOut;
  for (const XMLElement* e = root->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string n = e->Name();
    const int line = e->GetLineNum();
    if (n == "vary") {
      xml::allowOnly(e, {"name", "values", "from", "to", "step"}, path);
      SweepVary v;
      v.name = xml::required(e, "name", path);
      v.line = line;
      if (!seenVary.insert(v.name).second) throw InputError(path, line, "duplicate <vary> (got \"" + v.name + "\" twice)");
      const bool list = xml::hasAttr(e, "values");
      const bool range = xml::hasAttr(e, "from") || xml::hasAttr(e, "to") || xml::hasAttr(e, "step");
      if (list == range) throw InputError(path, line, "give either values or from/to/step on <vary>");
      if (list) {
        v.values = splitWords(e->Attribute("values"));
        if (v.values.empty()) throw InputError(path, line, "empty values (expected at least one value)");
      } else {
        const double a = parseNumber(xml::required(e, "from", path), path, line, "from");
        const double b = parseNumber(xml::required(e, "to", path), path, line, "to");
        const double s = parseNumber(xml::required(e, "step", path), path, line, "step");
        if (!(s > 0) || b < a) throw InputError(path, line, "bad range (got from=" + fmtNum(a) + " to=" + fmtNum(b) + " step=" + fmtNum(s) + ", expected from <= to and step > 0)");
        const long cnt = static_cast<long>(std::floor((b - a) / s + 1e-9)) + 1;
        if (cnt > 100000) throw InputError(path, line, "range too long (got " + std::to_string(cnt) + " values, expected <= 100000)");
        for (long i = 0; i < cnt; ++i) v.values.push_back(fmtNum(a + i * s));
      }
      std::set<std::string> uniq;
      for (const std::string& x : v.values) {
        if (x.find_first_of(",\"") != std::string::npos) throw InputError(path, line, "values may not contain commas or quotes (got \"" + x + "\")");
        if (!uniq.insert(x).second) throw InputError(path, line, "duplicate value (got \"" + x + "\" twice)");
        // Every value is checked on its own here; combinations are checked by expandSweep.
        Scenario probe = sp.base;
        applySubstitution(probe, v.name, x, path, line);
      }
      sp.vary.push_back(std::move(v));
    } else if (n == "output") {
      xml::allowOnly(e, {"column"}, path);
      const std::string c = xml::required(e, "column", path);
      if (c == "wall_time_s" || c == "real_time_factor")
        throw InputError(path, line, "wall-time columns go to timing.csv, not sweep.csv (got \"" + c + "\")");
      requireKnownColumn(c, path, line);
      if (!seenOut.insert(c).second) throw InputError(path, line, "duplicate output column (got \"" + c + "\" twice)");
      sp.outputs.push_back(c);
    } else if (n == "bisect") {
      if (sp.bisect.active()) throw InputError(path, line, "duplicate <bisect> (expected at most one)");
      parseBisect(e, path, sp);
    } else {
      throw InputError(path, line, "unknown element (got <" + n + ">, expected vary, bisect or output)");
    }
  }
  if (sp.bisect.active() && seenVary.count(sp.bisect.name))
    throw InputError(path, sp.bisect.line, "the bisected field is also varied (got \"" + sp.bisect.name + "\")");
  if (sp.outputs.empty()) sp.outputs = defaultOutputColumns();
  return sp;
}

Scenario sweepScenario(const SweepSpec& sp, const SweepRun& run) {
  Scenario sc = sp.base;
  sc.name = run.name;
  // Parameters first (a surface preset or the mass may depend on them), then re-resolve the
  // base's preset surfaces against the new parameters, then the other fields in listed order.
  bool anyParam = false;
  for (std::size_t k = 0; k < sp.vary.size(); ++k) {
    if (sp.vary[k].name.rfind("param:", 0) == 0) {
      applySubstitution(sc, sp.vary[k].name, run.values[k], sp.file, sp.vary[k].line);
      anyParam = true;
    }
  }
  if (anyParam) {
    TerrainSpec& t = sc.terrain;
    if (t.left.name != "custom") t.left = surfaceFromParams(sc.params, t.left.name, sp.file, 1);
    if (t.right.name != "custom") t.right = surfaceFromParams(sc.params, t.right.name, sp.file, 1);
  }
  int lastLine = 1;
  for (std::size_t k = 0; k < sp.vary.size(); ++k) {
    lastLine = sp.vary[k].line;
    if (sp.vary[k].name.rfind("param:", 0) != 0)
      applySubstitution(sc, sp.vary[k].name, run.values[k], sp.file, sp.vary[k].line);
  }
  checkConsistency(sc, sp.file, lastLine);
  return sc;
}

std::vector<SweepRun> expandSweep(const SweepSpec& sp) {
  std::size_t total = 1;
  for (const SweepVary& v : sp.vary) {
    total *= v.values.size();
    if (total > kMaxSweepRuns)
      throw InputError(sp.file, v.line, "sweep too large (expected <= " + std::to_string(kMaxSweepRuns) + " runs; split it)");
  }
  const int width = std::max<int>(4, static_cast<int>(std::to_string(total - 1).size()));
  std::vector<SweepRun> runs;
  runs.reserve(total);
  std::vector<std::size_t> idx(sp.vary.size(), 0);
  for (std::size_t r = 0; r < total; ++r) {
    // Grid order: the last <vary> changes fastest.
    std::size_t rem = r;
    for (std::size_t k = sp.vary.size(); k-- > 0;) {
      idx[k] = rem % sp.vary[k].values.size();
      rem /= sp.vary[k].values.size();
    }
    SweepRun run;
    run.index = r;
    std::string nb = std::to_string(r);
    if (static_cast<int>(nb.size()) < width) nb.insert(0, width - nb.size(), '0');
    run.name = sp.name + "_" + nb;
    for (std::size_t k = 0; k < sp.vary.size(); ++k) run.values.push_back(sp.vary[k].values[idx[k]]);
    run.duration_s = sweepScenario(sp, run).duration_s;  // validates; the scenario itself is rebuilt when run
    runs.push_back(std::move(run));
  }
  return runs;
}

namespace {

std::string headerLine(const SweepSpec& sp) {
  std::string h = "run,name";
  for (const SweepVary& v : sp.vary) h += "," + v.name;
  if (sp.bisect.active()) h += "," + sp.bisect.name + "," + sp.bisect.name + "_fail,bisect_result,bisect_runs,bisect_failed";
  h += ",complete";
  for (const std::string& c : sp.outputs) h += "," + c;
  return h;
}

void progressBar(std::size_t done, std::size_t total, double elapsed) {
  char detail[48];
  std::snprintf(detail, sizeof detail, "%zu/%zu runs", done, total);
  drawProgress(total ? double(done) / total : 1.0, done ? elapsed * (total - done) / done : -1.0, detail);
}

struct RowResult {
  std::string row;
  double wall_s = 0, rtf = 0;
  bool failed = false;
  std::string error;
};

}  // namespace

SweepOutcome runSweep(const SweepSpec& sp, const std::vector<SweepRun>& all, const SweepOptions& opt) {
  if (opt.shards < 1 || opt.shard < 0 || opt.shard >= opt.shards)
    throw InputError("--shard", 0, "bad shard (got " + std::to_string(opt.shard) + "/" + std::to_string(opt.shards) + ", expected I/N with 0 <= I < N)");
  std::vector<const SweepRun*> mine;
  for (const SweepRun& r : all)
    if (static_cast<int>(r.index % opt.shards) == opt.shard) mine.push_back(&r);
  makeDirs(opt.out_dir);
  makeDirs(opt.out_dir + "/runs");
  // shard.json is written last and marks the shard complete. An earlier write's mark goes first,
  // so a task killed from here on leaves a shard that merge reports missing, not the earlier
  // results. The earlier writes of the same shard of the same inputs are kept: a requeued task
  // (or a repeated run) shows in the history, and merge reports it.
  const std::string metaPath = opt.out_dir + "/shard.json";
  const std::string inputs = fnv1a64(readBytes(sp.file) + '\0' + readBytes(sp.base_path));
  nlohmann::json writes = nlohmann::json::array();
  if (std::ifstream pf{metaPath}) {
    const nlohmann::json prev = nlohmann::json::parse(pf, nullptr, false);
    if (field(prev, "inputs_fnv1a64") == inputs && prev.contains("shard") && prev["shard"] == opt.shard &&
        prev.contains("shards") && prev["shards"] == opt.shards && prev.contains("writes") && prev["writes"].is_array())
      writes = prev["writes"];
  }
  std::remove(metaPath.c_str());

  std::vector<RowResult> res(mine.size());
  std::atomic<std::size_t> next{0}, done{0};
  std::mutex errMu;
  const char* env = std::getenv("GRADER_SIM_MODELS");
  const std::string modelsDir = !opt.models_dir.empty() ? opt.models_dir : env && *env ? env : GRADER_SIM_MODELS_DIR;
  auto worker = [&] {
    for (;;) {
      const std::size_t i = next.fetch_add(1);
      if (i >= mine.size()) return;
      const SweepRun& run = *mine[i];
      RowResult& rr = res[i];
      std::string row = std::to_string(run.index) + "," + run.name;
      for (const std::string& v : run.values) row += "," + v;
      const auto t0 = std::chrono::steady_clock::now();
      nlohmann::json j;
      // One simulation: the run's scenario, with the bisected field at `x` when there is one.
      auto simulate = [&](const std::string& outDir, const std::string* x) {
        MetricsObserver mo;
        RunOptions ro;
        ro.out_dir = outDir;
        ro.write_csv = sp.timeseries;
        ro.observers.push_back(&mo);
        Scenario sc = sweepScenario(sp, run);
        if (x) applySubstitution(sc, sp.bisect.name, *x, sp.file, sp.bisect.line);
        nlohmann::json out = runScenario(sc, modelsDir, ro);
        out.update(mo.m.json());
        return out;
      };
      try {
        if (!sp.bisect.active()) {
          j = simulate(opt.out_dir + "/runs/" + run.name, nullptr);
        } else {
          const SweepBisect& b = sp.bisect;
          int nRuns = 0, nFailed = 0;
          std::map<double, nlohmann::json> tried;
          auto ok = [&](double x) {
            const std::string v = fmtNum(x);
            nlohmann::json r;
            try {
              r = simulate(opt.out_dir + "/runs/" + run.name + "/" + b.name + "=" + v, &v);
            } catch (const SimulationError&) {
              r = {{"complete", false}};  // a run that diverges does not pass (counted)
              ++nFailed;
            }
            ++nRuns;
            tried[x] = r;
            return passes(b, r);
          };
          double lo = b.from, hi = b.to;
          std::string result = "ok";
          if (!ok(lo)) { result = "none"; hi = lo; }
          else if (ok(hi)) { result = "lower_bound"; lo = hi; }
          else {
            while (hi - lo > b.resolution * (1 + 1e-9)) {
              const double mid = 0.5 * (lo + hi);
              (ok(mid) ? lo : hi) = mid;
            }
          }
          j = tried[lo];
          row += "," + (result == "none" ? std::string() : fmtNum(lo)) + "," +
                 (result == "lower_bound" ? std::string() : fmtNum(hi)) + "," + result + "," + std::to_string(nRuns) + "," + std::to_string(nFailed);
        }
      } catch (const std::exception& e) {
        if (sp.bisect.active() && std::count(row.begin(), row.end(), ',') == 1 + long(run.values.size())) row += ",,,error,0,0";
        rr.failed = true;
        rr.error = e.what();
        std::lock_guard<std::mutex> lk(errMu);
        std::fprintf(stderr, "%s%s: %s\n", opt.progress && isatty(STDERR_FILENO) ? "\n" : "", run.name.c_str(), e.what());
      }
      rr.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      rr.rtf = rr.wall_s > 0 ? run.duration_s / rr.wall_s : 0;
      row += rr.failed ? ",0" : ",1";
      for (const std::string& c : sp.outputs) row += "," + (rr.failed ? std::string() : cell(j, c));
      rr.row = row;
#ifdef __GLIBC__
      // Each run compiles and frees a whole model; glibc keeps the freed pages (tools/soak.cpp
      // measured the RSS creeping ~2 MiB per run with a flat heap). Give them back.
      malloc_trim(0);
#endif
      done.fetch_add(1);
    }
  };
  const auto t0 = std::chrono::steady_clock::now();
  const int nThreads = std::max(1, std::min<int>(opt.jobs, static_cast<int>(std::max<std::size_t>(1, mine.size()))));
  std::vector<std::thread> threads;
  for (int k = 0; k < nThreads; ++k) threads.emplace_back(worker);
  const bool tty = opt.progress && !opt.quiet && isatty(STDERR_FILENO);
  if (tty) {
    while (done.load() < mine.size()) {
      progressBar(done.load(), mine.size(), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    progressBar(mine.size(), mine.size(), 0);
    std::fprintf(stderr, "\n");
  }
  for (std::thread& t : threads) t.join();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const std::string header = headerLine(sp);
  std::string csv = header + "\n", timing = "run,name,wall_time_s,real_time_factor\n";
  SweepOutcome out;
  out.runs_total = all.size();
  out.runs_done = mine.size();
  out.wall_s = wall;
  for (std::size_t i = 0; i < mine.size(); ++i) {
    csv += res[i].row + "\n";
    char b[128];
    std::snprintf(b, sizeof b, "%zu,%s,%.4f,%.3f\n", mine[i]->index, mine[i]->name.c_str(), res[i].wall_s, res[i].rtf);
    timing += b;
    out.runs_failed += res[i].failed;
    out.run_wall_sum_s += res[i].wall_s;
  }
  writeText(opt.out_dir + "/sweep.csv", csv);
  writeText(opt.out_dir + "/timing.csv", timing);
  const std::string csvHash = fnv1a64(csv);
  writes.push_back(shardWriter(csvHash));
  nlohmann::json meta = {{"sweep", sp.name}, {"file", sp.file}, {"runs", all.size()},
                         {"shard", opt.shard}, {"shards", opt.shards}, {"header", header},
                         {"inputs_fnv1a64", inputs}, {"sweep_csv_fnv1a64", csvHash}, {"writes", writes}};
  nlohmann::json tj = {{"jobs", nThreads}, {"runs", mine.size()}, {"wall_s", wall},
                       {"runs_per_min", wall > 0 ? 60.0 * mine.size() / wall : 0.0},
                       {"failed", out.runs_failed}};
  writeText(opt.out_dir + "/timing.json", tj.dump(2) + "\n");
  writeText(metaPath, meta.dump(2) + "\n");
  return out;
}

std::vector<std::string> mergeSweeps(const std::vector<std::string>& dirs, const std::string& outDir) {
  if (dirs.empty()) throw InputError("merge", 0, "no shard directories given");
  std::vector<std::string> warnings;
  std::string name, header, inputs;
  long total = -1, shards = -1;
  std::set<long> seenShards;
  std::map<std::size_t, std::string> rows, timingRows;
  for (const std::string& d : dirs) {
    const std::string mp = d + "/shard.json";
    std::ifstream f(mp);
    if (!f) throw InputError(mp, 0, "cannot read file (the shard did not finish, or " + d + " is not a sweep output directory)");
    nlohmann::json m;
    try {
      f >> m;
    } catch (const std::exception& e) {
      throw InputError(mp, 1, std::string("malformed shard.json (") + e.what() + ")");
    }
    if (!m.contains("sweep") || !m.contains("runs") || !m.contains("shard") || !m.contains("shards") || !m.contains("header"))
      throw InputError(mp, 1, "malformed shard.json (expected sweep, runs, shard, shards, header)");
    if (total < 0) {
      name = m["sweep"];
      header = m["header"];
      total = m["runs"];
      shards = m["shards"];
    } else if (m["sweep"] != name || m["header"] != header || m["runs"] != total || m["shards"] != shards) {
      throw InputError(mp, 1, "shard of a different sweep (got " + m["sweep"].get<std::string>() + " with " +
                                  std::to_string(m["runs"].get<long>()) + " runs in " + std::to_string(m["shards"].get<long>()) +
                                  " shards, expected " + name + " with " + std::to_string(total) + " runs in " + std::to_string(shards) + ")");
    }
    const long sh = m["shard"];
    if (!seenShards.insert(sh).second) throw InputError(mp, 1, "shard given twice (got shard " + std::to_string(sh) + " again)");
    // Shards of one sweep come from the same sweep file and base scenario (older shard.json files
    // carry no fingerprint and are not compared).
    const std::string in = field(m, "inputs_fnv1a64");
    if (inputs.empty()) inputs = in;
    else if (!in.empty() && in != inputs)
      throw InputError(mp, 1, "shard of a different sweep (got inputs " + in + ", expected " + inputs +
                                  ": the sweep file or its base scenario changed between shards; re-run shard " + std::to_string(sh) + ")");
    const std::string csvBytes = readBytes(d + "/sweep.csv"), csvHash = field(m, "sweep_csv_fnv1a64");
    if (!csvHash.empty() && csvHash != fnv1a64(csvBytes))
      throw InputError(d + "/sweep.csv", 0, "does not match its shard.json (got fnv1a64 " + fnv1a64(csvBytes) + ", expected " +
                                                csvHash + ": written by two tasks at once? re-run shard " + std::to_string(sh) + ")");
    // A shard written more than once (a requeued task, a re-run): harmless when every write gave
    // the same rows (runs are deterministic), reported either way.
    if (m.contains("writes") && m["writes"].is_array() && m["writes"].size() > 1) {
      std::set<std::string> results;
      std::string who;
      for (const auto& w : m["writes"]) {
        results.insert(field(w, "sweep_csv_fnv1a64"));
        who += (who.empty() ? "" : ", then ") + describeWriter(w);
      }
      const std::string what = "shard " + std::to_string(sh) + " written " + std::to_string(m["writes"].size()) + " times (" + who + ")";
      if (results.size() > 1)
        throw InputError(mp, 1, what + " with different results (got " + std::to_string(results.size()) +
                                    " different sweep.csv, expected 1); re-run shard " + std::to_string(sh) + " once");
      warnings.push_back(d + ": " + what + ": a requeued or repeated task; every write gave the same rows");
    }
    std::vector<std::string> lines;
    std::istringstream ls(csvBytes);
    for (std::string l; std::getline(ls, l);) lines.push_back(l);
    if (lines.empty() || lines[0] != header) throw InputError(d + "/sweep.csv", 1, "header differs from shard.json");
    for (std::size_t i = 1; i < lines.size(); ++i) {
      const std::size_t k = rowIndex(lines[i], d + "/sweep.csv", int(i + 1));
      if (long(k) >= total || long(k % shards) != sh || !rows.emplace(k, lines[i]).second)
        throw InputError(d + "/sweep.csv", int(i + 1), "run index not in this shard (got " + std::to_string(k) + ")");
    }
    std::ifstream tf(d + "/timing.csv");
    if (tf) {
      std::string l;
      std::getline(tf, l);
      while (std::getline(tf, l))
        if (!l.empty()) timingRows.emplace(rowIndex(l, d + "/timing.csv", 0), l);
    }
  }
  if (long(rows.size()) != total) {
    // Comma separated, as Slurm's --array takes them: the indices to submit again.
    std::string missing;
    for (long s = 0; s < shards; ++s)
      if (!seenShards.count(s)) missing += (missing.empty() ? "" : ",") + std::to_string(s);
    throw InputError(dirs[0], 0, "incomplete merge (got " + std::to_string(rows.size()) + " runs, expected " +
                                     std::to_string(total) + (missing.empty() ? "" : "; missing shards " + missing) + ")");
  }
  makeDirs(outDir);
  std::string csv = header + "\n", timing = "run,name,wall_time_s,real_time_factor\n";
  for (const auto& kv : rows) csv += kv.second + "\n";
  for (const auto& kv : timingRows) timing += kv.second + "\n";
  writeText(outDir + "/sweep.csv", csv);
  writeText(outDir + "/timing.csv", timing);
  nlohmann::json meta = {{"sweep", name}, {"runs", total}, {"shard", 0}, {"shards", 1}, {"header", header},
                         {"merged_from", dirs}};
  if (!inputs.empty()) meta["inputs_fnv1a64"] = inputs;
  writeText(outDir + "/shard.json", meta.dump(2) + "\n");
  return warnings;
}

}  // namespace gs
