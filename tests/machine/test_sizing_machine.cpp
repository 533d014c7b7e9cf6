// `grader-sim size` as a user meets it (exit codes, one-line errors, no partial output, the
// written design loads as scenario overrides) and the round trip: size a design, simulate it on the
// platform rig, find the sized maximum speed and traction within 3 %.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "../common/harness.h"
#include "hydrostatic/binding/hydraulic_signals.h"
#include "hydrostatic/ecu/ecu_params.h"
#include "sizing/report.h"
#include "sizing/sizing.h"

namespace {

using gs::test::exists;
using gs::test::readAll;
using gs::test::runCli;
using gs::test::testTag;

constexpr double kRoundTripTol = 0.03;  // issue: sized speed and traction within 3 %
const std::string kSpec = std::string(GRADER_SIM_SCENARIOS_DIR) + "/sizing/hmk600.xml";


std::string tmp(const std::string& name) { return ::testing::TempDir() + testTag() + "_" + name; }

}  // namespace

TEST(SizingCli, ReportJsonAndFiles) {
  const std::string design = tmp("design.xml"), png = tmp("char.png");
  std::remove(design.c_str());
  auto c = runCli("size " + kSpec + " -o " + design + " --plot " + png);
  ASSERT_EQ(c.rc, 0) << c.err;
  EXPECT_NE(c.out.find("conversion range R"), std::string::npos);
  EXPECT_NE(c.out.find("<- corner point"), std::string::npos);
  EXPECT_NE(c.out.find("adhesion is BINDING"), std::string::npos);
  EXPECT_TRUE(exists(design));
  EXPECT_TRUE(exists(tmp("char.csv")));
  EXPECT_TRUE(exists(tmp("char.gp")));
  if (std::system("command -v gnuplot >/dev/null 2>&1") == 0) EXPECT_TRUE(exists(png));
  // The design file is a params file of overrides: every name it sets must be declared.
  gs::ParamSet p = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  bool declared = true;
  for (const char* n : {"pump.max_displacement_cc", "motor.min_displacement_cc", "relief.pressure_bar", "hub.ratio"})
    declared = declared && p.has(n);
  if (declared) {
    p.overrideFromFile(design);
    EXPECT_EQ(p.get("pump.max_displacement_cc"), 56);
    EXPECT_EQ(p.get("motor.max_displacement_cc"), 55);
    EXPECT_NEAR(p.get("motor.min_displacement_cc"), 17.44, 0.01);
  }

  c = runCli("size " + kSpec + " --json");
  ASSERT_EQ(c.rc, 0) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["chosen"]["pump"]["size_cc"].get<double>(), 56);
  EXPECT_NEAR(j["configuration"]["conversion_range"].get<double>(), 10.069, 1e-3);
  EXPECT_TRUE(j["traction"]["adhesion_binding"].get<bool>());
  EXPECT_GT(j["characteristic"].size(), 10u);
}

TEST(SizingCli, BadSpecExit2OneLineNoOutput) {
  const std::string spec = tmp("bad.xml");
  std::ofstream(spec) << R"(<sizing name="bad">
  <vehicle mass_kg="16000" front_axle_share="0.30" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="40" grade_percent="10" grade_deg="5" rolling_resistance="0.03" mu="0.55"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="30"/>
</sizing>)";
  const std::string design = tmp("design.xml"), png = tmp("char.png");
  std::remove(design.c_str());
  std::remove(png.c_str());
  const auto c = runCli("size " + spec + " -o " + design + " --plot " + png);
  EXPECT_EQ(c.rc, 2);
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
  EXPECT_EQ(c.err.rfind(spec + ":3: grade given twice (got grade_percent and grade_deg", 0), 0u) << c.err;
  EXPECT_FALSE(exists(design));
  EXPECT_FALSE(exists(png));
  EXPECT_FALSE(exists(tmp("char.csv")));

  std::ofstream(spec) << R"(<sizing name="bad">
  <vehicle mass_kg="NaN" front_axle_share="0.3" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="27" traction_N="20000" mu="0.55"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="30"/>
