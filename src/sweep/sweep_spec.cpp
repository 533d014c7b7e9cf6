// Sweep files: <vary>, <bisect> and <output> parsed and checked, the grid expanded, each run's
// scenario built from the base by the scenario field table (scenario/fields.h).
#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/files.h"
#include "core/input_error.h"
#include "core/suggest.h"
#include "core/xml_util.h"
#include "scenario/fields.h"
#include "sweep/sweep.h"
#include "sweep/sweep_common.h"

namespace gs {

using namespace sweep_detail;

namespace {

using tinyxml2::XMLElement;

const std::vector<std::string> kSummaryColumns = {
    "grade_percent", "surface", "surface_right", "hydraulics", "terrain", "duration_s", "steps",
    "distance_m", "displacement_x_m", "height_gained_m", "max_speed_kmh", "final_speed_kmh",
    "max_pressure_bar", "max_engine_speed_rpm", "min_engine_speed_rpm", "final_engine_speed_rpm",
    "final_x_m", "final_z_m", "final_front_share", "climbed", "rollback_m",
    // energy ledger (sim/energy_ledger.h)
    "fuel_l", "fuel_energy_kJ", "fuel_rate_mean_lph", "fuel_per_km_l", "fuel_per_drawbar_work_l_per_kNkm",
    "engine_work_kJ", "engine_energy_kJ", "engine_friction_kJ", "engine_heat_kJ", "mean_engine_power_kW",
    "hydraulic_energy_in_kJ", "hydraulic_energy_out_kJ", "hydraulic_energy_supplied_kJ",
    "hydraulic_energy_delivered_kJ", "hydraulic_efficiency", "pump_shaft_energy_kJ",
    "motor_shaft_energy_kJ", "hydraulic_stored_kJ", "heat_kJ", "drawbar_work_kJ", "loss_leakage_kJ",
    "loss_relief_kJ", "loss_charge_relief_kJ", "loss_makeup_kJ", "loss_flushing_kJ", "loss_divider_kJ",
    "loss_friction_kJ", "loss_hub_kJ"};
const std::vector<std::string> kMetricColumns = {
    "mean_speed_kmh", "mean_traction_front_N", "mean_traction_rear_N", "mean_traction_total_N",
    "mean_slip_front", "mean_slip_rear", "max_slip_front", "max_slip_rear", "sync_error",
    "max_blade_force_N", "max_draft_N", "pull_moving_N", "steady_draft_N", "steady_speed_kmh", "steady_slip_front",
    "steady_slip_rear"};

}  // namespace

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

namespace {

// A schedule channel on every row of the schedule.
void applySchedule(Scenario& sc, const std::string& ch, const std::string& v, const std::string& file, int line) {
  const std::string full = "schedule." + ch;
  const ScheduleChannel* c = findScheduleChannel(ch);
  if (!c) {
    std::string list;
    std::vector<std::string> names;
    for (const ScheduleChannel& s : scheduleChannels()) {
      list += (list.empty() ? "" : ", ") + std::string(s.name);
      names.push_back(s.name);
    }
    throw InputError(file, line, "unknown schedule channel (got \"" + full + "\", expected schedule. + one of " + list +
                                     didYouMean(ch, names) + ")");
  }
  Schedule out;
  for (ScheduleRow r : sc.schedule.rows()) {
    c->set(r.in, v, file, line, full);
    out.add(r);
  }
  sc.schedule = out;
}

}  // namespace

void applySubstitution(Scenario& sc, const std::string& name, const std::string& v, const std::string& file,
                       int line) {
  if (name.rfind("param:", 0) == 0) {
    sc.params.set(name.substr(6), v, file, line);
  } else if (name.rfind("schedule.", 0) == 0) {
    applySchedule(sc, name.substr(9), v, file, line);
  } else if (const ScenarioField* f = findScenarioField(name)) {
    f->set(sc, v, file, line, name);
  } else {
    std::vector<std::string> fields;
    for (const ScenarioField& sf : scenarioFields()) fields.push_back(sf.name);
    if (file == "--set")  // a parameter by its own name too
      for (const auto& kv : sc.params.all()) fields.push_back(kv.first);
    throw InputError(file, line, (file == "--set" ? std::string("unknown parameter or field (got \"") : std::string("unknown sweep field (got \"")) + name +
                                     "\", expected scenario (files), param:NAME, schedule.CHANNEL, terrain.{type, grade_percent, "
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

}  // namespace

SweepSpec loadSweep(const std::string& path, const std::string& modelsDir) {
  SweepSpec sp;
  sp.file = path;
  tinyxml2::XMLDocument doc;
  const XMLElement* root = xml::loadRoot(doc, path, "sweep");
  xml::allowOnly(root, {"name", "base", "timeseries"}, path);
  sp.name = xml::required(root, "name", path);
  checkName(sp.name, ",", path, root->GetLineNum());
  auto resolve = [&](const std::string& f) { return !f.empty() && f[0] == '/' ? f : dirOf(path) + "/" + f; };
  // A <vary name="scenario"> gives each run its own scenario file, and the base is optional.
  const XMLElement* scenarioVary = nullptr;
  for (const XMLElement* e = root->FirstChildElement("vary"); e; e = e->NextSiblingElement("vary"))
    if (e->Attribute("name") && std::string(e->Attribute("name")) == "scenario") scenarioVary = e;
  std::string base;
  if (scenarioVary && !xml::hasAttr(root, "base")) {
    const std::vector<std::string> files = splitWords(scenarioVary->Attribute("values") ? scenarioVary->Attribute("values") : "");
    if (files.empty()) throw InputError(path, scenarioVary->GetLineNum(), "empty values (expected scenario files)");
    base = files[0];
  } else {
    base = xml::required(root, "base", path);
  }
  sp.base_path = resolve(base);
  if (xml::hasAttr(root, "timeseries"))
    sp.timeseries = parseRangedInt("timeseries", root->Attribute("timeseries"), path, root->GetLineNum(), 0, 1) == 1;
  if (!isRegularFile(sp.base_path))
    throw InputError(path, scenarioVary && !xml::hasAttr(root, "base") ? scenarioVary->GetLineNum() : root->GetLineNum(),
                     "cannot read the base scenario (got \"" + base + "\")");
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
      if (v.name == "scenario") {
        if (!list) throw InputError(path, line, "a scenario vary takes values (scenario files), not from/to/step");
        sp.scenario_vary = static_cast<int>(sp.vary.size());
      }
      for (const std::string& x : v.values) {
        if (x.find_first_of(",\"") != std::string::npos) throw InputError(path, line, "values may not contain commas or quotes (got \"" + x + "\")");
        if (!uniq.insert(x).second) throw InputError(path, line, "duplicate value (got \"" + x + "\" twice)");
        if (v.name == "scenario") {
          if (!isRegularFile(resolve(x))) throw InputError(path, line, "cannot read the scenario (got \"" + x + "\")");
          sp.scenarios.emplace(x, loadScenario(resolve(x), modelsDir));
          continue;
        }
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

void applySubstitutions(Scenario& sc, const std::vector<Substitution>& subs, const std::string& file,
                        bool rowsWithinDuration) {
  // Parameters first (a surface preset or the mass may depend on them), then re-resolve the
  // base's preset surfaces against the new parameters, then the other fields in listed order.
  bool anyParam = false;
  for (const Substitution& x : subs)
    if (x.name.rfind("param:", 0) == 0) {
      applySubstitution(sc, x.name, x.value, file, x.line);
      anyParam = true;
    }
  if (anyParam) {
    TerrainSpec& t = sc.terrain;
    if (t.left.name != "custom") t.left = surfaceFromParams(sc.params, t.left.name, file, 1);
    if (t.right.name != "custom") t.right = surfaceFromParams(sc.params, t.right.name, file, 1);
  }
  int lastLine = 1;
  for (const Substitution& x : subs) {
    lastLine = x.line;
    if (x.name.rfind("param:", 0) != 0) applySubstitution(sc, x.name, x.value, file, x.line);
  }
  checkConsistency(sc, file, lastLine, rowsWithinDuration);
}

Scenario sweepScenario(const SweepSpec& sp, const SweepRun& run) {
  Scenario sc = sp.scenario_vary >= 0 ? sp.scenarios.at(run.values[sp.scenario_vary]) : sp.base;
  sc.name = run.name;
  std::vector<Substitution> subs;
  for (std::size_t k = 0; k < sp.vary.size(); ++k)
    if (static_cast<int>(k) != sp.scenario_vary) subs.push_back({sp.vary[k].name, run.values[k], sp.vary[k].line});
  applySubstitutions(sc, subs, sp.file, sp.settings.empty());  // sweep --set duration may end runs early
  return sc;
}

void applySettings(Scenario& sc, const std::vector<std::string>& sets) {
  std::vector<Substitution> subs;
  for (const std::string& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", 0, "expected NAME=VALUE (got \"" + s + "\")");
    std::string name = s.substr(0, eq);
    // A declared parameter by its own name, or param:NAME, a scenario field or schedule.CHANNEL as a sweep names them.
    if (sc.params.has(name)) name = "param:" + name;
    subs.push_back({name, s.substr(eq + 1), 0});
  }
  applySubstitutions(sc, subs, "--set", false);  // a shorter duration ends the run early
  sc.settings.insert(sc.settings.end(), sets.begin(), sets.end());
}

void applySweepSettings(SweepSpec& spec, const std::vector<std::string>& sets) {
  if (sets.empty()) return;
  applySettings(spec.base, sets);
  for (auto& [file, sc] : spec.scenarios) applySettings(sc, sets);
  spec.settings = sets;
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

}  // namespace gs
