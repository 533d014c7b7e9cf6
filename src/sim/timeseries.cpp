#include "sim/timeseries.h"

#include <string>
#include <vector>

#include "core/files.h"
#include "core/number_format.h"
#include "sim/drive_registry.h"

namespace gs {

namespace {

// Listed once, so the header and the rows cannot drift apart.
using Column = TimeseriesColumn;

double sumOf(const double* v, std::initializer_list<int> idx) {
  double s = 0;
  for (int i : idx) s += v[i];
  return s;
}
#define FRONT(a) sumOf(s.a, {FL, FR})
#define REAR(a) sumOf(s.a, {RL_F, RL_B, RR_F, RR_B})

// The host's columns up to the per-wheel ones, in file order.
std::vector<Column> hostColumns() {
  return {
      {"t_s", "%.4f", [](const Signals& s) { return s.t_s; }},
      {"throttle_pct", "%.4g", [](const Signals& s) { return s.in.throttle_pct; }},
      {"brake_pct", "%.4g", [](const Signals& s) { return s.in.brake_pct; }},
      {"inching_pct", "%.4g", [](const Signals& s) { return s.in.inching_pct; }},
      {"gear", "%.0f", [](const Signals& s) { return double(s.in.gear); }},
      {"gear_engaged", "%.0f", [](const Signals& s) { return double(s.gear_engaged); }},
      {"mode", "%.0f", [](const Signals& s) { return double(static_cast<int>(s.in.mode)); }},
      {"awd_button", "%.0f", [](const Signals& s) { return s.in.awd ? 1.0 : 0.0; }},
      {"awd_active", "%.0f", [](const Signals& s) { return s.hyd.awd_active ? 1.0 : 0.0; }},
      {"engine_speed_rpm", "%.6g", [](const Signals& s) { return s.engine_speed_rpm; }},
      {"engine_desired_rpm", "%.6g", [](const Signals& s) { return s.engine_desired_rpm; }},
      {"engine_torque_Nm", "%.6g", [](const Signals& s) { return s.engine_torque_Nm; }},
      {"engine_friction_Nm", "%.6g", [](const Signals& s) { return s.engine_friction_Nm; }},
      {"clutch_torque_Nm", "%.6g", [](const Signals& s) { return s.clutch_torque_Nm; }},
      {"pump_load_torque_Nm", "%.6g", [](const Signals& s) { return s.pump_load_torque_Nm; }},
      {"vehicle_speed_kmh", "%.6g", [](const Signals& s) { return s.vehicle_speed_kmh; }},
      {"pump_displacement_cc", "%.6g", [](const Signals& s) { return s.hyd.pump_displacement_cc; }},
      {"motor_displacement_left_cc", "%.6g", [](const Signals& s) { return s.hyd.motor_displacement_left_cc; }},
      {"motor_displacement_right_cc", "%.6g", [](const Signals& s) { return s.hyd.motor_displacement_right_cc; }},
      {"pressure_high_bar", "%.6g", [](const Signals& s) { return s.hyd.pressure_high_bar; }},
      {"pressure_low_bar", "%.6g", [](const Signals& s) { return s.hyd.pressure_low_bar; }},
      {"front_torque_desired_Nm", "%.6g", [](const Signals& s) { return s.hyd.front_torque_desired_Nm; }},
      {"front_torque_actual_Nm", "%.6g", [](const Signals& s) { return s.hyd.front_torque_actual_Nm; }},
      {"wheel_speed_rear_rpm", "%.6g", [](const Signals& s) { return 0.25 * REAR(wheel_speed_rpm); }},
      {"traction_front_N", "%.6g", [](const Signals& s) { return FRONT(traction_N); }},
      {"traction_rear_N", "%.6g", [](const Signals& s) { return REAR(traction_N); }},
      {"normal_front_N", "%.6g", [](const Signals& s) { return FRONT(normal_N); }},
      {"normal_rear_N", "%.6g", [](const Signals& s) { return REAR(normal_N); }},
      {"slip_front", "%.5g", [](const Signals& s) { return 0.5 * FRONT(slip); }},
      {"slip_rear", "%.5g", [](const Signals& s) { return 0.25 * REAR(slip); }},
      {"diff_lock", "%.0f", [](const Signals& s) { return s.hyd.diff_lock ? 1.0 : 0.0; }},
      {"pump_flow_lpm", "%.6g", [](const Signals& s) { return s.hyd.pump_flow_lpm; }},
      {"relief_flow_lpm", "%.6g", [](const Signals& s) { return s.hyd.relief_flow_lpm; }},
      {"flushing_flow_lpm", "%.6g", [](const Signals& s) { return s.hyd.flushing_flow_lpm; }},
      {"hydraulic_power_in_kW", "%.6g", [](const Signals& s) { return s.hyd.hydraulic_power_in_kW; }},
      {"hydraulic_power_out_kW", "%.6g", [](const Signals& s) { return s.hyd.hydraulic_power_out_kW; }},
      {"x_m", "%.6f", [](const Signals& s) { return s.x_m; }},
      {"z_m", "%.6f", [](const Signals& s) { return s.z_m; }},
      {"y_m", "%.6f", [](const Signals& s) { return s.y_m; }},
      {"pitch_deg", "%.5g", [](const Signals& s) { return s.pitch_deg; }},
      {"heading_deg", "%.5g", [](const Signals& s) { return s.heading_deg; }},
      {"articulation_deg", "%.5g", [](const Signals& s) { return s.articulation_deg; }},
      {"steer_cmd_deg", "%.4g", [](const Signals& s) { return s.in.steer_deg; }},
      {"blade_force_N", "%.6g", [](const Signals& s) { return s.in.blade_force_N; }},
      {"rear_diff_lock", "%.0f", [](const Signals& s) { return s.in.diff_lock ? 1.0 : 0.0; }},
      {"sprocket_torque_left_Nm", "%.6g", [](const Signals& s) { return s.sprocket_torque_left_Nm; }},
      {"sprocket_torque_right_Nm", "%.6g", [](const Signals& s) { return s.sprocket_torque_right_Nm; }},
#define PER_WHEEL(prefix, field, suffix, fmt)                                              \
  {prefix "_fl" suffix, fmt, [](const Signals& s) { return s.field[FL]; }},                \
      {prefix "_fr" suffix, fmt, [](const Signals& s) { return s.field[FR]; }},            \
      {prefix "_rl_f" suffix, fmt, [](const Signals& s) { return s.field[RL_F]; }},        \
      {prefix "_rl_b" suffix, fmt, [](const Signals& s) { return s.field[RL_B]; }},        \
      {prefix "_rr_f" suffix, fmt, [](const Signals& s) { return s.field[RR_F]; }},        \
      {prefix "_rr_b" suffix, fmt, [](const Signals& s) { return s.field[RR_B]; }}
      PER_WHEEL("normal", normal_N, "_N", "%.6g"),
      PER_WHEEL("traction", traction_N, "_N", "%.6g"),
      PER_WHEEL("slip", slip, "", "%.5g"),
      PER_WHEEL("wheel_speed", wheel_speed_rpm, "_rpm", "%.6g"),
#undef PER_WHEEL
  };
}

// Draft as a reaction, load car and fuel (issue 14), appended later: after the drive's columns.
std::vector<Column> draftAndFuelColumns() {
  return {
      {"load_speed_kmh", "%.4g", [](const Signals& s) { return s.in.load_speed_kmh; }},
      {"draft_demand_N", "%.6g", [](const Signals& s) { return s.draft_demand_N; }},
      {"draft_force_N", "%.6g", [](const Signals& s) { return s.draft_force_N; }},
      {"draft_power_kW", "%.6g", [](const Signals& s) { return s.draft_power_kW; }},
      {"fuel_rate_lph", "%.5g", [](const Signals& s) { return s.fuel_rate_lph; }},
  };
}

// Front-wheel steering and lean (issue 28), appended after those.
std::vector<Column> steeringColumns() {
  return {
      {"wheel_steer_cmd_deg", "%.4g", [](const Signals& s) { return s.in.wheel_steer_deg; }},
      {"wheel_steer_deg", "%.5g", [](const Signals& s) { return s.wheel_steer_deg; }},
      {"steer_fl_cmd_deg", "%.5g", [](const Signals& s) { return s.steer_cmd_deg[0]; }},
      {"steer_fr_cmd_deg", "%.5g", [](const Signals& s) { return s.steer_cmd_deg[1]; }},
      {"steer_fl_deg", "%.5g", [](const Signals& s) { return s.steer_deg[0]; }},
      {"steer_fr_deg", "%.5g", [](const Signals& s) { return s.steer_deg[1]; }},
      {"lean_cmd_deg", "%.4g", [](const Signals& s) { return s.in.lean_deg; }},
      {"lean_fl_deg", "%.5g", [](const Signals& s) { return s.lean_deg[0]; }},
      {"lean_fr_deg", "%.5g", [](const Signals& s) { return s.lean_deg[1]; }},
  };
}

const std::vector<Column>& columns() {
  static const std::vector<Column> cols = [] {
    std::vector<Column> cols = hostColumns();
    const std::vector<DriveColumn>& drive = frontDriveColumns();
    for (std::size_t i = 0; i < drive.size(); ++i)
      cols.push_back({drive[i].name, drive[i].fmt, nullptr, static_cast<int>(i)});
    for (const Column& c : draftAndFuelColumns()) cols.push_back(c);
    for (const Column& c : steeringColumns()) cols.push_back(c);
    return cols;
  }();
  return cols;
}

// The columns' printf formats, parsed once (formatNumber prints what printf would: output files
// are read by people and diffed byte for byte).
const std::vector<NumberFormat>& formats() {
  static const std::vector<NumberFormat> f = [] {
    std::vector<NumberFormat> f;
    for (const Column& c : columns()) f.push_back(parseNumberFormat(c.fmt));
    return f;
  }();
  return f;
}

}  // namespace

const std::vector<TimeseriesColumn>& timeseriesColumns() { return columns(); }

std::string TimeseriesWriter::header() {
  std::string h;
  for (const Column& c : columns()) h += (h.empty() ? "" : ",") + std::string(c.name);
  return h;
}

TimeseriesWriter::TimeseriesWriter(const std::string& path) : f_(std::make_unique<OutputFile>(path)) {
  const std::string h = header() + "\n";
  f_->write(h.data(), h.size());
}

TimeseriesWriter::TimeseriesWriter(const std::string& path, long long keep)
    : f_(std::make_unique<OutputFile>(path, keep)) {}

void TimeseriesWriter::sync() {
  if (f_) f_->sync();
}

long long TimeseriesWriter::bytes() const { return f_ ? f_->bytes() : 0; }

// Quietly: a destructor runs on the way out of an error already being reported.
TimeseriesWriter::~TimeseriesWriter() = default;

void TimeseriesWriter::close() {
  if (!f_) return;
  std::unique_ptr<OutputFile> f = std::move(f_);
  f->close();
}

void TimeseriesWriter::write(const Signals& s) {
  char buf[4096];
  char* p = buf;
  char* const end = buf + sizeof(buf) - 1;
  const std::vector<Column>& cols = columns();
  const std::vector<NumberFormat>& fmts = formats();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    double v = cols[i].value(s);
    if (v == 0) v = 0;  // no "-0" in the file
    p = formatNumber(p, end - 1, v, fmts[i]);
    *p++ = ',';
  }
  p[-1] = '\n';
  if (!f_) return;  // closed after a failed write: the run is already being stopped
  f_->write(buf, static_cast<size_t>(p - buf));
}

}  // namespace gs
