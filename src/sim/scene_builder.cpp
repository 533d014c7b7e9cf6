#include "sim/scene_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "core/input_error.h"
#include "sim/drive_registry.h"
#include "sim/hfield_contact.h"

namespace gs {

namespace {

double gradeAngle(const TerrainSpec& t) { return std::atan(t.grade_percent / 100.0); }

const RoadProfile& roadOf(const TerrainSpec& t) {
  if (!t.road) throw std::logic_error("terrain ramp/profile without its road (buildRoadProfile not called)");
  return *t.road;
}

// A ramp or profile as one MuJoCo height field: nrow = 2 rows at y = +-half width (a cross-slope
// is linear in y, so two rows hold it exactly), one column every terrain.profile_cell_m along x.
// One geom for the whole road: no joins between geoms for a tyre to meet (hfield_contact.h).
// The geom sits at the lowest height, the samples are [0, 1] of size z above it (MuJoCo's scale).
struct RoadField {
  double xa = 0, xb = 0, w = 0, zmin = 0, range = 1;
  int ncol = 0;
  std::vector<float> data;  // row-major, row 0 at y = -w (MuJoCo's order)
};

RoadField roadField(const Scenario& sc) {
  const RoadProfile& road = roadOf(sc.terrain);
  RoadField f;
  f.w = sc.params.get("terrain.ramp_half_width_m");
  const double margin = sc.params.get("terrain.profile_margin_m");
  f.xa = road.firstX() - margin;
  f.xb = road.lastX() + margin;
  f.ncol = static_cast<int>(std::ceil((f.xb - f.xa) / sc.params.get("terrain.profile_cell_m"))) + 1;
  std::vector<double> z(2 * static_cast<std::size_t>(f.ncol));
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < f.ncol; ++i) {
      const double x = f.xa + (f.xb - f.xa) * i / (f.ncol - 1), y = j == 0 ? -f.w : f.w;
      z[static_cast<std::size_t>(j * f.ncol + i)] = road.height(x) + road.crossSlope(x) * y;
    }
  f.zmin = *std::min_element(z.begin(), z.end());
  const double zmax = *std::max_element(z.begin(), z.end());
  f.range = zmax > f.zmin ? zmax - f.zmin : 1.0;  // a level road: any size z, every sample at 0
  for (double v : z) f.data.push_back(static_cast<float>((v - f.zmin) / f.range));
  return f;
}

// MuJoCo 2.2.2's hfield takes its heights from a file or from mjModel after compiling (no
// elevation attribute yet): the scene declares the grid, compileScene fills it (fillRoad).
void roadHeightField(const Scenario& sc, std::ostringstream& asset, std::ostringstream& body) {
  const RoadProfile& road = roadOf(sc.terrain);
  const RoadField f = roadField(sc);
  const double xa = f.xa, xb = f.xb, w = f.w;
  asset << "    <hfield name=\"road\" nrow=\"2\" ncol=\"" << f.ncol << "\" size=\"" << (xb - xa) / 2 << " " << w << " "
        << f.range << " " << sc.params.get("terrain.profile_base_m") << "\"/>\n";
  body << "    <geom name=\"ground\" type=\"hfield\" hfield=\"road\" class=\"terrain\" pos=\"" << (xa + xb) / 2 << " 0 " << f.zmin
       << "\"/>\n";
  // Level ground from the field's ends to the edge of the world, colliding with nothing (the
  // contact holds the end heights there); in both models, so they keep the same terrain geoms.
  const double L = sc.params.get("terrain.ground_size_m");
  for (const auto& [x0, x1] : {std::pair{-L, xa}, std::pair{xb, L}}) {
    if (x1 <= x0) continue;
    const double xe = x0 == -L ? xa : xb, ze = road.height(xe), c = road.crossSlope(xe), depth = 1.0 + std::fabs(c) * w;
    body << "    <geom type=\"box\" group=\"2\" material=\"scene_ground\" contype=\"0\" conaffinity=\"0\" pos=\"" << (x0 + x1) / 2
         << " 0 " << ze - depth / 2 << "\" size=\"" << (x1 - x0) / 2 << " " << w << " " << depth / 2 << "\" euler=\""
         << std::atan(c) << " 0 0\"/>\n";
  }
}

}  // namespace

double terrainPitch(const TerrainSpec& t, double x) {
  switch (t.type) {
    case TerrainType::Slope: return gradeAngle(t);
    case TerrainType::Ramp:
    case TerrainType::Profile: return std::atan(roadOf(t).grade(x));
    default: return 0.0;
  }
}