</sizing>)";
  const auto n = runCli("size " + spec);
  EXPECT_EQ(n.rc, 2);
  EXPECT_NE(n.err.find(":2: mass_kg must be finite (got NaN)"), std::string::npos) << n.err;
  EXPECT_EQ(runCli("size /nonexistent/spec.xml").rc, 2);
}

TEST(SizingCli, CatalogueShortfallPrintsTheoreticalSizesExit4) {
  // 40 km/h through hub ratio 100: 16 076 rpm, above every catalogue motor. Not bad input: the
  // sheet is complete with the theoretical motor, the shortfall is named, the exit code is 4.
  const std::string spec = tmp("short.xml");
  std::ofstream(spec) << R"(<sizing name="short">
  <vehicle mass_kg="16000" front_axle_share="0.30" wheel_radius_m="0.66"/>
  <requirements max_speed_kmh="40" traction_N="20000" mu="0.55"/>
  <drive power_regulation_kW="25" pump_speed_rpm="2200" max_dp_bar="400" hub_ratio="100"/>
</sizing>)";
  const std::string design = tmp("design.xml");
  std::remove(design.c_str());
  auto c = runCli("size " + spec + " -o " + design);
  EXPECT_EQ(c.rc, 4) << c.err;
  EXPECT_NE(c.out.find("THEORETICAL SIZES"), std::string::npos);
  EXPECT_NE(c.out.find("CATALOGUE SHORTFALL"), std::string::npos);
  EXPECT_NE(c.out.find("NOT IN THE CATALOGUE"), std::string::npos);
  EXPECT_EQ(std::count(c.err.begin(), c.err.end(), '\n'), 1) << c.err;
  EXPECT_NE(c.err.find("motor speed 16076 rpm is above the limit of every motor large enough"), std::string::npos) << c.err;
  EXPECT_TRUE(exists(design));  // the theoretical design simulates; its source says so
  EXPECT_NE(readAll(design).find("theoretical"), std::string::npos);
  c = runCli("size " + spec + " --json");
  EXPECT_EQ(c.rc, 4);
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_FALSE(j["catalogue_ok"].get<bool>());
  EXPECT_FALSE(j["chosen"]["motor_from_catalogue"].get<bool>());
  EXPECT_EQ(j["chosen"]["motor"]["series"], "theoretical");
  EXPECT_NEAR(j["chosen"]["motor"]["size_cc"].get<double>(), j["theoretical"]["motor_displacement_each_cc"].get<double>(), 1e-9);
}

TEST(SizingCli, CheckModeSheetAndJson) {
  const std::string check = std::string(GRADER_SIM_SCENARIOS_DIR) + "/sizing/hmk600_check.xml";
  // The thesis drive reaches 26.2 km/h against the SPEC's 27: a missed requirement is exit 4 (as a
  // catalogue shortfall is for `size`), listed under WARNINGS and named on stderr.
  auto c = runCli("size --check " + check);
  ASSERT_EQ(c.rc, 4) << c.err;
  EXPECT_NE(c.err.find("requirement missed by the given drive (exit 4): maximum speed 26.2 km/h against the 27 km/h required"),
            std::string::npos) << c.err;
  for (const char* s : {"TRACTIVE EFFORT PER DRIVEN AXLE", "GRADEABILITY", "SPEED PER MOTOR DISPLACEMENT",
                        "POWER CORNER AND CONVERSION RANGE", "AGAINST THE REQUIREMENTS", "<- corner point",
                        "WARNINGS", "requirement missed: maximum speed"})
    EXPECT_NE(c.out.find(s), std::string::npos) << s;
  c = runCli("size --check " + check + " --json");
  ASSERT_EQ(c.rc, 4) << c.err;
  const nlohmann::json j = nlohmann::json::parse(c.out);
  EXPECT_EQ(j["mode"], "check");
  const auto& d = j["drive"];
  ASSERT_EQ(d["axles"].size(), 1u);
  EXPECT_EQ(d["axles"][0]["limit"], "adhesion");
  // tan(gradeability) = mu s - f = 0.55 x 0.3 - 0.03 (adhesion-limited front drive alone).
  EXPECT_NEAR(d["gradeability_percent"].get<double>(), 13.5, 1e-6);
  EXPECT_NEAR(d["gradeability_deg"].get<double>(), std::atan(0.135) * 180 / M_PI, 1e-6);
  EXPECT_EQ(d["settings"].size(), 4u);
  EXPECT_GT(d["power_corner"]["speed_kmh"].get<double>(), 0);
  EXPECT_NEAR(d["conversion_range"]["motor"].get<double>(), 55.0 / 18, 1e-9);
  EXPECT_TRUE(j["margins"]["pump_pressure"].is_null());  // nothing to compare without a catalogue unit
  // Mode and SPEC must agree; -o writes sized designs only.
  EXPECT_EQ(runCli("size " + check).rc, 2);
  EXPECT_EQ(runCli("size --check " + kSpec).rc, 2);
  const auto o = runCli("size --check " + check + " -o " + tmp("x.xml"));
  EXPECT_EQ(o.rc, 2);
  EXPECT_NE(o.err.find("-o writes a sized design"), std::string::npos) << o.err;
}

