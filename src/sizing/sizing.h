#pragma once
// Hydrostatic drive sizing (thesis section 2.2): conversion range, configuration rule, pump and
// motor displacements, motor speed, flow, power, torque, catalogue choice and limit checks.
// Pure computation: no MuJoCo, no output files. See src/sizing/README.md for the SPEC format.
#include <functional>
#include <string>
#include <vector>

#include "core/units.h"

namespace gs::sizing {

// ---- exact unit constants (the thesis rounds some of them; see README "Where the thesis rounds")
// eq. 2.3/2.4: V [cc] * n [rpm] * dp [bar] / 600000 = P [kW] = v [km/h] * F [N] / 3600, so
// V = K * v * F / (dp * n) with K = 600000 / 3600 = 1000/6 = 166.67. The thesis writes 170 (+2.0 %).
constexpr double kDisplacementConst = 1000.0 / 6.0;
// eq. 2.5: [rpm] = K * [km/h] * i / [m]; K = 60 / (2 pi 3.6) = 2.6526. The thesis writes 2.65.
constexpr double kMotorSpeedConst = 60.0 / (2.0 * kPi * 3.6);
// eq. 2.1: [km/h]*[N]/3600 = [kW] (exact: 3.6 km/h per m/s times 1000 W per kW).
constexpr double kKmhNToKw = 3600.0;
// eq. 2.8: Q [l/min] = V [cc] * n [rpm] / 1000.
constexpr double kCcRpmToLpm = 1000.0;
// eq. 2.7: P [kW] = dp [bar] * Q [l/min] / 600 (exact: 1e5 Pa * 1e-3/60 m3/s / 1e3 W).
constexpr double kBarLpmToKw = 600.0;
// eq. 2.27: T [Nm] = V [cc] * dp [bar] / (20 pi) (exact: 1e-6 m3 * 1e5 Pa / 2 pi).
constexpr double kTorqueDenom = 20.0 * kPi;
// Table 2.1: R <= 3 -> variable pump only; R > 3 -> variable pump and variable motor.
constexpr double kConversionRangePumpOnly = 3.0;

// ---- the formulas, each in the thesis' units (the name says the unit)
double conversionRange(double v_max_kmh, double F_max_N, double eta_t, double eta_g,
                       double P_kW);                                              // eq. 2.1
double pumpDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_pump_rpm,
                          double eta_t, double eta_g, double R_pump);             // eq. 2.3
double motorDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_motor_rpm,
                           double eta_hm, double eta_g);                          // eq. 2.4 (all motors)
double motorSpeedRpm(double v_kmh, double hub_ratio, double r_w_m);               // eq. 2.5
double vehicleSpeedKmh(double n_motor_rpm, double hub_ratio, double r_w_m);       // inverse of 2.5
double flowLpm(double V_cc, double n_rpm, double eta_vol);                        // eq. 2.8
double hydraulicPowerKw(double dp_bar, double Q_lpm);                             // eq. 2.7
double motorTorqueNm(double V_cc, double dp_bar);                                 // eq. 2.27
double dpForTorqueBar(double T_Nm, double V_cc);                                  // eq. 2.27 inverted
std::string shortNumber(double v);    // 6 significant digits, for messages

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
// One axle of the vehicle. Axles with motors > 0 are driven by the hydrostatic drive; the others
// only carry load (they matter for the load shares and the weight transfer).
struct Axle {
  std::string name;
  double load_share = 0;              // static axle load / weight on level ground
  int motors = 0;                     // hydrostatic wheel motors on this axle
  double mu = 0;                      // tyre-ground friction of this axle
  double x_m = 0;                     // longitudinal position from the CG, + forward (weight transfer)
  int line = 0;
};

