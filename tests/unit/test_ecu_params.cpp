// The ECU parameter loader's circuit calibration: dual_pump_pto runs one loop per pump and has no
// divider between pumps and motors; single_pump_divider keeps ecu.xml's divider law and one loop.
#include <gtest/gtest.h>

#include <string>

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

}  // namespace
}  // namespace gs::ecu