double terrainHeight(const TerrainSpec& t, double x) {
  switch (t.type) {
    case TerrainType::Slope: return t.grade_percent / 100.0 * x;
    case TerrainType::Ramp:
    case TerrainType::Profile: return roadOf(t).height(x);
    default: return 0.0;
  }
}

namespace {

// The solver options of every scene, the shipped scene files' too (a test compares them).
// Semi-implicit Euler: MuJoCo 2.2.2 integrates joint damping implicitly in it, which is where this
// machine is stiff (articulation, lean and steer dampers); "implicit" adds only the velocity
// derivatives of actuators and passive forces, and the position servos and motors have none. Every
// physics check was made with it. The cone only shapes MuJoCo's own friction: the runs have none
// (tyre and terrain contacts are normal-only), so elliptic and pyramidal give the same bytes, and
// elliptic keeps a scene file's friction independent of the heading in mujoco-simulate.
constexpr const char* kSceneOptions = "integrator=\"Euler\" cone=\"elliptic\"";
// The physics model collides only its predefined pairs, every tyre against every terrain geom
// (the only geoms that collide: grader.xml, the terrain class): MuJoCo skips its broad phase and
// its tests of pairs that cannot touch (the tyres against each other across the machine). The
// visual model and `grader-sim scene` keep dynamic collision, so a scene file stays editable.
constexpr const char* kPhysicsCollision = " collision=\"predefined\"";
// grader.xml's contract: the six tyre collision geoms.
constexpr const char* kTyreGeoms[] = {"tyre_fl", "tyre_fr", "tyre_rl_f", "tyre_rl_b", "tyre_rr_f", "tyre_rr_b"};

// The scene with `machineFile` as its include. The physics model gets no textures: they are drawn
// only, and MuJoCo builds their pixels at compile time (the two here were 90 % of a compile).
std::string sceneXml(const Scenario& given, const std::string& machineFile, MachineModel which) {
  Scenario sc = given;  // the road from the fields as they are now (a sweep may have set them)
  buildRoadProfile(sc.terrain, sc.params, sc.file);
  const bool visual = which == MachineModel::Visual;
  const double L = sc.params.get("terrain.ground_size_m");
  std::ostringstream os, roadAsset, road;
  for (std::ostringstream* o : {&os, &roadAsset, &road}) o->precision(10);
  if (sc.terrain.road) roadHeightField(sc, roadAsset, road);
  os << "<mujoco model=\"" << sc.name << "\">\n"
     << "  <include file=\"" << machineFile << "\"/>\n"
     << "  <option timestep=\"" << sc.timestep_s << "\" " << kSceneOptions << (visual ? "" : kPhysicsCollision) << "/>\n"
     << "  <size nuserdata=\"" << frontDriveStateSize(sc.hydraulics) << "\"/>\n"
     << "  <visual><headlight ambient=\"0.3 0.3 0.3\" diffuse=\"0.5 0.5 0.5\"/><quality shadowsize=\"4096\"/></visual>\n"
     << "  <asset>\n";
  if (visual)
    os << "    <texture name=\"scene_sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.7 0.9\" rgb2=\"0.95 0.95 1\" width=\"512\" height=\"512\"/>\n"
       << "    <texture name=\"scene_ground\" type=\"2d\" builtin=\"checker\" rgb1=\"0.62 0.52 0.38\" rgb2=\"0.55 0.46 0.33\" mark=\"edge\" markrgb=\"0.4 0.33 0.24\" width=\"512\" height=\"512\"/>\n";
  os << "    <material name=\"scene_ground\"" << (visual ? " texture=\"scene_ground\" texrepeat=\"0.5 0.5\" texuniform=\"true\"" : "")
     << " reflectance=\"0\"/>\n"
     << roadAsset.str() << "  </asset>\n"
     << "  <default><default class=\"terrain\"><geom material=\"scene_ground\" contype=\"1\" conaffinity=\"1\" condim=\"1\"/></default></default>\n"
     << "  <worldbody>\n";
  if (visual)  // drawn only; MuJoCo poses every light each step
    os << "    <light name=\"sun\" directional=\"true\" pos=\"0 0 50\" dir=\"-0.3 0.2 -1\" castshadow=\"true\" diffuse=\"0.7 0.7 0.7\"/>\n";
  std::vector<std::string> terrain = {"ground"};  // the geoms of class terrain, for the pairs
  switch (sc.terrain.type) {
    case TerrainType::Flat:
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" size=\"" << L << " " << L << " 1\"/>\n";
      break;
    case TerrainType::Slope: {
      const double a = gradeAngle(sc.terrain);
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" size=\"" << L << " " << L
         << " 1\" euler=\"0 " << -a << " 0\"/>\n";
      break;
    }
    case TerrainType::Ramp:
    case TerrainType::Profile: os << road.str(); break;
    case TerrainType::Platform: {
      const double drop = sc.params.get("platform.ground_drop_m");
      os << "    <geom name=\"ground\" type=\"plane\" class=\"terrain\" pos=\"0 0 " << -drop << "\" size=\"" << L
         << " " << L << " 1\"/>\n";
      // Stands under the rear frame and the front frame: visual only, the weld holds the machine.
      os << "    <geom name=\"stand_rear\" type=\"box\" pos=\"0 0 " << (0.3 - drop) / 2 << "\" size=\"0.5 0.8 "
         << (0.3 + drop) / 2 << "\" rgba=\"0.3 0.3 0.35 1\" contype=\"0\" conaffinity=\"0\"/>\n";
      break;
    }
  }
  int k = 0;
  for (const Obstacle& o : sc.terrain.obstacles) {
    const double z = terrainHeight(sc.terrain, o.x_m);
    terrain.push_back("obstacle_" + std::to_string(k++));
    os << "    <geom name=\"" << terrain.back() << "\" type=\"box\" class=\"terrain\" rgba=\"0.5 0.5 0.5 1\" pos=\""
       << o.x_m << " " << o.y_m << " " << z + o.height_m / 2 << "\" size=\"" << o.length_m / 2 << " "
       << o.width_m / 2 << " " << o.height_m / 2 << "\" euler=\"0 " << -terrainPitch(sc.terrain, o.x_m) << " 0\"/>\n";
  }
  os << "  </worldbody>\n";
  if (!visual) {
    // Parameters are filled in after compiling (setPairsFromGeoms), from the geoms themselves.
    os << "  <contact>\n";
    for (const std::string& g : terrain)
      for (const char* tyre : kTyreGeoms) os << "    <pair geom1=\"" << g << "\" geom2=\"" << tyre << "\"/>\n";
    os << "  </contact>\n";
  }
  if (sc.terrain.type == TerrainType::Platform)
    os << "  <equality><weld name=\"platform\" body1=\"rear_frame\"/></equality>\n";
  os << "</mujoco>\n";
  return os.str();
}

// The name the scene includes the machine by; both files are in a MuJoCo virtual file system.
constexpr const char* kMachineVfsName = "grader.xml";
constexpr const char* kSceneVfsName = "scene.xml";

// Compiles `scene` with `machine` as the file it includes; null and MuJoCo's message on failure.
mjModel* loadFromMemory(const std::string& scene, const std::string& machine, std::string* error) {
  mjVFS vfs;
  mj_defaultVFS(&vfs);
  for (const auto& [name, text] : {std::pair{kSceneVfsName, &scene}, std::pair{kMachineVfsName, &machine}}) {
    if (mj_makeEmptyFileVFS(&vfs, name, static_cast<int>(text->size())) != 0) {
      mj_deleteVFS(&vfs);
      *error = "cannot build the scene in memory";
      return nullptr;
    }
    std::memcpy(vfs.filedata[mj_findFileVFS(&vfs, name)], text->data(), text->size());
  }
  char err[1024] = "";
  mjModel* m = mj_loadXML(kSceneVfsName, &vfs, err, sizeof(err));
  mj_deleteVFS(&vfs);
  *error = err;
  for (char& c : *error)
    if (c == '\n') c = ' ';
  return m;
}

}  // namespace

