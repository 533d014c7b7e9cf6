#include "sim/vehicle.h"

#include <cmath>
#include <string>

#include "core/input_error.h"
#include "core/units.h"
#include "sim/model_ids.h"
#include "sim/scene_builder.h"
#include "sim/wrench.h"

namespace gs {

namespace {

int need(const mjModel* m, mjtObj type, const std::string& name, const std::string& file) {
  return gs::need(m, type, name, file, "the simulator");
}

void normalize3(mjtNum v[3]) {
  const mjtNum n = mju_norm3(v);
  if (n > 0) mju_scl3(v, v, 1.0 / n);
}

}  // namespace

VehicleIds VehicleIds::resolve(const mjModel* m, const std::string& file) {
  VehicleIds id{};
  id.rear_frame = need(m, mjOBJ_BODY, "rear_frame", file);
  id.root_body = id.rear_frame;
  id.front_frame = need(m, mjOBJ_BODY, "front_frame", file);
  id.blade_site = need(m, mjOBJ_SITE, "blade_edge", file);
  id.tandem_site = need(m, mjOBJ_SITE, "tandem_centre", file);
  const int root = need(m, mjOBJ_JOINT, "root", file);
  id.root_qpos = m->jnt_qposadr[root];
  id.root_dof = m->jnt_dofadr[root];
  id.articulation_jnt = need(m, mjOBJ_JOINT, "articulation", file);
  for (int w = 0; w < kWheels; ++w) {
    const std::string n = kWheelNames[w];
    id.wheel_body[w] = need(m, mjOBJ_BODY, "wheel_" + n, file);
    id.wheel_jnt[w] = need(m, mjOBJ_JOINT, "wheel_" + n, file);
    id.wheel_dof[w] = m->jnt_dofadr[id.wheel_jnt[w]];
    id.tyre_geom[w] = need(m, mjOBJ_GEOM, "tyre_" + n, file);
    id.act_brake[w] = need(m, mjOBJ_ACTUATOR, "brake_" + n, file);
  }
  id.act_drive_left = need(m, mjOBJ_ACTUATOR, "drive_left", file);
  id.act_drive_right = need(m, mjOBJ_ACTUATOR, "drive_right", file);
  id.act_drive_fl = need(m, mjOBJ_ACTUATOR, "drive_fl", file);
  id.act_drive_fr = need(m, mjOBJ_ACTUATOR, "drive_fr", file);
  id.act_articulation = need(m, mjOBJ_ACTUATOR, "articulation", file);
  id.act_steer_fl = need(m, mjOBJ_ACTUATOR, "steer_fl", file);
  id.act_steer_fr = need(m, mjOBJ_ACTUATOR, "steer_fr", file);
  id.act_lean_fl = need(m, mjOBJ_ACTUATOR, "lean_fl", file);
  id.act_lean_fr = need(m, mjOBJ_ACTUATOR, "lean_fr", file);
  id.steer_jnt[0] = need(m, mjOBJ_JOINT, "steer_fl", file);
  id.steer_jnt[1] = need(m, mjOBJ_JOINT, "steer_fr", file);
  id.lean_jnt[0] = need(m, mjOBJ_JOINT, "lean_fl", file);
  id.lean_jnt[1] = need(m, mjOBJ_JOINT, "lean_fr", file);
  id.ten_drive_left = need(m, mjOBJ_TENDON, "drive_left", file);
  id.ten_drive_right = need(m, mjOBJ_TENDON, "drive_right", file);
  return id;
}

void applyVehicleParams(mjModel* m, const VehicleIds& ids, const ParamSet& p) {
  for (int w = 0; w < kWheels; ++w) m->geom_condim[ids.tyre_geom[w]] = 1;
  setPairsFromGeoms(m);  // the predefined pairs carry their own copy

  // Total mass: scale every body (mass and inertia) so the machine keeps its mass distribution.
  double total = 0;
  for (int b = 1; b < m->nbody; ++b) total += m->body_mass[b];
  const double scale = p.get("vehicle.mass_kg") / total;
  for (int b = 1; b < m->nbody; ++b) {
    m->body_mass[b] *= scale;
    for (int k = 0; k < 3; ++k) m->body_inertia[3 * b + k] *= scale;
  }
  total *= scale;

  // Static front-axle share on level ground: moments about the tandem centre (each walking beam
  // shares its pivot load between its wheels, so only the front axle and the pivot line matter).
  mjData* d = mj_makeData(m);
  mj_kinematics(m, d);
  const double xTandem = d->site_xpos[3 * ids.tandem_site];
  const double xFront = 0.5 * (d->xpos[3 * ids.wheel_body[FL]] + d->xpos[3 * ids.wheel_body[FR]]);
  double moment = 0;
  for (int b = 1; b < m->nbody; ++b) moment += m->body_mass[b] * (d->xipos[3 * b] - xTandem);
  const double want = p.get("vehicle.front_axle_share") * (xFront - xTandem) * total;
  // Move the rear frame's centre of mass (engine, counterweight) to make up the difference.
  m->body_ipos[3 * ids.rear_frame] += (want - moment) / m->body_mass[ids.rear_frame];
  mj_setConst(m, d);
  mj_deleteData(d);
}

Vehicle::Vehicle(const mjModel* m, const ParamSet& p, const TerrainSpec& terrain,
                 const InitialState& init, const std::string& modelFile)
    : ids_(VehicleIds::resolve(m, modelFile)),
      terrain_(terrain),
      initial_(init),
      steer_(SteerGeometry::fromModel(m, modelFile)),
      tyreParams_(TyreParams::from(p)),
      fuel_(FuelMapParams::from(p)),
      loadCar_(LoadCarParams{p.get("loadcar.kp_N_per_mps"), p.get("loadcar.ki_N_per_m"),
                             p.get("loadcar.max_force_N")}),
      draftRegSpeed_(p.get("blade.draft_reg_speed_mps")) {
  auto surf = [](const SurfaceRef& s) {
    SurfaceParams sp;
    sp.mu = s.mu;
    sp.rolling_resistance = s.rolling_resistance;
    sp.slip_peak = s.slip_peak;
    sp.slide_ratio = s.slide_ratio;
    return sp;
  };
  surfLeft_ = surf(terrain.left);
  surfRight_ = surf(terrain.right);
  const BrakeParams bp = BrakeParams::from(p);
  for (int w = 0; w < kWheels; ++w) {
    tyres_.emplace_back(tyreParams_, surfLeft_);
    brakes_.emplace_back(bp);
    dyno_.emplace_back(bp.stiffness_Nm_per_rad, bp.damping_Nms_per_rad);  // same 65 kg m^2 wheel: same stability
  }
  powertrain_ = std::make_unique<Powertrain>(PowertrainParams::from(p));
  airDensity_ = p.get("air.density_kgm3");
  dragArea_ = p.get("vehicle.drag_coefficient") * p.get("vehicle.frontal_area_m2");
  windSpeed_ = p.get("air.wind_speed_mps");
  geomWheel_.assign(m->ngeom, -1);
  for (int w = 0; w < kWheels; ++w) geomWheel_[ids_.tyre_geom[w]] = w;
  resetStates();
}

void Vehicle::resetStates() {
  for (auto& t : tyres_) t.reset();
  for (auto& b : brakes_) b.reset();
  for (auto& e : dyno_) e.reset();
  loadCar_.reset();
  powertrain_->reset(powertrain_->params().throttle.idle_speed_rpm);
  normalPrev_.fill(0.0);
  onLeftTrack_.fill(true);
  for (int w = 0; w < kWheels; ++w) tyres_[w].setSurface(surfLeft_);
  sig_ = Signals{};
}

void Vehicle::reset(const mjModel* m, mjData* d) const {
  mj_resetData(m, d);
  // Turn the level pose to the initial heading about z, then tilt it onto the terrain at x = 0
  // about the world y axis through the origin (a slope rises along +x).
  const double yaw = initial_.heading_deg * kPi / 180.0;
  const double a = terrainPitch(terrain_, 0.0);
  mjtNum qyaw[4] = {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)};
  mjtNum qtilt[4] = {std::cos(-a / 2), 0, std::sin(-a / 2), 0};
  mjtNum rot[4], out[4], pos[3];
  mju_mulQuat(rot, qtilt, qyaw);
  mjtNum* q = d->qpos + ids_.root_qpos;
  mju_rotVecQuat(pos, q, rot);
  mju_copy3(q, pos);
  mju_mulQuat(out, rot, q + 3);
  mju_copy4(q + 3, out);
  mj_forward(m, d);
}

