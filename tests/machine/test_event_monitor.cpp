// The run monitor (src/sim/event_monitor.h) on synthetic signals: each detector against the
// closed form of what it was fed (powers, durations, speeds), the merge gap, the end of a run,
// and events.csv read back as it was written.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "core/units.h"
#include "powertrain/engine.h"
#include "sim/event_log.h"
#include "sim/event_monitor.h"
#include "../common/harness.h"
#include "hydrostatic/binding/hydraulic_signals.h"

using namespace gs;

namespace {

const ParamSet& params() {
  static ParamSet ps = [] {
    ParamSet p;
    p.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
    return p;
  }();
  return ps;
}

constexpr double kDt = 0.002;

// A machine rolling straight at 5 km/h, engine at 1500 rpm, nothing wrong.
Signals rolling() {
  Signals s;
  s.vehicle_speed_kmh = 5;
  s.engine_speed_rpm = s.engine_desired_rpm = 1500;
  const double rpm = 5 / 3.6 / params().get("tyre.rolling_radius_m") * kRpmPerRadps;
  for (int w = 0; w < kWheels; ++w) s.wheel_speed_rpm[w] = rpm, s.normal_N[w] = 25000;
  s.sprocket_speed_left_radps = s.sprocket_speed_right_radps = rpm * kRadpsPerRpm;
  s.hyd.wheel_joint_speed_radps[0] = s.hyd.wheel_joint_speed_radps[1] = rpm * kRadpsPerRpm;
  s.in.throttle_pct = 50;
  s.hyd.hub_ratio = 30;
  return s;
}

// Runs `seconds` of steps, `edit` shaping each step's signals at time t; returns the events.
std::vector<Event> run(double seconds, const std::function<void(Signals&, double)>& edit) {
  EventMonitor m(params());
  Signals s = rolling();
  m.begin(s);
  const long n = std::lround(seconds / kDt);
  for (long k = 1; k <= n; ++k) {
    Signals x = rolling();
    x.t_s = k * kDt;
    edit(x, x.t_s);
    m.step(x);
  }
  m.finish(n * kDt);
  return m.events();
}

std::vector<Event> ofKind(const std::vector<Event>& ev, EventKind k) {
  std::vector<Event> o;
  for (const Event& e : ev)
    if (e.kind == k) o.push_back(e);
  return o;
}

}  // namespace

TEST(EventMonitor, QuietRunHasNoEvents) {
  const auto ev = run(2.0, [](Signals&, double) {});
  EXPECT_TRUE(ev.empty()) << eventsTable(ev);
  EXPECT_EQ(eventsLine(ev), "events: none");
}

// Front drives 1 kNm at the wheels while the rear brakes 500 Nm per tandem, for 0.2 s: the
// circulating power is the smaller of the two magnitudes, 2 x 500 Nm x w (exact).
TEST(EventMonitor, AxleFightIsTheSmallerPowerAndLastsItsTime) {
  const double w = rolling().wheel_speed_rpm[FL] * kRadpsPerRpm;
  const auto ev = run(1.0, [](Signals& s, double t) {
    if (t > 0.3 && t <= 0.5 + 1e-9) {
      s.hyd.wheel_torque_Nm[0] = s.hyd.wheel_torque_Nm[1] = 1000;
      s.sprocket_torque_left_Nm = s.sprocket_torque_right_Nm = -500;
    }
  });
  const auto f = ofKind(ev, EventKind::AxleFight);
  ASSERT_EQ(f.size(), 1u) << eventsTable(ev);
  EXPECT_NEAR(f[0].peak, 2 * 500 * w / 1e3, 1e-9);
  EXPECT_NEAR(f[0].start_s, 0.302, 1e-9);
  EXPECT_NEAR(f[0].end_s, 0.5, 1e-9);
  EXPECT_TRUE(f[0].defect);
  EXPECT_EQ(f[0].tag, "rear brakes");
}

