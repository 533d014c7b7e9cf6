// The AWD controller keeps its own cycle (ecu_link.cycle_s) at any simulation step
// (plugins/hydrostatic/binding/ecu_link.h): at a step of a quarter of the cycle its inputs are
// taken, and its commands change, on every fourth step only, always the same one of the four; at
// the default step (= the cycle) on every step. Reference: the cycle's definition; exact counts.
#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

#include "../common/harness.h"
#include "hydrostatic/binding/ecu_link.h"

using namespace gs;
using namespace gs::test;

namespace {

// Steps (counted from the settled start) on which the controller took new inputs, over 1 s of a
// start with the AWD on, at step dt.
std::set<long> cycleSteps(const std::string& dt, long* steps) {
  Simulation sim(scenario("ecu_cycle", "<scenario name=\"s\" duration=\"1\" timestep=\"" + dt + "\" output_dt=\"" + dt +
                                           "\"><terrain type=\"flat\" surface=\"dry_clay_loam\"/>"
                                           "<hydraulics config=\"single_pump_divider\"/>"
                                           "<schedule><at t=\"0\" gear=\"1\" throttle=\"60\" awd=\"1\"/></schedule></scenario>"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  std::set<long> out;
  EcuLinkState prev, now;
  EXPECT_TRUE(readEcuLinkState(sim.model(), sim.data(), &prev));
  for (*steps = 0; sim.time() < 1.0 - 1e-9; ++*steps) {
    sim.step();
    EXPECT_TRUE(readEcuLinkState(sim.model(), sim.data(), &now));
    if (std::memcmp(&now.input, &prev.input, sizeof now.input) != 0) out.insert(*steps);
    EXPECT_GE(now.next_cycle_s, -1e-12);
    prev = now;
  }
  return out;
}

TEST(EcuCycle, KeepsItsOwnCycleAtAShorterStep) {
  long steps = 0;
  const std::set<long> at = cycleSteps("0.0005", &steps);
  ASSERT_EQ(steps, 2000);
  EXPECT_GE(at.size(), 450u);  // the inputs move on nearly every cycle (engine speed, pressures)
  EXPECT_LE(at.size(), 500u);  // 1 s / 2 ms
  for (long k : at) EXPECT_EQ(k % 4, *at.begin() % 4) << "a cycle out of phase at step " << k;
}

TEST(EcuCycle, OneCycleAStepAtTheDefaultStep) {
  long steps = 0;
  const std::set<long> at = cycleSteps("0.002", &steps);
  ASSERT_EQ(steps, 500);
  EXPECT_GE(at.size(), 450u);
}

}  // namespace
