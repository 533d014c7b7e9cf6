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
// Both also read a grader-sim timeseries.csv (`run -o DIR` writes DIR/timeseries.csv): ecu-replay
// rebuilds the J1939 frames and sensors from its signals (plugins/hydrostatic/replay/timeseries_replay.h),
// hydro-replay takes the pump and motor commands from the logged displacements
// (plugins/hydrostatic/replay/replay_log.cpp). Sample logs: tests/data/ecu_replay_sim1.csv,
// tests/data/hydro_replay_rig.csv.
//
// Both logs: '#' comment lines and blank lines are skipped; a column not listed here, or one
// given twice, is an error (a misspelt optional column would otherwise silently default).
// Bad logs: one line FILE:LINE: ..., exit 2, nothing written (output is built in memory first).
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include "cli/commands.h"
#include "core/files.h"
#include "core/input_error.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "hydrostatic/replay/replay_log.h"
#include "hydrostatic/replay/timeseries_replay.h"
#include "scenario/scenario.h"
#include "sim/simulation.h"

namespace gs::cli {

namespace {

void write(const std::string& out, const std::string& text) {
  if (out.empty()) {
    std::cout << text;
    return;
  }
  // A folder that is not there or not writable is a bad -o (exit 2); a write that fails once
  // begun is an output failure (OutputError, exit 5). Either way nothing is left behind.
  if (::access(dirOf(out).c_str(), W_OK) != 0)
    throw InputError("--out", 0, "cannot write there (got \"" + out + "\", expected a file in a writable directory)");
  writeFileAtomic(out, text);
}

std::string ecuReplay(const std::string& path, double fixedDt) {
  const ParamSet p = loadDefaultParams(modelsDir());
  // A bad row anywhere: no output at all.
  const EcuLog log = fileIsGraderTimeseries(path) ? ecuLogFromTimeseries(path, p) : loadEcuLog(path);
  return runEcuReplay(log, ecu::loadEcuParams(p), fixedDt);
}

std::string hydroReplay(const std::string& path, const std::string& config) {
  Scenario sc;
  sc.file = path;
  sc.name = "hydro_replay";  // timestep and output interval: the scenario defaults
  sc.terrain.type = TerrainType::Platform;
  sc.params = loadDefaultParams(modelsDir());
  sc.terrain.left = sc.terrain.right = surfaceFromParams(sc.params, "dry_clay_loam", path, 0);
  if (config == "single_pump_divider") sc.hydraulics = HydraulicsConfig::SinglePumpDivider;
  else if (config == "dual_pump_pto") sc.hydraulics = HydraulicsConfig::DualPumpPto;
  else throw InputError("--config", 0, "unknown configuration (got \"" + config + "\", expected single_pump_divider or dual_pump_pto)");
  sc.hydraulics_control = HydraulicsControl::Manual;
  const HydroLog log = loadHydroLog(path, sc.params);
  const std::vector<double>& t = log.t_s;
  const double t0 = t.front();
  sc.schedule = log.schedule;
  sc.duration_s = t.back() - t0;
  Simulation sim(sc, modelsDir());
  sim.settle();
  std::string out =
      "t_s,engine_speed_log_rpm,engine_speed_rpm,pump_cmd_pct,pump_displacement_cc,pressure_a_bar,pressure_b_bar,"
      "pressure_high_bar,motor_speed_left_rpm,motor_speed_right_rpm,wheel_speed_fl_rpm,wheel_speed_fr_rpm,"
      "front_torque_actual_Nm,pump_flow_lpm\n";
  char buf[512];
  const double dt = sim.model()->opt.timestep;
  for (std::size_t r = 0; r < t.size(); ++r) {
    while (sim.time() < t[r] - t0 - 0.5 * dt) sim.step();
    const Signals& s = sim.signals();
    const HydraulicSignals h = hydraulicSignals(s);
    std::snprintf(buf, sizeof buf, "%.6f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", t[r],
                  log.engine_speed_rpm[r], s.engine_speed_rpm, s.in.pump_cmd_pct, h.pump_displacement_cc, h.pressure_a_bar,
                  h.pressure_b_bar, h.pressure_high_bar, h.motor_speed_left_rpm, h.motor_speed_right_rpm,
                  s.wheel_speed_rpm[FL], s.wheel_speed_rpm[FR], h.front_torque_actual_Nm, h.pump_flow_lpm);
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
  sub->add_option("log", args->log, "log CSV (t_s, eec1, eec2, etc2, ccvs1 as hex, awd_button, mode, direction, sensors), or a grader-sim timeseries.csv")->required();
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
  sub->add_option("log", args->log, "log CSV (t_s, engine_speed_rpm, pump_cmd_pct[, motor_cmd_pct, awd, front_load_Nm]), or a grader-sim timeseries.csv")->required();
  sub->add_option("-o,--out", args->out, "output CSV (default stdout)");
  sub->add_option("--config", args->config, "single_pump_divider (default) or dual_pump_pto");
  return {sub, [args] {
            const std::string text = hydroReplay(args->log, args->config);
            write(args->out, text);
            return 0;
          }};
}

}  // namespace gs::cli
