// The two models compiled from the one MJCF (src/sim/machine_mjcf.h) and the scene options:
//  - the physics model is the visual model less drawn-only geoms, cameras and lights: the same
//    bodies, joints, masses, constraints and solver scale, every geom it leaves out collides with
//    nothing, and its predefined contact pairs are the contacts the visual model's dynamic
//    collision would make, with the same parameters;
//  - the renderer's pose (the visual model at Simulation::posedQpos, kinematics only) is the
//    physics' own frames, bit for bit: a frame shows exactly what the physics saw;
//  - the shipped scene files set the options every scenario runs with.
// Exact comparisons throughout: the same inputs through the same MuJoCo code give the same bits.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>
#include <tinyxml2.h>

#include <cstdio>
#include <cstring>
#include <fstream>
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "../common/harness.h"
#include "sim/scene_builder.h"

namespace {

using namespace gs;
using namespace gs::test;

const char* kTerrains[] = {
    R"(<terrain type="flat" surface="dry_clay_loam"/>)",
    R"(<terrain type="slope" grade_percent="20" surface="dry_clay_loam"/>)",
    R"(<terrain type="ramp" grade_percent="15" flat_m="5" slope_m="10" top_m="5" surface="dry_clay_loam"/>
       <obstacle x_m="3" y_m="1.25" length_m="0.5" width_m="0.5" height_m="0.1"/>)",
    R"(<terrain type="platform" surface="dry_clay_loam"/>)",
};

Scenario onTerrain(const std::string& terrain) {
  return scenario("scene_models", "<scenario name=\"s\" duration=\"1\">" + terrain +
                                      "<schedule><at t=\"0\" gear=\"3\" throttle=\"40\"/></schedule></scenario>");
}

struct Models {
  mjModel* physics;
  mjModel* visual;
  explicit Models(const Scenario& sc)
      : physics(compileScene(sc, GRADER_SIM_MODELS_DIR, MachineModel::Physics)),
        visual(compileScene(sc, GRADER_SIM_MODELS_DIR, MachineModel::Visual)) {}
  ~Models() {
    mj_deleteModel(physics);
    mj_deleteModel(visual);
  }
};

template <class T>
bool same(const T* a, const T* b, int n) {
  return n == 0 || std::memcmp(a, b, sizeof(T) * n) == 0;
}

bool sameGeom(const mjModel* p, int i, const mjModel* v, int j) {
  return p->geom_type[i] == v->geom_type[j] && p->geom_bodyid[i] == v->geom_bodyid[j] &&
         p->geom_contype[i] == v->geom_contype[j] && p->geom_conaffinity[i] == v->geom_conaffinity[j] &&
         p->geom_condim[i] == v->geom_condim[j] && p->geom_priority[i] == v->geom_priority[j] &&
         same(p->geom_size + 3 * i, v->geom_size + 3 * j, 3) && same(p->geom_pos + 3 * i, v->geom_pos + 3 * j, 3) &&
         same(p->geom_quat + 4 * i, v->geom_quat + 4 * j, 4) &&
         same(p->geom_friction + 3 * i, v->geom_friction + 3 * j, 3) &&
         same(p->geom_solref + mjNREF * i, v->geom_solref + mjNREF * j, mjNREF) &&
         same(p->geom_solimp + mjNIMP * i, v->geom_solimp + mjNIMP * j, mjNIMP) &&
         p->geom_margin[i] == v->geom_margin[j] && p->geom_gap[i] == v->geom_gap[j];
}