// ---- round trip: the sized design on the platform rig (thesis 4.1.6: frame on stands)

namespace {

struct Sized {
  gs::sizing::Spec spec;
  gs::sizing::Result r;
  std::string design;
};

Sized sizeThesisDesign() {
  Sized s;
  s.spec = gs::sizing::loadSpec(kSpec, GRADER_SIM_MODELS_DIR);
  s.r = gs::sizing::size(s.spec, gs::sizing::loadCatalogue(s.spec.pumps_file, "pumps"),
                         gs::sizing::loadCatalogue(s.spec.motors_file, "motors"));
  s.design = tmp("design.xml");
  std::ofstream(s.design) << gs::sizing::paramsXml(s.spec, s.r);
  return s;
}

// Empty when the design can be simulated; otherwise why not (the hydrostatic plugin is written in
// parallel: its parameters or its binding may not be there yet).
std::string whyNotSimulable(const Sized& s) {
  const gs::ParamSet p = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
  std::string missing;
  for (const auto& dp : gs::sizing::designParams(s.spec, s.r))
    if (!p.has(dp.name)) missing += " " + dp.name;
  if (!missing.empty()) return "hydraulic parameters not declared in models/params/hydraulics*.xml yet:" + missing;
  return "";
}

// Platform rig, manual hydraulics at full engine speed; returns the means over the last 2 s.
struct RigMeans {
  double wheel_rpm = 0, dyno_torque_Nm = 0, dp_bar = 0, engine_rpm = 0;
};

RigMeans rig(const Sized& s, const std::string& name, double pump_pct, double motor_pct, double load_Nm) {
  std::ostringstream xml;
  xml << "<scenario name=\"" << name << "\" duration=\"10\" timestep=\"0.002\" output_dt=\"0.01\">\n"
      << "  <terrain type=\"platform\"/>\n  <hydraulics config=\"single_pump_divider\" control=\"manual\"/>\n"
      << "  <params file=\"" << s.design << "\"/>\n  <schedule>\n"
      << "    <at t=\"0\" gear=\"0\" throttle=\"100\" awd=\"1\" pump_cmd_pct=\"0\" motor_cmd_pct=\"" << motor_pct
      << "\" front_load_Nm=\"" << load_Nm << "\"/>\n"
      << "    <at t=\"3\" pump_cmd_pct=\"" << pump_pct << "\"/>\n  </schedule>\n</scenario>\n";
  const gs::Scenario sc = gs::test::scenario(name, xml.str());
  gs::Simulation sim(sc, GRADER_SIM_MODELS_DIR);
  RigMeans m;
  sim.settle();
  int n = 0;
  while (sim.time() < sc.duration_s) {
    sim.step();
    if (sim.time() < sc.duration_s - 2) continue;
    const gs::Signals& g = sim.signals();
    m.wheel_rpm += 0.5 * (std::fabs(g.wheel_speed_rpm[gs::FL]) + std::fabs(g.wheel_speed_rpm[gs::FR]));
    m.dyno_torque_Nm += std::fabs(g.brake_torque_Nm[gs::FL]) + std::fabs(g.brake_torque_Nm[gs::FR]);
    m.dp_bar += g.hyd.pressure_high_bar - g.hyd.pressure_low_bar;
    m.engine_rpm += g.engine_speed_rpm;
    ++n;
  }
  m.wheel_rpm /= n, m.dyno_torque_Nm /= n, m.dp_bar /= n, m.engine_rpm /= n;
  return m;
}

}  // namespace

