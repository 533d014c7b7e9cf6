#pragma once
// MuJoCo glue for the machine: binds the powertrain, service brakes and tyre models to the
// grader's joints, tendons, actuators and tyre geoms by name, and moves data between them once
// per step (after mj_step1, before mj_step2). The physics lives in src/powertrain and src/tyre.
#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <vector>

#include "core/params.h"
#include "implement/draft.h"
#include "powertrain/fuel_map.h"
#include "powertrain/powertrain.h"
#include "scenario/scenario.h"
#include "sim/signals.h"
#include "sim/steering.h"
#include "tyre/tyre_model.h"

namespace gs {

// Model ids the binding needs, resolved by name; throws InputError if the MJCF lacks one.
struct VehicleIds {
  int root_body, rear_frame, front_frame, blade_site, tandem_site;
  int root_qpos, root_dof, articulation_jnt;
  int wheel_body[kWheels], wheel_jnt[kWheels], wheel_dof[kWheels], tyre_geom[kWheels];
  int act_drive_left, act_drive_right, act_drive_fl, act_drive_fr, act_articulation;
  int act_steer_fl, act_steer_fr, act_lean_fl, act_lean_fr;
  int steer_jnt[2], lean_jnt[2];  // left, right
  int act_brake[kWheels];
  int ten_drive_left, ten_drive_right;
  static VehicleIds resolve(const mjModel* m, const std::string& file);
};

// Adjusts a compiled model to the parameters: total mass, static front-axle share, tyre contacts
// switched to normal-only (condim 1; the tyre model supplies the tangential forces).
void applyVehicleParams(mjModel* m, const VehicleIds& ids, const ParamSet& p);

class Vehicle {
 public:
  // `modelFile` names the MJCF in errors (a body or joint the binding needs is missing).
  Vehicle(const mjModel* m, const ParamSet& p, const TerrainSpec& terrain, const InitialState& init,
          const std::string& modelFile);
  // A copy of every state it carries (powertrain, tyres, brakes, load car, last contacts): what
  // Simulation::saveState keeps. Everything in it is a value; the powertrain is copied deep.
  Vehicle(const Vehicle& o);
  Vehicle& operator=(const Vehicle& o);
  // Puts the machine at the start of the terrain (mjData only; the vehicle's own states start
  // fresh when it is constructed).
  void reset(const mjModel* m, mjData* d) const;
  // After mj_step1: computes and applies every force and actuator command for this step.
  void beforeStep(const mjModel* m, mjData* d, const OperatorInputs& in, double dt,
                  double pump_load_torque_Nm);
  // After mj_step2: reads the contact normal forces of the finished step, fills signals.
  void afterStep(const mjModel* m, mjData* d);
  const Signals& signals() const { return sig_; }
  const VehicleIds& ids() const { return ids_; }
  double engineSpeedRadps() const { return powertrain_->engine().speedRadps(); }
  double wheelRadius() const { return tyreParams_.rolling_radius_m; }
  // Every state that evolves (core/archive.h): tyres, brakes, the rig's dynamometer, the
  // powertrain, the load car, the last contacts and signals. The rest is the scenario's.
  template <class Ar>
  void visit(Ar& ar) {
    ar(tyres_, brakes_, dyno_, *powertrain_, loadCar_, contact_, normalPrev_, onLeftTrack_, sig_);
  }

 private:
  void resetStates();
  struct Contact {
    int n = 0;
    mjtNum pos[3] = {0, 0, 0};
    mjtNum normal[3] = {0, 0, 0};  // from terrain into the tyre
    template <class Ar>
    void visit(Ar& ar) {
      ar(n, pos, normal);
    }
  };
  int wheelOf(const mjContact& con, mjtNum* sign) const;  // wheel index of a contact, -1 if none
  void collectContacts(const mjData* d);
  void applyTyres(const mjModel* m, mjData* d, double dt);
  void applyBladeAndAir(const mjModel* m, mjData* d, const OperatorInputs& in, double dt);

  VehicleIds ids_;
  TerrainSpec terrain_;
  InitialState initial_;
  SteerGeometry steer_;  // read from the model once (sim/steering.h)
  TyreParams tyreParams_;
  SurfaceParams surfLeft_, surfRight_;
  std::vector<TyreModel> tyres_;
  std::vector<ServiceBrake> brakes_;
  std::vector<FrictionElement> dyno_;  // front wheels on a rig: the dynamometer
  std::unique_ptr<Powertrain> powertrain_;
  FuelMap fuel_;
  LoadCar loadCar_;
  double draftRegSpeed_;
  double airDensity_, dragArea_, windSpeed_;
  std::vector<int> geomWheel_;  // geom id -> wheel index, -1 otherwise
  std::array<Contact, kWheels> contact_{};
  std::array<double, kWheels> normalPrev_{};
  std::array<bool, kWheels> onLeftTrack_{};
  Signals sig_;
};

}  // namespace gs
