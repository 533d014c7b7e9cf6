#include "hydrostatic/replay/replay_log.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <set>

#include "core/input_error.h"
#include "core/suggest.h"

namespace gs {

namespace {

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == ',') {
      out.push_back(cur);
      cur.clear();
    } else if (c != '\r') {
      cur += c;
    }
  }
  out.push_back(cur);
  for (auto& f : out) {
    const auto a = f.find_first_not_of(" \t"), b = f.find_last_not_of(" \t");
    f = a == std::string::npos ? "" : f.substr(a, b - a + 1);
  }
  return out;
}

std::vector<double> times(const ReplayCsv& c) {
  const int ct = c.col("t_s", true);
  std::vector<double> t;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    t.push_back(c.num(r, ct));
    if (r > 0 && t[r] <= t[r - 1])
      throw InputError(c.file, c.lines[r], "t_s must increase (got " + c.rows[r][ct] + " after " + c.rows[r - 1][ct] + ")");
  }
  return t;
}

j1939::CanFrame frame(const ReplayCsv& c, std::size_t r, int col, std::uint32_t id) {
  const std::string& s = c.rows[r][col];
  j1939::CanFrame f;
  if (s.empty()) {
    f.dlc = 0;
    return f;
  }
  if (s.size() != 16 || s.find_first_not_of("0123456789abcdefABCDEF") != std::string::npos)
    throw InputError(c.file, c.lines[r], c.header[col] + " must be 16 hex digits or empty (got \"" + s + "\")");
  f.id = id;
  f.dlc = 8;
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<std::uint8_t>(std::stoul(s.substr(2 * i, 2), nullptr, 16));
  return f;
}

}  // namespace

bool isGraderTimeseries(const std::vector<std::string>& header) {
  const auto has = [&](const char* n) { return std::find(header.begin(), header.end(), n) != header.end(); };
  return has("t_s") && has("gear_engaged") && has("vehicle_speed_kmh");
}

int ReplayCsv::col(const std::string& name, bool required) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return static_cast<int>(i);
  if (required) throw InputError(file, header_line, "missing column " + name);
  return -1;
}

double ReplayCsv::num(std::size_t r, int c) const {
  const std::string& s = rows[r][c];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v))
    throw InputError(file, lines[r], header[c] + " is not a finite number (got \"" + s + "\")");
  return v;
}

ReplayCsv readReplayCsv(const std::string& path, const std::vector<std::string>& known) {
  requireRegularFile(path);
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the log");
  ReplayCsv c;
  c.file = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    auto f = split(line);
    if (c.header.empty()) {
      std::set<std::string> seen;
      // grader-sim's own timeseries.csv: every column is known (the caller takes what it needs),
      // and files written before 2026-12 have wheel_speed_fl/fr_rpm twice (col() takes the first).
      for (const std::string& h : isGraderTimeseries(f) ? std::vector<std::string>{} : f) {
        if (h.empty()) throw InputError(path, n, "empty column name in the header");
        if (std::find(known.begin(), known.end(), h) == known.end()) {
          std::string list;
          for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
          throw InputError(path, n, "unknown column (got \"" + h + "\", expected " + list + didYouMean(h, known) + ")");
        }
        if (!seen.insert(h).second) throw InputError(path, n, "duplicate column (got \"" + h + "\" twice)");
      }
      c.header = f;
      c.header_line = n;
      continue;
    }
    if (f.size() != c.header.size())
      throw InputError(path, n, "wrong number of fields (got " + std::to_string(f.size()) + ", expected " +
                                    std::to_string(c.header.size()) + ")");
    c.rows.push_back(f);
    c.lines.push_back(n);
  }
  if (in.bad()) throw InputError(path, n, "cannot read the log");
  if (c.header.empty()) throw InputError(path, n, "empty log (expected a header row)");
  if (c.rows.empty()) throw InputError(path, c.header_line, "no data rows");
  return c;
}

