#pragma once
// Hydrostatic drive sizing (thesis section 2.2): conversion range, configuration rule, pump and
// motor displacements, motor speed, flow, power, torque, catalogue choice and limit checks.
// Pure computation: no MuJoCo, no output files. See src/sizing/README.md for the SPEC format.
#include <string>
#include <vector>

namespace gs::sizing {

// ---- exact unit constants (the thesis rounds some of them; see README "Where the thesis rounds")
constexpr double kPi = 3.14159265358979323846;
// eq 2.3/2.4: V [cc] * n [rpm] * dp [bar] / 600000 = P [kW] = v [km/h] * F [N] / 3600, so
// V = K * v * F / (dp * n) with K = 600000 / 3600 = 1000/6 = 166.67. The thesis writes 170 (+2.0 %).
constexpr double kDisplacementConst = 1000.0 / 6.0;
// eq 2.5: [rpm] = K * [km/h] * i / [m]; K = 60 / (2 pi 3.6) = 2.6526. The thesis writes 2.65.
constexpr double kMotorSpeedConst = 60.0 / (2.0 * kPi * 3.6);
// eq 2.1: [km/h]*[N]/3600 = [kW] (exact: 3.6 km/h per m/s times 1000 W per kW).
constexpr double kKmhNToKw = 3600.0;
// eq 2.8: Q [l/min] = V [cc] * n [rpm] / 1000.
constexpr double kCcRpmToLpm = 1000.0;
// eq 2.7: P [kW] = dp [bar] * Q [l/min] / 600 (exact: 1e5 Pa * 1e-3/60 m3/s / 1e3 W).
constexpr double kBarLpmToKw = 600.0;
// eq 2.27: T [Nm] = V [cc] * dp [bar] / (20 pi) (exact: 1e-6 m3 * 1e5 Pa / 2 pi).
constexpr double kTorqueDenom = 20.0 * kPi;
// Table 2.1: R <= 3 -> variable pump only; R > 3 -> variable pump and variable motor.
constexpr double kConversionRangePumpOnly = 3.0;

// ---- the formulas, each in the thesis' units (the name says the unit)
double conversionRange(double v_max_kmh, double F_max_N, double eta_t, double eta_g,
                       double P_kW);                                              // eq 2.1
double pumpDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_pump_rpm,
                          double eta_t, double eta_g, double R_pump);             // eq 2.3
double motorDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_motor_rpm,
                           double eta_hm, double eta_g);                          // eq 2.4 (all motors)
double motorSpeedRpm(double v_kmh, double hub_ratio, double r_w_m);               // eq 2.5
double vehicleSpeedKmh(double n_motor_rpm, double hub_ratio, double r_w_m);       // inverse of 2.5
double flowLpm(double V_cc, double n_rpm, double eta_vol);                        // eq 2.8
double hydraulicPowerKw(double dp_bar, double Q_lpm);                             // eq 2.7
double motorTorqueNm(double V_cc, double dp_bar);                                 // eq 2.27
double dpForTorqueBar(double T_Nm, double V_cc);                                  // eq 2.27 inverted

// ---- catalogue (models/catalogue/pumps.xml, motors.xml)
struct CatalogueUnit {
  std::string series, source;
  double size_cc = 0;
  double max_speed_rpm = 0;           // at Vg max
  double max_speed_reduced_rpm = 0;   // motors: at reduced displacement (pumps: = max_speed_rpm)
  double min_displacement_fraction = 0;  // motors: smallest Vg min / Vg max
  double nominal_pressure_bar = 0, max_pressure_bar = 0;
  std::string file;
  int line = 0;
};
// kind is "pumps" or "motors" (the root element). InputError on any format error.
std::vector<CatalogueUnit> loadCatalogue(const std::string& path, const std::string& kind);

// ---- the SPEC
struct Spec {
  std::string file, name;
  int line_root = 1, line_vehicle = 0, line_requirements = 0, line_drive = 0;
  // vehicle
  double mass_kg = 0, front_axle_share = 0, wheel_radius_m = 0;
  // requirements
  double max_speed_kmh = 0;
  bool traction_given = false;
  double traction_N = 0;              // hydrostatic drive traction (overrides eq 2.6)
  double grade_percent = 0, rolling_resistance = 0, acceleration_mps2 = 0;
  double mu = 0;                      // front tyre-ground friction
  std::string surface;                // preset the mu / rolling resistance came from ("" if none)
  // drive
  double power_regulation_kW = 0;     // pump input power the AWD may take (power regulation)
  double pump_speed_rpm = 0;          // pump speed at full engine speed
  double pto_ratio = 1;               // pump speed / engine speed
  double max_dp_bar = 0;
  double hub_ratio = 0;
  int motors = 2;
  double traction_share = 0;          // share of eq 2.6's traction the front drive delivers
  bool traction_share_given = false;
  // efficiencies
  double eta_pump_vol = 0, eta_pump_hm = 0, eta_motor_vol = 0, eta_motor_hm = 0, eta_hub = 0;
  // where the constants came from
  double gravity_mps2 = 9.81;
  int table_points = 28;
  std::string pumps_file, motors_file;
};