struct Spec {
  std::string file, name;
  int line_root = 1, line_vehicle = 0, line_requirements = 0, line_drive = 0, line_components = 0;
  // vehicle
  double mass_kg = 0, wheel_radius_m = 0;
  double front_axle_share = 0;        // given, or with <axle>: the driven axles' load share
  double cg_height_m = 0;             // 0: no weight transfer (static axle loads)
  std::vector<Axle> axles;            // every axle; from <axle> or built from front_axle_share
  bool axles_given = false;           // <axle> elements were given
  // requirements
  bool max_speed_given = false;       // required in sizing, optional in --check
  double max_speed_kmh = 0;
  bool traction_given = false;
  double traction_N = 0;              // hydrostatic drive traction (overrides eq. 2.6)
  double grade_percent = 0, rolling_resistance = 0, acceleration_mps2 = 0;
  bool grade_given = false;
  double mu = 0;                      // tyre-ground friction (default of every axle)
  std::string surface;                // preset the mu / rolling resistance came from ("" if none)
  // drive
  double power_regulation_kW = 0;     // pump input power the AWD may take (power regulation)
  double pump_speed_rpm = 0;          // pump speed at full engine speed
  double pto_ratio = 1;               // pump speed / engine speed
  double max_dp_bar = 0;
  double hub_ratio = 0;
  int motors = 2;                     // all hydrostatic motors (sum over the axles)
  int pumps = 1;                      // pumps sharing the motors (2: dual pump on a PTO)
  double traction_share = 0;          // share of eq. 2.6's traction the hydrostatic drive delivers
  bool traction_share_given = false;
  // efficiencies
  double eta_pump_vol = 0, eta_pump_hm = 0, eta_motor_vol = 0, eta_motor_hm = 0, eta_hub = 0;
  bool laminar_leakage = false;       // eq. 2.11/2.14: leakage ~ dp, the eta_vol hold at max_dp
  // components (size --check): the given drive
  bool components_given = false;
  double pump_cc = 0;                 // each pump
  double pump_stroke_limit = 1;       // largest pump stroke (stroke limiter / ECU), fraction of Vg max
  double motor_cc = 0, motor_min_cc = 0;  // each motor, Vg max and Vg min
  bool motor_from_torque = false;     // motor_cc came from motor_torque_Nm
  double motor_torque_Nm = 0;
  std::vector<double> motor_settings_cc;  // displacements tabulated (Vg max .. Vg min)
  double pump_max_speed_rpm = 0, motor_max_speed_rpm = 0, motor_max_speed_reduced_rpm = 0;  // 0: not given
  double pump_leakage_lpm_per_bar = -1, motor_leakage_lpm_per_bar = -1;  // < 0: not given
  // where the constants came from
  double gravity_mps2 = 9.81;
  int table_points = 28;
  std::string pumps_file, motors_file;
};

// Reads and validates a SPEC; defaults from modelsDir/catalogue/sizing_defaults.xml, surface
// presets from modelsDir/params (surface.NAME.mu, surface.NAME.rolling_resistance).
Spec loadSpec(const std::string& path, const std::string& modelsDir);

// Normal load on each axle [N] on a grade (rad) while accelerating (m/s2): the static shares times
// m g cos(a), minus the pitch moment m (g sin a + acc) h spread over the axles as on equal springs
// (two axles: exactly the textbook m (g sin a + acc) h / L off the front axle). Never below 0.
std::vector<double> axleLoadsN(const Spec& s, double grade_rad, double acceleration_mps2);

// Grade (rad) a traction force F(grade) can hold at steady speed against m g (sin a + f cos a):
// the largest a in [0, 60 deg] with F(a) >= resistance, by bisection (F may fall with a through
// the adhesion and the weight transfer). Closed form for a constant F:
// a = asin(F / (m g sqrt(1 + f^2))) - atan(f).
double gradeabilityRad(const Spec& s, const std::function<double(double)>& F);

// ---- the result: every name carries its unit
struct TractionPoint {
  double speed_kmh, traction_N, power_kW;
  const char* limit;                  // "pressure", "power", "speed"
};

// One driven axle of the drive as built (both modes).
struct AxleResult {
  std::string name;
  int motors = 0;
  double normal_N = 0;                // level ground, static
  double normal_design_N = 0;         // on the design grade while accelerating (sizing mode)
  double pressure_limit_N = 0;        // its motors at Vg max and max_dp (eq. 2.27, hub, wheel)
  double adhesion_limit_N = 0;        // mu x normal load, level ground
  double traction_N = 0;              // the smaller of the two
  const char* limit = "pressure";     // "pressure" or "adhesion"
  double gradeability_rad = 0;        // this axle alone driving the whole machine
};

