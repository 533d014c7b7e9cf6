// Replays of recorded logs (thesis 4.1.6, Figs 4.19-4.22: test data applied as model input).
//
// grader-sim ecu-replay LOG.csv [-o OUT.csv] [--dt S]
//   The AWD controller alone (plugins/hydrostatic/ecu) on a recorded signal log, one controller
//   cycle per row (dt = time since the previous row, the first row the second's spacing; or
//   --dt S fixed, so a simulation's log replays bit-exactly: t_s differences round),
//   from power-on. Columns (header row, any order, all required):
//     t_s                      strictly increasing [s]
//     eec1 eec2 etc2 ccvs1     the raw J1939 frames' 8 data bytes as 16 hex digits (byte 1
//                              first, as on the bus); empty = frame not received (dlc 0)
//     awd_button               0/1
//     mode                     park | work | travel | creep
//     direction                F/N/R lever -1/0/1
//     motor_speed_left_rpm motor_speed_right_rpm pressure_high_bar pressure_low_bar
//     swash_position           -1..1
//   Output, one row per input row: t_s, state, reasons, active, pump_cmd, motor_cmd_left,
//   motor_cmd_right, clutch_valve, fr_valve, divider_position, front_torque_desired_Nm,
//   front_torque_estimate_Nm, pump_ff, pump_fb, pump_int (%.17g: exact doubles).
//
// grader-sim hydro-replay LOG.csv [-o OUT.csv] [--config single_pump_divider|dual_pump_pto]
//   The hydrostatic drive on the platform rig (front wheels in the air, manual control, gear
//   neutral), fed the recorded engine speed and pump command. Columns: t_s, engine_speed_rpm,
//   pump_cmd_pct (required); motor_cmd_pct (default 100), awd (clutch valve, default 1),
//   front_load_Nm (default 0). The engine speed is imposed through the throttle with the inverse
//   of thesis eq. 3.1 (throttle = (n - throttle.idle_speed_rpm) / throttle.speed_per_pct_rpm), so
//   the engine's governor follows the log (its droop under the pump load shows as a difference:
//   both speeds are written). Inputs are linear between rows. Output, one row per input row:
//   t_s, engine_speed_log_rpm, engine_speed_rpm, pump_cmd_pct, pump_displacement_cc,
//   pressure_a_bar, pressure_b_bar, pressure_high_bar, motor_speed_left_rpm,
//   motor_speed_right_rpm, wheel_speed_fl_rpm, wheel_speed_fr_rpm, front_torque_actual_Nm,
//   pump_flow_lpm.
//
// Bad logs: one line FILE:LINE: ..., exit 2, nothing written (output is built in memory first).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli/commands.h"
#include "core/input_error.h"
#include "hydrostatic/ecu/ecu.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace gs::cli {

namespace {

struct Csv {
  std::string file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;
  int col(const std::string& name, bool required) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return static_cast<int>(i);
    if (required) throw InputError(file, 1, "missing column " + name);
    return -1;
  }
};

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

Csv readCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, 0, "cannot read the log");
  Csv c;
  c.file = path;
  std::string line;
  int n = 0;
  while (std::getline(in, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    auto f = split(line);
    if (c.header.empty()) {
      c.header = f;
      continue;
    }
    if (f.size() != c.header.size())
      throw InputError(path, n, "wrong number of fields (got " + std::to_string(f.size()) + ", expected " +
                                    std::to_string(c.header.size()) + ")");
    c.rows.push_back(f);
    c.lines.push_back(n);
  }
  if (c.header.empty()) throw InputError(path, n, "empty log (expected a header row)");
  if (c.rows.empty()) throw InputError(path, n, "no data rows");
  return c;
}

double num(const Csv& c, std::size_t r, int col) {
  const std::string& s = c.rows[r][col];
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || *end || !std::isfinite(v))
    throw InputError(c.file, c.lines[r], c.header[col] + " is not a finite number (got \"" + s + "\")");
  return v;
}

std::vector<double> times(const Csv& c) {
  const int ct = c.col("t_s", true);
  std::vector<double> t;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    t.push_back(num(c, r, ct));
    if (r > 0 && t[r] <= t[r - 1])
      throw InputError(c.file, c.lines[r], "t_s must increase (got " + c.rows[r][ct] + " after " + c.rows[r - 1][ct] + ")");
  }
  return t;
}

