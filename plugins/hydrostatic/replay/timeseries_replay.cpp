#include "hydrostatic/replay/timeseries_replay.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/files.h"
#include "core/input_error.h"
#include "core/units.h"
#include "hydrostatic/binding/ecu_link.h"
#include "hydrostatic/ecu/ecu_params.h"

namespace gs {

bool fileIsGraderTimeseries(const std::string& path) {
  if (!isRegularFile(path)) return false;
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> h;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) h.push_back(c);
    return isGraderTimeseries(h);
  }
  return false;
}

EcuLog ecuLogFromTimeseries(const std::string& path, const ParamSet& p) {
  const ReplayCsv c = readReplayCsv(path, {});
  const int ct = c.col("t_s", true), cth = c.col("throttle_pct", true), cbr = c.col("brake_pct", true);
  const int cg = c.col("gear", true), cge = c.col("gear_engaged", true), cm = c.col("mode", true);
  const int cb = c.col("awd_button", true), cn = c.col("engine_speed_rpm", true), cq = c.col("engine_torque_Nm", true);
  const int cv = c.col("vehicle_speed_kmh", true), cml = c.col("motor_speed_left_rpm", true);
  const int cmr = c.col("motor_speed_right_rpm", true), cpa = c.col("pressure_a_bar", true);
  const int cpb = c.col("pressure_b_bar", true), cpd = c.col("pump_displacement_cc", true);
  // What the controller also reads (EEC3 friction, CCVS1 from the rear wheels, articulation and
  // inclination sensors); optional, so an older run's CSV still replays.
  const int cfr = c.col("engine_friction_Nm", false), cart = c.col("articulation_deg", false);
  const int cpitch = c.col("pitch_deg", false), csteer = c.col("wheel_steer_deg", false);
  const int crw[4] = {c.col("wheel_speed_rl_f_rpm", false), c.col("wheel_speed_rl_b_rpm", false),
                      c.col("wheel_speed_rr_f_rpm", false), c.col("wheel_speed_rr_b_rpm", false)};
  const int cfw[2] = {c.col("wheel_speed_fl_rpm", false), c.col("wheel_speed_fr_rpm", false)};
  EcuLinkParams lp;
  lp.engine_reference_torque_Nm = ecu::loadEcuParams(p).engine_reference_torque_Nm;
  lp.brake_switch_pct = p.get("ecu_link.brake_switch_pct");
  lp.ccvs1_wheel_radius_m = p.get("ecu_link.ccvs1_wheel_radius_m");
  lp.steer_sensor_resolution_deg = p.get("ecu_link.steer_sensor_resolution_deg");
  const double vp = p.get("pump.max_displacement_cc");
  EcuLog log;
  Signals prev;
  EcuSensors sensors;
  for (std::size_t r = 0; r < c.rows.size(); ++r) {
    const double t = c.num(r, ct);
    if (r > 0 && t <= log.t_s.back())
      throw InputError(c.file, c.lines[r], "t_s must increase (got " + c.rows[r][ct] + " after " + c.rows[r - 1][ct] + ")");
    OperatorInputs in;
    in.throttle_pct = c.num(r, cth);
    in.brake_pct = c.num(r, cbr);
    // Integers checked before the cast (a cast of an out-of-range double is undefined).
    auto integer = [&](int col, int lo, int hi) {
      const double x = c.num(r, col);
      if (x != std::floor(x) || x < lo || x > hi)
        throw InputError(c.file, c.lines[r], c.header[col] + " out of range (got " + c.rows[r][col] + ", expected an integer " +
                                                 std::to_string(lo) + " .. " + std::to_string(hi) + ")");
      return static_cast<int>(x);
    };
    in.gear = integer(cg, -3, 6);
    in.mode = static_cast<Mode>(integer(cm, 0, 3));
    in.awd = c.num(r, cb) != 0;
    Signals now;
    now.engine_torque_Nm = c.num(r, cq);
    now.gear_engaged = integer(cge, -3, 6);
    now.vehicle_speed_kmh = c.num(r, cv);
    if (cfr >= 0) now.engine_friction_Nm = c.num(r, cfr);
    if (cart >= 0) now.articulation_deg = c.num(r, cart);
    if (cpitch >= 0) now.pitch_deg = c.num(r, cpitch);
    if (csteer >= 0) now.wheel_steer_deg = c.num(r, csteer);  // the logged sensor (issue 28)
    const int rear[4] = {RL_F, RL_B, RR_F, RR_B};
    for (int k = 0; k < 4; ++k)  // without the rear wheel speeds: the speed through the tyre radius
      now.wheel_speed_rpm[rear[k]] = crw[k] >= 0 ? c.num(r, crw[k])
                                                 : now.vehicle_speed_kmh / 3.6 / lp.ccvs1_wheel_radius_m * kRpmPerRadps;
    const int front[2] = {FL, FR};
    for (int k = 0; k < 2; ++k)  // the front wheels' hub sensors, the same way
      now.wheel_speed_rpm[front[k]] = cfw[k] >= 0 ? c.num(r, cfw[k])
                                                  : now.vehicle_speed_kmh / 3.6 / lp.ccvs1_wheel_radius_m * kRpmPerRadps;
    in.direction = now.vehicle_speed_kmh < 0 ? -1 : 1;
    if (r == 0) prev = now;
    const int latched = leverDirection(in);
    log.t_s.push_back(t);
    log.in.push_back(makeEcuInput(lp, in, prev, c.num(r, cn), sensors, latched));
    prev = now;
    sensors.motor_speed_left_rpm = c.num(r, cml);
    sensors.motor_speed_right_rpm = c.num(r, cmr);
    sensors.port_a_bar[0] = c.num(r, cpa);
    sensors.port_b_bar[0] = c.num(r, cpb);
    sensors.swash_position[0] = std::clamp(c.num(r, cpd) / vp, -1.0, 1.0);
  }
  return log;
}

}  // namespace gs