EcuLog loadEcuLog(const std::string& path) {
  const ReplayCsv c = readReplayCsv(path, {"t_s", "eec1", "eec2", "etc2", "ccvs1", "awd_button", "mode", "direction",
                                           "motor_speed_left_rpm", "motor_speed_right_rpm", "pressure_high_bar",
                                           "pressure_low_bar", "swash_position",
                                           // optional (older logs lack them): EEC3, the second
                                           // loop's sensors, articulation, wheel steer, inclination
                                           "eec3", "pressure2_high_bar", "pressure2_low_bar", "swash2_position",
                                           "articulation_deg", "wheel_steer_deg", "inclination_deg",
                                           "front_wheel_speed_left_rpm", "front_wheel_speed_right_rpm"});
  EcuLog log;
  log.t_s = times(c);
  const int ce1 = c.col("eec1", true), ce2 = c.col("eec2", true), ct2 = c.col("etc2", true), ccv = c.col("ccvs1", true);
  const int cb = c.col("awd_button", true), cm = c.col("mode", true), cd = c.col("direction", true);
  const int cnl = c.col("motor_speed_left_rpm", true), cnr = c.col("motor_speed_right_rpm", true);
  const int cph = c.col("pressure_high_bar", true), cpl = c.col("pressure_low_bar", true), csw = c.col("swash_position", true);
  const int ce3 = c.col("eec3", false), cp2h = c.col("pressure2_high_bar", false), cp2l = c.col("pressure2_low_bar", false);
  const int csw2 = c.col("swash2_position", false), cart = c.col("articulation_deg", false);
  const int cst = c.col("wheel_steer_deg", false), cinc = c.col("inclination_deg", false);
  const int cfl = c.col("front_wheel_speed_left_rpm", false), cfr = c.col("front_wheel_speed_right_rpm", false);
  log.in.resize(c.rows.size());
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    ecu::EcuInput& e = log.in[r];
    e.eec1 = frame(c, r, ce1, j1939::kIdEec1);
    e.eec2 = frame(c, r, ce2, j1939::kIdEec2);
    e.etc2 = frame(c, r, ct2, j1939::kIdEtc2);
    e.ccvs1 = frame(c, r, ccv, j1939::kIdCcvs1);
    const double b = c.num(r, cb);
    if (b != 0 && b != 1) throw InputError(c.file, c.lines[r], "awd_button must be 0 or 1 (got " + c.rows[r][cb] + ")");
    e.awd_button = b == 1;
    const std::string& m = c.rows[r][cm];
    if (m == "park") e.mode = ecu::Mode::Park;
    else if (m == "work") e.mode = ecu::Mode::WorkTravel;
    else if (m == "travel") e.mode = ecu::Mode::Travel;
    else if (m == "creep") e.mode = ecu::Mode::Creep;
    else throw InputError(c.file, c.lines[r], "unknown mode (got \"" + m + "\", expected park, work, travel or creep)");
    const double d = c.num(r, cd);
    if (d != -1 && d != 0 && d != 1) throw InputError(c.file, c.lines[r], "direction must be -1, 0 or 1 (got " + c.rows[r][cd] + ")");
    e.direction = static_cast<int>(d);
    e.motor_speed_left_rpm = c.num(r, cnl);
    e.motor_speed_right_rpm = c.num(r, cnr);
    e.pump_pressure_high_bar = c.num(r, cph);
    e.pump_pressure_low_bar = c.num(r, cpl);
    e.swash_position = c.num(r, csw);
    if (std::fabs(e.swash_position) > 1)
      throw InputError(c.file, c.lines[r], "swash_position out of range (got " + c.rows[r][csw] + ", expected -1 .. 1)");
    if (ce3 >= 0) e.eec3 = frame(c, r, ce3, j1939::kIdEec3);
    if (cp2h >= 0) e.pump2_pressure_high_bar = c.num(r, cp2h);
    if (cp2l >= 0) e.pump2_pressure_low_bar = c.num(r, cp2l);
    if (csw2 >= 0) e.swash2_position = c.num(r, csw2);
    if (std::fabs(e.swash2_position) > 1)
      throw InputError(c.file, c.lines[r], "swash2_position out of range (got " + c.rows[r][csw2] + ", expected -1 .. 1)");
    if (cart >= 0) e.articulation_deg = c.num(r, cart);
    if (cst >= 0) e.wheel_steer_deg = c.num(r, cst);
    if (cinc >= 0) e.inclination_deg = c.num(r, cinc);
    // Both or none: without them (an older log) the ECU runs as it did without the sensors.
    e.front_wheel_sensors = cfl >= 0 && cfr >= 0;
    if (e.front_wheel_sensors) {
      e.front_wheel_speed_left_rpm = c.num(r, cfl);
      e.front_wheel_speed_right_rpm = c.num(r, cfr);
    }
  }
  return log;
}

std::string runEcuReplay(const EcuLog& log, const ecu::EcuParams& p, double fixedDt) {
  ecu::EcuState s{};
  std::string out =
      "t_s,state,reasons,active,pump_cmd,motor_cmd_left,motor_cmd_right,clutch_valve,fr_valve,"
      "divider_position,front_torque_desired_Nm,front_torque_estimate_Nm,pump_ff,pump_fb,pump_int\n";
  const std::vector<double>& t = log.t_s;
  char buf[512];
  for (std::size_t r = 0; r < log.in.size(); ++r) {
    const double dt = fixedDt > 0 ? fixedDt : r > 0 ? t[r] - t[r - 1] : (t.size() > 1 ? t[1] - t[0] : 0.01);
    const ecu::EcuOutput o = ecu::ecuStep(p, s, log.in[r], dt);
    std::snprintf(buf, sizeof buf, "%.17g,%s,%u,%d,%.17g,%.17g,%.17g,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", t[r],
                  ecu::toString(o.state), o.reasons, o.cmd.active ? 1 : 0, o.cmd.pump_cmd, o.cmd.motor_cmd_left,
                  o.cmd.motor_cmd_right, o.cmd.clutch_valve ? 1 : 0, o.cmd.fr_valve, o.cmd.divider_position,
                  o.cmd.front_torque_desired_Nm, o.front_torque_estimate_Nm, o.pump_ff, o.pump_fb, o.pump_int);
    out += buf;
  }
  return out;
}