// The physics model collides only predefined pairs (collision="predefined"): they must be every
// pair the visual model's dynamic collision could make contacts from, bar the tyres against each
// other (never within reach: the two of a tandem, the closest, are excluded in grader.xml; the
// others are a track or a wheelbase apart, checked here at qpos0 with 0.1 m to spare), each with
// the parameters MuJoCo would mix:
// the higher-priority geom's condim, solref, solimp and friction, the larger margin and gap.
void expectPairsAreTheDynamicContacts(const mjModel* p, const mjModel* v) {
  EXPECT_EQ(p->opt.collision, mjCOL_PAIR);
  EXPECT_EQ(v->opt.collision, mjCOL_ALL);
  std::set<std::pair<std::string, std::string>> dynamic, pairs;
  auto name = [](const mjModel* m, int g) { return std::string(mj_id2name(m, mjOBJ_GEOM, g)); };
  mjData* d = mj_makeData(v);
  mj_forward(v, d);
  for (int a = 0; a < v->ngeom; ++a)
    for (int b = a + 1; b < v->ngeom; ++b) {
      const bool canTouch = (v->geom_contype[a] & v->geom_conaffinity[b]) || (v->geom_contype[b] & v->geom_conaffinity[a]);
      const int ba = v->geom_bodyid[a], bb = v->geom_bodyid[b];
      if (!canTouch || ba == bb) continue;
      bool excluded = false;
      for (int e = 0; e < v->nexclude; ++e) {
        const int s = v->exclude_signature[e];
        excluded = excluded || s == ((ba << 16) + bb) || s == ((bb << 16) + ba);
      }
      if (excluded) continue;
      if (v->geom_bodyid[a] != 0 && v->geom_bodyid[b] != 0) {  // tyre against tyre
        const double gap = std::sqrt(std::pow(d->geom_xpos[3 * a] - d->geom_xpos[3 * b], 2) +
                                     std::pow(d->geom_xpos[3 * a + 1] - d->geom_xpos[3 * b + 1], 2) +
                                     std::pow(d->geom_xpos[3 * a + 2] - d->geom_xpos[3 * b + 2], 2)) -
                           v->geom_size[3 * a] - v->geom_size[3 * b];
        EXPECT_GT(gap, 0.1) << name(v, a) << " " << name(v, b);
        continue;
      }
      dynamic.insert({name(v, a), name(v, b)});
    }
  mj_deleteData(d);
  for (int i = 0; i < p->npair; ++i) {
    const int g1 = p->pair_geom1[i], g2 = p->pair_geom2[i];
    pairs.insert(g1 < g2 ? std::pair{name(p, g1), name(p, g2)} : std::pair{name(p, g2), name(p, g1)});
    const int g = p->geom_priority[g1] > p->geom_priority[g2] ? g1 : g2;
    EXPECT_NE(p->geom_priority[g1], p->geom_priority[g2]);
    EXPECT_EQ(p->pair_dim[i], p->geom_condim[g]);
    EXPECT_TRUE(same(p->pair_solref + mjNREF * i, p->geom_solref + mjNREF * g, mjNREF));
    EXPECT_TRUE(same(p->pair_solimp + mjNIMP * i, p->geom_solimp + mjNIMP * g, mjNIMP));
    const mjtNum* f = p->geom_friction + 3 * g;
    const mjtNum want[5] = {f[0], f[0], f[1], f[2], f[2]};
    EXPECT_TRUE(same(p->pair_friction + 5 * i, want, 5));
    EXPECT_EQ(p->pair_margin[i], std::max(p->geom_margin[g1], p->geom_margin[g2]));
    EXPECT_EQ(p->pair_gap[i], std::max(p->geom_gap[g1], p->geom_gap[g2]));
  }
  EXPECT_EQ(pairs, dynamic);
  EXPECT_EQ(static_cast<int>(pairs.size()), p->npair);  // no pair twice
}