// Reads and validates a SPEC; defaults from modelsDir/catalogue/sizing_defaults.xml, surface
// presets from modelsDir/params (surface.NAME.mu, surface.NAME.rolling_resistance).
Spec loadSpec(const std::string& path, const std::string& modelsDir);

// ---- the result: every name carries its unit
struct TractionPoint {
  double speed_kmh, traction_N, power_kW;
  const char* limit;                  // "pressure", "power", "speed"
};

struct Result {
  // required traction (eq 2.6)
  double grade_rad = 0;
  double F_rolling_N = 0, F_climbing_N = 0, F_acceleration_N = 0, F_required_N = 0;
  double F_front_required_N = 0;      // the front drive's share (or traction_N when given)
  double front_axle_load_N = 0, F_adhesion_N = 0;  // mu * front axle load
  bool adhesion_binding = false;
  double F_design_N = 0;              // min(front required, adhesion)
  // efficiencies
  double eta_t = 0, eta_g = 0;
  // eq 2.1, Table 2.1, eq 2.2
  double corner_power_kW = 0;         // F_design * v_max / 3600 (output corner power)
  double R = 0;
  bool variable_motor = false;
  std::string configuration;
  double R_pump = 0, R_motor = 0;
  // eq 2.5, 2.3, 2.4 (theoretical, exact constants); *_thesis: with the thesis' 170 and 2.65
  double n_motor_max_rpm = 0, n_motor_max_rpm_thesis = 0;
  double V_pump_req_cc = 0, V_pump_req_cc_thesis = 0;
  double V_pump_flow_cc = 0;          // pump the chosen motors need at v_max (eq 2.8 backwards)
  double V_motor_total_req_cc = 0, V_motor_total_req_cc_thesis = 0, V_motor_req_cc = 0;
  double engine_speed_rpm = 0;
  // chosen catalogue units
  CatalogueUnit pump, motor;
  double V_motor_min_cc = 0;          // set so that the full pump flow gives v_max
  // performance of the chosen design
  double Q_pump_max_lpm = 0;          // eq 2.8 at full stroke and pump speed
  double Q_motor_lpm = 0;             // per motor at v_max
  double pump_corner_power_kW = 0;    // eq 2.7: max_dp * Q_max / 600
  double motor_torque_theoretical_Nm = 0;  // eq 2.27 at Vg max, max_dp
  double motor_torque_Nm = 0;              // times eta_hm
  double wheel_torque_Nm = 0;              // per wheel: motor torque * i * eta_g
  double F_max_N = 0;                 // all motors at Vg max and max_dp
  double v_max_kmh = 0;               // full pump flow through all motors at Vg min
  double v_corner_kmh = 0;            // where the power regulation starts to limit traction
  double v_full_stroke_kmh = 0;       // motors at Vg max, pump at full stroke
  double output_power_kW = 0;         // eta_t * eta_g * P at the wheels
  double pump_input_torque_Nm = 0;    // at max_dp, full stroke (over eta_hm of the pump)
  // limit checks and margins (positive = inside the limit)
  double n_motor_at_vmax_rpm = 0, n_motor_at_full_stroke_rpm = 0;
  double pump_speed_margin = 0, motor_speed_margin = 0, motor_speed_vgmax_margin = 0;
  double pump_pressure_margin = 0, motor_pressure_margin = 0;  // vs nominal pressure
  double traction_margin = 0;         // F_max / F_design - 1
  double adhesion_use = 0;            // F_max / F_adhesion
  std::vector<std::string> warnings;
  std::vector<TractionPoint> characteristic;
};

// Sizes the drive; InputError (naming the SPEC's file and line) on impossible combinations.
Result size(const Spec& s, const std::vector<CatalogueUnit>& pumps,
            const std::vector<CatalogueUnit>& motors);

// Traction force the chosen design can deliver at speed v [km/h] (Fig 2.3 characteristic):
// min(pressure limit, power regulation), zero above the maximum speed.
TractionPoint tractionAt(const Spec& s, const Result& r, double v_kmh);

}  // namespace gs::sizing