j1939::CanFrame frame(const Csv& c, std::size_t r, int col, std::uint32_t id) {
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

void write(const std::string& out, const std::string& text) {
  if (out.empty()) {
    std::cout << text;
    return;
  }
  const std::string tmp = out + ".tmp";
  {
    std::ofstream f(tmp);
    if (!f) throw InputError(out, 0, "cannot write the output");
    f << text;
    if (!f) throw InputError(out, 0, "cannot write the output");
  }
  if (std::rename(tmp.c_str(), out.c_str()) != 0) throw InputError(out, 0, "cannot write the output");
}

std::string ecuReplay(const std::string& path, double fixedDt) {
  const Csv c = readCsv(path);
  const std::vector<double> t = times(c);
  const int ce1 = c.col("eec1", true), ce2 = c.col("eec2", true), ct2 = c.col("etc2", true), ccv = c.col("ccvs1", true);
  const int cb = c.col("awd_button", true), cm = c.col("mode", true), cd = c.col("direction", true);
  const int cnl = c.col("motor_speed_left_rpm", true), cnr = c.col("motor_speed_right_rpm", true);
  const int cph = c.col("pressure_high_bar", true), cpl = c.col("pressure_low_bar", true), csw = c.col("swash_position", true);
  // Parse everything first (a bad row anywhere: no output at all).
  std::vector<ecu::EcuInput> in(c.rows.size());
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    ecu::EcuInput& e = in[r];
    e.eec1 = frame(c, r, ce1, j1939::kIdEec1);
    e.eec2 = frame(c, r, ce2, j1939::kIdEec2);
    e.etc2 = frame(c, r, ct2, j1939::kIdEtc2);
    e.ccvs1 = frame(c, r, ccv, j1939::kIdCcvs1);
    const double b = num(c, r, cb);
    if (b != 0 && b != 1) throw InputError(c.file, c.lines[r], "awd_button must be 0 or 1 (got " + c.rows[r][cb] + ")");
    e.awd_button = b == 1;
    const std::string& m = c.rows[r][cm];
    if (m == "park") e.mode = ecu::Mode::Park;
    else if (m == "work") e.mode = ecu::Mode::WorkTravel;
    else if (m == "travel") e.mode = ecu::Mode::Travel;
    else if (m == "creep") e.mode = ecu::Mode::Creep;
    else throw InputError(c.file, c.lines[r], "unknown mode (got \"" + m + "\", expected park, work, travel or creep)");
    const double d = num(c, r, cd);
    if (d != -1 && d != 0 && d != 1) throw InputError(c.file, c.lines[r], "direction must be -1, 0 or 1 (got " + c.rows[r][cd] + ")");
    e.direction = static_cast<int>(d);
    e.motor_speed_left_rpm = num(c, r, cnl);
    e.motor_speed_right_rpm = num(c, r, cnr);
    e.pump_pressure_high_bar = num(c, r, cph);
    e.pump_pressure_low_bar = num(c, r, cpl);
    e.swash_position = num(c, r, csw);
  }
  const ecu::EcuParams p = ecu::loadEcuParams(loadDefaultParams(modelsDir()));
  ecu::EcuState s{};
  std::string out =
      "t_s,state,reasons,active,pump_cmd,motor_cmd_left,motor_cmd_right,clutch_valve,fr_valve,"
      "divider_position,front_torque_desired_Nm,front_torque_estimate_Nm,pump_ff,pump_fb,pump_int\n";
  char buf[512];
  for (std::size_t r = 0; r < in.size(); ++r) {
    const double dt = fixedDt > 0 ? fixedDt : r > 0 ? t[r] - t[r - 1] : (t.size() > 1 ? t[1] - t[0] : 0.01);
    const ecu::EcuOutput o = ecu::ecuStep(p, s, in[r], dt);
    std::snprintf(buf, sizeof buf, "%.17g,%s,%u,%d,%.17g,%.17g,%.17g,%d,%d,%d,%.17g,%.17g,%.17g,%.17g,%.17g\n", t[r],
                  ecu::toString(o.state), o.reasons, o.cmd.active ? 1 : 0, o.cmd.pump_cmd, o.cmd.motor_cmd_left,
                  o.cmd.motor_cmd_right, o.cmd.clutch_valve ? 1 : 0, o.cmd.fr_valve, o.cmd.divider_position,
                  o.cmd.front_torque_desired_Nm, o.front_torque_estimate_Nm, o.pump_ff, o.pump_fb, o.pump_int);
    out += buf;
  }
  return out;
}