int Vehicle::wheelOf(const mjContact& con, mjtNum* sign) const {
  // The contact normal points from geom1 to geom2: -1 flips it when the tyre is geom1.
  if (geomWheel_[con.geom1] >= 0) {
    if (sign) *sign = -1;
    return geomWheel_[con.geom1];
  }
  if (sign) *sign = 1;
  return geomWheel_[con.geom2];
}

void Vehicle::collectContacts(const mjData* d) {
  for (auto& c : contact_) c = Contact{};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& con = d->contact[i];
    mjtNum sign;
    const int w = wheelOf(con, &sign);
    if (w < 0) continue;
    Contact& c = contact_[w];
    c.n++;
    mju_addTo3(c.pos, con.pos);
    mju_addToScl3(c.normal, con.frame, sign);
  }
  for (auto& c : contact_) {
    if (c.n == 0) continue;
    mju_scl3(c.pos, c.pos, 1.0 / c.n);
    normalize3(c.normal);
  }
}

void Vehicle::applyTyres(const mjModel* m, mjData* d, double dt) {
  const double R = tyreParams_.rolling_radius_m;
  for (int w = 0; w < kWheels; ++w) {
    const int body = ids_.wheel_body[w];
    mjtNum vel[6];  // [angular, linear] at the wheel centre, world frame
    mj_objectVelocity(m, d, mjOBJ_XBODY, body, vel, 0);
    const mjtNum* axle = d->xaxis + 3 * ids_.wheel_jnt[w];
    const double spin = mju_dot3(vel, axle);
    sig_.wheel_speed_rpm[w] = spin * kRpmPerRadps;
    const Contact& c = contact_[w];
    if (c.n == 0) {
      sig_.traction_N[w] = sig_.lateral_N[w] = sig_.slip[w] = 0;
      tyres_[w].step(TyreInput{0, 0, 0, 0, spin * R, dt});
      continue;
    }
    const bool left = c.pos[1] >= 0;
    if (left != onLeftTrack_[w]) {
      onLeftTrack_[w] = left;
      tyres_[w].setSurface(left ? surfLeft_ : surfRight_);
    }
    mjtNum ex[3], ey[3];
    mju_cross(ex, axle, c.normal);
    normalize3(ex);
    mju_cross(ey, c.normal, ex);
    // Velocity of the tyre material at the contact: v_centre + omega x (-R n).
    mjtNum r[3], wxr[3], vmat[3];
    mju_scl3(r, c.normal, -R);
    mju_cross(wxr, vel, r);
    mju_add3(vmat, vel + 3, wxr);
    TyreInput in;
    in.normal_force_N = normalPrev_[w];
    in.v_slip_x_mps = mju_dot3(vmat, ex);
    in.v_slip_y_mps = mju_dot3(vmat, ey);
    in.v_hub_x_mps = mju_dot3(vel + 3, ex);
    in.omega_R_mps = spin * R;
    in.dt_s = dt;
    const TyreOutput out = tyres_[w].step(in);
    mjtNum force[3], torque[3];
    mju_scl3(force, ex, out.force_x_N);
    mju_addToScl3(force, ey, out.force_y_N);
    mju_scl3(torque, axle, out.rolling_moment_Nm);
    applyWrench(m, d, body, c.pos, force, torque, d->qfrc_applied);
    sig_.traction_N[w] = out.force_x_N;
    sig_.lateral_N[w] = out.force_y_N;
    sig_.slip[w] = out.slip_x;
  }
}