TEST(SceneModels, PhysicsModelLeavesOutOnlyDrawnGeoms) {
  for (const char* terrain : kTerrains) {
    SCOPED_TRACE(terrain);
    Models m(onTerrain(terrain));
    const mjModel *p = m.physics, *v = m.visual;
    // The tree, the actuators, the constraints and the state layout are the same.
    EXPECT_EQ(p->nbody, v->nbody);
    EXPECT_EQ(p->njnt, v->njnt);
    EXPECT_EQ(p->nq, v->nq);
    EXPECT_EQ(p->nv, v->nv);
    EXPECT_EQ(p->nu, v->nu);
    EXPECT_EQ(p->neq, v->neq);
    EXPECT_EQ(p->ntendon, v->ntendon);
    EXPECT_EQ(p->nsite, v->nsite);
    // Cameras and lights are drawn only: the renderer's visual model keeps them.
    EXPECT_EQ(p->ncam, 0);
    EXPECT_EQ(p->nlight, 0);
    EXPECT_GT(v->ncam, 0);
    EXPECT_EQ(p->nexclude, v->nexclude);
    EXPECT_EQ(p->nuserdata, v->nuserdata);
    EXPECT_TRUE(same(p->body_mass, v->body_mass, p->nbody));
    EXPECT_TRUE(same(p->body_inertia, v->body_inertia, 3 * p->nbody));
    EXPECT_TRUE(same(p->body_ipos, v->body_ipos, 3 * p->nbody));
    EXPECT_TRUE(same(p->body_pos, v->body_pos, 3 * p->nbody));
    EXPECT_TRUE(same(p->body_quat, v->body_quat, 4 * p->nbody));
    EXPECT_TRUE(same(p->jnt_axis, v->jnt_axis, 3 * p->njnt));
    EXPECT_TRUE(same(p->dof_damping, v->dof_damping, p->nv));
    EXPECT_TRUE(same(p->qpos0, v->qpos0, p->nq));
    EXPECT_TRUE(same(p->actuator_gainprm, v->actuator_gainprm, mjNGAIN * p->nu));
    EXPECT_TRUE(same(p->actuator_biasprm, v->actuator_biasprm, mjNBIAS * p->nu));
    // The constraint solver scales its tolerance by the mean inertia at qpos0.
    EXPECT_EQ(p->stat.meaninertia, v->stat.meaninertia);
    // Every physics geom is a visual geom, in the same order; every geom left out collides with
    // nothing and is in group 2 (the machine's drawn geoms).
    int j = 0, dropped = 0;
    for (int i = 0; i < p->ngeom; ++i, ++j) {
      for (; j < v->ngeom && !sameGeom(p, i, v, j); ++j) {
        EXPECT_EQ(v->geom_contype[j], 0) << "visual geom " << j;
        EXPECT_EQ(v->geom_conaffinity[j], 0) << "visual geom " << j;
        EXPECT_EQ(v->geom_group[j], 2) << "visual geom " << j;
        ++dropped;
      }
      ASSERT_LT(j, v->ngeom) << "physics geom " << i << " has no twin in the visual model";
    }
    dropped += v->ngeom - j;
    // grader.xml: 184 drawn-only geoms (the rest are the 6 tyres and the scene's terrain).
    EXPECT_EQ(dropped, 184);
    EXPECT_EQ(p->ngeom + dropped, v->ngeom);
    for (const char* tyre : {"tyre_fl", "tyre_fr", "tyre_rl_f", "tyre_rl_b", "tyre_rr_f", "tyre_rr_b"})
      EXPECT_GE(mj_name2id(p, mjOBJ_GEOM, tyre), 0) << tyre;
    expectPairsAreTheDynamicContacts(p, v);
  }
}

