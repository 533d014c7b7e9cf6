// Standalone static check of the grader MJCF (models/grader.xml via a scene file).
//
// Loads a scene, forces the tyre contacts to condim 1 (as the host does; --keep-condim leaves the
// file's condim), holds the wheel joints with a large temporary damping, simulates at rest and
// prints: total mass, CG, contact normal force per wheel (mj_contactForce), front-axle share,
// normal sum vs m g, static tyre deflection, and stability figures. Exit status 1 on a load
// error, a MuJoCo warning, a NaN, or a target missed (mass 16000 kg +-0.1 %, front share
// 30.0 +-0.5 point, normal sum = m g cos(slope) within 0.5 %) on a scene with ground contact.
//
// Build (by hand, not part of the CMake build):
//   g++ -O2 -std=c++17 tools/check_model.cpp -o /tmp/check_model -lmujoco
// Run:
//   /tmp/check_model models/scene_flat.xml [seconds=3] [--keep-condim]

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

int g_warnings = 0;
void on_warning(const char* msg) {
  ++g_warnings;
  std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
}

const char* kWheels[6] = {"fl", "fr", "rl_f", "rl_b", "rr_f", "rr_b"};
constexpr double kMassTarget = 16000.0;      // docs/design.md section 6
constexpr double kFrontShareTarget = 0.30;   // docs/design.md section 6
constexpr double kWheelbase = 6.1;           // front axle to tandem centre, m
constexpr double kRadius = 0.66;             // tyre rolling radius, m