std::string roadHeightsBin(const Scenario& given) {
  Scenario sc = given;
  buildRoadProfile(sc.terrain, sc.params, sc.file);
  if (!sc.terrain.road) return {};
  const RoadField f = roadField(sc);
  // MuJoCo's custom hfield file: int32 nrow, int32 ncol, then nrow x ncol float32, row-major.
  const std::int32_t dims[2] = {2, f.ncol};
  std::string bytes(reinterpret_cast<const char*>(dims), sizeof dims);
  bytes.append(reinterpret_cast<const char*>(f.data.data()), f.data.size() * sizeof(float));
  return bytes;
}

std::string buildSceneXml(const Scenario& sc, const std::string& modelsDir, const std::string& roadFile) {
  // Self-contained: the machine's elements in place of the include. MuJoCo 2.2.2 puts the including
  // file's folder in front of even an absolute include path, so an include opens only from the
  // folder it names; the inlined scene opens anywhere, on any machine.
  const std::string machinePath = modelsDir + "/grader.xml";
  const std::string machine = machineXml(machinePath, MachineModel::Visual);
  std::size_t root = machine.find("\n<mujoco");
  root = root == std::string::npos ? machine.find("<mujoco") : root + 1;
  const std::size_t open = machine.find('>', root), close = machine.rfind("</mujoco>");
  if (root == std::string::npos || open == std::string::npos || close == std::string::npos || close < open)
    throw InputError(machinePath, 0, "not an MJCF file (expected a <mujoco> root)");
  std::string scene = sceneXml(sc, machinePath, MachineModel::Visual);
  // The road's heights (a ramp or profile): MuJoCo 2.2.2 reads an hfield's from a file only, so a
  // printed scene declares the grid level and says so; with a file beside it, it carries them.
  const std::size_t hf = scene.find("<hfield name=\"road\" ");
  if (hf != std::string::npos) {
    const std::size_t sz = scene.find(" size=", hf);
    if (!roadFile.empty())
      scene.replace(hf, sz - hf, "<hfield name=\"road\" file=\"" + roadFile + "\"");
    else
      scene.insert(hf, "<!-- the road's heights are not in a printed scene (MuJoCo 2.2.2 reads them from a file only):\n"
                       "         this hfield is level; grader-sim scene SCENARIO -o DIR writes it with DIR/road.bin -->\n    ");
  }
  const std::string include = "  <include file=\"" + machinePath + "\"/>\n";
  scene.replace(scene.find(include), include.size(),
                "  <!-- the machine, " + machinePath + ", inlined -->" + machine.substr(open + 1, close - open - 1));
  return scene;
}