namespace {

// A grader-sim timeseries.csv as a hydro-replay log: the manual commands from what the run
// logged. pump_cmd_pct = pump displacement / pump.max_displacement_cc (the actual stroke, so the
// replay adds the swashplate lag once more); motor_cmd_pct from the left motor's displacement
// between motor.min/max_displacement_cc; awd = awd_active; front_load_Nm 0 (a rig load is not
// logged). Columns named like the log's own (pump_cmd_pct, ...) win where a run has them.
ReplayCsv hydroColumnsFromTimeseries(const ReplayCsv& ts, const ParamSet& p) {
  ReplayCsv c;
  c.file = ts.file;
  c.header_line = ts.header_line;
  c.lines = ts.lines;
  c.header = {"t_s", "engine_speed_rpm", "pump_cmd_pct", "motor_cmd_pct", "awd", "front_load_Nm"};
  const int ct = ts.col("t_s", true), cn = ts.col("engine_speed_rpm", true);
  const int cp = ts.col("pump_cmd_pct", false), cpd = cp >= 0 ? -1 : ts.col("pump_displacement_cc", true);
  const int cm = ts.col("motor_cmd_pct", false), cmd = cm >= 0 ? -1 : ts.col("motor_displacement_left_cc", true);
  const int ca = ts.col("awd_active", true), cl = ts.col("front_load_Nm", false);
  const double vp = p.get("pump.max_displacement_cc");
  const double vmin = p.get("motor.min_displacement_cc"), vmax = p.get("motor.max_displacement_cc");
  char b[64];
  auto f = [&](double v) {
    std::snprintf(b, sizeof b, "%.9g", v + 0.0);
    return std::string(b);
  };
  for (std::size_t r = 0; r < ts.rows.size(); ++r) {
    const double pump = cp >= 0 ? ts.num(r, cp) : std::clamp(100 * ts.num(r, cpd) / vp, -100.0, 100.0);
    const double motor = cm >= 0 ? ts.num(r, cm) : std::clamp(100 * (ts.num(r, cmd) - vmin) / (vmax - vmin), 0.0, 100.0);
    c.rows.push_back({ts.rows[r][ct], ts.rows[r][cn], f(pump), f(motor), ts.rows[r][ca], cl >= 0 ? ts.rows[r][cl] : "0"});
  }
  return c;
}

}  // namespace

HydroLog loadHydroLog(const std::string& path, const ParamSet& p) {
  ReplayCsv c = readReplayCsv(path, {"t_s", "engine_speed_rpm", "pump_cmd_pct", "motor_cmd_pct", "awd", "front_load_Nm"});
  if (isGraderTimeseries(c.header)) c = hydroColumnsFromTimeseries(c, p);
  HydroLog log;
  log.t_s = times(c);
  const int cn = c.col("engine_speed_rpm", true), cp = c.col("pump_cmd_pct", true);
  const int cmo = c.col("motor_cmd_pct", false), caw = c.col("awd", false), cl = c.col("front_load_Nm", false);
  const double idle = p.get("throttle.idle_speed_rpm"), per = p.get("throttle.speed_per_pct_rpm");
  const double t0 = log.t_s.front();
  // The same bound as a scenario's duration (the replay simulates the whole span).
  if (log.t_s.back() - t0 > 1e6)
    throw InputError(c.file, c.lines.back(), "log too long (got " + formatTime(log.t_s.back() - t0) + " s, expected <= 1e6 s)");
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    OperatorInputs in;
    in.gear = 0;
    const double n = c.num(r, cn);
    if (n < 0) throw InputError(c.file, c.lines[r], "engine_speed_rpm must be >= 0 (got " + c.rows[r][cn] + ")");
    log.engine_speed_rpm.push_back(n);
    in.throttle_pct = std::clamp((n - idle) / per, 0.0, 100.0);
    in.pump_cmd_pct = c.num(r, cp);
    if (std::fabs(in.pump_cmd_pct) > 100)
      throw InputError(c.file, c.lines[r], "pump_cmd_pct out of range (got " + c.rows[r][cp] + ", expected -100 .. 100)");
    if (cmo >= 0) in.motor_cmd_pct = c.num(r, cmo);
    if (in.motor_cmd_pct < 0 || in.motor_cmd_pct > 100)
      throw InputError(c.file, c.lines[r], "motor_cmd_pct out of range (got " + c.rows[r][cmo] + ", expected 0 .. 100)");
    if (caw >= 0) {
      const double a = c.num(r, caw);
      if (a != 0 && a != 1) throw InputError(c.file, c.lines[r], "awd must be 0 or 1 (got " + c.rows[r][caw] + ")");
      in.awd = a == 1;
    } else {
      in.awd = true;
    }
    if (cl >= 0) in.front_load_Nm = c.num(r, cl);
    if (in.front_load_Nm < 0 || in.front_load_Nm > 1e6)
      throw InputError(c.file, c.lines[r], "front_load_Nm out of range (got " + c.rows[r][cl] + ", expected 0 .. 1e6)");
    log.schedule.add({log.t_s[r] - t0, in});
  }
  return log;
}

}  // namespace gs