TEST(SizingRoundTrip, MaxSpeedOnPlatformRig) {
  const Sized s = sizeThesisDesign();
  if (const std::string why = whyNotSimulable(s); !why.empty()) GTEST_SKIP() << why;
  // Full pump stroke, motors at Vg min, a dynamometer load that holds ~90 % of max_dp: the
  // sizing's efficiencies are those at the nominal (maximum) pressure, where the plugin's leakage
  // is calibrated. (Running free, the leakage vanishes and the wheels turn faster than sized.)
  const double wheelTorqueAtVmin = gs::sizing::motorTorqueNm(s.r.V_motor_min_cc, s.spec.max_dp_bar) *
                                   s.spec.eta_motor_hm * s.spec.hub_ratio * s.spec.eta_hub;
  const RigMeans m = rig(s, "speed", 100, 0, 0.9 * wheelTorqueAtVmin);
  const double v_kmh = m.wheel_rpm * 2 * M_PI / 60 * s.spec.wheel_radius_m * 3.6;
  std::printf("round trip speed: sized %.2f km/h, simulated %.2f km/h (%+.2f %%), engine %.0f rpm, dp %.0f bar\n",
              s.r.v_max_kmh, v_kmh, 100 * (v_kmh / s.r.v_max_kmh - 1), m.engine_rpm, m.dp_bar);
  EXPECT_NEAR(v_kmh, s.r.v_max_kmh, kRoundTripTol * s.r.v_max_kmh);
}

TEST(SizingRoundTrip, MaxTractionOnPlatformRig) {
  const Sized s = sizeThesisDesign();
  if (const std::string why = whyNotSimulable(s); !why.empty()) GTEST_SKIP() << why;
  // Motors at Vg max, part pump stroke, a dynamometer (a holding brake) 30 % above what the motors
  // can give: the wheels stall, the cross-port relief (set to max_dp) caps the pressure and the
  // dynamometer reads the drive's maximum torque. At a standstill the plugin's losses vanish: the
  // motor friction of eq. 2.15 goes with the sign of the speed (smoothed over w_thresh) and the
  // hub's efficiency blends to 1 at zero power, so the stalled drive gives the ideal torque, the
  // sized one over the running efficiencies eta_hm eta_hub the sizing uses (a real motor's
  // starting torque is below its running torque: breakaway friction is not modelled).
  const RigMeans m = rig(s, "traction", 30, 100, 1.3 * s.r.wheel_torque_Nm);
  const double F_N = m.dyno_torque_Nm / s.spec.wheel_radius_m;
  const double F_stall = s.r.F_max_N / (s.spec.eta_motor_hm * s.spec.eta_hub);
  std::printf("round trip traction: sized %.0f N running, %.0f N stalled (losses 0), simulated %.0f N (%+.2f %%), dp %.0f bar, wheel %.2f rpm\n",
              s.r.F_max_N, F_stall, F_N, 100 * (F_N / F_stall - 1), m.dp_bar, m.wheel_rpm);
  EXPECT_LT(m.wheel_rpm, 0.5) << "the wheels must stall";
  EXPECT_NEAR(F_N, F_stall, kRoundTripTol * F_stall);
}