std::string hydroReplay(const std::string& path, const std::string& config) {
  const Csv c = readCsv(path);
  const std::vector<double> t = times(c);
  const int cn = c.col("engine_speed_rpm", true), cp = c.col("pump_cmd_pct", true);
  const int cmo = c.col("motor_cmd_pct", false), caw = c.col("awd", false), cl = c.col("front_load_Nm", false);
  Scenario sc;
  sc.file = path;
  sc.name = "hydro_replay";
  sc.timestep_s = 0.002;
  sc.output_dt_s = 0.01;
  sc.terrain.type = TerrainType::Platform;
  sc.params = loadDefaultParams(modelsDir());
  sc.terrain.left = sc.terrain.right = surfaceFromParams(sc.params, "dry_clay_loam", path, 0);
  if (config == "single_pump_divider") sc.hydraulics = HydraulicsConfig::SinglePumpDivider;
  else if (config == "dual_pump_pto") sc.hydraulics = HydraulicsConfig::DualPumpPto;
  else throw InputError("--config", 0, "unknown configuration (got \"" + config + "\", expected single_pump_divider or dual_pump_pto)");
  sc.hydraulics_control = HydraulicsControl::Manual;
  const double idle = sc.params.get("throttle.idle_speed_rpm"), per = sc.params.get("throttle.speed_per_pct_rpm");
  const double t0 = t.front();
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    OperatorInputs in;
    in.gear = 0;
    const double n = num(c, r, cn);
    if (n < 0) throw InputError(c.file, c.lines[r], "engine_speed_rpm must be >= 0 (got " + c.rows[r][cn] + ")");
    in.throttle_pct = std::clamp((n - idle) / per, 0.0, 100.0);
    in.pump_cmd_pct = num(c, r, cp);
    if (std::fabs(in.pump_cmd_pct) > 100) throw InputError(c.file, c.lines[r], "pump_cmd_pct out of range (got " + c.rows[r][cp] + ", expected -100 .. 100)");
    if (cmo >= 0) in.motor_cmd_pct = num(c, r, cmo);
    if (in.motor_cmd_pct < 0 || in.motor_cmd_pct > 100) throw InputError(c.file, c.lines[r], "motor_cmd_pct out of range (expected 0 .. 100)");
    in.awd = caw < 0 || num(c, r, caw) != 0;
    if (cl >= 0) in.front_load_Nm = num(c, r, cl);
    if (in.front_load_Nm < 0) throw InputError(c.file, c.lines[r], "front_load_Nm must be >= 0");
    sc.schedule.add({t[r] - t0, in});
  }
  sc.duration_s = t.back() - t0;
  Simulation sim(sc, modelsDir());
  sim.settle();
  std::string out =
      "t_s,engine_speed_log_rpm,engine_speed_rpm,pump_cmd_pct,pump_displacement_cc,pressure_a_bar,pressure_b_bar,"
      "pressure_high_bar,motor_speed_left_rpm,motor_speed_right_rpm,wheel_speed_fl_rpm,wheel_speed_fr_rpm,"
      "front_torque_actual_Nm,pump_flow_lpm\n";
  char buf[512];
  const double dt = sim.model()->opt.timestep;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    while (sim.time() < t[r] - t0 - 0.5 * dt) sim.step();
    const Signals& s = sim.signals();
    std::snprintf(buf, sizeof buf, "%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", t[r],
                  num(c, r, cn), s.engine_speed_rpm, s.in.pump_cmd_pct, s.hyd.pump_displacement_cc, s.hyd.pressure_a_bar,
                  s.hyd.pressure_b_bar, s.hyd.pressure_high_bar, s.hyd.motor_speed_left_rpm, s.hyd.motor_speed_right_rpm,
                  s.wheel_speed_rpm[FL], s.wheel_speed_rpm[FR], s.hyd.front_torque_actual_Nm, s.hyd.pump_flow_lpm);
    out += buf;
  }
  return out;
}

struct ReplayArgs {
  std::string log, out, config = "single_pump_divider";
  double dt = 0;
};

}  // namespace

Command addEcuReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand("ecu-replay", "run the AWD controller alone on a recorded J1939/sensor log (CSV)");
  sub->add_option("log", args->log, "log CSV (t_s, eec1, eec2, etc2, ccvs1 as hex, awd_button, mode, direction, sensors)")->required();
  sub->add_option("-o,--out", args->out, "output CSV (default stdout)");
  sub->add_option("--dt", args->dt, "fixed controller cycle [s] (default: the t_s spacing; a simulation's own log: its timestep)")
      ->check(CLI::PositiveNumber);
  return {sub, [args] {
            const std::string text = ecuReplay(args->log, args->dt);
            write(args->out, text);
            return 0;
          }};
}

Command addHydroReplayCommand(CLI::App& app) {
  auto args = std::make_shared<ReplayArgs>();
  CLI::App* sub = app.add_subcommand("hydro-replay", "feed a recorded engine speed and pump command to the hydrostatic drive on the platform rig");
  sub->add_option("log", args->log, "log CSV (t_s, engine_speed_rpm, pump_cmd_pct[, motor_cmd_pct, awd, front_load_Nm])")->required();
  sub->add_option("-o,--out", args->out, "output CSV (default stdout)");
  sub->add_option("--config", args->config, "single_pump_divider (default) or dual_pump_pto");
  return {sub, [args] {
            const std::string text = hydroReplay(args->log, args->config);
            write(args->out, text);
            return 0;
          }};
}

}  // namespace gs::cli
