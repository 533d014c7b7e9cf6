#pragma once
// Adds a force F and torque T acting on `body` at world point p to the generalized force vector,
// like mj_applyFT but walking only the body's dof chain with the com-based motion axes d->cdof
// (needs mj_comPos, i.e. after mj_step1 or mj_forward). For dof i, with r = p - subtree_com(root):
//   qfrc_i += cdof_lin_i . F + cdof_ang_i . (r x F + T)
// which is exactly (J_p^T F + J_r^T T)_i of mj_jac. mj_applyFT builds two dense 3 x nv
// Jacobians per call; this costs a tenth of that in the per-step tyre loop.
#include <mujoco/mujoco.h>

namespace gs {

inline void applyWrench(const mjModel* m, const mjData* d, int body, const mjtNum p[3],
                        const mjtNum F[3], const mjtNum T[3], mjtNum* qfrc) {
  const mjtNum* c = d->subtree_com + 3 * m->body_rootid[body];
  const mjtNum r[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  mjtNum rxF[3];
  mju_cross(rxF, r, F);
  const mjtNum M[3] = {rxF[0] + T[0], rxF[1] + T[1], rxF[2] + T[2]};
  // Skip up to the body's own last dof (a body without dofs hangs on its parent's).
  int b = body;
  while (b > 0 && m->body_dofnum[b] == 0) b = m->body_parentid[b];
  if (b <= 0) return;
  for (int i = m->body_dofadr[b] + m->body_dofnum[b] - 1; i >= 0; i = m->dof_parentid[i]) {
    const mjtNum* cd = d->cdof + 6 * i;  // [angular(3), linear(3)]
    qfrc[i] += mju_dot3(cd + 3, F) + mju_dot3(cd, M);
  }
}

}  // namespace gs
