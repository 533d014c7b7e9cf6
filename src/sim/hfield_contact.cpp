#include "sim/hfield_contact.h"

#include <algorithm>
#include <cmath>

namespace gs {

namespace {

// Closest point of triangle abc to p (Ericson, Real-Time Collision Detection, 5.1.5).
void closestOnTriangle(const mjtNum p[3], const mjtNum a[3], const mjtNum b[3], const mjtNum c[3], mjtNum out[3]) {
  mjtNum ab[3], ac[3], ap[3], bp[3], cp[3];
  mju_sub3(ab, b, a);
  mju_sub3(ac, c, a);
  mju_sub3(ap, p, a);
  const mjtNum d1 = mju_dot3(ab, ap), d2 = mju_dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) return mju_copy3(out, a);
  mju_sub3(bp, p, b);
  const mjtNum d3 = mju_dot3(ab, bp), d4 = mju_dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) return mju_copy3(out, b);
  const mjtNum vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return mju_addScl3(out, a, ab, d1 / (d1 - d3));
  mju_sub3(cp, p, c);
  const mjtNum d5 = mju_dot3(ab, cp), d6 = mju_dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) return mju_copy3(out, c);
  const mjtNum vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return mju_addScl3(out, a, ac, d2 / (d2 - d6));
  const mjtNum va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) {
    mjtNum bc[3];
    mju_sub3(bc, c, b);
    return mju_addScl3(out, b, bc, (d4 - d3) / ((d4 - d3) + (d5 - d6)));
  }
  const mjtNum denom = 1 / (va + vb + vc), v = vb * denom, w = vc * denom;
  for (int i = 0; i < 3; ++i) out[i] = a[i] + ab[i] * v + ac[i] * w;
}

// g1: the height field, g2: the sphere (MuJoCo orders a pair by geom type). The normal points
// from g1 to g2, as MuJoCo's own functions give it.
int hfieldSphere(const mjModel* m, const mjData* d, mjContact* con, int g1, int g2, mjtNum margin) {
  const int h = m->geom_dataid[g1];
  const int nrow = m->hfield_nrow[h], ncol = m->hfield_ncol[h];
  const mjtNum* size = m->hfield_size + 4 * h;
  const float* data = m->hfield_data + m->hfield_adr[h];
  const mjtNum* hpos = d->geom_xpos + 3 * g1;
  const mjtNum* hmat = d->geom_xmat + 9 * g1;
  const mjtNum r = m->geom_size[3 * g2];
  mjtNum rel[3], q[3];  // sphere centre in the height field's frame
  mju_sub3(rel, d->geom_xpos + 3 * g2, hpos);
  mju_mulMatTVec(q, hmat, rel, 3, 3);
  // Grid vertex (i along x, j along y) at x = -sx + i dx, y = -sy + j dy, z = sz * data[j][i];
  // indices beyond the grid take the edge's height (the level ends continue).
  const mjtNum dx = 2 * size[0] / (ncol - 1), dy = 2 * size[1] / (nrow - 1);
  const auto vertex = [&](int i, int j, mjtNum v[3]) {
    v[0] = -size[0] + i * dx;
    v[1] = -size[1] + j * dy;
    v[2] = size[2] * data[std::clamp(j, 0, nrow - 1) * ncol + std::clamp(i, 0, ncol - 1)];
  };
  const mjtNum reach = r + margin;
  const int i0 = static_cast<int>(std::floor((q[0] - reach + size[0]) / dx));
  const int i1 = static_cast<int>(std::floor((q[0] + reach + size[0]) / dx));
  const int j0 = static_cast<int>(std::floor((q[1] - reach + size[1]) / dy));
  const int j1 = static_cast<int>(std::floor((q[1] + reach + size[1]) / dy));
  mjtNum best = mjMAXVAL, bestPoint[3] = {0, 0, 0}, bestUp[3] = {0, 0, 1};
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      mjtNum v00[3], v10[3], v01[3], v11[3];
      vertex(i, j, v00);
      vertex(i + 1, j, v10);
      vertex(i, j + 1, v01);
      vertex(i + 1, j + 1, v11);
      const mjtNum* tri[2][3] = {{v00, v10, v11}, {v00, v11, v01}};  // both wound counter-clockwise
      for (auto& t : tri) {
        mjtNum p[3], e1[3], e2[3], up[3];
        closestOnTriangle(q, t[0], t[1], t[2], p);
        const mjtNum dist = mju_dist3(q, p);
        if (dist >= best) continue;
        best = dist;
        mju_copy3(bestPoint, p);
        mju_sub3(e1, t[1], t[0]);
        mju_sub3(e2, t[2], t[0]);
        mju_cross(up, e1, e2);
        mju_normalize3(up);
        mju_copy3(bestUp, up);
      }
    }
  mjtNum n[3];
  mju_sub3(n, q, bestPoint);
  // The centre under the surface (never for a tyre: it sinks centimetres) or on it: the face's
  // own normal, and the distance counted as depth.
  mjtNum side = mju_dot3(n, bestUp);
  if (best < mjMINVAL || side <= 0) {
    mju_copy3(n, bestUp);
    best = -best;
  } else {
    mju_scl3(n, n, 1 / mju_norm3(n));
  }
  const mjtNum dist = best - r;
  if (dist > margin) return 0;
  mjtNum local[3], nw[3];
  mju_addScl3(local, bestPoint, n, dist / 2);  // midway between the two surfaces
  mju_mulMatVec(con->pos, hmat, local, 3, 3);
  mju_addTo3(con->pos, hpos);
  mju_mulMatVec(nw, hmat, n, 3, 3);
  mju_zero(con->frame, 9);
  mju_copy3(con->frame, nw);
  con->dist = dist;
  return 1;
}

}  // namespace

void installHFieldSphereContact() { mjCOLLISIONFUNC[mjGEOM_HFIELD][mjGEOM_SPHERE] = hfieldSphere; }

void unboundHFields(mjModel* m) {
  for (int g = 0; g < m->ngeom; ++g)
    if (m->geom_type[g] == mjGEOM_HFIELD) m->geom_rbound[g] = 0;
}

}  // namespace gs