void Vehicle::applyBladeAndAir(const mjModel* m, mjData* d, const OperatorInputs& in, double dt) {
  const mjtNum zero[3] = {0, 0, 0};
  // Draft as a reaction (implement/draft.h): along the front frame's forward axis, against the
  // blade's velocity on that axis. The load car, when set, regulates the demand to hold its speed
  // (measured as vehicle_speed_kmh: the rear frame's forward speed).
  const mjtNum* Rf = d->xmat + 9 * ids_.front_frame;  // column 0 = the front frame's forward axis
  const mjtNum axis[3] = {Rf[0], Rf[3], Rf[6]};
  mjtNum vel[6];
  mj_objectVelocity(m, d, mjOBJ_SITE, ids_.blade_site, vel, 0);
  const double vBlade = mju_dot3(vel + 3, axis);
  double demand = in.blade_force_N;
  if (in.load_speed_kmh > 0) {
    const mjtNum* Rr = d->xmat + 9 * ids_.rear_frame;
    const mjtNum* v = d->qvel + ids_.root_dof;
    const double vMachine = v[0] * Rr[0] + v[1] * Rr[3] + v[2] * Rr[6];
    demand = loadCar_.step(in.load_speed_kmh / 3.6, vMachine, dt);
  } else {
    loadCar_.reset();
  }
  const double draft = draftForce(demand, vBlade, draftRegSpeed_);
  sig_.draft_demand_N = demand;
  sig_.draft_force_N = draft;
  sig_.draft_power_kW = draft * vBlade / 1000;
  if (draft != 0) {
    const mjtNum f[3] = {-draft * axis[0], -draft * axis[1], -draft * axis[2]};
    applyWrench(m, d, m->site_bodyid[ids_.blade_site], d->site_xpos + 3 * ids_.blade_site, f, zero,
                d->qfrc_applied);
  }
  if (dragArea_ > 0 && airDensity_ > 0) {
    // Thesis eq. 3.6 in SI: F = 1/2 rho Cd A |v_rel| v_rel, v_rel = v - v_wind (wind along +x of
    // the machine's heading). The thesis' extra factor 3.6 would mix km/h into an SI formula.
    const mjtNum* v = d->qvel + ids_.root_dof;
    const mjtNum* R = d->xmat + 9 * ids_.rear_frame;
    const mjtNum vr[3] = {v[0] - windSpeed_ * R[0], v[1] - windSpeed_ * R[3], v[2] - windSpeed_ * R[6]};
    const double k = -0.5 * airDensity_ * dragArea_ * mju_norm3(vr);
    const mjtNum f[3] = {k * vr[0], k * vr[1], k * vr[2]};
    applyWrench(m, d, ids_.rear_frame, d->xipos + 3 * ids_.rear_frame, f, zero, d->qfrc_applied);
  }
}