int id_of(const mjModel* m, mjtObj type, const std::string& name) {
  int id = mj_name2id(m, type, name.c_str());
  if (id < 0) {
    std::fprintf(stderr, "missing %s\n", name.c_str());
    std::exit(1);
  }
  return id;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s scene.xml [seconds] [--keep-condim]\n", argv[0]);
    return 2;
  }
  double seconds = 3.0;
  bool keep_condim = false;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--keep-condim")) keep_condim = true;
    else seconds = std::atof(argv[i]);
  }
  mju_user_warning = on_warning;

  char err[1000] = "";
  mjModel* m = mj_loadXML(argv[1], nullptr, err, sizeof(err));
  if (!m) {
    std::fprintf(stderr, "load error: %s\n", err);
    return 1;
  }
  if (err[0]) std::fprintf(stderr, "load message: %s\n", err);
  mjData* d = mj_makeData(m);

  int tyre[6], wheel_body[6];
  for (int w = 0; w < 6; ++w) {
    tyre[w] = id_of(m, mjOBJ_GEOM, std::string("tyre_") + kWheels[w]);
    wheel_body[w] = id_of(m, mjOBJ_BODY, std::string("wheel_") + kWheels[w]);
    if (!keep_condim) m->geom_condim[tyre[w]] = 1;
    // hold the wheel: large damping on its axle joint, for this check only
    int j = id_of(m, mjOBJ_JOINT, std::string("wheel_") + kWheels[w]);
    m->dof_damping[m->jnt_dofadr[j]] = 1e6;
  }
  const int rear = id_of(m, mjOBJ_BODY, "rear_frame");
  const int front = id_of(m, mjOBJ_BODY, "front_frame");

  // the slope for the expected normal sum is taken from the contact normals themselves
  mj_forward(m, d);
  const double mass = mj_getTotalmass(m);
  const double g = -m->opt.gravity[2];

  // CG in the rear-frame coordinates at the start pose (ground at z = -0.665 local)
  auto cg_local = [&](double out[3]) {
    double rel[3];
    mju_sub3(rel, d->subtree_com + 3 * rear, d->xpos + 3 * rear);
    mju_mulMatTVec(out, d->xmat + 9 * rear, rel, 3, 3);
  };
  double cg0[3];
  cg_local(cg0);
  const double mass_front_group = m->body_subtreemass[front];

  // simulate at rest; track rear-frame height to see the settling
  const int nstep = static_cast<int>(std::lround(seconds / m->opt.timestep));
  double z_min = 1e9, z_max = -1e9, vmax_tail = 0;
  double z_first_min = 1e9;
  bool nan = false;
  for (int k = 0; k < nstep; ++k) {
    mj_step(m, d);
    for (int i = 0; i < m->nv; ++i)
      if (!std::isfinite(d->qvel[i])) nan = true;
    if (nan) break;
    const double z = d->xpos[3 * rear + 2];
    if (k * m->opt.timestep < 0.5) z_first_min = std::fmin(z_first_min, z);
    if (k * m->opt.timestep > seconds - 1.0) {
      z_min = std::fmin(z_min, z);
      z_max = std::fmax(z_max, z);
    }
    if (k * m->opt.timestep > seconds - 0.5)
      for (int i = 0; i < m->nv; ++i) vmax_tail = std::fmax(vmax_tail, std::fabs(d->qvel[i]));
  }
  if (nan) {
    std::printf("NaN in qvel at t = %.3f s\n", d->time);
    return 1;
  }
  for (int i = 0; i < mjNWARNING; ++i)
    if (d->warning[i].number) {
      std::printf("mjData warning %d raised %d times\n", i, d->warning[i].number);
      ++g_warnings;
    }

  // contact normal force per wheel; deflection = deepest penetration of that tyre's contacts
  double normal[6] = {0}, depth[6] = {0}, fz_world = 0, cos_slope = 1;
  int ncon[6] = {0};
  for (int i = 0; i < d->ncon; ++i) {
    const mjContact& c = d->contact[i];
    double f[6];
    mj_contactForce(m, d, i, f);
    for (int w = 0; w < 6; ++w) {
      if (c.geom1 != tyre[w] && c.geom2 != tyre[w]) continue;
      normal[w] += f[0];
      depth[w] = std::fmax(depth[w], -c.dist);
      ++ncon[w];
      fz_world += f[0] * std::fabs(c.frame[2]);
      cos_slope = std::fabs(c.frame[2]);
    }
  }
  double total = 0;
  for (double n : normal) total += n;
  const double front_share = total > 0 ? (normal[0] + normal[1]) / total : 0;
  double cg1[3];
  cg_local(cg1);
  // CG height above the ground under the rear frame (flat case: world z of the CG)
  const double cg_height_world = d->subtree_com[3 * rear + 2];

  std::printf("scene                 %s\n", argv[1]);
  std::printf("tyre condim           %s\n", keep_condim ? "as in file" : "forced to 1");
  std::printf("total mass            %.1f kg (target %.0f, %+.3f %%)\n", mass, kMassTarget,
              100 * (mass / kMassTarget - 1));
  std::printf("front frame subtree   %.1f kg (front frame + axle + blade + front wheels)\n",
              mass_front_group);
  std::printf("CG (rear-frame axes)  x %.4f m ahead of tandem centre -> static share %.4f\n",
              cg0[0], cg0[0] / kWheelbase);
  std::printf("CG height             %.3f m above pivot height, %.3f m above z = 0 (settled)\n",
              cg0[2], cg_height_world);
  std::printf("contacts              %d\n", d->ncon);
  for (int w = 0; w < 6; ++w) {
    const double zc = d->xpos[3 * wheel_body[w] + 2];
    std::printf("  wheel %-5s N %9.1f N  contacts %d  deflection %.4f m  (centre z %.4f, z-R %.4f)\n",
                kWheels[w], normal[w], ncon[w], depth[w], zc, zc - kRadius);
  }
  const double mg = mass * g;
  std::printf("normal sum            %.1f N, m g cos(slope) = %.1f N (%+.3f %%), vertical sum %.1f N\n",
              total, mg * cos_slope, total > 0 ? 100 * (total / (mg * cos_slope) - 1) : 0, fz_world);
  std::printf("front-axle share      %.4f (target %.2f)\n", front_share, kFrontShareTarget);
  std::printf("rear frame z          first 0.5 s min %.4f; last 1 s range %.6f .. %.6f m\n",
              z_first_min, z_min, z_max);
  std::printf("max |qvel| last 0.5 s %.3g\n", vmax_tail);
  if (total == 0) std::printf("no tyre contact: all six wheels hang free\n");
  std::printf("MuJoCo warnings       %d\n", g_warnings);

  bool ok = g_warnings == 0 && std::fabs(mass / kMassTarget - 1) <= 0.001;
  if (total > 0) {
    ok = ok && std::fabs(front_share - kFrontShareTarget) <= 0.005;
    ok = ok && std::fabs(total / (mg * cos_slope) - 1) <= 0.005;
  }
  std::printf("%s\n", ok ? "PASS" : "FAIL");
  mj_deleteData(d);
  mj_deleteModel(m);
  return ok ? 0 : 1;
}