void setPairsFromGeoms(mjModel* m) {
  for (int i = 0; i < m->npair; ++i) {
    const int g1 = m->pair_geom1[i], g2 = m->pair_geom2[i];
    // MuJoCo's rule for geoms of different priority: the higher one's parameters. Equal
    // priorities would mix (solmix); grader.xml gives the tyres priority 1 so that they never do.
    if (m->geom_priority[g1] == m->geom_priority[g2])
      throw std::logic_error("contact pair of geoms with equal priority: their mix is not reproduced");
    const int g = m->geom_priority[g1] > m->geom_priority[g2] ? g1 : g2;
    m->pair_dim[i] = m->geom_condim[g];
    std::memcpy(m->pair_solref + mjNREF * i, m->geom_solref + mjNREF * g, sizeof(mjtNum) * mjNREF);
    std::memcpy(m->pair_solimp + mjNIMP * i, m->geom_solimp + mjNIMP * g, sizeof(mjtNum) * mjNIMP);
    // Sliding, torsional and rolling friction, each used for both of its directions.
    const mjtNum* f = m->geom_friction + 3 * g;
    const mjtNum pairFriction[5] = {f[0], f[0], f[1], f[2], f[2]};
    std::memcpy(m->pair_friction + 5 * i, pairFriction, sizeof pairFriction);
    m->pair_margin[i] = std::max(m->geom_margin[g1], m->geom_margin[g2]);
    m->pair_gap[i] = std::max(m->geom_gap[g1], m->geom_gap[g2]);
  }
}

mjModel* compileScene(const Scenario& sc, const std::string& modelsDir, MachineModel which) {
  const std::string machineFile = modelsDir + "/grader.xml";
  std::string err;
  mjModel* m = loadFromMemory(sceneXml(sc, kMachineVfsName, which), machineXml(machineFile, which), &err);
  if (m) {
    setPairsFromGeoms(m);
    installHFieldSphereContact();
    unboundHFields(m);
    Scenario withRoad = sc;
    buildRoadProfile(withRoad.terrain, withRoad.params, withRoad.file);
    if (withRoad.terrain.road) {
      const RoadField f = roadField(withRoad);
      const int h = mj_name2id(m, mjOBJ_HFIELD, "road");
      std::copy(f.data.begin(), f.data.end(), m->hfield_data + m->hfield_adr[h]);
    }
    return m;
  }
  if (which == MachineModel::Physics) {
    // MuJoCo's message names lines of the filtered copy: the file as written gives its own lines.
    std::string fullErr;
    if (mjModel* full = loadFromMemory(sceneXml(sc, kMachineVfsName, MachineModel::Visual),
                                       machineXml(machineFile, MachineModel::Visual), &fullErr)) {
      mj_deleteModel(full);
      err += " (in the physics model, without the drawn-only geoms)";
    } else {
      err = fullErr;
    }
  }
  throw InputError(machineFile, 0, "MuJoCo rejected the scene (" + err + ")");
}

}  // namespace gs
