#pragma once
// Diesel powertrain of the rear (tandem) drive: throttle map (eq. 3.1) -> PI governor (eq. 3.2)
// -> engine with friction (eq. 3.3) -> clutch/inching -> 6F/3R transmission with total ratio and
// efficiency (eq. 3.4-3.5) -> open/lockable differential -> left/right tandem drive tendons.
//
// One step, given the sprocket (drive tendon) speeds MuJoCo produced at the start of the step:
//   1. the transmission follows the gear command (open while shifting);
//   2. the clutch wind-up advances with the start-of-step speeds (consistent with MuJoCo's
//      semi-implicit Euler, so positions of engine and wheels agree);
//   3. the engine speed steps by backward Euler with the governor and clutch torques as exact
//      piecewise-linear functions of the new engine speed (see engine.h);
//   4. the output torque K_out phi + C_out (w_e_new/i - w_out) is split by the differential.
// The sprocket torques are applied by MuJoCo over the coming step (explicitly). Positive sprocket
// speed and torque = forward motion. SI inside; rpm only where a name says rpm.
#include "core/params.h"
#include "powertrain/brake.h"
#include "powertrain/clutch.h"
#include "powertrain/differential.h"
#include "powertrain/engine.h"
#include "powertrain/governor.h"
#include "powertrain/throttle.h"
#include "powertrain/transmission.h"

namespace gs {

struct PowertrainParams {
  ThrottleParams throttle;
  EngineParams engine;
  GovernorParams governor;
  TransmissionParams transmission;
  ClutchParams clutch;
  DifferentialParams differential;
  static PowertrainParams from(const ParamSet& ps);
};

struct PowertrainInput {
  double dt_s = 0.002;
  double throttle_pct = 0;
  double inching_pct = 0;
  int gear_cmd = 0;  // -3..6
  bool diff_lock = false;
  double sprocket_speed_left_radps = 0, sprocket_speed_right_radps = 0;  // drive tendon velocities
  double pump_load_torque_Nm = 0;  // hydrostatic pump load on the engine shaft
};

struct PowertrainOutput {
  double sprocket_torque_left_Nm = 0, sprocket_torque_right_Nm = 0;
  double engine_speed_rpm = 0;
  double engine_torque_Nm = 0;      // governor (indicated) torque
  double engine_net_torque_Nm = 0;  // indicated - friction
  double friction_torque_Nm = 0;
  double clutch_torque_Nm = 0;      // on the engine shaft (engine side)
  double desired_speed_rpm = 0;
  double ratio = 0;                 // signed total ratio, 0 in neutral/shift
  int gear_engaged = 0;             // 0 while shifting
  bool shifting = false, clutch_slipping = false;
  // additions
  double output_torque_Nm = 0;      // transmission output (sum of both sprockets before the lock)
  double diff_lock_torque_Nm = 0;   // lock torque, + on the right sprocket
  bool engine_stalled = false;      // fell below engine.stall_speed_rpm; stays stalled until reset
};

class Powertrain {
 public:
  explicit Powertrain(const PowertrainParams& p);
  // Engine at this speed (idle to start), governor integrator at the friction torque there (so
  // it starts in equilibrium), wind-ups released, the given gear engaged without a shift.
  void reset(double engine_speed_rpm, int engaged_gear = 0);
  // Throws std::invalid_argument on a non-positive dt, non-finite input or gear out of range.
  PowertrainOutput step(const PowertrainInput& in);

  const PowertrainParams& params() const { return p_; }
  const Engine& engine() const { return engine_; }
  const Transmission& transmission() const { return transmission_; }
  // Every evolving state of the driveline (core/archive.h); the parameters are the scenario's.
  template <class Ar>
  void visit(Ar& ar) {
    ar(engine_, governor_, transmission_, clutch_, differential_);
  }

 private:
  PowertrainParams p_;
  Engine engine_;
  Governor governor_;
  Transmission transmission_;
  Clutch clutch_;
  Differential differential_;
};

}  // namespace gs