// A condition that lapses for less than the merge gap (events.merge_gap_s 0.05 s) is one event;
// for longer, two.
TEST(EventMonitor, MergeGapJoinsAFlickerOnly) {
  auto flicker = [](double gap) {
    return run(1.0, [gap](Signals& s, double t) {
      if ((t > 0.1 && t < 0.3) || (t > 0.3 + gap && t < 0.5)) s.hyd.cavitation_flow_lpm = 2;
    });
  };
  EXPECT_EQ(ofKind(flicker(0.02), EventKind::Cavitation).size(), 1u);
  EXPECT_EQ(ofKind(flicker(0.1), EventKind::Cavitation).size(), 2u);
}

// The divider locked with both wheels at the same slip: unwarranted. After a real skid (one
// wheel 0.3 ahead of the other): warranted, unless held on for longer than events.divider_hold_s.
TEST(EventMonitor, DividerLockWarrantedOnlyByATrueSkid) {
  const auto none = run(2.0, [](Signals& s, double t) { s.hyd.diff_lock = t > 0.5 && t < 1.5; });
  auto l = ofKind(none, EventKind::DividerLock);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].tag, "unwarranted");
  EXPECT_TRUE(l[0].defect);
  ASSERT_EQ(ofKind(none, EventKind::DividerUnlock).size(), 1u);

  const auto skid = run(2.0, [](Signals& s, double t) {
    if (t > 0.4 && t < 0.7) s.slip[FR] = 0.3;
    s.hyd.diff_lock = t > 0.5 && t < 1.5;
  });
  l = ofKind(skid, EventKind::DividerLock);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].tag, "warranted") << l[0].text;
  EXPECT_FALSE(l[0].defect);
  EXPECT_NEAR(l[0].peak, 0.3, 1e-12);

  const auto held = run(6.0, [](Signals& s, double t) {
    if (t > 0.4 && t < 0.7) s.slip[FR] = 0.3;
    s.hyd.diff_lock = t > 0.5;
  });
  l = ofKind(held, EventKind::DividerLock);
  ASSERT_EQ(l.size(), 1u);
  EXPECT_EQ(l[0].tag, "unwarranted") << l[0].text;
  EXPECT_NEAR(l[0].end_s, 6.0, 1e-9) << "still locked at the end: ends with the run";
  EXPECT_TRUE(ofKind(held, EventKind::DividerUnlock).empty());
}

// A hub clutch biting with the motor at -300 rpm (wheel side -10 rpm) on a wheel turning forward:
// against the rotation, a defect; one biting in sync is not.
TEST(EventMonitor, ClutchCloseAgainstTheRotationIsADefect) {
  const double wheel = rolling().wheel_speed_rpm[FL];
  auto closing = [&](double motor_rpm) {
    return run(0.5, [&](Signals& s, double t) {
      s.hyd.motor_speed_rpm[0] = s.hyd.motor_speed_rpm[1] = motor_rpm;
      const bool on = t > 0.1;
      s.hyd.clutch_capacity_Nm[0] = s.hyd.clutch_capacity_Nm[1] = on ? 1000 : 0;
      s.hyd.clutch_locked[0] = s.hyd.clutch_locked[1] = t > 0.2;
    });
  };
  auto c = ofKind(closing(-300), EventKind::ClutchClose);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].tag, "opposite");
  EXPECT_TRUE(c[0].defect);
  EXPECT_NEAR(c[0].peak, std::fabs(-300 - 30 * wheel), 1e-9);
  EXPECT_NEAR(c[0].end_s - c[0].start_s, 0.1, 1e-9);
  c = ofKind(closing(30 * wheel + 10), EventKind::ClutchClose);
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].tag, "matched");
  EXPECT_FALSE(c[0].defect);
}