void Vehicle::beforeStep(const mjModel* m, mjData* d, const OperatorInputs& in, double dt,
                         double pump_load_torque_Nm) {
  mju_zero(d->qfrc_applied, m->nv);
  sig_.in = in;
  collectContacts(d);
  applyTyres(m, d, dt);
  applyBladeAndAir(m, d, in, dt);

  PowertrainInput pin;
  pin.dt_s = dt;
  pin.throttle_pct = in.throttle_pct;
  pin.inching_pct = in.inching_pct;
  pin.gear_cmd = in.gear;
  pin.diff_lock = in.diff_lock;
  pin.sprocket_speed_left_radps = d->ten_velocity[ids_.ten_drive_left];
  pin.sprocket_speed_right_radps = d->ten_velocity[ids_.ten_drive_right];
  pin.pump_load_torque_Nm = pump_load_torque_Nm;
  const PowertrainOutput po = powertrain_->step(pin);
  d->ctrl[ids_.act_drive_left] = po.sprocket_torque_left_Nm;
  d->ctrl[ids_.act_drive_right] = po.sprocket_torque_right_Nm;

  // Service brakes act on the four tandem wheels; park mode holds them fully applied.
  const double brake = in.mode == Mode::Park ? 100.0 : in.brake_pct;
  for (int w = 0; w < kWheels; ++w) {
    const double spin = d->qvel[ids_.wheel_dof[w]];
    // Front wheels carry no service brake; on a rig their actuator is the dynamometer: a holding
    // brake of capacity front_load_Nm, stick-slip like the service brakes (brake.h), so a load
    // above the drive's torque holds the wheel still. (A torque tanh-smoothed over the spin was
    // stiffer at rest than an explicit step can hold: the "held" wheel chattered at +-10 rpm.)
    const double t = isFront(w) ? -dyno_[w].step(spin, std::max(0.0, in.front_load_Nm), dt)
                                : brakes_[w].torque(spin, brake, dt);
    d->ctrl[ids_.act_brake[w]] = t;
    sig_.brake_torque_Nm[w] = t;
  }
  d->ctrl[ids_.act_articulation] = in.steer_deg * kPi / 180.0;
  // Front wheels: Ackermann about the ICR on the rear axle line at the actual articulation
  // (sim/steering.h). Lean: the joints turn about +x (forward), so + (top to the left) is -x.
  const double gam = d->qpos[m->jnt_qposadr[ids_.articulation_jnt]];
  const WheelAngles wa = ackermannAngles(steer_, gam, in.wheel_steer_deg * kPi / 180.0);
  d->ctrl[ids_.act_steer_fl] = wa.left_rad;
  d->ctrl[ids_.act_steer_fr] = wa.right_rad;
  d->ctrl[ids_.act_lean_fl] = d->ctrl[ids_.act_lean_fr] = -in.lean_deg * kPi / 180.0;
  sig_.steer_cmd_deg[0] = wa.left_rad * 180.0 / kPi;
  sig_.steer_cmd_deg[1] = wa.right_rad * 180.0 / kPi;

  sig_.gear_engaged = po.gear_engaged;
  sig_.shifting = po.shifting;
  sig_.clutch_slipping = po.clutch_slipping;
  sig_.engine_speed_rpm = po.engine_speed_rpm;
  sig_.engine_desired_rpm = po.desired_speed_rpm;
  sig_.engine_torque_Nm = po.engine_torque_Nm;
  sig_.engine_friction_Nm = po.friction_torque_Nm;
  sig_.fuel_rate_lph = fuel_.rateLph(po.engine_speed_rpm, po.engine_torque_Nm, po.friction_torque_Nm);
  sig_.clutch_torque_Nm = po.clutch_torque_Nm;
  sig_.pump_load_torque_Nm = pump_load_torque_Nm;
  sig_.sprocket_torque_left_Nm = po.sprocket_torque_left_Nm;
  sig_.sprocket_torque_right_Nm = po.sprocket_torque_right_Nm;
  sig_.sprocket_speed_left_radps = pin.sprocket_speed_left_radps;
  sig_.sprocket_speed_right_radps = pin.sprocket_speed_right_radps;
}

