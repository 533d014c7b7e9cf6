// The ECU parameter loader's circuit calibration: dual_pump_pto runs one loop per pump and has no
// divider between pumps and motors; single_pump_divider keeps ecu.xml's divider law and one loop.
#include <gtest/gtest.h>

#include <string>

#include "core/input_error.h"
#include "core/params.h"
#include "hydrostatic/ecu/ecu_params.h"

namespace gs::ecu {
namespace {

ParamSet ecuXml() {
  ParamSet ps;
  ps.loadFile(std::string(GRADER_SIM_MODELS_DIR) + "/params/ecu.xml");
  return ps;
}

TEST(EcuParams, SinglePumpDividerKeepsTheDividerLawAndOneLoop) {
  const ParamSet ps = ecuXml();
  const EcuParams p = loadEcuParams(ps, PumpCircuit::SinglePumpDivider);
  EXPECT_EQ(p.pump_loops, 1);
  // Exactly the file's values: the loader copies them (no arithmetic, so no tolerance).
  EXPECT_EQ(p.divider_loss_a_bar, ps.get("ecu.divider_loss_a_bar"));
  EXPECT_EQ(p.divider_loss_b_bar_per_lpm, ps.get("ecu.divider_loss_b_bar_per_lpm"));
  EXPECT_EQ(p.divider_loss_c_bar_per_lpm2, ps.get("ecu.divider_loss_c_bar_per_lpm2"));
  EXPECT_GT(p.divider_loss_a_bar + p.divider_loss_b_bar_per_lpm + p.divider_loss_c_bar_per_lpm2, 0)
      << "ecu.xml's divider law is zero: this test no longer tells the circuits apart";
}

TEST(EcuParams, DualPumpRunsTwoLoopsWithoutADivider) {
  const ParamSet ps = ecuXml();
  const EcuParams single = loadEcuParams(ps, PumpCircuit::SinglePumpDivider);
  const EcuParams dual = loadEcuParams(ps, PumpCircuit::DualPump);
  EXPECT_EQ(dual.pump_loops, 2);
  EXPECT_EQ(dual.divider_loss_a_bar, 0);
  EXPECT_EQ(dual.divider_loss_b_bar_per_lpm, 0);
  EXPECT_EQ(dual.divider_loss_c_bar_per_lpm2, 0);
  // Everything else is the same calibration.
  EXPECT_EQ(dual.pump_max_displacement_cc, single.pump_max_displacement_cc);
  EXPECT_EQ(dual.motor_max_displacement_cc, single.motor_max_displacement_cc);
}

// One source (issue 25, defect 12): the ECU's copy of the plant data follows the plant
// parameters (declared from= in ecu.xml) unless the ecu.* parameter is itself overridden, so a
// sized design (`size -o`, plant names only) calibrates the ECU, and a mis-calibration is still
// one override away. Exact copies: no tolerance.
TEST(EcuParams, PlantKnowledgeFollowsThePlantUnlessOverridden) {
  ParamSet ps;
  ps.loadDir(std::string(GRADER_SIM_MODELS_DIR) + "/params");
  EXPECT_EQ(ps.get("ecu.motor_max_displacement_cc"), ps.get("motor.max_displacement_cc"));
  ps.set("motor.max_displacement_cc", "55", "design.xml", 3);
  ps.set("motor.min_displacement_cc", "17.44", "design.xml", 4);
  ps.set("hub.ratio", "25", "design.xml", 5);
  const EcuParams p = loadEcuParams(ps);
  EXPECT_EQ(p.motor_max_displacement_cc, 55);
  EXPECT_EQ(p.motor_min_displacement_cc, 17.44);
  EXPECT_EQ(p.hub_ratio, 25);
  // An explicit ecu.* override is the controller's own calibration: it stays, whichever order
  // the two sides are set in.
  ps.set("ecu.motor_max_displacement_cc", "70", "miscal.xml", 1);
  ps.set("motor.max_displacement_cc", "60", "design.xml", 3);
  EXPECT_EQ(loadEcuParams(ps).motor_max_displacement_cc, 70);
  EXPECT_EQ(loadEcuParams(ps).motor_min_displacement_cc, 17.44);
  // A plant value outside the ECU's range is an error at the plant value's file and line.
  try {
    ps.set("motor.min_displacement_cc", "0.5", "design.xml", 4);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("design.xml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("ecu.motor_min_displacement_cc"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gs::ecu