// Relief flow at a stall (machine and front wheels still) is the design; moving, a defect.
TEST(EventMonitor, ReliefFlowDefectOnlyOutsideAStall) {
  auto relief = [](bool moving) {
    return run(1.0, [moving](Signals& s, double t) {
      if (!moving) {
        s.vehicle_speed_kmh = 0;
        for (double& w : s.wheel_speed_rpm) w = 0;
      }
      if (t > 0.2 && t < 0.6) s.hyd.relief_flow_lpm = 20;
    });
  };
  auto r = ofKind(relief(false), EventKind::ReliefFlow);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].tag, "stall");
  EXPECT_FALSE(r[0].defect);
  r = ofKind(relief(true), EventKind::ReliefFlow);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].tag, "moving");
  EXPECT_TRUE(r[0].defect);
  EXPECT_NEAR(r[0].peak, 20, 1e-12);
}

// The engine pulled from 1500 down to 700 rpm at full load: a lug with its lowest speed; below
// engine.stall_speed_rpm: a stall (a defect).
TEST(EventMonitor, EngineLugAndStall) {
  const std::vector<double>& x = params().vec("engine.max_torque_curve_rpm");
  const std::vector<double>& y = params().vec("engine.max_torque_curve_Nm");
  const auto ev = run(2.0, [&](Signals& s, double t) {
    s.engine_desired_rpm = 2000;
    s.engine_speed_rpm = t < 1.0 ? 1500 - 800 * t : 100;
    s.engine_torque_Nm = interpolateTable(x, y, s.engine_speed_rpm);
  });
  const auto lug = ofKind(ev, EventKind::EngineLug);
  ASSERT_EQ(lug.size(), 1u) << eventsTable(ev);
  EXPECT_LT(lug[0].peak, 1000);
  EXPECT_GE(lug[0].peak, 300);
  const auto stall = ofKind(ev, EventKind::EngineStall);
  ASSERT_EQ(stall.size(), 1u);
  EXPECT_TRUE(stall[0].defect);
  EXPECT_NEAR(stall[0].end_s, 2.0, 1e-9);
}

TEST(EventMonitor, ControllerStateChangesAreNamed) {
  const auto ev = run(1.0, [](Signals& s, double t) {
    s.hyd.controller_state = t > 0.5 ? 2 : 0;
    s.hyd.controller_reasons = 0;
  });
  const auto st = ofKind(ev, EventKind::AwdState);
  ASSERT_EQ(st.size(), 1u);
  EXPECT_NEAR(st[0].start_s, 0.502, 1e-9);
  EXPECT_EQ(st[0].tag, "active");  // the hydrostatic plugin's names (linked into unit_tests)
}

TEST(EventMonitor, OutOfRangeTyreLoadAndDriveChecks) {
  const auto ev = run(1.0, [](Signals& s, double t) {
    if (t > 0.2 && t < 0.4) s.normal_N[RL_F] = 80000;
    s.hyd.range_checks = 1;
    s.hyd.range[0] = {"pump speed [rpm]", t > 0.6 ? 4000.0 : 2000.0, 3600};
  });
  const auto r = ofKind(ev, EventKind::OutOfRange);
  ASSERT_EQ(r.size(), 2u) << eventsTable(ev);
  EXPECT_EQ(r[0].where, "tyre rl_f");
  EXPECT_NEAR(r[0].peak, 80000, 1e-9);
  EXPECT_EQ(r[1].where, "pump speed [rpm]");
  EXPECT_NEAR(r[1].end_s, 1.0, 1e-9);
}

TEST(EventMonitor, SpeedDipWithTheThrottleHeldNotWhenBraking) {
  auto dip = [](double brake) {
    return run(3.0, [brake](Signals& s, double t) {
      if (t > 1.0 && t < 1.5) s.vehicle_speed_kmh = 5 - 2 * (t - 1.0) / 0.5;
      else if (t >= 1.5) s.vehicle_speed_kmh = 3;
      if (t > 1.0) s.in.brake_pct = brake;
    });
  };
  EXPECT_EQ(ofKind(dip(0), EventKind::SpeedDip).size(), 1u);
  EXPECT_TRUE(ofKind(dip(30), EventKind::SpeedDip).empty());
}

