// The sizing formulas of thesis 2.2 (eq. 2.1-2.8, 2.27) in the thesis' units, and the number
// format the messages use.
#include <sstream>
#include <string>

#include "sizing/sizing.h"

namespace gs::sizing {

double conversionRange(double v_max_kmh, double F_max_N, double eta_t, double eta_g, double P_kW) {
  return v_max_kmh * F_max_N / (kKmhNToKw * eta_t * eta_g * P_kW);
}

double pumpDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_pump_rpm,
                          double eta_t, double eta_g, double R_pump) {
  return kDisplacementConst * v_max_kmh * F_max_N /
         (dp_bar * n_pump_rpm * eta_t * eta_g * R_pump);
}

double motorDisplacementCc(double v_max_kmh, double F_max_N, double dp_bar, double n_motor_rpm,
                           double eta_hm, double eta_g) {
  return kDisplacementConst * v_max_kmh * F_max_N / (dp_bar * n_motor_rpm * eta_hm * eta_g);
}

double motorSpeedRpm(double v_kmh, double hub_ratio, double r_w_m) {
  return kMotorSpeedConst * v_kmh * hub_ratio / r_w_m;
}

double vehicleSpeedKmh(double n_motor_rpm, double hub_ratio, double r_w_m) {
  return n_motor_rpm * r_w_m / (kMotorSpeedConst * hub_ratio);
}

double flowLpm(double V_cc, double n_rpm, double eta_vol) { return V_cc * n_rpm * eta_vol / kCcRpmToLpm; }

double hydraulicPowerKw(double dp_bar, double Q_lpm) { return dp_bar * Q_lpm / kBarLpmToKw; }

double motorTorqueNm(double V_cc, double dp_bar) { return V_cc * dp_bar / kTorqueDenom; }

double dpForTorqueBar(double T_Nm, double V_cc) { return T_Nm * kTorqueDenom / V_cc; }

std::string shortNumber(double v) {
  std::ostringstream os;
  os.precision(6);
  os << v;
  return os.str();
}

}  // namespace gs::sizing