// One motor displacement setting (Vg max, the settings given, Vg min) with full pump flow.
struct SettingResult {
  double motor_cc = 0;
  double max_speed_kmh = 0;           // full pump flow at max_dp efficiencies (or a speed limit)
  const char* speed_limit = "flow";   // "flow" or "motor speed"
  double light_speed_kmh = 0;         // full pump flow at the rolling-resistance pressure (leakage)
  double traction_N = 0;              // pressure limit at this displacement, adhesion per axle
  double traction_at_max_speed_N = 0; // also under the power regulation at max_speed_kmh
  double gradeability_rad = 0;        // with traction_N
};
struct Result {
  // required traction (eq. 2.6)
  double grade_rad = 0;
  double F_rolling_N = 0, F_climbing_N = 0, F_acceleration_N = 0, F_required_N = 0;
  double F_front_required_N = 0;      // the hydrostatic drive's share (or traction_N when given)
  double front_axle_load_N = 0, F_adhesion_N = 0;  // driven axles' load on the grade; sum mu * load
  bool adhesion_binding = false;
  double F_design_N = 0;              // min(front required, adhesion)
  // efficiencies
  double eta_t = 0, eta_g = 0;
  // eq. 2.1, Table 2.1, eq. 2.2
  double corner_power_kW = 0;         // F_design * v_max / 3600 (output corner power)
  double R = 0;
  bool variable_motor = false;
  std::string configuration;
  double R_pump = 0, R_motor = 0;
  // eq. 2.5, 2.3, 2.4 (theoretical, exact constants); *_thesis: with the thesis' 170 and 2.65
  double n_motor_max_rpm = 0, n_motor_max_rpm_thesis = 0;
  double V_pump_req_cc = 0, V_pump_req_cc_thesis = 0;
  double V_pump_flow_cc = 0;          // pump the chosen motors need at v_max (eq. 2.8 backwards)
  double V_motor_total_req_cc = 0, V_motor_total_req_cc_thesis = 0, V_motor_req_cc = 0;
  double engine_speed_rpm = 0;
  // chosen catalogue units
  CatalogueUnit pump, motor;
  double V_motor_min_cc = 0;          // set so that the full pump flow gives v_max
  double pump_stroke_limit = 1;       // < 1 where a larger pump than needed must be capped to v_max
  // performance of the chosen design
  double Q_pump_max_lpm = 0;          // eq. 2.8 at full stroke and pump speed
  double Q_motor_lpm = 0;             // per motor at v_max
  double pump_corner_power_kW = 0;    // eq. 2.7: max_dp * Q_max / 600
  double motor_torque_theoretical_Nm = 0;  // eq. 2.27 at Vg max, max_dp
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
  // drive as built, per driven axle and in total (tractive effort, gradeability, settings)
  std::vector<AxleResult> axles;
  double traction_N = 0;              // sum over the axles of min(pressure, adhesion)
  double common_pressure_traction_N = 0;  // one pressure for all motors: first axle to slip caps it
  double gradeability_rad = 0;        // all driven axles, rolling resistance, weight transfer
  double gradeability_textbook_percent = 0;  // 100 F / W - 100 f (small-angle shop form)
  std::vector<SettingResult> settings;
  double R_design = 0, R_motor_design = 0, R_pump_design = 0;  // eq. 2.1 of the built drive
  // leakage (eq. 2.11/2.14): coefficients per unit, and running light at Vg min
  double pump_leakage_lpm_per_bar = 0, motor_leakage_lpm_per_bar = 0;
  double dp_light_bar = 0, v_light_kmh = 0, eta_pump_vol_light = 0, eta_motor_vol_light = 0;
  // catalogue: a part not found is sized theoretically and named here
  bool pump_from_catalogue = true, motor_from_catalogue = true;
  std::vector<std::string> shortfalls;
  // --check against the requirements the SPEC gives (NaN where not given)
  bool check_mode = false;
  double speed_vs_required = 0, grade_vs_required = 0, traction_vs_required = 0;
  std::vector<std::string> missed;  // requirements the given drive does not meet (also in warnings)
  std::vector<std::string> warnings;
  std::vector<TractionPoint> characteristic;
};

// Sizes the drive; InputError (naming the SPEC's file and line) on impossible combinations. A
// catalogue that has no fitting unit is not an error: the theoretical unit is used and named in
// shortfalls.
Result size(const Spec& s, const std::vector<CatalogueUnit>& pumps,
            const std::vector<CatalogueUnit>& motors);

// Reverse mode (size --check): the performance of the components the SPEC gives.
Result check(const Spec& s);

// Performance of the drive in r.pump, r.motor, r.V_motor_min_cc (both modes).
void performance(const Spec& s, Result& r);

// The smallest unit of `units` (sorted by size) not below need_cc that meets the SPEC's pressure
// and speed_rpm (`reduced`: the speed limit at reduced displacement); else the theoretical unit,
// with the shortfall named in r.shortfalls. `what` = "pump" or "motor"; found: from the catalogue.
CatalogueUnit chooseUnit(const Spec& s, Result& r, const std::vector<CatalogueUnit>& units, double need_cc,
                         double speed_rpm, bool reduced, const std::string& what, bool& found);

// Traction force the chosen design can deliver at speed v [km/h] (Fig 2.3 characteristic):
// min(pressure limit, power regulation), zero above the maximum speed.
TractionPoint tractionAt(const Spec& s, const Result& r, double v_kmh);

}  // namespace gs::sizing
