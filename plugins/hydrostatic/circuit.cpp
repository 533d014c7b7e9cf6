#include "hydrostatic/circuit.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Dense>

#include "hydrostatic/hydro_units.h"

namespace gs::hyd {

CircuitParams CircuitParams::from(const ParamSet& ps) {
  CircuitParams p;
  p.fluid = FluidParams::from(ps);
  p.pump = VariablePumpParams::from(ps);
  p.charge = ChargePumpParams::from(ps);
  p.motor = WheelMotorParams::from(ps);
  p.hub = HubGearboxParams::from(ps);
  p.flushing = FlushingValveParams::from(ps);
  p.divider = DividerValveParams::from(ps);
  p.pto_ratio = ps.get("pump.pto_ratio");
  p.line_volume_m3 = ps.get("line.volume_m3");
  p.pump_port_fraction = ps.get("line.pump_port_fraction");
  p.charge_volume_m3 = ps.get("charge.line_volume_m3");
  p.relief_Pa = ps.get("relief.pressure_bar") * kPaPerBar;
  p.relief_gain = lpmPerBarToSI(ps.get("relief.gain_lpm_per_bar"));
  p.makeup_crack_Pa = ps.get("makeup.cracking_pressure_bar") * kPaPerBar;
  p.makeup_gain = lpmPerBarToSI(ps.get("makeup.gain_lpm_per_bar"));
  p.smoothing_Pa = ps.get("valve.smoothing_bar") * kPaPerBar;
  p.newton_max_iterations = static_cast<int>(ps.get("hydro.newton_max_iterations"));
  p.newton_tolerance_Pa = ps.get("hydro.newton_tolerance_Pa");
  return p;
}

Circuit::Circuit(Layout layout, const CircuitParams& p)
    : layout_(layout),
      p_(p),
      pumpModel_(p.pump),
      chargeModel_(p.charge),
      motorModel_(p.motor),
      hubModel_(p.hub),
      flushModel_(p.flushing, p.fluid),
      dividerModel_(p.divider, p.fluid),
      controlBlock_(p.hub.time_constant_s),
      relief_(p.relief_Pa, p.relief_gain, p.smoothing_Pa),
      chargeRelief_(p.charge.pressure_Pa, p.charge.relief_gain, p.smoothing_Pa),
      makeup_(p.makeup_crack_Pa, p.makeup_gain, p.smoothing_Pa) {
  const double B = p.fluid.bulk_modulus_Pa, V = p.line_volume_m3;
  if (layout == Layout::SinglePumpDivider) {
    npumps_ = 1;
    topo_ = Topology{{0, -1}, {3, -1}, {1, 2}, {3, 3}, 4};
    cap_[0] = V * p.pump_port_fraction / B;                   // eq. 3.20: Q_s = V/E dp/dt
    cap_[1] = cap_[2] = V * (1.0 - p.pump_port_fraction) / 2 / B;
    cap_[3] = V / B;
  } else {
    npumps_ = 2;
    topo_ = Topology{{0, 2}, {1, 3}, {0, 2}, {1, 3}, 4};
    for (int k = 0; k < 4; ++k) cap_[k] = 0.5 * V / B;      // the same hose volume in two loops
  }
  cap_[4] = p.charge_volume_m3 / B;
}

void Circuit::initialize(CircuitState& s) const {
  s = CircuitState{};
  s.initialized = 1;
  for (int k = 0; k < kMaxNodes; ++k) s.p[k] = p_.charge.pressure_Pa - (k == topo_.charge ? 0.0 : p_.makeup_crack_Pa);
  for (int m = 0; m < 2; ++m) s.motor_disp[m] = p_.motor.max_displacement_m3_per_rad;
  for (int k = 0; k < kMaxNodes; ++k) s.p_start[k] = s.p[k];
}

// Per-step working set of the Newton solve.
struct Circuit::Work {
  int n = kMaxNodes;                // unknowns: pressures, then free motor speeds
  double x[kMaxUnknowns] = {};
  double p0[kMaxNodes] = {};
  double dt = 0, w_pump = 0;
  double stroke[2] = {}, flush[2] = {}, mdisp[2] = {};
  double w_motor[2] = {}, w_motor0[2] = {};
  int speed_index[2] = {-1, -1};    // unknown index of a free motor's speed, -1 = locked
  double clutch_torque[2] = {};     // on the motor shaft, explicit in the step
  double slip0[2] = {};             // wheel-side minus motor speed at the step's start (free motors)
  double divider_lock = 0;          // the valve between drive (0) and locked (1)
  double cav_fixed[kMaxNodes] = {};  // 1 = node pinned at the cavitation floor
  // evaluation results
  double F[kMaxNodes] = {};                       // net inflow per node
  double dF[kMaxNodes][kMaxUnknowns] = {};
  double T[2] = {}, dT[2][kMaxUnknowns] = {};     // motor output torque and slopes
  // book-keeping (book = true)
  CircuitReport* r = nullptr;
};

namespace {

inline double pr(const double* x, int k) { return k >= 0 ? x[k] : 0.0; }  // -1 = tank

}  // namespace

void Circuit::evaluate(Work& w, bool book) const {
  const double* x = w.x;
  for (int i = 0; i < kMaxNodes; ++i) {
    w.F[i] = 0;
    for (int j = 0; j < w.n; ++j) w.dF[i][j] = 0;
  }
  for (int m = 0; m < 2; ++m) {
    w.T[m] = 0;
    for (int j = 0; j < w.n; ++j) w.dT[m][j] = 0;
  }
  CircuitReport* r = book ? w.r : nullptr;
  // A flow q from node a to node b (-1 = tank) with slopes dq/dp_a, dq/dp_b.
  auto flow = [&](int a, int b, double q, double dqa, double dqb, int kind) {
    if (a >= 0) {
      w.F[a] -= q;
      w.dF[a][a] -= dqa;
      if (b >= 0) w.dF[a][b] -= dqb;
    }
    if (b >= 0) {
      w.F[b] += q;
      w.dF[b][b] += dqb;
      if (a >= 0) w.dF[b][a] += dqa;
    }
    if (r && kind >= 0) r->power_W[kind] += q * (pr(x, a) - pr(x, b));
  };

  // --- pumps (eq. 2.12, 2.14), charge pumps (eq. 2.16, 2.18), valves around each pump
  for (int k = 0; k < npumps_; ++k) {
    const int A = topo_.pumpA[k], Bn = topo_.pumpB[k];
    const double pa = x[A], pb = x[Bn], dp = pa - pb;
    const double D = pumpModel_.displacement(w.stroke[k]);
    const double qd = D * w.w_pump;
    const int in = qd >= 0 ? Bn : A;  // suction port
    const ValueSlope fill = pumpModel_.filling(x[in]);
    const double q = fill.v * qd;     // from B to A
    w.F[A] += q;
    w.F[Bn] -= q;
    w.dF[A][in] += fill.dv * qd;
    w.dF[Bn][in] -= fill.dv * qd;
    const double ki = pumpModel_.internalLeakCoeff(), ke = pumpModel_.externalLeakCoeff();
    flow(A, Bn, ki * dp, ki, -ki, E_LEAKAGE);
    flow(A, -1, ke * pa, ke, 0, E_LEAKAGE);
    flow(Bn, -1, ke * pb, ke, 0, E_LEAKAGE);
    const ValueSlope rab = relief_.flow(dp), rba = relief_.flow(-dp);  // eq. 3.22
    flow(A, Bn, rab.v, rab.dv, -rab.dv, E_RELIEF);
    flow(Bn, A, rba.v, rba.dv, -rba.dv, E_RELIEF);
    const int C = topo_.charge;
    const ValueSlope ma = makeup_.flow(x[C] - pa), mb = makeup_.flow(x[C] - pb);
    flow(C, A, ma.v, ma.dv, -ma.dv, E_MAKEUP);
    flow(C, Bn, mb.v, mb.dv, -mb.dv, E_MAKEUP);
    const ValueSlope fa = flushModel_.drainA(w.flush[k], pa), fb = flushModel_.drainB(w.flush[k], pb);
    flow(A, -1, fa.v, fa.dv, 0, E_FLUSHING);
    flow(Bn, -1, fb.v, fb.dv, 0, E_FLUSHING);
    // charge pump of this pump: ideal flow from tank, leakage back to tank
    const double qc = chargeModel_.displacement() * w.w_pump;
    w.F[C] += qc;
    const double kc = chargeModel_.leakCoeff();
    flow(C, -1, kc * x[C], kc, 0, E_LEAKAGE);
    if (r) {
      const double tf = pumpModel_.frictionTorque(w.stroke[k], dp, w.w_pump);
      const double tfc = chargeModel_.frictionTorque(x[C], w.w_pump);
      const double tcp = chargeModel_.displacement() * x[C];
      r->pump_hydraulic_W += q * dp + qc * x[C];
      r->pump_shaft_torque_Nm += fill.v * D * dp + tf + tcp + tfc;  // eq. 2.13, 2.15, 2.17, 2.19
      r->power_W[E_FRICTION] += (tf + tfc) * w.w_pump;
      r->pump_flow_ideal_m3ps += q;
      r->pump_flow_m3ps += q - ki * dp + (q >= 0 ? -ke * pa : ke * pb);  // delivered at the outlet
      r->leakage_flow += std::fabs(ki * dp) + std::fabs(ke * pa) + std::fabs(ke * pb) + std::fabs(kc * x[C]);
      r->relief_flow += rab.v + rba.v;
      r->makeup_flow += ma.v + mb.v;
      r->flushing_flow += fa.v + fb.v;
      r->charge_flow += qc - kc * x[C];
    }
  }
  {  // charge relief (eq. 3.22 to tank)
    const int C = topo_.charge;
    const ValueSlope cr = chargeRelief_.flow(x[C]);
    flow(C, -1, cr.v, cr.dv, 0, E_CHARGE_RELIEF);
    if (r) r->charge_relief_flow += cr.v;
  }

  // --- differential-lock valve (single pump)
  if (layout_ == Layout::SinglePumpDivider) {
    const int idx[3] = {topo_.pumpA[0], topo_.motorA[0], topo_.motorA[1]};
    // Between its positions (switching) the valve passes the blend of the two splits.
    const double f = w.divider_lock;
    DividerFlows d = dividerModel_.flows(f < 1 ? 1 : 2, x[idx[0]], x[idx[1]], x[idx[2]]);
    if (f > 0 && f < 1) {
      const DividerFlows l = dividerModel_.flows(2, x[idx[0]], x[idx[1]], x[idx[2]]);
      for (int i = 0; i < 3; ++i) {
        d.q[i] += f * (l.q[i] - d.q[i]);
        for (int j = 0; j < 3; ++j) d.dq[i][j] += f * (l.dq[i][j] - d.dq[i][j]);
      }
      d.balance *= 1 - f;
    }
    for (int i = 0; i < 3; ++i) {
      w.F[idx[i]] += d.q[i];
      for (int j = 0; j < 3; ++j) w.dF[idx[i]][idx[j]] += d.dq[i][j];
    }
    if (r) {
      double pw = 0;
      for (int i = 0; i < 3; ++i) pw -= d.q[i] * x[idx[i]];  // flow-weighted pressure drop
      r->power_W[E_DIVIDER] += pw;
      r->divider_flow[0] = d.q[1];
      r->divider_flow[1] = d.q[2];
      r->balance_flow = d.balance;
    }
  }

  // --- wheel motors (eq. 2.27, 3.23-3.25)
  for (int m = 0; m < 2; ++m) {
    const int A = topo_.motorA[m], Bn = topo_.motorB[m];
    const double pa = x[A], pb = x[Bn], dp = pa - pb, D = w.mdisp[m];
    const int u = w.speed_index[m];
    const double wm = u >= 0 ? x[u] : w.w_motor[m];
    const double q = D * wm;  // A -> B
    w.F[A] -= q;
    w.F[Bn] += q;
    if (u >= 0) {
      w.dF[A][u] -= D;
      w.dF[Bn][u] += D;
    }
    const double ki = motorModel_.internalLeakCoeff(), ke = motorModel_.externalLeakCoeff();
    flow(A, Bn, ki * dp, ki, -ki, E_LEAKAGE);
    flow(A, -1, ke * pa, ke, 0, E_LEAKAGE);
    flow(Bn, -1, ke * pb, ke, 0, E_LEAKAGE);
    const WheelMotor::Friction f = motorModel_.friction(D, dp, wm);
    w.T[m] = D * dp - f.t;
    w.dT[m][A] += D - f.dt_ddp;
    w.dT[m][Bn] -= D - f.dt_ddp;
    if (u >= 0) w.dT[m][u] -= f.dt_dw;
    if (r) {
      r->motor_hydraulic_W += q * dp;
      r->power_W[E_FRICTION] += f.t * wm;
      r->leakage_flow += std::fabs(ki * dp) + std::fabs(ke * pa) + std::fabs(ke * pb);
      r->motor_speed_radps[m] = wm;
      r->motor_torque_Nm[m] = w.T[m];
    }
  }
}

namespace {

// The Newton step's linear system, at most kMaxUnknowns square: Eigen with a fixed maximum size
// keeps the storage on the stack (no allocation per step), LU with partial pivoting.
using Jacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor, kMaxUnknowns, kMaxUnknowns>;
using Vector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxUnknowns, 1>;
static_assert(Jacobian::MaxRowsAtCompileTime == kMaxUnknowns && Vector::MaxRowsAtCompileTime == kMaxUnknowns,
              "fixed-maximum storage: nothing allocated per step");

// Solves J dx = b in place of b; false if a pivot is zero (singular J).
bool solveLinear(const Jacobian& J, Vector& b) {
  const Eigen::PartialPivLU<Jacobian> lu(J);
  const auto d = lu.matrixLU().diagonal();
  for (Eigen::Index i = 0; i < d.size(); ++i)
    if (!(std::fabs(d[i]) > 0)) return false;
  b = lu.solve(b);
  return true;
}

}  // namespace

// --- actuators and valves that move on the previous step's pressures
void Circuit::advanceActuators(CircuitState& s, const DriveCommand& cmd, double dt) const {
  const Topology& t = topo_;
  for (int k = 0; k < npumps_; ++k) {
    s.stroke[k] = pumpModel_.advanceStroke(s.stroke[k], pumpModel_.strokeForCurrent(cmd.pump_current_mA[k]), dt);
    s.flush_s[k] = flushModel_.advance(s.flush_s[k], s.p[t.pumpA[k]] - s.p[t.pumpB[k]], dt);
  }
  for (int m = 0; m < 2; ++m) s.motor_disp[m] = motorModel_.advanceDisplacement(s.motor_disp[m], cmd.motor_cmd[m], dt);
  const double lock = cmd.divider_position == 2 ? 1.0 : 0.0;  // the first step starts where it is asked
  const double step = dt / p_.divider.switch_time_s;
  s.divider_lock = s.steps == 0 ? lock : std::fmin(std::fmax(lock, s.divider_lock - step), s.divider_lock + step);
  const double supply = ControlBlock::supplyPa(cmd.direction, s.p[t.pumpA[0]], s.p[t.pumpB[0]]);
  s.clutch_p = controlBlock_.advanceClutch(s.clutch_p, cmd.clutch_valve, supply, dt);
}

// --- hub clutches: lock / open / slip (explicit torque). A free motor's speed becomes an unknown.
void Circuit::setUpClutches(CircuitState& s, const CircuitInput& in, Work& w) const {
  const double ratio = hubModel_.ratio();
  int n = kMaxNodes;
  for (int m = 0; m < 2; ++m) {
    const double cap = hubModel_.clutchCapacityNm(s.clutch_p);
    const double wl = ratio * in.wheel_speed_radps[m];
    if (s.locked[m] != 0 && cap <= 0) s.locked[m] = 0;  // opens; the motor keeps its speed
    if (s.locked[m] == 0 && cap > 0 && std::fabs(wl - s.motor_speed[m]) < p_.hub.sync_radps) s.locked[m] = 1;
    if (s.locked[m] != 0) {
      w.w_motor[m] = wl;
    } else {
      w.w_motor0[m] = s.motor_speed[m];
      w.speed_index[m] = n;
      w.x[n++] = s.motor_speed[m];
      w.slip0[m] = wl - s.motor_speed[m];
      w.clutch_torque[m] = cap > 0 ? std::copysign(cap / ratio, w.slip0[m]) : 0.0;
    }
  }
  w.n = n;
}

// Implicit residual of the step (node volumes, free rotors) and its norm in Pa.
double Circuit::residual(const Work& w, double* R) const {
  const double Jm = p_.motor.rotor_inertia_kgm2, dt = w.dt;
  double norm = 0;
  for (int k = 0; k < kMaxNodes; ++k) {
    if (w.cav_fixed[k] != 0) {
      R[k] = w.x[k] - p_.fluid.cavitation_floor_Pa;
    } else {
      R[k] = cap_[k] * (w.x[k] - w.p0[k]) / dt - w.F[k];
      norm = std::max(norm, std::fabs(R[k]) * dt / cap_[k]);  // in Pa
    }
  }
  for (int m = 0; m < 2; ++m) {
    const int u = w.speed_index[m];
    if (u < 0) continue;
    R[u] = Jm * (w.x[u] - w.w_motor0[m]) / dt - w.T[m] - w.clutch_torque[m];
    norm = std::max(norm, std::fabs(R[u]) * dt / Jm * 1e5);  // 1 rad/s ~ 1 bar
  }
  return norm;
}

// --- Newton on the implicit residual, with residual backtracking (valve knees); nodes that fall
// below the cavitation floor are pinned there and the solve repeated. Throws if it fails.
void Circuit::solve(Work& w, CircuitReport& rep) const {
  const double Jm = p_.motor.rotor_inertia_kgm2, dt = w.dt;
  const int n = w.n;
  int iter = 0;
  double R[kMaxUnknowns], resid = 0;
  for (int pass = 0; pass <= kMaxNodes; ++pass) {
    evaluate(w, false);
    resid = residual(w, R);
    bool converged = false;
    for (iter = 0; iter < p_.newton_max_iterations; ++iter) {
      Jacobian J = Jacobian::Zero(n, n);
      for (int k = 0; k < kMaxNodes; ++k) {
        if (w.cav_fixed[k] != 0) {
          J(k, k) = 1;
          continue;
        }
        for (int j = 0; j < n; ++j) J(k, j) = -w.dF[k][j];
        J(k, k) += cap_[k] / dt;
      }
      for (int m = 0; m < 2; ++m) {
        const int u = w.speed_index[m];
        if (u < 0) continue;
        for (int j = 0; j < n; ++j) J(u, j) = -w.dT[m][j];
        J(u, u) += Jm / dt;
      }
      Vector dx(n);
      for (int i = 0; i < n; ++i) dx[i] = -R[i];
      if (!solveLinear(J, dx)) {
        std::string msg = "hydraulic Newton solve: singular Jacobian; x =";
        for (int i = 0; i < n; ++i) msg += " " + std::to_string(w.x[i]);
        msg += "; R =";
        for (int i = 0; i < n; ++i) msg += " " + std::to_string(R[i]);
        throw std::runtime_error(msg);
      }
      double xold[kMaxUnknowns];
      for (int i = 0; i < n; ++i) xold[i] = w.x[i];
      double step = 1.0, newResid = 0;
      for (int ls = 0; ls < 8; ++ls) {  // residual backtracking (valve knees)
        for (int i = 0; i < n; ++i) w.x[i] = xold[i] + step * dx[i];
        evaluate(w, false);
        newResid = residual(w, R);
        if (newResid < resid || newResid < p_.newton_tolerance_Pa) break;
        step *= 0.5;
      }
      resid = newResid;
      double dmax = 0;
      for (int k = 0; k < kMaxNodes; ++k) dmax = std::max(dmax, std::fabs(step * dx[k]));
      if (dmax < p_.newton_tolerance_Pa && resid < 1e3 * p_.newton_tolerance_Pa) {
        converged = true;
        ++iter;
        break;
      }
    }
    // At the iteration cap with the equations already holding to the tolerance: near a valve
    // knee the update can dither above it (seen in gradeability sweeps at 30-56 % grades with
    // residuals of 3e-6 Pa); that is a solution, not a divergence.
    if (!converged && resid < p_.newton_tolerance_Pa) converged = true;
    if (!converged)
      throw std::runtime_error("hydraulic Newton solve did not converge (residual " + std::to_string(resid) + " Pa)");
    // Cavitation floor: pin any node below it and solve again.
    bool again = false;
    for (int k = 0; k < kMaxNodes; ++k)
      if (w.cav_fixed[k] == 0 && w.x[k] < p_.fluid.cavitation_floor_Pa) {
        w.cav_fixed[k] = 1;
        w.x[k] = p_.fluid.cavitation_floor_Pa;
        again = true;
      }
    if (!again) break;
  }
  rep.newton_iterations = iter;
  rep.newton_residual_Pa = resid;
}

// --- book-keeping at the converged state (the report's flows and powers): the new pressures,
// stored and cavitation energy
void Circuit::commitPressures(CircuitState& s, Work& w, CircuitReport& rep) const {
  const double dt = w.dt;
  w.r = &rep;
  evaluate(w, true);
  for (int k = 0; k < kMaxNodes; ++k) {
    if (!std::isfinite(w.x[k])) throw std::runtime_error("hydraulic pressure is not finite");
    double inflow = w.F[k];
    if (w.cav_fixed[k] != 0) {
      const double qv = cap_[k] * (w.x[k] - w.p0[k]) / dt - w.F[k];  // vapour volume made
      inflow += qv;
      rep.cavitation_flow += qv;
      rep.power_W[E_CAVITATION] += qv * w.x[k];
    }
    rep.power_W[E_STORED] += w.x[k] * cap_[k] * (w.x[k] - w.p0[k]) / dt;
    s.net_inflow_m3[k] += inflow * dt;
    s.p[k] = w.x[k];
    rep.p_node_Pa[k] = w.x[k];
  }
}

// --- motor speeds, clutch lock, wheel torques (hub gear), the energy ledger
void Circuit::motorsAndWheels(CircuitState& s, const CircuitInput& in, const Work& w, CircuitReport& rep) const {
  const double Jm = p_.motor.rotor_inertia_kgm2, dt = w.dt, ratio = hubModel_.ratio();
  for (int m = 0; m < 2; ++m) {
    const int u = w.speed_index[m];
    double tw = 0;
    if (u < 0) {
      s.motor_speed[m] = w.w_motor[m];
      tw = hubModel_.wheelTorque(w.T[m], w.w_motor[m]);
      rep.power_W[E_HUB] += w.T[m] * w.w_motor[m] - tw * in.wheel_speed_radps[m];
    } else {
      const double wl = ratio * in.wheel_speed_radps[m];
      if (w.clutch_torque[m] != 0 && (wl - w.x[u]) * w.slip0[m] <= 0) {
        // The rotor reached the wheel's speed within the step: the clutch sticks. It carried only
        // the torque that brought the rotor there (J_m (w_l - w0)/dt less the motor's own), not
        // its full capacity: a friction clutch cannot drive the rotor past synchronism, and the
        // wheel must not get the overshoot back as a one-step jolt.
        const double Tc = Jm * (wl - w.w_motor0[m]) / dt - w.T[m];
        s.motor_speed[m] = wl;
        s.locked[m] = 1;
        tw = -Tc * ratio;
      } else {
        s.motor_speed[m] = w.x[u];
        tw = -w.clutch_torque[m] * ratio;  // reaction of the slipping clutch on the wheel
        rep.power_W[E_HUB] += -w.clutch_torque[m] * w.x[u] - tw * in.wheel_speed_radps[m];
      }
    }
    rep.wheel_torque_Nm[m] = tw;
    rep.power_W[E_MOTOR_SHAFT] += w.T[m] * s.motor_speed[m];
    rep.motor_disp_m3_per_rad[m] = w.mdisp[m];
    rep.locked[m] = s.locked[m] != 0;
  }
  rep.power_W[E_PUMP_SHAFT] = rep.pump_shaft_torque_Nm * w.w_pump;
  for (int e = 0; e < kEnergyKinds; ++e) s.energy_J[e] += rep.power_W[e] * dt;
  s.steps += 1;
}

// --- summary pressures
void Circuit::summarize(const CircuitState& s, CircuitReport& rep) const {
  const Topology& t = topo_;
  double hi = -1e300, lo = 1e300;
  for (int k = 0; k < npumps_; ++k)
    for (int node : {t.pumpA[k], t.pumpB[k]}) {
      hi = std::max(hi, s.p[node]);
      lo = std::min(lo, s.p[node]);
    }
  rep.p_high_Pa = hi;
  rep.p_low_Pa = lo;
  for (int m = 0; m < 2; ++m) {
    rep.p_motor_a_Pa[m] = s.p[t.motorA[m]];
    rep.p_motor_b_Pa[m] = s.p[t.motorB[m]];
  }
  rep.p_charge_Pa = s.p[t.charge];
  rep.stroke = s.stroke[0];
  rep.pump_disp_m3_per_rad = pumpModel_.displacement(s.stroke[0]);
  rep.clutch_Pa = s.clutch_p;
}

CircuitReport Circuit::step(CircuitState& s, const DriveCommand& cmd, const CircuitInput& in) const {
  if (s.initialized == 0) initialize(s);
  advanceActuators(s, cmd, in.dt_s);
  Work w;
  w.dt = in.dt_s;
  w.w_pump = in.pump_speed_radps;
  w.divider_lock = s.divider_lock;
  for (int k = 0; k < 2; ++k) {
    w.stroke[k] = s.stroke[k];
    w.flush[k] = s.flush_s[k];
    w.mdisp[k] = s.motor_disp[k];
  }
  for (int k = 0; k < kMaxNodes; ++k) w.x[k] = w.p0[k] = s.p[k];
  setUpClutches(s, in, w);
  CircuitReport rep;
  solve(w, rep);
  commitPressures(s, w, rep);
  motorsAndWheels(s, in, w, rep);
  summarize(s, rep);
  return rep;
}

}  // namespace gs::hyd
