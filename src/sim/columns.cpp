#include "sim/columns.h"

#include <map>
#include <sstream>
#include <stdexcept>

#include "sim/drive_registry.h"
#include "sim/timeseries.h"

namespace gs {

namespace {

// Meanings by column name. Per-wheel columns (fl, fr, rl_f, rl_b, rr_f, rr_b) are described
// once per quantity below.
const std::map<std::string, std::string>& meanings() {
  static const std::map<std::string, std::string> m = [] {
    std::map<std::string, std::string> d = {
        {"t_s", "simulated time from the end of the settling phase"},
        {"throttle_pct", "throttle pedal (schedule)"},
        {"brake_pct", "service brake pedal (schedule)"},
        {"inching_pct", "inching pedal; 100 = clutch fully open (schedule)"},
        {"gear", "gear selected: sign = direction, 0 = neutral (F3 = 3, R1 = -1)"},
        {"gear_engaged", "gear actually engaged; 0 while a shift has the gear open"},
        {"mode", "operating mode: 0 park, 1 work & travel, 2 travel, 3 creep"},
        {"awd_button", "AWD button (0/1)"},
        {"awd_active", "AWD controller driving the front wheels (0/1)"},
        {"engine_speed_rpm", "engine speed"},
        {"engine_desired_rpm", "governor set point from the throttle (thesis eq. 3.1)"},
        {"engine_torque_Nm", "governor torque, gross (indicated), before friction (thesis eq. 3.2)"},
        {"engine_friction_Nm", "engine friction torque (thesis eq. 3.3)"},
        {"clutch_torque_Nm", "torque through the modulated clutch into the transmission"},
        {"pump_load_torque_Nm", "hydrostatic pump load on the engine shaft"},
        {"vehicle_speed_kmh", "forward speed of the rear frame (signed)"},
        {"pump_displacement_cc", "pump displacement, signed with the flow direction (cm^3/rev)"},
        {"motor_displacement_left_cc", "left front wheel-motor displacement (cm^3/rev)"},
        {"motor_displacement_right_cc", "right front wheel-motor displacement (cm^3/rev)"},
        {"pressure_high_bar", "high-side line pressure of the front-drive circuit"},
        {"pressure_low_bar", "low-side line pressure of the front-drive circuit"},
        {"front_torque_desired_Nm", "front-axle wheel torque the AWD controller asks for (sum of both wheels)"},
        {"front_torque_actual_Nm", "front-axle wheel torque delivered by the wheel motors (sum)"},
        {"wheel_speed_rear_rpm", "mean spin of the four tandem wheels"},
        {"traction_front_N", "longitudinal ground force on the front tyres (sum, + forward)"},
        {"traction_rear_N", "longitudinal ground force on the tandem tyres (sum, + forward)"},
        {"normal_front_N", "contact normal force on the front tyres (sum)"},
        {"normal_rear_N", "contact normal force on the tandem tyres (sum)"},
        {"slip_front", "mean longitudinal slip of the front tyres (-1..1)"},
        {"slip_rear", "mean longitudinal slip of the tandem tyres (-1..1)"},
        {"diff_lock", "flow divider in the locked (equal split) position (0/1)"},
        {"pump_flow_lpm", "pump delivery into the high side"},
        {"relief_flow_lpm", "flow over the cross-port relief valves"},
        {"flushing_flow_lpm", "flow out through the flushing valve"},
        {"hydraulic_power_in_kW", "hydraulic power the pump delivers (p dQ)"},
        {"hydraulic_power_out_kW", "hydraulic power the wheel motors take"},
        {"x_m", "tandem centre, world x (the terrain rises along +x)"},
        {"y_m", "tandem centre, world y"},
        {"z_m", "tandem centre, world z"},
        {"pitch_deg", "rear-frame pitch, + nose up"},
        {"heading_deg", "rear-frame heading from +x"},
        {"articulation_deg", "frame articulation angle"},
        {"steer_cmd_deg", "articulation command (schedule `steer_deg`)"},
        {"blade_force_N", "draft force at the blade edge (schedule)"},
        {"rear_diff_lock", "rear differential lock (schedule, 0/1)"},
        {"sprocket_torque_left_Nm", "drive torque into the left tandem (at the wheels)"},
        {"sprocket_torque_right_Nm", "drive torque into the right tandem (at the wheels)"},
        {"load_speed_kmh", "load car set speed (schedule; 0 = no load car)"},
        {"draft_demand_N", "draft asked of the blade or load car (schedule or load-car controller)"},
        {"draft_force_N", "draft actually applied: a resistance, zero at standstill (models/params/vehicle.xml blade.*)"},
        {"draft_power_kW", "draft force x travel speed: the drawbar work rate"},
        {"wheel_steer_cmd_deg", "front wheels' mean (bicycle) steer command, + = left of the front frame (schedule)"},
        {"wheel_steer_deg", "front wheels' actual mean steer: the steer sensor the AWD controller reads (src/sim/steering.h)"},
        {"steer_fl_cmd_deg", "front left knuckle's Ackermann command, + = left (src/sim/steering.h)"},
        {"steer_fr_cmd_deg", "front right knuckle's Ackermann command, + = left"},
        {"steer_fl_deg", "front left knuckle's actual steer angle, + = left"},
        {"steer_fr_deg", "front right knuckle's actual steer angle, + = left"},
        {"lean_cmd_deg", "front wheels' lean command, + = tops to the left (schedule)"},
        {"lean_fl_deg", "front left wheel's actual lean, + = top to the left"},
        {"lean_fr_deg", "front right wheel's actual lean, + = top to the left"},
        {"fuel_rate_lph", "engine fuel flow from the BSFC map at this speed and torque (models/params/engine.xml)"},
    };
    const char* place[kWheels] = {"front left",        "front right",        "left tandem, front",
                                   "left tandem, back", "right tandem, front", "right tandem, back"};
    for (int w = 0; w < kWheels; ++w) {
      const std::string id = kWheelNames[w], where = place[w];
      d["normal_" + id + "_N"] = "contact normal force, " + where;
      d["traction_" + id + "_N"] = "longitudinal ground force, " + where + " (+ forward)";
      d["slip_" + id] = "longitudinal slip, " + where;
      d["wheel_speed_" + id + "_rpm"] = "wheel spin about its axle, " + where;
    }
    return d;
  }();
  return m;
}

}  // namespace

std::string unitOfColumn(const std::string& name) {
  static const std::vector<std::pair<std::string, std::string>> suffix = {
      {"_kmh", "km/h"}, {"_rpm", "rpm"}, {"_pct", "%"}, {"_deg", "deg"}, {"_bar", "bar"}, {"_lpm", "L/min"},
      {"_kW", "kW"},    {"_Nm", "N m"},  {"_cc", "cm^3/rev"}, {"_N", "N"}, {"_m", "m"},   {"_s", "s"}};
  for (const auto& [s, u] : suffix)
    if (name.size() > s.size() && name.compare(name.size() - s.size(), s.size(), s) == 0) return u;
  return "-";
}

std::vector<ColumnDoc> timeseriesColumnDocs() {
  std::vector<ColumnDoc> out;
  std::stringstream ss(TimeseriesWriter::header());
  for (std::string c; std::getline(ss, c, ',');) {
    const auto it = meanings().find(c);
    std::string meaning = it == meanings().end() ? "" : it->second;
    for (const DriveColumn& dc : frontDriveColumns())
      if (c == dc.name) meaning = dc.meaning;
    if (meaning.empty())
      throw std::logic_error("timeseries column " + c + " has no meaning in src/sim/columns.cpp or its drive plugin's table");
    out.push_back({c, unitOfColumn(c), meaning});
  }
  return out;
}

std::string columnsMarkdown() {
  std::ostringstream os;
  os << "# timeseries.csv columns\n\n"
     << "Generated by `grader-sim columns` from the writer's column list (src/sim/timeseries.cpp) and\n"
     << "src/sim/columns.cpp; a test fails when this file is out of date. One row per `output_dt`;\n"
     << "columns are looked up by name (new ones are appended), and every name appears once. The unit is\n"
     << "the name's suffix; `-` is a count, flag or ratio.\n\n"
     << "| column | unit | meaning |\n|---|---|---|\n";
  for (const ColumnDoc& c : timeseriesColumnDocs()) os << "| `" << c.name << "` | " << c.unit << " | " << c.meaning << " |\n";
  return os.str();
}

}  // namespace gs
