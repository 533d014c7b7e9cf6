// applyWrench equals MuJoCo's own mj_applyFT on the grader model, for every wheel body.
#include <mujoco/mujoco.h>

#include "../common/harness.h"
#include "sim/wrench.h"

using namespace gs;
using namespace gs::test;

TEST(Wrench, MatchesMjApplyFT) {
  Simulation sim(scenario("wrench", R"(<scenario name="w" duration="1">
      <schedule><at t="0" gear="2" throttle="60" steer_deg="10"/></schedule></scenario>)"),
                 GRADER_SIM_MODELS_DIR);
  sim.settle();
  for (int k = 0; k < 300; ++k) sim.step();  // a general pose: moving, articulated, pitched
  const mjModel* m = sim.model();
  mjData* d = sim.data();
  mj_forward(m, d);
  std::vector<mjtNum> a(m->nv), b(m->nv);
  for (int body = 1; body < m->nbody; ++body) {
    std::fill(a.begin(), a.end(), 0);
    std::fill(b.begin(), b.end(), 0);
    const mjtNum F[3] = {1234.5, -678.9, 4321.0}, T[3] = {-55.5, 66.6, 7.7};
    mjtNum p[3] = {d->xpos[3 * body] + 0.3, d->xpos[3 * body + 1] - 0.2, d->xpos[3 * body + 2] - 0.6};
    mj_applyFT(m, d, F, T, p, body, a.data());
    applyWrench(m, d, body, p, F, T, b.data());
    for (int i = 0; i < m->nv; ++i)
      EXPECT_NEAR(a[i], b[i], 1e-9 * (1 + std::fabs(a[i]))) << "body " << body << " dof " << i;
  }
}