void Vehicle::afterStep(const mjModel* m, mjData* d) {
  normalPrev_.fill(0.0);
  for (int i = 0; i < d->ncon; ++i) {
    const int w = wheelOf(d->contact[i], nullptr);
    if (w < 0) continue;
    mjtNum f[6];
    mj_contactForce(m, d, i, f);
    normalPrev_[w] += f[0];
  }
  for (int w = 0; w < kWheels; ++w) sig_.normal_N[w] = normalPrev_[w];
  sig_.t_s = d->time;
  const mjtNum* R = d->xmat + 9 * ids_.rear_frame;
  const mjtNum* v = d->qvel + ids_.root_dof;
  sig_.vehicle_speed_kmh = 3.6 * (v[0] * R[0] + v[1] * R[3] + v[2] * R[6]);
  const mjtNum* p = d->site_xpos + 3 * ids_.tandem_site;
  sig_.x_m = p[0];
  sig_.y_m = p[1];
  sig_.z_m = p[2];
  sig_.pitch_deg = std::asin(std::max(-1.0, std::min(1.0, R[6]))) * 180.0 / kPi;
  sig_.heading_deg = std::atan2(R[3], R[0]) * 180.0 / kPi;
  sig_.articulation_deg = d->qpos[m->jnt_qposadr[ids_.articulation_jnt]] * 180.0 / kPi;
  for (int i = 0; i < 2; ++i) {
    sig_.steer_deg[i] = d->qpos[m->jnt_qposadr[ids_.steer_jnt[i]]] * 180.0 / kPi;
    sig_.lean_deg[i] = -d->qpos[m->jnt_qposadr[ids_.lean_jnt[i]]] * 180.0 / kPi;
  }
  sig_.wheel_steer_deg = meanSteerRad(sig_.steer_deg[0] * kPi / 180.0, sig_.steer_deg[1] * kPi / 180.0) * 180.0 / kPi;
}

Vehicle::Vehicle(const Vehicle& o)
    : ids_(o.ids_), terrain_(o.terrain_), initial_(o.initial_), steer_(o.steer_), tyreParams_(o.tyreParams_), surfLeft_(o.surfLeft_),
      surfRight_(o.surfRight_), tyres_(o.tyres_), brakes_(o.brakes_), dyno_(o.dyno_),
      powertrain_(std::make_unique<Powertrain>(*o.powertrain_)), fuel_(o.fuel_), loadCar_(o.loadCar_),
      draftRegSpeed_(o.draftRegSpeed_), airDensity_(o.airDensity_), dragArea_(o.dragArea_), windSpeed_(o.windSpeed_),
      geomWheel_(o.geomWheel_), contact_(o.contact_), normalPrev_(o.normalPrev_), onLeftTrack_(o.onLeftTrack_),
      sig_(o.sig_) {}

Vehicle& Vehicle::operator=(const Vehicle& o) {
  if (this != &o) {
    powertrain_ = std::make_unique<Powertrain>(*o.powertrain_);
    ids_ = o.ids_;
    terrain_ = o.terrain_;
    initial_ = o.initial_;
    steer_ = o.steer_;
    tyreParams_ = o.tyreParams_;
    surfLeft_ = o.surfLeft_;
    surfRight_ = o.surfRight_;
    tyres_ = o.tyres_;
    brakes_ = o.brakes_;
    dyno_ = o.dyno_;
    fuel_ = o.fuel_;
    loadCar_ = o.loadCar_;
    draftRegSpeed_ = o.draftRegSpeed_;
    airDensity_ = o.airDensity_;
    dragArea_ = o.dragArea_;
    windSpeed_ = o.windSpeed_;
    geomWheel_ = o.geomWheel_;
    contact_ = o.contact_;
    normalPrev_ = o.normalPrev_;
    onLeftTrack_ = o.onLeftTrack_;
    sig_ = o.sig_;
  }
  return *this;
}

}  // namespace gs