TEST(SceneModels, RendererPoseIsThePhysicsFrames) {
  for (const char* terrain : {kTerrains[0], kTerrains[3]}) {
    SCOPED_TRACE(terrain);
    Simulation sim(onTerrain(terrain), GRADER_SIM_MODELS_DIR);
    sim.settle();
    for (int k = 0; k < 200; ++k) sim.step();  // moving: the pose lags qpos by one step
    const mjModel* pm = sim.model();
    const mjData* pd = sim.data();
    mjModel* vm = sim.compileVisualModel();
    mjData* vd = mj_makeData(vm);
    mju_copy(vd->qpos, sim.posedQpos(), vm->nq);
    mj_kinematics(vm, vd);
    mj_comPos(vm, vd);
    mj_camlight(vm, vd);
    EXPECT_TRUE(same(vd->xpos, pd->xpos, 3 * pm->nbody));
    EXPECT_TRUE(same(vd->xquat, pd->xquat, 4 * pm->nbody));
    EXPECT_TRUE(same(vd->xmat, pd->xmat, 9 * pm->nbody));
    EXPECT_TRUE(same(vd->subtree_com, pd->subtree_com, 3 * pm->nbody));
    EXPECT_TRUE(same(vd->site_xpos, pd->site_xpos, 3 * pm->nsite));
    EXPECT_TRUE(same(vd->cam_xpos, pd->cam_xpos, 3 * pm->ncam));
    const int tp = mj_name2id(pm, mjOBJ_GEOM, "tyre_fl"), tv = mj_name2id(vm, mjOBJ_GEOM, "tyre_fl");
    EXPECT_TRUE(same(vd->geom_xpos + 3 * tv, pd->geom_xpos + 3 * tp, 3));
    // And the current qpos is a step ahead of what the frames show.
    EXPECT_FALSE(same(pd->qpos, sim.posedQpos(), pm->nq));
    mj_deleteData(vd);
    mj_deleteModel(vm);
  }
}

std::map<std::string, std::string> optionOf(const std::string& xml, const std::string& label) {
  tinyxml2::XMLDocument doc;
  EXPECT_EQ(doc.Parse(xml.c_str()), tinyxml2::XML_SUCCESS) << label;
  std::map<std::string, std::string> out;
  const tinyxml2::XMLElement* o = doc.RootElement() ? doc.RootElement()->FirstChildElement("option") : nullptr;
  EXPECT_NE(o, nullptr) << label << " has no <option>";
  for (const tinyxml2::XMLAttribute* a = o ? o->FirstAttribute() : nullptr; a; a = a->Next()) out[a->Name()] = a->Value();
  return out;
}

// The scene files are what mujoco-simulate and the mujoco_testspeed ctests load: they step with
// the options the scenarios run with (the default 2 ms step).
TEST(SceneModels, SceneFilesSetTheOptionsTheRunsUse) {
  const std::map<std::string, const char*> files = {
      {"flat", kTerrains[0]}, {"slope", kTerrains[1]}, {"platform", kTerrains[3]}};
  for (const auto& [name, terrain] : files) {
    const std::string path = std::string(GRADER_SIM_MODELS_DIR) + "/scene_" + name + ".xml";
    const Scenario sc = onTerrain(terrain);
    EXPECT_EQ(optionOf(readAll(path), path), optionOf(buildSceneXml(sc, GRADER_SIM_MODELS_DIR), "builder")) << path;
    // And MuJoCo reads them alike.
    char err[512] = "";
    mjModel* file = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
    ASSERT_NE(file, nullptr) << err;
    mjModel* run = compileScene(sc, GRADER_SIM_MODELS_DIR);
    EXPECT_EQ(file->opt.timestep, run->opt.timestep) << path;
    EXPECT_EQ(file->opt.integrator, run->opt.integrator) << path;
    EXPECT_EQ(file->opt.cone, run->opt.cone) << path;
    EXPECT_EQ(file->opt.solver, run->opt.solver) << path;
    EXPECT_EQ(file->opt.iterations, run->opt.iterations) << path;
    EXPECT_EQ(file->opt.noslip_iterations, run->opt.noslip_iterations) << path;
    EXPECT_EQ(file->opt.jacobian, run->opt.jacobian) << path;
    EXPECT_EQ(file->opt.impratio, run->opt.impratio) << path;
    EXPECT_EQ(run->opt.integrator, mjINT_EULER);
    mj_deleteModel(file);
    mj_deleteModel(run);
  }
}

