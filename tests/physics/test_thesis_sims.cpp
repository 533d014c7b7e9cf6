// Thesis simulations 1-3 (sec. 4.1.5, Tables 4.1-4.3, Figs 4.10-4.15): scenarios/sim1-3.xml, flat
// dry clay loam, single_pump_divider, ECU control, run in-process. Criteria (issue): pump at zero
// before the AWD button (5 s) and active after; in constant-gear phases, after 1 s of settling,
// the front torque tracks the desired within 10 % RMS; the upshift of simulation 2 ramps to the
// new motor displacement and a new pump displacement; during the deceleration of simulation 3
// the pump stays near zero; the front wheels lead the rear by the lead factor +- 1 %.
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

#include "harness.h"
#include "hydrostatic/binding/ecu_link.h"

using namespace gs;
using namespace gs::test;

namespace {

struct Sample {
  double t;
  Signals s;
  EcuLinkState ecu;
};

std::vector<Sample> runSim(const std::string& name) {
  Simulation sim(loadScenario(std::string(GRADER_SIM_SCENARIOS_DIR) + "/" + name + ".xml", GRADER_SIM_MODELS_DIR),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  std::vector<Sample> out;
  const double T = sim.scenario().duration_s;
  while (sim.time() < T - 1e-9) {
    sim.step();
    if (sim.steps() % 5) continue;  // every 10 ms
    Sample x{sim.time(), sim.signals(), {}};
    EXPECT_TRUE(readEcuLinkState(sim.model(), sim.data(), &x.ecu));
    out.push_back(x);
  }
  return out;
}

// RMS of (actual - desired) over RMS of desired, on t in [a, b).
double rmsRel(const std::vector<Sample>& v, double a, double b, const std::function<double(const Sample&)>& actual) {
  double e = 0, d = 0;
  for (const Sample& x : v)
    if (x.t >= a && x.t < b) {
      const double des = x.s.hyd.front_torque_desired_Nm;
      e += (actual(x) - des) * (actual(x) - des);
      d += des * des;
    }
  return d > 0 ? std::sqrt(e / d) : INFINITY;
}
double wheelTorque(const Sample& x) { return x.s.hyd.front_torque_actual_Nm; }
double ecuEstimate(const Sample& x) { return x.ecu.output.front_torque_estimate_Nm; }

double meanLead(const std::vector<Sample>& v, double a, double b) {
  double f = 0, r = 0;
  for (const Sample& x : v)
    if (x.t >= a && x.t < b) {
      f += 0.5 * (x.s.wheel_speed_rpm[FL] + x.s.wheel_speed_rpm[FR]);
      r += 0.25 * (x.s.wheel_speed_rpm[RL_F] + x.s.wheel_speed_rpm[RL_B] + x.s.wheel_speed_rpm[RR_F] + x.s.wheel_speed_rpm[RR_B]);
    }
  return f / r - 1;
}

double maxAbs(const std::vector<Sample>& v, double a, double b, const std::function<double(const Sample&)>& f) {
  double m = 0;
  for (const Sample& x : v)
    if (x.t >= a && x.t < b) m = std::max(m, std::fabs(f(x)));
  return m;
}
double pumpCc(const Sample& x) { return x.s.hyd.pump_displacement_cc; }

const double kLead = 0.015;  // ecu.front_lead

// Pump at zero before 5 s; active (commanding, the swash stroked) from 5.5 s on, except where
// a scenario suspends it.
void checkActivation(const std::vector<Sample>& v) {
  EXPECT_EQ(maxAbs(v, 0, 5.0, pumpCc), 0.0) << "pump stroked before the AWD button";
  for (const Sample& x : v)
    if (x.t < 5.0) ASSERT_FALSE(x.s.hyd.awd_active) << x.t;
  for (const Sample& x : v)
    if (x.t >= 5.5 && x.t < 10) {
      ASSERT_TRUE(x.s.hyd.awd_active) << x.t;
      ASSERT_GT(pumpCc(x), 10.0) << x.t;
    }
}

// The torque criterion for one phase. Tolerance 10 % RMS (issue). Two "actual" torques are
// reported: the ECU's own (c V_M dp from the measured pressures, what it controls) and the
// wheel torque of the plant (after motor friction and hub losses, what the thesis plots).
void checkTracking(const char* sim, const std::vector<Sample>& v, double a, double b) {
  const double est = rmsRel(v, a, b, ecuEstimate), act = rmsRel(v, a, b, wheelTorque);
  std::printf("%s %5.1f-%5.1f s: torque RMS error: ECU estimate %.1f %%, wheel torque %.1f %%; lead %.2f %%\n",
              sim, a, b, est * 100, act * 100, meanLead(v, a, b) * 100);
  EXPECT_LT(est, 0.10) << sim << " " << a << "-" << b;
  // The wheel torque of the plant: the ECU corrects the pump-side pressure by the divider
  // valve's loss (eq. 4.12) and the motor x hub efficiency; what is left (motor no-load friction,
  // leakage at part pressure) must stay inside the 10 %.
  EXPECT_LT(act, 0.10) << sim << " " << a << "-" << b << " (wheel torque)";
  // Lead: front wheel speed = (1 + lead) x rear, +- 1 % (absolute, of the ratio).
  EXPECT_NEAR(meanLead(v, a, b), kLead, 0.01) << sim << " " << a << "-" << b;
}

}  // namespace

TEST(ThesisSims, Simulation1ConstantGear) {
  const auto v = runSim("sim1");
  checkActivation(v);
  for (auto [a, b] : {std::pair{6.0, 10.0}, {11.0, 15.0}, {16.0, 20.0}, {21.0, 25.0}})
    checkTracking("sim1", v, a, b);
}

TEST(ThesisSims, Simulation2Upshift) {
  const auto v = runSim("sim2");
  checkActivation(v);
  checkTracking("sim2", v, 6.0, 10.0);
  // F3 -> F4 at 10 s (shift 0.4 s): the motor command ramps to the F4 table entry and the pump
  // settles on a new displacement; tracking resumes 1 s after the new gear settled.
  const auto at = [&](double t) -> const Sample& {
    for (const Sample& x : v)
      if (x.t >= t - 1e-9) return x;
    return v.back();
  };
  const double m3 = at(9.9).s.hyd.motor_displacement_left_cc, m4 = at(12).s.hyd.motor_displacement_left_cc;
  const double p3 = at(9.9).s.hyd.pump_displacement_cc, p4 = at(14).s.hyd.pump_displacement_cc;
  std::printf("sim2 motor %.2f -> %.2f cc, pump %.2f -> %.2f cc\n", m3, m4, p3, p4);
  EXPECT_LT(m4, m3 - 5) << "smaller motors in the higher gear (table F4 < F3)";
  // Ramp, not a step: no 10 ms sample moves the motor by more than the ramp rate allows
  // (motor.displacement_rate_cc_per_s 80 + margin).
  for (std::size_t i = 1; i < v.size(); ++i)
    ASSERT_LT(std::fabs(v[i].s.hyd.motor_displacement_left_cc - v[i - 1].s.hyd.motor_displacement_left_cc), 1.0) << v[i].t;
  EXPECT_GT(p4, 10.0);
  EXPECT_GT(std::fabs(p4 - p3) + std::fabs(at(11).s.hyd.pump_displacement_cc - p3), 1.0) << "a new pump displacement";
  checkTracking("sim2", v, 12.0, 25.0);
}

TEST(ThesisSims, Simulation3DownshiftDeceleration) {
  const auto v = runSim("sim3");
  checkActivation(v);
  checkTracking("sim3", v, 6.0, 10.0);
  // Downshift F3 -> F2 at 10 s: the machine slows in overrun; the ECU suspends (reason decel)
  // and the pump goes to zero: after the swashplate's stroking time (0.4 s from full stroke)
  // it stays below 2 % of full stroke (1.1 cc) for as long as the deceleration lasts.
  double t_on = -1, t_off = -1;
  for (const Sample& x : v)
    if (x.t > 10) {
      const bool decel = x.ecu.output.reasons & ecu::kReasonDecel;
      if (decel && t_on < 0) t_on = x.t;
      if (!decel && t_on > 0 && t_off < 0) t_off = x.t;
    }
  std::printf("sim3 deceleration %.2f .. %.2f s, pump max %.2f cc after %.2f s\n", t_on, t_off,
              maxAbs(v, t_on + 0.5, t_off, pumpCc), t_on + 0.5);
  ASSERT_GT(t_on, 10.0);
  ASSERT_GT(t_off, t_on + 0.5);
  EXPECT_LT(maxAbs(v, t_on + 0.5, t_off, pumpCc), 0.02 * 56);
  // It stays driven afterwards and a new pump displacement is found.
  checkTracking("sim3", v, t_off + 1.5, 25.0);
}