// The sized design on the whole machine under the AWD controller (issue 25, defect 12): the ECU's
// calibration follows the sized plant (motors 55 / 17.4 cc, not ecu.xml's 75 / 18), so the front
// tracks its desired torque within 10 % (the issue's bound; main: 3.0 kNm delivered for 1.1
// desired) and the axles do not fight: no power back through either axle at any step (< 0.1 kW,
// as LevelGroundPartLoadNeverFights) and the same adhesion utilisation front and rear: mean
// traction / normal load per axle within 0.02 (LevelGroundPartLoadNeverFights' bound; main's
// front +3.2 kN against rear -3.2 kN is 0.07 apart). F1 and F3 at part load,
// the AWD button at 5 s; the whole run from 1 s after the button (Sync, fill and ramp before).
TEST(SizingRoundTrip, SizedMachineUnderTheEcu) {
  const Sized s = sizeThesisDesign();
  if (const std::string why = whyNotSimulable(s); !why.empty()) GTEST_SKIP() << why;
  {
    gs::ParamSet p = gs::loadDefaultParams(GRADER_SIM_MODELS_DIR);
    p.overrideFromFile(s.design);
    const gs::ecu::EcuParams e = gs::ecu::loadEcuParams(p);
    EXPECT_EQ(e.motor_max_displacement_cc, p.get("motor.max_displacement_cc"));
    EXPECT_EQ(e.motor_min_displacement_cc, p.get("motor.min_displacement_cc"));
    EXPECT_EQ(e.pump_max_displacement_cc, p.get("pump.max_displacement_cc"));
  }
  struct Case { int gear; double throttle; } cases[] = {{1, 50}, {3, 58}};
  for (const Case& c : cases) {
    std::ostringstream xml;
    xml << "<scenario name=\"sized_ecu\" duration=\"14\" timestep=\"0.002\" output_dt=\"0.01\">\n"
        << "  <terrain type=\"flat\" surface=\"dry_clay_loam\"/>\n  <hydraulics config=\"single_pump_divider\"/>\n"
        << "  <params file=\"" << s.design << "\"/>\n  <schedule>\n"
        << "    <at t=\"0\" gear=\"" << c.gear << "\" throttle=\"" << c.throttle << "\" awd=\"0\" mode=\"work\"/>\n"
        << "    <at t=\"5\" awd=\"1\"/>\n  </schedule>\n</scenario>\n";
    const gs::Scenario sc = gs::test::scenario("sized_ecu", xml.str());
    gs::Simulation sim(sc, GRADER_SIM_MODELS_DIR);
    sim.settle();
    double err = 0, des = 0, back_W = 0, tf = 0, tr = 0, nf = 0, nr = 0;
    while (sim.time() < sc.duration_s - 1e-9) {
      sim.step();
      const gs::Signals& g = sim.signals();
      if (g.t_s < 6.0) continue;
      err += std::fabs(g.hyd.front_torque_actual_Nm - g.hyd.front_torque_desired_Nm);
      des += g.hyd.front_torque_desired_Nm;
      const gs::HydraulicSignals h = gs::hydraulicSignals(g);
      const double rpm = M_PI / 30;
      back_W = std::max({back_W, -h.wheel_torque_left_Nm * g.wheel_speed_rpm[gs::FL] * rpm,
                         -h.wheel_torque_right_Nm * g.wheel_speed_rpm[gs::FR] * rpm,
                         -g.sprocket_torque_left_Nm * g.wheel_speed_rpm[gs::RL_F] * rpm,
                         -g.sprocket_torque_right_Nm * g.wheel_speed_rpm[gs::RR_F] * rpm});
      for (int w = 0; w < gs::kWheels; ++w) {
        (gs::isFront(w) ? tf : tr) += g.traction_N[w];
        (gs::isFront(w) ? nf : nr) += g.normal_N[w];
      }
    }
    const double du = tf / nf - tr / nr;
    std::printf("sized design under the ECU, F%d %.0f %%: tracking error %.3f, max back power %.0f W, u_f - u_r %.4f\n",
                c.gear, c.throttle, err / des, back_W, du);
    EXPECT_LE(err / des, 0.10) << "F" << c.gear;
    EXPECT_LT(back_W, 100.0) << "F" << c.gear;
    EXPECT_LE(std::fabs(du), 0.02) << "F" << c.gear;
  }
}