// `grader-sim scene` prints a self-contained scene: MuJoCo's own loader opens it from any folder
// (2.2.2 resolves an include against the including file's folder, even an absolute one) and it
// compiles to the model the renderer draws: the same bodies, geoms and masses.
TEST(SceneModels, SceneOutputOpensFromAnotherFolder) {
  const Scenario sc = onTerrain(kTerrains[2]);
  const std::string dir = ::testing::TempDir() + "scene_output_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  const std::string path = dir + "/scene.xml";
  std::ofstream(path) << buildSceneXml(sc, GRADER_SIM_MODELS_DIR);
  char err[512] = "";
  mjModel* m = mj_loadXML(path.c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  mjModel* v = compileScene(sc, GRADER_SIM_MODELS_DIR, MachineModel::Visual);
  EXPECT_EQ(m->nbody, v->nbody);
  EXPECT_EQ(m->ngeom, v->ngeom);
  EXPECT_EQ(m->njnt, v->njnt);
  for (int b = 0; b < m->nbody; ++b) EXPECT_EQ(m->body_mass[b], v->body_mass[b]) << b;
  mj_deleteModel(m);
  mj_deleteModel(v);
  std::remove(path.c_str());
  ::rmdir(dir.c_str());
}

// A ramp's or profile's heights live in a file beside the scene (MuJoCo 2.2.2 reads an hfield's
// heights from a file only): scene.xml with road.bin loads to the heights the simulator compiles;
// the printed scene says that its road is level.
TEST(SceneModels, SceneOutputCarriesTheRoadsHeights) {
  Scenario sc = onTerrain(kTerrains[2]);
  ASSERT_FALSE(roadHeightsBin(sc).empty()) << "the case must have a road";
  const std::string dir = ::testing::TempDir() + "scene_road_" + std::to_string(::getpid());
  ASSERT_EQ(::mkdir(dir.c_str(), 0755), 0);
  std::ofstream(dir + "/road.bin", std::ios::binary) << roadHeightsBin(sc);
  std::ofstream(dir + "/scene.xml") << buildSceneXml(sc, GRADER_SIM_MODELS_DIR, "road.bin");
  char err[512] = "";
  mjModel* m = mj_loadXML((dir + "/scene.xml").c_str(), nullptr, err, sizeof err);
  ASSERT_NE(m, nullptr) << err;
  mjModel* v = compileScene(sc, GRADER_SIM_MODELS_DIR, MachineModel::Visual);
  const int hm = mj_name2id(m, mjOBJ_HFIELD, "road"), hv = mj_name2id(v, mjOBJ_HFIELD, "road");
  ASSERT_GE(hm, 0);
  ASSERT_EQ(m->hfield_nrow[hm], v->hfield_nrow[hv]);
  ASSERT_EQ(m->hfield_ncol[hm], v->hfield_ncol[hv]);
  float worst = 0;
  for (int i = 0; i < m->hfield_nrow[hm] * m->hfield_ncol[hm]; ++i)
    worst = std::max(worst, std::fabs(m->hfield_data[m->hfield_adr[hm] + i] - v->hfield_data[v->hfield_adr[hv] + i]));
  EXPECT_LE(worst, 1e-6f) << "the file's heights against the compiled ones (float32 both)";
  for (int k = 0; k < 4; ++k) EXPECT_EQ(m->hfield_size[4 * hm + k], v->hfield_size[4 * hv + k]);
  mj_deleteModel(m);
  mj_deleteModel(v);
  EXPECT_NE(buildSceneXml(sc, GRADER_SIM_MODELS_DIR).find("this hfield is level"), std::string::npos);
  std::remove((dir + "/scene.xml").c_str());
  std::remove((dir + "/road.bin").c_str());
  ::rmdir(dir.c_str());
}

}  // namespace