TEST(EventLog, CsvRoundTripAndCounts) {
  const auto ev = run(1.0, [](Signals& s, double t) {
    if (t > 0.2 && t < 0.4) s.hyd.cavitation_flow_lpm = 3.25;
    s.hyd.controller_state = t > 0.5 ? 5 : 0;
  });
  ASSERT_EQ(ev.size(), 2u);
  const std::string path = ::testing::TempDir() + "events_roundtrip.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    const std::string csv = eventsCsv(ev);
    std::fwrite(csv.data(), 1, csv.size(), f);
    std::fclose(f);
  }
  const auto back = readEventsCsv(path);
  ASSERT_EQ(back.size(), ev.size());
  for (std::size_t i = 0; i < ev.size(); ++i) {
    EXPECT_EQ(back[i].kind, ev[i].kind);
    EXPECT_EQ(back[i].text, ev[i].text);
    EXPECT_EQ(back[i].defect, ev[i].defect);
    EXPECT_NEAR(back[i].peak, ev[i].peak, 1e-5 * std::fabs(ev[i].peak));
  }
  EXPECT_EQ(eventsCsv(back), eventsCsv(ev)) << "what is read back prints the same bytes";
  const nlohmann::json j = eventsJson(ev);
  EXPECT_EQ(j["defects"], 1);
  EXPECT_EQ(j["counts"]["cavitation"], 1);
  EXPECT_EQ(j["counts"]["axle_fight"], 0);
  EXPECT_EQ(eventsLine(ev).rfind("events: 1 defect: 1 cavitation (peak 3.25 L/min)", 0), 0u) << eventsLine(ev);
  std::remove(path.c_str());
}

// The monitor's ground truth (FrontDriveSignals' truth block) is the plant's own report: on a whole
// run of the machine it equals the hydrostatic plugin's detail columns, step by step (a field of the
// same name in the plugin's report once shadowed the truth and the monitor read 0 L/min).
TEST(EventMonitor, TruthBlockIsThePlantsReport) {
  Simulation sim(test::scenario("truth", R"(<scenario name="truth" duration="3">
    <terrain type="flat" surface="dry_clay_loam"/><hydraulics config="single_pump_divider"/>
    <schedule><at t="0" gear="1" throttle="60" awd="1" steer_deg="0"/><at t="3" steer_deg="20"/></schedule>
  </scenario>)"), GRADER_SIM_MODELS_DIR);
  sim.settle();
  int closed = 0;
  while (sim.time() < 3 - 1e-9) {
    sim.step();
    const Signals& s = sim.signals();
    const HydraulicSignals h = hydraulicSignals(s);
    ASSERT_EQ(s.hyd.cavitation_flow_lpm, h.cavitation_flow_lpm);
    ASSERT_EQ(s.hyd.wheel_torque_Nm[0], h.wheel_torque_left_Nm);
    ASSERT_EQ(s.hyd.wheel_torque_Nm[1], h.wheel_torque_right_Nm);
    ASSERT_EQ(s.hyd.motor_speed_rpm[0], h.motor_speed_left_rpm);
    ASSERT_EQ(s.hyd.motor_speed_rpm[1], h.motor_speed_right_rpm);
    ASSERT_EQ(s.hyd.controller_state, h.awd_state);
    ASSERT_EQ(s.hyd.clutch_capacity_Nm[0] > 0, h.clutch_pressure_bar > sim.scenario().params.get("hub.clutch_release_pressure_bar"));
    closed += s.hyd.clutch_locked[0] && s.hyd.clutch_locked[1];
  }
  EXPECT_GT(closed, 0) << "the clutches closed during the run";
}
